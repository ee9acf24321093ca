#include "background_reference.h"

#include <gtest/gtest.h>

#include "gltf_scene_loader.h"
#include "reference_renderer.h"

namespace shclip::host {
namespace {

constexpr int kWidth = 16, kHeight = 9;

Scene room_spheres() { return load_gltf_scene(std::string(SHCLIP_SCENES_DIRECTORY) + "/room_spheres.gltf").scene; }

TEST(BackgroundReference, FinishesWithTheReferenceRenderersImage) {
  const Scene scene = room_spheres();
  BackgroundReference reference;
  EXPECT_EQ(reference.state(), BackgroundReferenceState::none);
  EXPECT_FALSE(reference.image());
  reference.request(scene, kWidth, kHeight, ReferenceBrdf::ggx, 2);
  reference.wait();
  ASSERT_EQ(reference.state(), BackgroundReferenceState::finished) << reference.error();
  EXPECT_DOUBLE_EQ(reference.progress(), 1.0);
  ASSERT_TRUE(reference.image());
  EXPECT_EQ(reference.image()->values, render_reference(scene, kWidth, kHeight).radiance.values);
  EXPECT_TRUE(reference.is_current_for(scene, kWidth, kHeight, ReferenceBrdf::ggx));
}

TEST(BackgroundReference, IsStaleAfterAnyEditOfItsInputs) {
  const Scene scene = room_spheres();
  BackgroundReference reference;
  reference.request(scene, kWidth, kHeight, ReferenceBrdf::ggx, 2);
  reference.wait();
  ASSERT_TRUE(reference.is_current_for(scene, kWidth, kHeight, ReferenceBrdf::ggx));
  EXPECT_FALSE(reference.is_current_for(scene, kWidth + 1, kHeight, ReferenceBrdf::ggx));
  EXPECT_FALSE(reference.is_current_for(scene, kWidth, kHeight, ReferenceBrdf::phong));
  Scene moved = scene;
  moved.camera.camera_to_world[3].x += 1e-6;
  EXPECT_FALSE(reference.is_current_for(moved, kWidth, kHeight, ReferenceBrdf::ggx));
  Scene brighter = scene;
  brighter.lights.at(0).radiance *= 2.0;
  EXPECT_FALSE(reference.is_current_for(brighter, kWidth, kHeight, ReferenceBrdf::ggx));
  Scene rougher = scene;
  rougher.materials.at(0).roughness = 0.5f * (rougher.materials.at(0).roughness + 1.0f) + 0.01f;
  EXPECT_FALSE(reference.is_current_for(rougher, kWidth, kHeight, ReferenceBrdf::ggx));
  EXPECT_TRUE(reference_inputs_equal(scene, Scene(scene)));
}

TEST(BackgroundReference, CancelStopsARunningRender) {
  const Scene scene = room_spheres();
  BackgroundReference reference;
  reference.request(scene, 320, 180, ReferenceBrdf::ggx, 1);  // long enough to be running still
  EXPECT_TRUE(reference.was_requested_for(scene, 320, 180, ReferenceBrdf::ggx));
  reference.cancel();
  EXPECT_EQ(reference.state(), BackgroundReferenceState::none);
  EXPECT_FALSE(reference.image());
  EXPECT_LT(reference.progress(), 1.0);
}

TEST(BackgroundReference, ReportsAFailure) {
  Scene scene = room_spheres();
  // The reference cannot integrate a mirror (roughness 0): host/reference rejects it.
  for (Material& material : scene.materials)
    material = make_metallic_roughness_material(material.name, material.base_color, material.metallic, 0.0f,
                                                material.double_sided);
  BackgroundReference reference;
  reference.request(scene, kWidth, kHeight, ReferenceBrdf::ggx, 1);
  reference.wait();
  EXPECT_EQ(reference.state(), BackgroundReferenceState::failed);
  EXPECT_NE(reference.error().find("roughness"), std::string::npos) << reference.error();
}

}  // namespace
}  // namespace shclip::host
