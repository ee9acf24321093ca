#include "glsl_baselines.h"

#ifdef SHCLIP_HAVE_GLSL_AS_CPP
#include "arvo_glsl_shim.h"
#include "ltc_glsl_shim.h"
#endif

namespace shclip::testing {

#ifdef SHCLIP_HAVE_GLSL_AS_CPP
namespace {

std::vector<float> xyz_of(const BaselineCase& c) {
  std::vector<float> xyz;
  for (const auto& v : c.vertices) xyz.insert(xyz.end(), {float(v.x), float(v.y), float(v.z)});
  return xyz;
}

// SHCLIP_AXIAL_MOMENT_AUTOMATIC (arvo_phong.glsl).
constexpr int kGlslAutomaticMethod = 0;

}  // namespace
#endif

std::vector<BaselineIntegrator> glsl_baseline_integrators() {
  std::vector<BaselineIntegrator> integrators;
#ifdef SHCLIP_HAVE_GLSL_AS_CPP
  integrators.push_back({"glsl as c++, arvo (automatic)", "float", BaselineKind::arvo_phong,
                         [](const BaselineCase& c) {
                           const std::vector<float> xyz = xyz_of(c);
                           const float normal[3] = {float(c.normal.x), float(c.normal.y), float(c.normal.z)};
                           const float axis[3] = {float(c.axis.x), float(c.axis.y), float(c.axis.z)};
                           return double(glsl_arvo::integrate_phong_over_polygon_light(
                                             xyz.data(), int(xyz.size() / 3), normal, axis, c.exponent, false,
                                             kGlslAutomaticMethod)
                                             .brdf_times_cosine);
                         },
                         true});
  integrators.push_back({"glsl as c++, ltc", "float", BaselineKind::ltc,
                         [](const BaselineCase& c) {
                           const std::vector<float> xyz = xyz_of(c);
                           const glsl_ltc::Coefficients coefficients{
                               float(c.coefficients.m00), float(c.coefficients.m02), float(c.coefficients.m11),
                               float(c.coefficients.m20), float(c.coefficients.magnitude), float(c.coefficients.fresnel)};
                           return double(glsl_ltc::ltc_distribution_integral(xyz.data(), int(xyz.size() / 3), coefficients));
                         },
                         true});
#endif
  return integrators;
}

}  // namespace shclip::testing
