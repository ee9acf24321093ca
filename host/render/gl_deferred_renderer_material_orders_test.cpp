// Per-material SH orders (GlDeferredRendererOptions::material_orders, lighting.frag's
// SHCLIP_RENDER_MATERIAL_ORDERS): on every surface pixel the per-material render equals a render
// of the whole scene at that pixel's material order (with polygon lights, emitters and portals),
// and the choice from an error budget (scene_material_orders.h) on room_spheres. Without an OpenGL
// context every test FAILS with the EGL error.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "gl_deferred_renderer.h"
#include "render_plan.h"
#include "render_test_support.h"
#include "scene_material_orders.h"

namespace shclip::host {
namespace {

constexpr int kWidth = kTestWidth, kHeight = kTestHeight;

std::unique_ptr<GlDeferredRenderer> make_renderer(const Scene& scene, const std::vector<int>& orders,
                                                  std::string& error, GlDeferredRendererOptions options = {}) {
  try {
    options.material_orders = orders;
    return std::make_unique<GlDeferredRenderer>(scene, kWidth, kHeight, options);
  } catch (const std::exception& exception) {
    error = exception.what();
    return nullptr;
  }
}

// room_spheres with its lights given the emission profile of emitter_panel's panel (a band-limited
// emitter of order 3), or replaced by portals onto sky.exr (shadow tests' board_under_a_window):
// the per-material variant's two effects, on seven materials.
Scene room_spheres_with_emitters() {
  Scene scene = load_test_scene("room_spheres.gltf");
  const Scene panel = load_test_scene("emitter_panel.gltf");
  for (PolygonLight& light : scene.lights) light.emission_profile = panel.lights.at(0).emission_profile;
  return scene;
}
Scene room_spheres_under_windows() {
  Scene scene = load_test_scene("room_spheres.gltf");
  for (const PolygonLight& light : scene.lights) {
    PolygonPortal portal;
    portal.name = light.name + " window";
    portal.vertices = light.vertices;
    portal.front_normal = light.front_normal;
    portal.environment_path = std::string(SHCLIP_SCENES_DIRECTORY) + "/../environments/sky.exr";
    scene.portals.push_back(portal);
  }
  scene.lights.clear();
  return scene;
}

// The materials alternately at orders 1 and 2 (the shader compiled at 2): each surface pixel
// equals the uniform render at its material's order, to float rounding (the per-material shader
// runs the same loops to a run-time bound and, with emitters or portals, reads the prefix of the
// order-2 triple-product table that is the order-1 table). sh-legendre only: sh reads the same
// per-pixel order, and each variant costs a compile on llvmpipe (cold, room_spheres' three took
// 78 s at orders 2 and 4 and 69 s at 1 and 2 on the loaded 2-core VM).
void check_each_material_at_its_own_order(const Scene& scene, const char* label, GlDeferredRendererOptions options = {}) {
  std::vector<int> orders;
  for (std::size_t k = 0; k < scene.materials.size(); ++k) orders.push_back(k % 2 == 0 ? 1 : 2);
  std::string error;
  const std::unique_ptr<GlDeferredRenderer> uniform = make_renderer(scene, {}, error, options);
  ASSERT_NE(uniform, nullptr) << error;
  const GpuGBuffer gbuffer = uniform->render_gbuffer();
  const std::unique_ptr<GlDeferredRenderer> per_material = make_renderer(scene, orders, error, options);
  ASSERT_NE(per_material, nullptr) << error;
  for (const ShadingMethod method : {ShadingMethod::sh_legendre}) {
    const RgbImage mixed = per_material->render(method, 2, 1).radiance;
    const std::map<int, RgbImage> at_order = {{1, uniform->render(method, 1, 1).radiance},
                                              {2, uniform->render(method, 2, 1).radiance}};
    double largest = 0, largest_between_orders = 0;
    int pixels[2] = {0, 0};
    for (int y = 0; y < kHeight; ++y)
      for (int x = 0; x < kWidth; ++x) {
        const std::size_t pixel = static_cast<std::size_t>(y) * kWidth + static_cast<std::size_t>(x);
        if (gbuffer.kind[pixel] != GpuPixelKind::surface) continue;
        const int order = orders.at(static_cast<std::size_t>(gbuffer.material_index[pixel]));
        ++pixels[order == 2];
        for (int c = 0; c < 3; ++c) {
          const double expected = at_order.at(order).at(x, y, c);
          largest = std::max(largest, std::abs(mixed.at(x, y, c) - expected) / std::max(std::abs(expected), 1e-3));
          const double other = at_order.at(3 - order).at(x, y, c);
          largest_between_orders =
              std::max(largest_between_orders, std::abs(other - expected) / std::max(std::abs(expected), 1e-3));
        }
      }
    std::printf("%s, %s: %d pixels at order 1, %d at order 2; largest relative difference from the uniform render "
                "at the pixel's order %.3g (orders 1 and 2 differ by up to %.3g)\n",
                label, shading_method_name(method), pixels[0], pixels[1], largest, largest_between_orders);
    EXPECT_GT(pixels[0], 100);
    EXPECT_GT(pixels[1], 100);
    EXPECT_LT(largest, 1e-5);
    EXPECT_GT(largest_between_orders, 1e3 * std::max(largest, 1e-7));
  }
}

TEST(GlDeferredRendererMaterialOrders, EachMaterialIsDrawnAsAtItsOwnOrder) {
  check_each_material_at_its_own_order(load_test_scene("room_spheres.gltf"), "room_spheres");
}

TEST(GlDeferredRendererMaterialOrders, EachMaterialIsDrawnAsAtItsOwnOrderWithEmitters) {
  const Scene scene = room_spheres_with_emitters();
  ASSERT_TRUE(derive_scene_features(scene).has(SceneFeature::emitters));
  check_each_material_at_its_own_order(scene, "room_spheres, order-3 emitters");
}

TEST(GlDeferredRendererMaterialOrders, EachMaterialIsDrawnAsAtItsOwnOrderThroughPortals) {
  const Scene scene = room_spheres_under_windows();
  ASSERT_TRUE(derive_scene_features(scene).has(SceneFeature::portals));
  GlDeferredRendererOptions options;
  options.environment_order = 3;
  check_each_material_at_its_own_order(scene, "room_spheres under windows, environment order 3", options);
}

// The choice for the default budget (5%) on room_spheres: the rough materials get fewer bands than
// the smoother ones; the renderer draws the result.
TEST(GlDeferredRendererMaterialOrders, TheDefaultBudgetsOrdersOnRoomSpheres) {
  const Scene scene = load_test_scene("room_spheres.gltf");
  const SceneMaterialOrders chosen = choose_scene_material_orders(scene, MaterialOrderTable::load_default(),
                                                                  kDefaultMaterialErrorBudget, kMaximumShOrder);
  std::printf("%s", describe_scene_material_orders(scene, chosen).c_str());
  ASSERT_EQ(chosen.orders.size(), scene.materials.size());
  int smallest = kMaximumShOrder;
  for (std::size_t k = 0; k < scene.materials.size(); ++k) {
    smallest = std::min(smallest, chosen.orders[k]);
    if (chosen.choices[k].meets_budget) EXPECT_LE(chosen.choices[k].estimated_error, kDefaultMaterialErrorBudget);
  }
  EXPECT_EQ(chosen.maximum_order, *std::max_element(chosen.orders.begin(), chosen.orders.end()));
  EXPECT_LT(smallest, chosen.maximum_order);
  // A looser budget: no material's order rises.
  const SceneMaterialOrders loose =
      choose_scene_material_orders(scene, MaterialOrderTable::load_default(), 0.2, kMaximumShOrder);
  for (std::size_t k = 0; k < scene.materials.size(); ++k) EXPECT_LE(loose.orders[k], chosen.orders[k]);
}

TEST(GlDeferredRendererMaterialOrders, RejectsBadOrders) {
  const Scene scene = load_test_scene("room_spheres.gltf");
  std::string error;
  EXPECT_EQ(make_renderer(scene, {2, 3}, error), nullptr);
  EXPECT_NE(error.find("2 given for 7 materials"), std::string::npos) << error;
  std::vector<int> orders(scene.materials.size(), 3);
  orders[1] = 17;
  EXPECT_EQ(make_renderer(scene, orders, error), nullptr);
  EXPECT_NE(error.find("order 17 for material 1"), std::string::npos) << error;
}

}  // namespace
}  // namespace shclip::host
