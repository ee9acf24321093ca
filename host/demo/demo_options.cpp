#include "demo_options.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <exception>

#include "gl_deferred_renderer.h"  // kMinimumShOrder, kMaximumShOrder
#include "render_size.h"

namespace shclip::host {

const char* const kDemoUsage =
    "usage: shclip-demo SCENE.gltf [--size WxH] [--method sh|sh-legendre|ltc|arvo|mc] [--order N]\n"
    "                   [--backend gl|vulkan] [--exposure STOPS] [--frames K --screenshot FILE.png]\n"
    "                   [--orbit YAW,PITCH] [--zoom F] [--drag X0,Y0,X1,Y1] [--wheel STEPS] [--no-panel]\n"
    "                   [--wait-for-reference [--orbit-after-reference YAW,PITCH]]\n"
    "                   [--reference-threads N]\n";

const char* const kDemoHelp =
    "\n"
    "Interactive viewer of shclip's deferred renderer (host/render): a GLFW window, an orbit camera\n"
    "and a Dear ImGui panel to switch the method, the SH order, the lights' radiance and the\n"
    "materials' parameters. The panel shows the GPU time per frame (GL timer queries, or Vulkan\n"
    "timestamp queries with --backend vulkan) and, once the\n"
    "exact CPU reference of the current view has been rendered (panel button or key F, in the\n"
    "background), the RMSE against it; it says when the reference is stale (the view or a parameter\n"
    "changed since it was requested).\n"
    "\n"
    "  --size WxH             window and render size (default 640x360)\n"
    "  --backend B            gl (default: the OpenGL 4.5 renderer, a window with an OpenGL context)\n"
    "                         or vulkan (the Vulkan renderer, a window with a Vulkan surface and\n"
    "                         swapchain; timestamps are Vulkan timestamp queries)\n"
    "  --method M             sh (default), sh-legendre, ltc, arvo or mc (see shclip-render --help)\n"
    "  --order N              SH order 1 to 16 (default 8; orders above 8 compile slowly on llvmpipe)\n"
    "  --exposure STOPS       tone-mapping exposure (default 0; ACES curve, sRGB)\n"
    "  --frames K             non-interactive: render K frames and exit (mc: the mean of the K frames)\n"
    "  --screenshot FILE.png  with --frames: write the window's framebuffer (panel included) after the\n"
    "                         last frame\n"
    "  --orbit YAW,PITCH      orbit the camera by these degrees before the first frame (positive yaw\n"
    "                         to the camera's right, positive pitch up over the scene)\n"
    "  --zoom F               multiply the distance to the orbit pivot by F (< 1 closer) first\n"
    "  --drag X0,Y0,X1,Y1     with --frames K >= 4: a scripted left-button drag (window pixels),\n"
    "                         pressed from the third frame, at X1,Y1 in the last; handled like\n"
    "                         the real mouse\n"
    "  --wheel STEPS          a scripted mouse-wheel turn at the third frame (positive: closer)\n"
    "  --no-panel             hide the panel (key H toggles it)\n"
    "  --wait-for-reference   render the CPU reference of the first view before the first frame and\n"
    "                         wait for it (so the RMSE is shown from the first frame)\n"
    "  --orbit-after-reference YAW,PITCH  then orbit the camera (the reference is stale in the frames)\n"
    "  --reference-threads N  CPU threads of the reference (default 1: the other core draws)\n"
    "\n"
    "Mouse: left drag orbits, the wheel zooms. Keys: R resets the camera to the scene's, M / Shift+M\n"
    "the next / previous method, + / - the SH order, arrows orbit, PageUp / PageDown zoom, F renders\n"
    "the reference, H hides the panel, Esc quits.\n"
    "\n"
    "Needs a display (X11; without one run it under xvfb-run). After --frames, or when the window is\n"
    "closed, it prints a summary: the method, the GPU frame time, the camera and the RMSE when a current\n"
    "reference exists. Exit code 0 on\n"
    "success, 1 when the scene cannot be loaded, the window or the renderer cannot be made or the\n"
    "screenshot cannot be written, 2 for bad usage.\n";

namespace {

bool parse_integer(const std::string& text, long smallest, long largest, int& value) {
  char* end = nullptr;
  errno = 0;
  const long number = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || errno != 0 || number < smallest || number > largest) return false;
  value = static_cast<int>(number);
  return true;
}

bool parse_real(const std::string& text, double& value) {
  char* end = nullptr;
  errno = 0;
  const double number = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || errno != 0 || !std::isfinite(number)) return false;
  value = number;
  return true;
}

// "A,B,...": exactly `count` finite numbers separated by commas.
bool parse_real_list(const std::string& text, std::size_t count, double* values) {
  std::size_t start = 0;
  for (std::size_t i = 0; i < count; ++i) {
    const std::size_t comma = text.find(',', start);
    const bool last = i + 1 == count;
    if (last != (comma == std::string::npos)) return false;
    if (!parse_real(text.substr(start, last ? std::string::npos : comma - start), values[i])) return false;
    start = comma + 1;
  }
  return true;
}

// "YAW,PITCH".
bool parse_angle_pair(const std::string& text, double& yaw, double& pitch) {
  double pair[2];
  if (!parse_real_list(text, 2, pair)) return false;
  yaw = pair[0];
  pitch = pair[1];
  return true;
}

