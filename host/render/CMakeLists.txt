# shclip_host_render: the OpenGL deferred renderer (G-buffer pass + lighting pass with the sh,
# sh-legendre, ltc and arvo methods) and the shclip-render tool, which also runs the CPU
# `reference` and writes error heat maps. Needs host/gpu_compute's headless GL context (EGL) and the
# reference renderer.
if(NOT TARGET shclip_gpu_compute OR NOT TARGET shclip_host_reference OR NOT TARGET shclip_host_brdf_sh)
  message(STATUS "host/render skipped: needs host/gpu_compute (EGL, Vulkan headers, glslang), "
                 "host/reference and host/brdf_sh")
  return()
endif()

# shclip_embed_glsl_shader(SOURCE SYMBOL OUT_VARIABLE): resolves the includes of SOURCE
# (glsl/include_resolver, search path glsl/) at build time and embeds the self-contained text as
# `const char shclip::gpu::SYMBOL[]` (host/gpu_compute/embed_text.cmake); appends the generated
# .cpp to OUT_VARIABLE.
set(render_generated ${CMAKE_CURRENT_BINARY_DIR}/generated)
file(MAKE_DIRECTORY ${render_generated})
file(GLOB_RECURSE render_glsl_library CONFIGURE_DEPENDS ${SHCLIP_GLSL_INCLUDE_DIR}/shclip/*.glsl)
function(shclip_embed_glsl_shader source symbol out_variable)
  get_filename_component(name ${source} NAME)
  set(resolved ${render_generated}/${name}.resolved)
  set(embedded ${render_generated}/${name}_source.cpp)
  add_custom_command(
    OUTPUT ${embedded}
    COMMAND $<TARGET_FILE:shclip-resolve-glsl-includes> -I ${SHCLIP_GLSL_INCLUDE_DIR} ${source} -o ${resolved}
    COMMAND ${CMAKE_COMMAND} -DINPUT=${resolved} -DOUTPUT=${embedded} -DNAME=${symbol}
            -P ${PROJECT_SOURCE_DIR}/host/gpu_compute/embed_text.cmake
    DEPENDS ${source} ${render_glsl_library} shclip-resolve-glsl-includes
            ${PROJECT_SOURCE_DIR}/host/gpu_compute/embed_text.cmake
    COMMENT "Resolving the includes of ${name} for OpenGL"
    VERBATIM)
  set(${out_variable} ${${out_variable}} ${embedded} PARENT_SCOPE)
endfunction()

set(render_shader_sources)
shclip_embed_glsl_shader(${CMAKE_CURRENT_SOURCE_DIR}/shaders/gbuffer.vert kRenderGbufferVertexSource render_shader_sources)
shclip_embed_glsl_shader(${CMAKE_CURRENT_SOURCE_DIR}/shaders/gbuffer.frag kRenderGbufferFragmentSource render_shader_sources)
shclip_embed_glsl_shader(${CMAKE_CURRENT_SOURCE_DIR}/shaders/full_screen_triangle.vert kRenderFullScreenTriangleSource
                         render_shader_sources)
shclip_embed_glsl_shader(${CMAKE_CURRENT_SOURCE_DIR}/shaders/lighting.frag kRenderLightingFragmentSource render_shader_sources)

shclip_add_host_library(shclip_host_render
  shading_method.cpp light_polygon_triangulation.cpp gl_deferred_renderer.cpp error_heat_map.cpp
  ${render_shader_sources})
add_library(shclip::host_render ALIAS shclip_host_render)
target_link_libraries(shclip_host_render PUBLIC shclip_gpu_compute shclip_host_reference shclip_host_brdf_sh)
target_compile_definitions(shclip_host_render PRIVATE SHCLIP_ASSETS_DIRECTORY="${PROJECT_SOURCE_DIR}/assets")

add_executable(shclip-render render_main.cpp)
target_compile_options(shclip-render PRIVATE -Wall -Wextra -Wpedantic)
target_link_libraries(shclip-render PRIVATE shclip_host_render)

# Tests. The CPU-only ones through the host helper (label unit); the OpenGL ones (label render:
# shader compiles on llvmpipe, a CPU reference at 64x36) the same way with their own label and a
# longer timeout. They FAIL, never skip, when no OpenGL context can be created.
shclip_add_host_unit_tests(shclip_host_render light_polygon_triangulation_test error_heat_map_test)
if(SHCLIP_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  foreach(test_name gl_deferred_renderer_test render_tool_test)
    add_executable(${test_name} ${test_name}.cpp)
    target_link_libraries(${test_name} PRIVATE shclip_host_render GTest::gtest_main)
    target_compile_definitions(${test_name} PRIVATE SHCLIP_SCENES_DIRECTORY="${PROJECT_SOURCE_DIR}/assets/scenes")
    gtest_discover_tests(${test_name} PROPERTIES LABELS render TIMEOUT 900 DISCOVERY_TIMEOUT 60)
  endforeach()
  target_compile_definitions(render_tool_test PRIVATE SHCLIP_RENDER_PATH="$<TARGET_FILE:shclip-render>")
  add_dependencies(render_tool_test shclip-render)
endif()
