// The lighting shader's variant for a scene: the generated source of the diffuse-only quad-light
// scene compiles in none of the emitter, portal, medium or shadow code (checked on the source
// preprocessed by glslangValidator -E, with every method), and a plan with those effects does.
#include "lighting_shader_variant.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "gltf_scene_loader.h"

#ifndef SHCLIP_GLSLANG_VALIDATOR
#error "SHCLIP_GLSLANG_VALIDATOR must name glslangValidator"
#endif

namespace shclip::host {
namespace {

namespace fs = std::filesystem;

const std::string kScenes = SHCLIP_SCENES_DIRECTORY;
// The grid macros of brdf_sh_table.glsl (their values do not matter to the preprocessor).
const std::string kBrdfShDefines =
    "#define SHCLIP_BRDF_SH_TABLE_ROUGHNESS_COUNT 32\n#define SHCLIP_BRDF_SH_TABLE_VIEW_COUNT 64\n"
    "#define SHCLIP_BRDF_SH_TABLE_ORDER 16\n#define SHCLIP_BRDF_SH_TABLE_MINIMUM_ROUGHNESS 0.05\n"
    "#define SHCLIP_BRDF_SH_TABLE_MINIMUM_COS_THETA_VIEW 0.00390625\n";

struct Preprocessed {
  int exit_code = -1;
  std::string output;  // the preprocessed text, or the errors
};

// glslangValidator -E on the source (as a fragment shader).
Preprocessed preprocess(const std::string& source) {
  const fs::path directory = fs::temp_directory_path() / ("shclip_lighting_variant_" + std::to_string(::getpid()));
  fs::create_directories(directory);
  const fs::path input = directory / "lighting.frag", output = directory / "out.txt";
  std::ofstream(input) << source;
  const std::string command = std::string("'") + SHCLIP_GLSLANG_VALIDATOR + "' -E '" + input.string() + "' >'" +
                              output.string() + "' 2>&1";
  const int status = std::system(command.c_str());
  Preprocessed result;
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream in(output);
  std::ostringstream text;
  text << in.rdbuf();
  result.output = text.str();
  fs::remove_all(directory);
  return result;
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

const ShadingMethod kMethods[] = {ShadingMethod::sh, ShadingMethod::sh_legendre, ShadingMethod::ltc,
                                  ShadingMethod::arvo, ShadingMethod::mc};

TEST(LightingShaderVariant, TheDiffuseQuadSceneCompilesOnlyThePolygonLightCode) {
  const Scene scene = load_gltf_scene(kScenes + "/diffuse_quad.gltf").scene;
  const RenderPlan plan = make_deferred_renderer_plan(derive_scene_features(scene), "the test");
  for (ShadingMethod method : kMethods) {
    SCOPED_TRACE(shading_method_name(method));
    const std::string source = lighting_shader_source(method, 3, kBrdfShDefines, plan);
    EXPECT_TRUE(contains(source, "#define SHCLIP_FEATURE_POLYGON_LIGHTS\n"));
    for (const char* absent : {"#define SHCLIP_FEATURE_EMITTERS", "#define SHCLIP_FEATURE_PORTALS",
                               "#define SHCLIP_FEATURE_MEDIUM", "#define SHCLIP_FEATURE_SHADOWS"})
      EXPECT_FALSE(contains(source, absent)) << absent;
    const Preprocessed preprocessed = preprocess(source);
    ASSERT_EQ(preprocessed.exit_code, 0) << preprocessed.output;
    // The light loop is compiled in; no code of another effect is.
    EXPECT_TRUE(contains(preprocessed.output, "light_contribution(light, point)"));
    EXPECT_FALSE(contains(preprocessed.output, "emission_weighted_basis_integrals"));
    EXPECT_FALSE(contains(preprocessed.output, "medium_light_transmittance"));
    EXPECT_FALSE(contains(preprocessed.output, "medium_extinction"));
    // No shadow rays: neither the BVH traversal nor the estimator's visibility (mc's estimator is
    // compiled in with its unshadowed integrand).
    EXPECT_FALSE(contains(preprocessed.output, "shclip_trace_visibility"));
    EXPECT_FALSE(contains(preprocessed.output, "shclip_mc_segment_visibility"));
    EXPECT_FALSE(contains(preprocessed.output, "shclip_bvh_nodes"));
    EXPECT_FALSE(plan.has_pass(RenderPass::visibility));
    // ... and no ray-march pass runs.
    EXPECT_FALSE(plan.has_pass(RenderPass::ray_march));
    for (const char* absent : {"emitters", "portals", "participating media", "shadows"})
      EXPECT_FALSE(contains(preprocessed.output, absent)) << absent;
  }
}

TEST(LightingShaderVariant, APlanWithTheEffectsCompilesTheirCode) {
  // Today the code of emitters and portals for methods other than sh, and of shadows for ltc and
  // arvo, is an #error naming it (lighting.frag): the variant that asks for it stops there.
  for (SceneFeature feature : {SceneFeature::emitters, SceneFeature::portals, SceneFeature::shadows}) {
    SCOPED_TRACE(scene_feature_name(feature));
    const RenderPlan plan = make_render_plan(SceneFeatureSet{SceneFeature::polygon_lights, feature});
    // Emitters and portals are drawn by the sh methods only, shadows by the sh methods and mc: ltc
    // reaches the #error.
    const ShadingMethod method = ShadingMethod::ltc;
    const Preprocessed preprocessed = preprocess(lighting_shader_source(method, 3, kBrdfShDefines, plan));
    EXPECT_NE(preprocessed.exit_code, 0);
    EXPECT_TRUE(contains(preprocessed.output, std::string(scene_feature_define(feature)) + ": ")) << preprocessed.output;
    EXPECT_TRUE(contains(preprocessed.output, "not implemented yet")) << preprocessed.output;
  }
  // Emitters with the sh methods: the product with the emission's SH vector, the polygon projected
  // to order 3 + 4 - 1.
  const RenderPlan emitters = make_render_plan(SceneFeatureSet{SceneFeature::emitters});
  for (ShadingMethod method : {ShadingMethod::sh, ShadingMethod::sh_legendre}) {
    const std::string source = lighting_shader_source(method, 3, kBrdfShDefines, emitters, 4);
    EXPECT_TRUE(contains(source, "#define SHCLIP_MAX_ORDER 6\n#define SHCLIP_BRDF_ORDER 3\n#define SHCLIP_EMISSION_ORDER 4\n"));
    const Preprocessed preprocessed = preprocess(source);
    ASSERT_EQ(preprocessed.exit_code, 0) << preprocessed.output;
    EXPECT_TRUE(contains(preprocessed.output, "emission_weighted_basis_integrals(light, point"));
  }
  // Emitters with mc (and the sh methods' shadow residual): every sample times the profile.
  for (const RenderPlan& plan : {emitters, make_render_plan(SceneFeatureSet{SceneFeature::emitters, SceneFeature::shadows})}) {
    const Preprocessed preprocessed = preprocess(lighting_shader_source(ShadingMethod::mc, 3, kBrdfShDefines, plan));
    ASSERT_EQ(preprocessed.exit_code, 0) << preprocessed.output;
    EXPECT_TRUE(contains(preprocessed.output, "render_emission_factor(shclip_mc_world_direction(light, l))"));
  }
  const Preprocessed emitter_shadows = preprocess(lighting_shader_source(
      ShadingMethod::sh, 3, kBrdfShDefines, make_render_plan(SceneFeatureSet{SceneFeature::emitters, SceneFeature::shadows}),
      3));
  ASSERT_EQ(emitter_shadows.exit_code, 0) << emitter_shadows.output;
  EXPECT_TRUE(contains(emitter_shadows.output, "render_emission_factor(shclip_mc_world_direction(light, l))"));
  EXPECT_TRUE(contains(emitter_shadows.output, "emission_weighted_basis_integrals(light, point"));
  // Portals with the sh methods: the environment rotated into the shading frame and multiplied
  // with the BRDF by the triple-product table, the portal projected to order 3 + 5 - 1.
  const RenderPlan portals = make_render_plan(SceneFeatureSet{SceneFeature::portals, SceneFeature::diffuse});
  for (ShadingMethod method : {ShadingMethod::sh, ShadingMethod::sh_legendre}) {
    const std::string source = lighting_shader_source(method, 3, kBrdfShDefines, portals, 5);
    EXPECT_TRUE(contains(source, "#define SHCLIP_MAX_ORDER 7\n#define SHCLIP_BRDF_ORDER 3\n#define SHCLIP_EMISSION_ORDER 5\n"));
    const Preprocessed preprocessed = preprocess(source);
    ASSERT_EQ(preprocessed.exit_code, 0) << preprocessed.output;
    EXPECT_TRUE(contains(preprocessed.output, "radiance += portal_contribution(portal, point)"));
    EXPECT_TRUE(contains(preprocessed.output, "environment_in_shading_frame("));
    EXPECT_FALSE(contains(preprocessed.output, "light_contribution(light, point)"));  // no polygon lights
  }
  // Emitters of profile order 4 with an order-2 environment: the product is of order 4, the
  // environment's weights keep their own stride (SHCLIP_ENVIRONMENT_ORDER 2); an environment order
  // above the product's is an #error.
  const RenderPlan emitters_and_portals = make_render_plan(
      SceneFeatureSet{SceneFeature::polygon_lights, SceneFeature::emitters, SceneFeature::portals, SceneFeature::diffuse});
  const std::string both = lighting_shader_source(ShadingMethod::sh_legendre, 3, kBrdfShDefines, emitters_and_portals,
                                                  4, false, 2);
  EXPECT_TRUE(contains(both, "#define SHCLIP_EMISSION_ORDER 4\n#define SHCLIP_ENVIRONMENT_ORDER 2\n"));
  const Preprocessed both_preprocessed = preprocess(both);
  ASSERT_EQ(both_preprocessed.exit_code, 0) << both_preprocessed.output;
  EXPECT_TRUE(contains(both_preprocessed.output, "environment *(2 * 2)"));
  const Preprocessed too_high = preprocess(
      lighting_shader_source(ShadingMethod::sh_legendre, 3, kBrdfShDefines, emitters_and_portals, 2, false, 3));
  EXPECT_NE(too_high.exit_code, 0);
  EXPECT_TRUE(contains(too_high.output, "SHCLIP_ENVIRONMENT_ORDER must not exceed SHCLIP_EMISSION_ORDER"))
      << too_high.output;
  // Shadows with sh, sh-legendre and mc: the BVH traversal and the estimator's shadow rays, with
  // the control variate's residual (integrand 2) for the sh methods and shadowed samples
  // (integrand 1) for mc; ltc and arvo stop at the #error.
  const RenderPlan shadows = make_render_plan(SceneFeatureSet{SceneFeature::polygon_lights, SceneFeature::shadows});
  EXPECT_TRUE(shadows.has_pass(RenderPass::visibility));
  for (ShadingMethod method : kMethods) {
    SCOPED_TRACE(shading_method_name(method));
    const Preprocessed preprocessed = preprocess(lighting_shader_source(method, 3, kBrdfShDefines, shadows));
    if (method == ShadingMethod::ltc || method == ShadingMethod::arvo) {
      EXPECT_NE(preprocessed.exit_code, 0);
      EXPECT_TRUE(contains(preprocessed.output, "SHCLIP_FEATURE_SHADOWS: ")) << preprocessed.output;
      continue;
    }
    ASSERT_EQ(preprocessed.exit_code, 0) << preprocessed.output;
    EXPECT_TRUE(contains(preprocessed.output, "shclip_trace_visibility(origin, direction"));
    EXPECT_TRUE(contains(preprocessed.output, "shclip_mc_segment_visibility(origin, direction"));
    EXPECT_TRUE(contains(preprocessed.output, "return visibility - 1.0;") == (method != ShadingMethod::mc));
    EXPECT_TRUE(contains(preprocessed.output, "return visibility;") == (method == ShadingMethod::mc));
    // The sh methods add the residual to the SH integral and keep a running mean.
    if (method != ShadingMethod::mc)
      EXPECT_TRUE(contains(preprocessed.output, "brdf_integral + monte_carlo_light_estimate(light, point)"));
    EXPECT_TRUE(contains(preprocessed.output, "texelFetch(mc_previous_mean, pixel, 0)"));
  }
  // The medium: each light's contribution attenuated from its centre (every method), and the
  // ray-march pass's shader, which preprocesses at the order asked for.
  const RenderPlan medium = make_render_plan(SceneFeatureSet{SceneFeature::polygon_lights, SceneFeature::medium});
  EXPECT_TRUE(medium.has_pass(RenderPass::ray_march));
  for (ShadingMethod method : kMethods) {
    SCOPED_TRACE(shading_method_name(method));
    const Preprocessed preprocessed = preprocess(lighting_shader_source(method, 3, kBrdfShDefines, medium));
    ASSERT_EQ(preprocessed.exit_code, 0) << preprocessed.output;
    EXPECT_TRUE(contains(preprocessed.output, "radiance += medium_light_transmittance(light, "));
  }
  const std::string march = ray_march_shader_source(ShadingMethod::sh_legendre, 5, "");
  EXPECT_TRUE(contains(march, "#define SHCLIP_MAX_ORDER 5\n"));
  const Preprocessed march_preprocessed = preprocess(march);
  ASSERT_EQ(march_preprocessed.exit_code, 0) << march_preprocessed.output;
  EXPECT_TRUE(contains(march_preprocessed.output, "shclip_single_lobe_zonal_integrals(polygon, direction"));
  EXPECT_FALSE(contains(march_preprocessed.output, "portal_inscattering"));
  EXPECT_FALSE(contains(march_preprocessed.output, "sampled_inscattering"));
  EXPECT_FALSE(contains(march_preprocessed.output, "shclip_trace_visibility"));
  // Shadows in the medium: the march's occluded residual per step (lights, and portals with them)
  // and its running mean.
  for (const int environment_order : {0, 3}) {
    SCOPED_TRACE(environment_order);
    const Preprocessed shadowed_march =
        preprocess(ray_march_shader_source(ShadingMethod::sh_legendre, 4, "", environment_order, true));
    ASSERT_EQ(shadowed_march.exit_code, 0) << shadowed_march.output;
    EXPECT_TRUE(contains(shadowed_march.output, "light_sampled_inscattering(light, x, direction, i)"));
    EXPECT_TRUE(contains(shadowed_march.output, "shclip_trace_visibility(origin, direction"));
    EXPECT_TRUE(contains(shadowed_march.output, "return visibility - 1.0;"));
    EXPECT_TRUE(contains(shadowed_march.output, "texelFetch(residual_previous_mean, pixel, 0)"));
    EXPECT_EQ(contains(shadowed_march.output, "portal_sampled_inscattering(portal, x, direction, i)"),
              environment_order > 0);
  }
  // mc's march: the in-scattering sampled with the exact phase function, no SH term in the loop.
  for (const bool shadowed : {false, true}) {
    SCOPED_TRACE(shadowed);
    const Preprocessed mc_march = preprocess(ray_march_shader_source(ShadingMethod::mc, 0, "", 3, shadowed));
    ASSERT_EQ(mc_march.exit_code, 0) << mc_march.output;
    EXPECT_TRUE(contains(mc_march.output, "shclip_evaluate_lobe_profile(ShclipLobeShape(phase_lobe_kind"));
    EXPECT_TRUE(contains(mc_march.output, "sampled_at_step += light_sampled_inscattering(light, x, direction, i)"));
    EXPECT_FALSE(contains(mc_march.output, "at_step += light_inscattering(light, x, direction)"));
    EXPECT_FALSE(contains(mc_march.output, "portal_inscattering(portal, x, frame, product)"));
    EXPECT_EQ(contains(mc_march.output, "shclip_trace_visibility(origin, direction"), shadowed);
  }
  // Portals in the medium: the march's portal term (the polygon at order 5 + 3 - 1), and the
  // lighting pass's portal term attenuated from the portal's centre (sh methods).
  const std::string portal_march = ray_march_shader_source(ShadingMethod::sh, 5, "", 3);
  EXPECT_TRUE(contains(portal_march, "#define SHCLIP_PHASE_ORDER 5\n#define SHCLIP_MAX_ORDER 7\n"));
  const Preprocessed portal_march_preprocessed = preprocess(portal_march);
  ASSERT_EQ(portal_march_preprocessed.exit_code, 0) << portal_march_preprocessed.output;
  EXPECT_TRUE(contains(portal_march_preprocessed.output, "portal_inscattering(portal, x, frame, product)"));
  const RenderPlan portal_medium = make_render_plan(SceneFeatureSet{SceneFeature::portals, SceneFeature::medium});
  const Preprocessed portal_lighting =
      preprocess(lighting_shader_source(ShadingMethod::sh_legendre, 3, kBrdfShDefines, portal_medium, 3));
  ASSERT_EQ(portal_lighting.exit_code, 0) << portal_lighting.output;
  EXPECT_TRUE(contains(portal_lighting.output, "radiance += medium_portal_transmittance(portal, "));
  // Portals under mc: the estimator's samples carry the environment's radiance; with shadows the
  // sh methods add the portal's residual.
  const RenderPlan portals_alone = make_render_plan(SceneFeatureSet{SceneFeature::portals});
  const Preprocessed mc_portals = preprocess(lighting_shader_source(ShadingMethod::mc, 0, "", portals_alone, 3, false, 3));
  ASSERT_EQ(mc_portals.exit_code, 0) << mc_portals.output;
  EXPECT_TRUE(contains(mc_portals.output, "return monte_carlo_portal_estimate(portal, point);"));
  EXPECT_TRUE(contains(mc_portals.output, "factor = environment_radiance("));
  const RenderPlan shadowed_portals = make_render_plan(SceneFeatureSet{SceneFeature::portals, SceneFeature::shadows});
  const Preprocessed sh_shadowed_portals =
      preprocess(lighting_shader_source(ShadingMethod::sh_legendre, 3, kBrdfShDefines, shadowed_portals, 3, false, 3));
  ASSERT_EQ(sh_shadowed_portals.exit_code, 0) << sh_shadowed_portals.output;
  EXPECT_TRUE(contains(sh_shadowed_portals.output, "brdf_integral + monte_carlo_portal_estimate(portal, point)"));
  // Without polygon lights the light loop is left out.
  const Preprocessed no_lights = preprocess(lighting_shader_source(ShadingMethod::ltc, 0, "", make_render_plan({})));
  ASSERT_EQ(no_lights.exit_code, 0) << no_lights.output;
  EXPECT_FALSE(contains(no_lights.output, "light_contribution(light, point)"));
}

}  // namespace
}  // namespace shclip::host