bool ends_with(const std::string& text, const std::string& suffix) {
  return text.size() >= suffix.size() && text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace

std::optional<DemoOptions> parse_demo_options(int argc, const char* const* argv, std::string& error) {
  DemoOptions options;
  bool have_scene = false;
  for (int i = 1; i < argc; ++i) {
    const std::string flag = argv[i];
    if (flag == "--no-panel") {
      options.show_panel = false;
      continue;
    }
    if (flag == "--wait-for-reference") {
      options.wait_for_reference = true;
      continue;
    }
    if (flag.rfind("--", 0) != 0) {
      if (have_scene) {
        error = "more than one scene given ('" + options.scene + "', '" + flag + "')";
        return std::nullopt;
      }
      options.scene = flag;
      have_scene = true;
      continue;
    }
    if (flag != "--size" && flag != "--method" && flag != "--order" && flag != "--exposure" && flag != "--frames" &&
        flag != "--screenshot" && flag != "--orbit" && flag != "--zoom" && flag != "--reference-threads" &&
        flag != "--orbit-after-reference" && flag != "--drag" && flag != "--wheel" && flag != "--backend") {
      error = "unknown option '" + flag + "'";
      return std::nullopt;
    }
    if (i + 1 >= argc) {
      error = flag + " needs a value";
      return std::nullopt;
    }
    const std::string value = argv[++i];
    const auto bad = [&](const std::string& expected) {
      error = "bad " + flag + " '" + value + "' (" + expected + ")";
      return std::nullopt;
    };
    if (flag == "--size") {
      try {
        const RenderSize size = parse_render_size(value);
        options.width = size.width;
        options.height = size.height;
      } catch (const std::exception& failure) {
        error = failure.what();
        return std::nullopt;
      }
    } else if (flag == "--backend") {
      if (value == "gl") options.backend = DemoBackend::gl;
      else if (value == "vulkan") options.backend = DemoBackend::vulkan;
      else return bad("gl or vulkan");
    } else if (flag == "--method") {
      const std::optional<ShadingMethod> method = parse_shading_method(value);
      if (!method) return bad("sh, sh-legendre, ltc, arvo or mc");
      options.method = *method;
    } else if (flag == "--order") {
      if (!parse_integer(value, kMinimumShOrder, kMaximumShOrder, options.order))
        return bad("an integer " + std::to_string(kMinimumShOrder) + " to " + std::to_string(kMaximumShOrder));
    } else if (flag == "--frames") {
      if (!parse_integer(value, 1, 100000, options.frames)) return bad("an integer 1 to 100000");
    } else if (flag == "--reference-threads") {
      if (!parse_integer(value, 1, 256, options.reference_threads)) return bad("an integer 1 to 256");
    } else if (flag == "--exposure") {
      double stops = 0;
      if (!parse_real(value, stops) || std::abs(stops) > 20) return bad("a number of stops in [-20, 20]");
      options.exposure_stops = static_cast<float>(stops);
    } else if (flag == "--zoom") {
      if (!parse_real(value, options.zoom) || !(options.zoom > 0)) return bad("a positive number");
    } else if (flag == "--orbit") {
      if (!parse_angle_pair(value, options.orbit_yaw_degrees, options.orbit_pitch_degrees))
        return bad("YAW,PITCH in degrees, e.g. 30,-10");
    } else if (flag == "--orbit-after-reference") {
      if (!parse_angle_pair(value, options.orbit_after_reference_yaw_degrees,
                            options.orbit_after_reference_pitch_degrees))
        return bad("YAW,PITCH in degrees, e.g. 30,-10");
    } else if (flag == "--drag") {
      double corners[4];
      if (!parse_real_list(value, 4, corners)) return bad("X0,Y0,X1,Y1 in window pixels");
      options.scripted_drag = true;
      options.drag_from_x = static_cast<float>(corners[0]);
      options.drag_from_y = static_cast<float>(corners[1]);
      options.drag_to_x = static_cast<float>(corners[2]);
      options.drag_to_y = static_cast<float>(corners[3]);
    } else if (flag == "--wheel") {
      double steps = 0;
      if (!parse_real(value, steps) || std::abs(steps) > 100) return bad("a number of steps in [-100, 100]");
      options.wheel_steps = static_cast<float>(steps);
    } else {  // --screenshot
      if (!ends_with(value, ".png")) return bad("a file name ending in .png");
      options.screenshot = value;
    }
  }
  if (!have_scene) {
    error = "no scene given";
    return std::nullopt;
  }
  if (!options.screenshot.empty() && options.frames == 0) {
    error = "--screenshot needs --frames K (the non-interactive mode)";
    return std::nullopt;
  }
  if (options.scripted_drag && options.frames < kScriptedPressFrame + 2) {
    error = "--drag needs --frames K with K >= " + std::to_string(kScriptedPressFrame + 2);
    return std::nullopt;
  }
  if ((options.orbit_after_reference_yaw_degrees != 0.0 || options.orbit_after_reference_pitch_degrees != 0.0) &&
      !options.wait_for_reference) {
    error = "--orbit-after-reference needs --wait-for-reference";
    return std::nullopt;
  }
  return options;
}

}  // namespace shclip::host
