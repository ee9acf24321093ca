# Host-side code that drives the GLSL library on a GPU (or a software driver): the headless OpenGL
# context (EGL) the renderer draws with, and the OpenGL and Vulkan compute backends that
# `shclip integrate --backend gl|vulkan` and the parity tests use (those two behind
# SHCLIP_BUILD_GPU_BACKENDS). Skips itself when EGL, Vulkan or glslang are missing.
add_subdirectory(gpu_compute)
# The deferred-shading host's shared layer: glTF scenes with polygon lights, image files, the CPU
# ray caster for the reference G-buffer. Each folder skips itself (STATUS message) when a package
# it needs is missing.
# shclip_add_host_library(NAME SOURCE...): a static library whose headers sit beside its sources.
function(shclip_add_host_library name)
  add_library(${name} STATIC ${ARGN})
  target_include_directories(${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_features(${name} PUBLIC cxx_std_20)
  target_compile_options(${name} PRIVATE -Wall -Wextra -Wpedantic)
  set_target_properties(${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
endfunction()
# shclip_add_host_unit_tests(LIBRARY NAME...): GoogleTest executables NAME.cpp (label unit) linked
# to LIBRARY; SHCLIP_SCENES_DIRECTORY is assets/scenes.
function(shclip_add_host_unit_tests library)
  if(NOT SHCLIP_BUILD_TESTS)
    return()
  endif()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  foreach(test_name IN LISTS ARGN)
    add_executable(${test_name} ${test_name}.cpp)
    target_link_libraries(${test_name} PRIVATE ${library} GTest::gtest_main)
    target_compile_definitions(${test_name} PRIVATE SHCLIP_SCENES_DIRECTORY="${PROJECT_SOURCE_DIR}/assets/scenes")
    gtest_discover_tests(${test_name} PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
  endforeach()
endfunction()
add_subdirectory(scene)
add_subdirectory(features)  # the effects a scene calls for, the render plan (issue 7)
add_subdirectory(image)
add_subdirectory(environment)  # environment maps for portals (issue 7): projection, product matrix
add_subdirectory(raycast)
add_subdirectory(brdf_sh)
add_subdirectory(reference)  # the `reference` method: exact unshadowed images on the CPU
add_subdirectory(render)  # shclip-render: the OpenGL deferred renderer and its methods (needs the GPU backends)
add_subdirectory(monte_carlo)  # the `mc` method: the Monte Carlo estimator as GLSL, tested as C++
add_subdirectory(demo)  # shclip-demo: the interactive viewer (GLFW, Dear ImGui) of the renderer
