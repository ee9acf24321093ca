# shclip-demo: the interactive viewer (README.md): a GLFW window with an OpenGL 4.5 context (EGL),
# or with --backend vulkan a Vulkan surface and swapchain, a Dear ImGui panel (Debian's
# libimgui-dev: a static library with its GLFW, OpenGL 3 and Vulkan backends), the OpenGL or Vulkan
# deferred renderer of host/render drawing offscreen, the CPU reference in the background. Skipped
# (STATUS message) without host/render, GLFW or ImGui.
if(NOT TARGET shclip_host_render OR NOT TARGET shclip_host_render_vulkan)
  message(STATUS "host/demo skipped: needs host/render")
  return()
endif()
find_package(glfw3 3.3 QUIET)
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(IMGUI QUIET IMPORTED_TARGET imgui)
endif()
find_package(OpenGL QUIET COMPONENTS OpenGL)
find_package(Vulkan QUIET)
if(NOT glfw3_FOUND OR NOT IMGUI_FOUND OR NOT TARGET OpenGL::OpenGL OR NOT TARGET Vulkan::Vulkan)
  message(STATUS "host/demo skipped: needs GLFW 3.3 (libglfw3-dev), Dear ImGui (libimgui-dev) and libOpenGL")
  return()
endif()

# The parts without a window (unit-tested without a display) ...
shclip_add_host_library(shclip_host_demo_core orbit_camera_controller.cpp background_reference.cpp demo_options.cpp
                        material_edit.cpp)
target_link_libraries(shclip_host_demo_core PUBLIC shclip_host_render)
# ... and the window, the panel and the loop.
shclip_add_host_library(shclip_host_demo glfw_window_support.cpp demo_window.cpp vulkan_demo_window.cpp image_texture.cpp
                        demo_renderer.cpp demo_panel.cpp demo_app.cpp)
target_link_libraries(shclip_host_demo PUBLIC shclip_host_demo_core PRIVATE shclip_host_render_vulkan glfw PkgConfig::IMGUI
                      OpenGL::OpenGL Vulkan::Vulkan)
# Vulkan structs are zero-initialised from their sType alone ({VK_STRUCTURE_TYPE_...}).
set_source_files_properties(vulkan_demo_window.cpp PROPERTIES COMPILE_OPTIONS -Wno-missing-field-initializers)

add_executable(shclip-demo demo_main.cpp)
target_compile_options(shclip-demo PRIVATE -Wall -Wextra -Wpedantic)
# libimgui.a's backends call dlopen (its OpenGL loader), GLFW and Vulkan (its Vulkan backend links
# the loader's prototypes).
target_link_libraries(shclip-demo PRIVATE shclip_host_demo glfw PkgConfig::IMGUI Vulkan::Vulkan ${CMAKE_DL_LIBS})

shclip_add_host_unit_tests(shclip_host_demo_core orbit_camera_controller_test background_reference_test demo_options_test
                           material_edit_test)
if(SHCLIP_BUILD_TESTS)
  # The executable's tests (label demo): the help and error paths (no display needed) and, under
  # xvfb-run, screenshots of the window. xvfb-run (package xvfb) is found at configure time; a test
  # that needs it says so and skips when it is absent (CI installs it).
  find_package(GTest REQUIRED)
  include(GoogleTest)
  find_program(SHCLIP_XVFB_RUN xvfb-run)
  if(NOT SHCLIP_XVFB_RUN)
    message(STATUS "xvfb-run not found: the demo's screenshot tests will skip (install xvfb and xauth)")
    set(SHCLIP_XVFB_RUN "")
  endif()
  # The renderer behind the loop, both backends (label render: an OpenGL context and a Vulkan
  # device, llvmpipe and lavapipe on CI; no display).
  add_executable(demo_renderer_test demo_renderer_test.cpp)
  target_link_libraries(demo_renderer_test PRIVATE shclip_host_demo shclip_host_render_vulkan GTest::gtest_main)
  target_compile_definitions(demo_renderer_test PRIVATE SHCLIP_SCENES_DIRECTORY="${PROJECT_SOURCE_DIR}/assets/scenes")
  gtest_discover_tests(demo_renderer_test PROPERTIES LABELS render TIMEOUT 300 DISCOVERY_TIMEOUT 60)
  add_executable(demo_tool_test demo_tool_test.cpp)
  target_link_libraries(demo_tool_test PRIVATE shclip_host_render GTest::gtest_main)
  target_compile_definitions(demo_tool_test PRIVATE SHCLIP_DEMO_PATH="$<TARGET_FILE:shclip-demo>"
                             SHCLIP_RENDER_PATH="$<TARGET_FILE:shclip-render>" SHCLIP_XVFB_RUN="${SHCLIP_XVFB_RUN}"
                             SHCLIP_SCENES_DIRECTORY="${PROJECT_SOURCE_DIR}/assets/scenes")
  add_dependencies(demo_tool_test shclip-demo shclip-render)
  # One virtual X server at a time: concurrent `xvfb-run -a` can pick the same display number.
  gtest_discover_tests(demo_tool_test PROPERTIES LABELS demo TIMEOUT 300 RESOURCE_LOCK xvfb_display DISCOVERY_TIMEOUT 60)
  # The keys and a panel click through real X events (xdotool: XTEST input into the window under
  # xvfb-run).
  find_program(SHCLIP_XDOTOOL xdotool)
  if(SHCLIP_XVFB_RUN AND SHCLIP_XDOTOOL)
    add_test(NAME demo_real_input
             COMMAND ${SHCLIP_XVFB_RUN} -a ${CMAKE_CURRENT_SOURCE_DIR}/real_input_test.sh $<TARGET_FILE:shclip-demo>
                     ${PROJECT_SOURCE_DIR}/assets/scenes/room_spheres.gltf)
    # RUN_SERIAL: real input is timed (keys held 0.2 s, under Dear ImGui's 0.25 s key repeat); with
    # other tests beside it on 2 cores frames took longer than that and keys were missed.
    set_tests_properties(demo_real_input PROPERTIES LABELS demo TIMEOUT 300 RESOURCE_LOCK xvfb_display RUN_SERIAL ON)
    # The same keys and click in the Vulkan window (--backend vulkan: a Vulkan surface on Xvfb,
    # lavapipe), at 256 x 144. M switches to arvo, whose pipeline takes ~70 s to compile on lavapipe
    # with a cold shader cache (host/demo/README.md); the script holds Escape until the exit.
    add_test(NAME demo_real_input_vulkan
             COMMAND ${SHCLIP_XVFB_RUN} -a ${CMAKE_CURRENT_SOURCE_DIR}/real_input_test.sh $<TARGET_FILE:shclip-demo>
                     ${PROJECT_SOURCE_DIR}/assets/scenes/room_spheres.gltf --backend vulkan --size 256x144)
    set_tests_properties(demo_real_input_vulkan PROPERTIES LABELS demo TIMEOUT 300 RESOURCE_LOCK xvfb_display RUN_SERIAL ON)
  else()
    message(STATUS "xvfb-run or xdotool not found: the demo's real-input test is not built (install xvfb and xdotool)")
  endif()
endif()
