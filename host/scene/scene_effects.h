// The effects a glTF scene can mark beyond diffuse polygon lights (host/scene/README.md, issue 7):
//   - a band-limited angular emission profile on a polygon light (SHCLIP_polygon_light.emission):
//     zonal about the light's front normal, given as Legendre coefficients a_l, l < N <= 16:
//       L(x, w) = radiance * sum_l a_l P_l(w . front_normal)   for w leaving the front face;
//   - portals (the SHCLIP_portal node extension): planar polygons through which an environment
//     map file is seen;
//   - a homogeneous participating medium filling the scene (the file-level SHCLIP_medium
//     extension): extinction, single-scattering albedo and a phase function (isotropic,
//     Henyey-Greenstein with g, or Schlick with k).
// The make_* functions validate their values and throw shclip::InvalidInput naming the problem.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

namespace shclip::host {

// The largest order of an emission profile: the BRDF SH table's order (host/brdf_sh).
inline constexpr std::size_t kMaximumEmissionProfileOrder = 16;
// Points in [0, 1] (cos theta over the front hemisphere) at which a profile must be >= 0.
inline constexpr int kEmissionProfileCheckPoints = 1025;

// sum_l coefficients[l] P_l(cos_theta) (shclip::legendre_polynomial).
double evaluate_zonal_emission_profile(const std::vector<double>& legendre_coefficients, double cos_theta);
// Checks 1..kMaximumEmissionProfileOrder finite coefficients whose profile is >= 0 (within
// 1e-9 of the largest coefficient magnitude) at kEmissionProfileCheckPoints evenly spaced
// cos theta in [0, 1]: emitted radiance cannot be negative.
void check_zonal_emission_profile(const std::vector<double>& legendre_coefficients);

// A polygonal window onto an environment map, in world space. Front: the side from which the
// vertices run counter-clockwise (as a light's front); shading points in front see the
// environment through it.
struct PolygonPortal {
  std::string name;
  std::vector<glm::dvec3> vertices;  // world space, counter-clockwise seen from the front
  glm::dvec3 front_normal{0.0};
  std::string environment_path;      // EXR or HDR file, resolved against the glTF's folder
};

enum class PhaseFunctionKind { isotropic, henyey_greenstein, schlick };

struct HomogeneousMedium {
  double extinction = 0.0;        // sigma_t, 1/m, > 0
  glm::dvec3 albedo{0.0};         // sigma_s / sigma_t per RGB channel, in [0, 1]
  PhaseFunctionKind phase = PhaseFunctionKind::isotropic;
  double phase_parameter = 0.0;   // Henyey-Greenstein g or Schlick k, in (-1, 1); 0 for isotropic
};

// "isotropic", "henyey-greenstein", "schlick", or throws InvalidInput listing them.
PhaseFunctionKind parse_phase_function_kind(const std::string& name);
HomogeneousMedium make_homogeneous_medium(double extinction, glm::dvec3 albedo, PhaseFunctionKind phase,
                                          double phase_parameter);

}  // namespace shclip::host
