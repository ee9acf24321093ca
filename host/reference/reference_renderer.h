// The `reference` method: the exact image of an unshadowed scene, on the CPU, deterministic.
//
// Per pixel of the ray-cast G-buffer (host/raycast/gbuffer.h):
//   - a camera ray that sees a light itself (emitter_visibility.h: nearer than the surface, the
//     front of a one-sided light or either face of a two-sided one) gives the light's radiance;
//   - otherwise a surface hit gives the sum over the scene's lights, in their order, of
//     integrate_polygon_light (polygon_light_integral.h): the light's polygon clipped to the
//     normal's hemisphere, radiance * f(v, l) * cos(theta_l) integrated over it by adaptive
//     quadrature in long double, f the shared BRDF of the pixel's material. No shadows: every
//     light reaches every point on its lit side;
//   - a ray that hits nothing gives 0 (black background);
//   - in a scene with a medium (medium_scattering.h), each light's contribution to a surface is
//     attenuated by the transmittance from the light's centre, every pixel's radiance by the
//     transmittance along the eye ray's part inside the medium's region (up to the surface or the
//     light it sees, or to the region's exit), and the in-scattering of that part is added;
//   - a surface hit also gets the environment through the scene's portals (portal_integral.h;
//     in a medium attenuated from the portal's centre, and the eye ray scatters it in, as for a
//     light: medium_scattering.h).
// Each pixel's error estimate is the sum over its lights of the quadrature's estimates (a bound
// on |error| of each of its channels, in radiance units); emitter and background pixels have 0.
//
// Threads take rows in turn; each pixel depends only on its own inputs and the lights are summed
// in a fixed order, so the image does not change by a bit with the thread count.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "gbuffer.h"
#include "medium_scattering.h"
#include "polygon_light_integral.h"
#include "portal_integral.h"
#include "rgb_image.h"
#include "scene.h"
#include "shclip/ground_truth.h"

namespace shclip::host {

struct ReferenceRenderOptions {
  ground_truth::QuadratureOptions quadrature = reference_quadrature_options();
  int thread_count = 2;  // std::thread workers (the calling thread is one); <= 0: all cores
  // The BRDF integrated (polygon_light_integral.h): the shared GGX one, or Phong for `arvo`.
  ReferenceBrdf brdf = ReferenceBrdf::ggx;
  // A scene with a medium (medium_scattering.h): the quadrature along the eye rays.
  MediumQuadratureOptions medium;
  // A scene with portals (portal_integral.h): their quadrature, and the environment integrated:
  // 0 the maps themselves (bilinear), M > 0 their order-M SH projections (the truncation an SH
  // method makes, measured against the maps).
  ground_truth::QuadratureOptions portal_quadrature = portal_quadrature_options();
  int environment_order = 0;
  // Called after each finished row with (rows finished, total rows), from the worker threads but
  // never concurrently and with a rising count; may be empty (RenderProgressPrinter fits).
  std::function<void(int, int)> progress;
};

// In a medium a background pixel (a ray that hits nothing) has the in-scattering of its ray.
enum class PixelKind : std::uint8_t { background, surface, emitter };

struct ReferenceRender {
  RgbImage radiance;                       // linear RGB, W / (m^2 sr)
  std::vector<PixelKind> pixel_kind;       // per pixel (y * width + x)
  std::vector<float> error_estimate;       // per pixel (y * width + x), absolute, radiance units
  std::vector<float> integrand_evaluations;  // per pixel, how many integrand values it took
  double max_error_estimate = 0.0;         // over all pixels
  // Over pixels with a non-zero value: error estimate / the pixel's largest channel.
  double max_relative_error_estimate = 0.0;
  long long total_integrand_evaluations = 0;
  int surface_pixels = 0;  // shaded surface points
  int emitter_pixels = 0;  // pixels that see a light
};

// Shades a G-buffer of the scene (render_gbuffer of the same scene and size). Throws InvalidInput
// for a material that a pixel uses and the reference cannot integrate (roughness 0, see
// reference_brdf_material), or a G-buffer whose arrays do not match its size or the scene, and
// NotImplementedYet (render_plan.h) for a scene that marks an effect it cannot draw yet, and the
// environment map's errors (environment_map.h);
// shadows are not drawn (the image is unshadowed by definition).
ReferenceRender render_reference(const Scene& scene, const GBuffer& gbuffer, const ReferenceRenderOptions& options = {});
// The same, ray casting the G-buffer first (with options.thread_count threads).
ReferenceRender render_reference(const Scene& scene, int width, int height, const ReferenceRenderOptions& options = {});

// The settings of the finer quadrature the reference is checked against: a 10^4 times tighter
// tolerance and a deeper subdivision limit.
inline ground_truth::QuadratureOptions finer_quadrature_options() { return {1e-10L, 18}; }

// How a render compares with the finer quadrature on some of its surface pixels. Differences are
// per channel, between the render's float value and the finer double value.
struct FinerQuadratureCheck {
  int pixels_checked = 0;
  double max_difference = 0.0;           // radiance units
  double max_relative_difference = 0.0;  // over the pixel's largest channel
  // |difference| / (the render's estimate + the finer estimate + the float rounding of the value):
  // above 1 where the estimates failed to bound the difference.
  double max_difference_over_estimates = 0.0;
  int pixels_outside_estimates = 0;
};

// Recomputes pixel_count surface pixels of the render (evenly spaced in raster order among the
// surface pixels, and the one with the largest relative error estimate) with the finer options,
// on thread_count threads (portals with finer_portal_quadrature_options(), portal_integral.h).
// gbuffer and options.quadrature must be those the render was made with.
// Throws InvalidInput for a scene with a medium (the check covers the surface integrals alone).
FinerQuadratureCheck check_against_finer_quadrature(const Scene& scene, const GBuffer& gbuffer,
                                                    const ReferenceRender& render, int pixel_count,
                                                    const ground_truth::QuadratureOptions& finer = finer_quadrature_options(),
                                                    int thread_count = 2, ReferenceBrdf brdf = ReferenceBrdf::ggx);

// The per-pixel error estimates as an image (for an EXR file beside the render): R = the absolute
// estimate (radiance units, a bound for every channel), G = the estimate relative to the pixel's
// largest channel (0 where that is 0), B = the number of integrand evaluations the pixel took.
RgbImage error_estimate_image(const ReferenceRender& render);

}  // namespace shclip::host
