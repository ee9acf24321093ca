#include "glsl_integrators.h"

#include <string>

#ifdef SHCLIP_HAVE_GLSL_AS_CPP
#include "glsl_shim.h"
SHCLIP_DECLARE_GLSL_SHIM(stability_glsl_legendre)
SHCLIP_DECLARE_GLSL_SHIM(stability_glsl_zhf)
#endif

namespace shclip::testing {

namespace {

#ifdef SHCLIP_HAVE_GLSL_AS_CPP
// The entry points of one compiled instance of the GLSL library.
struct GlslEntryPoints {
  int (*clip_to_hemisphere)(const float*, int, const float*, float*);
  void (*project)(const float*, int, int, float*);
  float (*integrate_zonal_lobe)(const float*, int, int, float, float, const float*, int);
};

// The case's polygon as x, y, z floats (exact: the cases are float-exact). A case clipped away
// entirely is clipped again here by the GLSL clipper.
std::vector<float> glsl_polygon(const StabilityCase& c, const GlslEntryPoints& glsl) {
  const std::vector<Vector3<double>>& source = c.vertices.empty() ? c.unclipped_vertices : c.vertices;
  std::vector<float> xyz;
  for (const auto& v : source) xyz.insert(xyz.end(), {float(v.x), float(v.y), float(v.z)});
  if (!c.vertices.empty()) return xyz;
  const float normal[3] = {float(c.horizon_normal->x), float(c.horizon_normal->y), float(c.horizon_normal->z)};
  std::vector<float> clipped(3 * 72);
  const int count = glsl.clip_to_hemisphere(xyz.data(), int(source.size()), normal, clipped.data());
  clipped.resize(3 * count);
  return clipped;
}

StabilityIntegrator glsl_as_cpp_integrator(const std::string& name, const GlslEntryPoints& glsl) {
  StabilityIntegrator integrator;
  integrator.name = name;
  integrator.precision = "float";
  integrator.max_order = kStabilityMaxOrderFloat;
  integrator.evaluate = [glsl](const StabilityCase& c, int order, double* values) {
    const std::vector<float> xyz = glsl_polygon(c, glsl);
    const int count = int(xyz.size() / 3);
    if (c.lobe) {
      const float axis[3] = {float(c.lobe->axis.x), float(c.lobe->axis.y), float(c.lobe->axis.z)};
      values[0] = glsl.integrate_zonal_lobe(xyz.data(), count, int(c.lobe->shape.kind), float(c.lobe->shape.exponent),
                                            float(c.lobe->shape.asymmetry), axis, order);
      return true;
    }
    std::vector<float> basis(order * order);
    glsl.project(xyz.data(), count, order, basis.data());
    for (int i = 0; i < order * order; ++i) values[i] = basis[i];
    return true;
  };
  return integrator;
}
#endif

}  // namespace

bool glsl_as_cpp_available() {
#ifdef SHCLIP_HAVE_GLSL_AS_CPP
  return true;
#else
  return false;
#endif
}

std::vector<StabilityIntegrator> glsl_stability_integrators() {
  std::vector<StabilityIntegrator> integrators;
#ifdef SHCLIP_HAVE_GLSL_AS_CPP
  integrators.push_back(glsl_as_cpp_integrator(
      kGlslAsCppLegendreName, {stability_glsl_legendre::clip_to_hemisphere, stability_glsl_legendre::project,
                               stability_glsl_legendre::integrate_zonal_lobe}));
  integrators.push_back(glsl_as_cpp_integrator(
      "glsl as c++, zhf", {stability_glsl_zhf::clip_to_hemisphere, stability_glsl_zhf::project,
                           stability_glsl_zhf::integrate_zonal_lobe}));
#endif
  return integrators;
}

}  // namespace shclip::testing
