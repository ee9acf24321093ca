# shclip_host_reference: the `reference` method, the exact image of an unshadowed scene computed on
# the CPU (polygon lights clipped to each pixel's hemisphere, the shared BRDF integrated over them by
# the ground truth's adaptive quadrature), and its tool shclip-render-reference.
if(NOT TARGET shclip_host_raycast OR NOT TARGET shclip_host_image OR NOT TARGET shclip_host_environment)
  message(STATUS "host/reference skipped: needs host/raycast, host/image and host/environment")
  return()
endif()

shclip_add_host_library(shclip_host_reference
  polygon_light_integral.cpp portal_integral.cpp emitter_visibility.cpp medium_scattering.cpp parallel_rows.cpp reference_renderer.cpp render_progress.cpp
  render_size.cpp)
add_library(shclip::host_reference ALIAS shclip_host_reference)
target_link_libraries(shclip_host_reference PUBLIC shclip_host_raycast shclip_host_image shclip_host_features
                      shclip_host_environment)

add_executable(shclip-render-reference render_reference_main.cpp)
target_compile_options(shclip-render-reference PRIVATE -Wall -Wextra -Wpedantic)
target_link_libraries(shclip-render-reference PRIVATE shclip_host_reference)

shclip_add_host_unit_tests(shclip_host_reference
  polygon_light_integral_test portal_integral_test emitter_visibility_test medium_scattering_test medium_portal_test parallel_rows_test reference_renderer_test
  render_progress_test render_reference_tool_test)
if(TARGET render_reference_tool_test)
  # The tool test runs the built binary.
  target_compile_definitions(render_reference_tool_test PRIVATE
    SHCLIP_RENDER_REFERENCE_PATH="$<TARGET_FILE:shclip-render-reference>")
  add_dependencies(render_reference_tool_test shclip-render-reference)
endif()
