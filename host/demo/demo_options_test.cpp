#include "demo_options.h"

#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace shclip::host {
namespace {

std::optional<DemoOptions> parse(std::vector<const char*> arguments, std::string& error) {
  arguments.insert(arguments.begin(), "shclip-demo");
  return parse_demo_options(static_cast<int>(arguments.size()), arguments.data(), error);
}

std::string error_of(std::vector<const char*> arguments) {
  std::string error;
  EXPECT_FALSE(parse(std::move(arguments), error));
  return error;
}

TEST(DemoOptions, DefaultsAndEveryOption) {
  std::string error;
  const std::optional<DemoOptions> defaults = parse({"scene.gltf"}, error);
  ASSERT_TRUE(defaults) << error;
  EXPECT_EQ(defaults->scene, "scene.gltf");
  EXPECT_EQ(defaults->width, 640);
  EXPECT_EQ(defaults->height, 360);
  EXPECT_EQ(defaults->method, ShadingMethod::sh);
  EXPECT_EQ(defaults->backend, DemoBackend::gl);
  EXPECT_EQ(defaults->order, 8);
  EXPECT_EQ(defaults->frames, 0);
  EXPECT_TRUE(defaults->show_panel);
  const std::optional<DemoOptions> all =
      parse({"--size", "320x180", "--method", "ltc", "--order", "3", "--exposure", "-1.5", "--frames", "4",
             "--screenshot", "out.png", "--orbit", "30,-10.5", "--zoom", "0.5", "--no-panel", "--wait-for-reference",
             "--reference-threads", "2", "--orbit-after-reference", "5,6", "--drag", "1,2.5,3,4", "--wheel", "-2",
             "--backend", "vulkan", "s.gltf"},
            error);
  ASSERT_TRUE(all) << error;
  EXPECT_EQ(all->width, 320);
  EXPECT_EQ(all->height, 180);
  EXPECT_EQ(all->method, ShadingMethod::ltc);
  EXPECT_EQ(all->order, 3);
  EXPECT_FLOAT_EQ(all->exposure_stops, -1.5f);
  EXPECT_EQ(all->frames, 4);
  EXPECT_EQ(all->screenshot, "out.png");
  EXPECT_DOUBLE_EQ(all->orbit_yaw_degrees, 30.0);
  EXPECT_DOUBLE_EQ(all->orbit_pitch_degrees, -10.5);
  EXPECT_DOUBLE_EQ(all->zoom, 0.5);
  EXPECT_FALSE(all->show_panel);
  EXPECT_TRUE(all->wait_for_reference);
  EXPECT_EQ(all->reference_threads, 2);
  EXPECT_DOUBLE_EQ(all->orbit_after_reference_yaw_degrees, 5.0);
  EXPECT_DOUBLE_EQ(all->orbit_after_reference_pitch_degrees, 6.0);
  EXPECT_TRUE(all->scripted_drag);
  EXPECT_FLOAT_EQ(all->drag_from_x, 1.0f);
  EXPECT_FLOAT_EQ(all->drag_from_y, 2.5f);
  EXPECT_FLOAT_EQ(all->drag_to_x, 3.0f);
  EXPECT_FLOAT_EQ(all->drag_to_y, 4.0f);
  EXPECT_FLOAT_EQ(all->wheel_steps, -2.0f);
  EXPECT_EQ(all->backend, DemoBackend::vulkan);
  EXPECT_EQ(parse({"s.gltf", "--backend", "gl"}, error)->backend, DemoBackend::gl);
}

TEST(DemoOptions, RejectsBadUsageNamingTheProblem) {
  EXPECT_EQ(error_of({}), "no scene given");
  EXPECT_NE(error_of({"a.gltf", "b.gltf"}).find("more than one scene"), std::string::npos);
  EXPECT_EQ(error_of({"a.gltf", "--bogus"}), "unknown option '--bogus'");
  EXPECT_EQ(error_of({"a.gltf", "--order"}), "--order needs a value");
  EXPECT_NE(error_of({"a.gltf", "--order", "17"}).find("bad --order '17'"), std::string::npos);
  EXPECT_NE(error_of({"a.gltf", "--order", "0"}).find("bad --order"), std::string::npos);
  EXPECT_NE(error_of({"a.gltf", "--method", "phong"}).find("bad --method 'phong'"), std::string::npos);
  EXPECT_EQ(error_of({"a.gltf", "--backend", "metal"}), "bad --backend 'metal' (gl or vulkan)");
  EXPECT_NE(error_of({"a.gltf", "--size", "320by180"}).find("320by180"), std::string::npos);
  EXPECT_NE(error_of({"a.gltf", "--frames", "0"}).find("bad --frames"), std::string::npos);
  EXPECT_NE(error_of({"a.gltf", "--orbit", "30"}).find("YAW,PITCH"), std::string::npos);
  EXPECT_NE(error_of({"a.gltf", "--orbit", "x,1"}).find("bad --orbit"), std::string::npos);
  EXPECT_NE(error_of({"a.gltf", "--zoom", "-2"}).find("bad --zoom"), std::string::npos);
  EXPECT_NE(error_of({"a.gltf", "--exposure", "nan"}).find("bad --exposure"), std::string::npos);
  EXPECT_NE(error_of({"a.gltf", "--frames", "2", "--screenshot", "a.jpg"}).find(".png"), std::string::npos);
  EXPECT_NE(error_of({"a.gltf", "--screenshot", "a.png"}).find("needs --frames"), std::string::npos);
  EXPECT_NE(error_of({"a.gltf", "--frames", "3", "--drag", "1,2,3"}).find("X0,Y0,X1,Y1"), std::string::npos);
  EXPECT_NE(error_of({"a.gltf", "--frames", "3", "--drag", "1,2,3,4,5"}).find("X0,Y0,X1,Y1"), std::string::npos);
  EXPECT_EQ(error_of({"a.gltf", "--frames", "3", "--drag", "1,2,3,4"}), "--drag needs --frames K with K >= 4");
  EXPECT_NE(error_of({"a.gltf", "--wheel", "1e9"}).find("bad --wheel"), std::string::npos);
  EXPECT_EQ(error_of({"a.gltf", "--orbit-after-reference", "10,0"}), "--orbit-after-reference needs --wait-for-reference");
  EXPECT_NE(error_of({"a.gltf", "--wait-for-reference", "--orbit-after-reference", "10"}).find("YAW,PITCH"),
            std::string::npos);
}

}  // namespace
}  // namespace shclip::host
