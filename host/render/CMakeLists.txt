# shclip_host_render: the OpenGL deferred renderer (G-buffer pass + lighting pass with the sh,
# sh-legendre, ltc, arvo and mc methods) and the shclip-render tool, which also runs the CPU
# `reference` and writes error heat maps. Needs host/gpu_compute's headless GL context (EGL) and the
# reference renderer.
if(NOT TARGET shclip_gpu_compute OR NOT TARGET shclip_host_reference OR NOT TARGET shclip_host_brdf_sh)
  message(STATUS "host/render skipped: needs host/gpu_compute (EGL, Vulkan headers, glslang), "
                 "host/reference and host/brdf_sh")
  return()
endif()

# shclip_embed_glsl_shader(SOURCE SYMBOL OUT_VARIABLE): resolves the includes of SOURCE
# (glsl/include_resolver, search path glsl/ and host/monte_carlo/, the mc method's estimator) at build time and embeds the self-contained text as
# `const char shclip::gpu::SYMBOL[]` (host/gpu_compute/embed_text.cmake); appends the generated
# .cpp to OUT_VARIABLE.
set(render_generated ${CMAKE_CURRENT_BINARY_DIR}/generated)
file(MAKE_DIRECTORY ${render_generated})
file(GLOB_RECURSE render_glsl_library CONFIGURE_DEPENDS ${SHCLIP_GLSL_INCLUDE_DIR}/shclip/*.glsl
     ${CMAKE_CURRENT_SOURCE_DIR}/shaders/*.glsl
     ${PROJECT_SOURCE_DIR}/host/monte_carlo/shaders/*.glsl)
function(shclip_embed_glsl_shader source symbol out_variable)
  get_filename_component(name ${source} NAME)
  set(resolved ${render_generated}/${name}.resolved)
  set(embedded ${render_generated}/${name}_source.cpp)
  add_custom_command(
    OUTPUT ${embedded}
    COMMAND $<TARGET_FILE:shclip-resolve-glsl-includes> -I ${SHCLIP_GLSL_INCLUDE_DIR}
            -I ${PROJECT_SOURCE_DIR}/host/monte_carlo ${source} -o ${resolved}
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
shclip_embed_glsl_shader(${CMAKE_CURRENT_SOURCE_DIR}/shaders/ray_march.frag kRenderRayMarchFragmentSource render_shader_sources)

# What both OpenGL renderer builds and the Vulkan renderer share: the shaders' text, the scene's
# GPU data, the shader variants, the frame times.
shclip_add_host_library(shclip_host_render_common
  shading_method.cpp light_polygon_triangulation.cpp render_scene_data.cpp
  lighting_shader_variant.cpp scene_material_orders.cpp gl_render_result.cpp
  error_heat_map.cpp roughness_range.cpp
  ${render_shader_sources})
target_link_libraries(shclip_host_render_common PUBLIC shclip_gpu_compute shclip_host_reference shclip_host_brdf_sh
                      shclip_host_features)
target_compile_definitions(shclip_host_render_common PRIVATE SHCLIP_ASSETS_DIRECTORY="${PROJECT_SOURCE_DIR}/assets")
# The OpenGL deferred renderer with the scene effects (emitters, portals, medium, shadows).
shclip_add_host_library(shclip_host_render gl_deferred_renderer.cpp portal_render_data.cpp shadow_rays.cpp)
add_library(shclip::host_render ALIAS shclip_host_render)
target_link_libraries(shclip_host_render PUBLIC shclip_host_render_common)
# The same renderer built without them (SHCLIP_RENDER_EFFECTS=0, gl_deferred_renderer.cpp): it
# draws polygon-light scenes only and fails on a scene that calls for an effect. The benchmark
# times an effect-free scene with both (tools/bench: issue 7's "the effect-capable build costs
# that scene nothing").
shclip_add_host_library(shclip_host_render_polygon_lights gl_deferred_renderer.cpp)
target_link_libraries(shclip_host_render_polygon_lights PUBLIC shclip_host_render_common)
target_compile_definitions(shclip_host_render_polygon_lights PRIVATE SHCLIP_RENDER_EFFECTS=0)

add_executable(shclip-render render_main.cpp)
target_compile_options(shclip-render PRIVATE -Wall -Wextra -Wpedantic)
target_link_libraries(shclip-render PRIVATE shclip_host_render)
# shclip-render built on the renderer without the scene effects (same options and output).
add_executable(shclip-render-polygon-lights render_main.cpp)
target_compile_options(shclip-render-polygon-lights PRIVATE -Wall -Wextra -Wpedantic)
target_link_libraries(shclip-render-polygon-lights PRIVATE shclip_host_render_polygon_lights)

# Tests. The CPU-only ones through the host helper (label unit); the OpenGL ones (label render:
# shader compiles on llvmpipe, a CPU reference at 64x36) the same way with their own label and a
# longer timeout. They FAIL, never skip, when no OpenGL context can be created.
shclip_add_host_unit_tests(shclip_host_render light_polygon_triangulation_test error_heat_map_test roughness_range_test
                           lighting_shader_variant_test)
if(TARGET lighting_shader_variant_test)
  # Preprocesses the generated source (glslangValidator -E) to see which code is compiled in.
  target_compile_definitions(lighting_shader_variant_test PRIVATE
                             SHCLIP_GLSLANG_VALIDATOR="${SHCLIP_GPU_GLSLANG_VALIDATOR}")
endif()
if(SHCLIP_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  foreach(test_name gl_deferred_renderer_test gl_deferred_renderer_mc_test gl_deferred_renderer_lights_test
                    gl_deferred_renderer_emitter_test gl_deferred_renderer_medium_test gl_deferred_renderer_portal_test
                    gl_deferred_renderer_portal_fog_test gl_deferred_renderer_portal_shadow_test
                    render_tool_test gl_deferred_renderer_shadow_test gl_deferred_renderer_material_orders_test)
    add_executable(${test_name} ${test_name}.cpp)
    target_link_libraries(${test_name} PRIVATE shclip_host_render GTest::gtest_main)
    target_compile_definitions(${test_name} PRIVATE SHCLIP_SCENES_DIRECTORY="${PROJECT_SOURCE_DIR}/assets/scenes")
    gtest_discover_tests(${test_name} PROPERTIES LABELS render TIMEOUT 900 DISCOVERY_TIMEOUT 60)
  endforeach()
  target_compile_definitions(render_tool_test PRIVATE SHCLIP_RENDER_PATH="$<TARGET_FILE:shclip-render>"
                             SHCLIP_RENDER_POLYGON_LIGHTS_PATH="$<TARGET_FILE:shclip-render-polygon-lights>")
  add_dependencies(render_tool_test shclip-render shclip-render-polygon-lights)
endif()

# ---- The Vulkan backend (vulkan_deferred_renderer.h): the same shaders compiled to SPIR-V at build
# time by glslangValidator with SHCLIP_RENDER_VULKAN defined (push constants and one descriptor set
# instead of plain uniforms), one module per lighting variant, embedded as uint32 arrays
# (glslangValidator --vn). host/gpu_compute, which this folder needs, already requires the Vulkan
# headers, the loader and glslangValidator. The BRDF SH table's grid is compiled in: the values of
# the committed assets/brdf_sh/ggx_sh_table.bin (brdf_sh_table.glsl's defaults), passed both to the
# shaders and to the renderer, which rejects a table with another grid.
find_package(Vulkan REQUIRED)
set(vulkan_render_brdf_sh_grid
    SHCLIP_BRDF_SH_TABLE_ROUGHNESS_COUNT=32 SHCLIP_BRDF_SH_TABLE_VIEW_COUNT=64 SHCLIP_BRDF_SH_TABLE_ORDER=16
    SHCLIP_BRDF_SH_TABLE_MINIMUM_ROUGHNESS=0.05 SHCLIP_BRDF_SH_TABLE_MINIMUM_COS_THETA_VIEW=0.00390625)
set(vulkan_render_spirv_headers)
set(vulkan_render_spirv_includes "")
set(vulkan_render_spirv_table "")
# shclip_compile_vulkan_shader(NAME SOURCE DEFINES...): SPIR-V of SOURCE with the defines, as the
# array k_<identifier of NAME>_spv; NAME is the module's name in vulkan_render_shaders.h.
function(shclip_compile_vulkan_shader name source)
  string(MAKE_C_IDENTIFIER ${name} identifier)
  set(header ${render_generated}/vulkan_${identifier}_spv.h)
  set(defines -DSHCLIP_RENDER_VULKAN)
  foreach(define IN LISTS ARGN)
    list(APPEND defines -D${define})
  endforeach()
  add_custom_command(
    OUTPUT ${header}
    COMMAND ${SHCLIP_GPU_GLSLANG_VALIDATOR} --quiet -V --target-env vulkan1.1 ${defines} -I${SHCLIP_GLSL_INCLUDE_DIR}
            -I${PROJECT_SOURCE_DIR}/host/monte_carlo --depfile ${render_generated}/vulkan_${identifier}_spv.d --vn k_${identifier}_spv ${source} -o ${header}
    DEPENDS ${source}
    DEPFILE ${render_generated}/vulkan_${identifier}_spv.d
    COMMENT "Compiling ${name} to SPIR-V for Vulkan"
    VERBATIM)
  set(vulkan_render_spirv_headers ${vulkan_render_spirv_headers} ${header} PARENT_SCOPE)
  set(vulkan_render_spirv_includes "${vulkan_render_spirv_includes}#include \"vulkan_${identifier}_spv.h\"\n" PARENT_SCOPE)
  set(vulkan_render_spirv_table
      "${vulkan_render_spirv_table}  {\"${name}\", k_${identifier}_spv, sizeof k_${identifier}_spv / sizeof(std::uint32_t)},\n"
      PARENT_SCOPE)
endfunction()
set(render_shader_directory ${CMAKE_CURRENT_SOURCE_DIR}/shaders)
# The scene features the Vulkan lighting modules are compiled with: the render plan of every
# scene the deferred renderers draw (host/features/render_plan.h: polygon-lights; diffuse and
# glossy have no define). VulkanDeferredRenderer rejects a plan with other defines.
set(vulkan_render_features SHCLIP_FEATURE_POLYGON_LIGHTS)
shclip_compile_vulkan_shader(gbuffer.vert ${render_shader_directory}/gbuffer.vert)
shclip_compile_vulkan_shader(gbuffer.frag ${render_shader_directory}/gbuffer.frag)
shclip_compile_vulkan_shader(full_screen_triangle.vert ${render_shader_directory}/full_screen_triangle.vert)
shclip_compile_vulkan_shader(lighting.ltc ${render_shader_directory}/lighting.frag SHCLIP_RENDER_METHOD_LTC ${vulkan_render_features})
shclip_compile_vulkan_shader(lighting.arvo ${render_shader_directory}/lighting.frag SHCLIP_RENDER_METHOD_ARVO ${vulkan_render_features})
shclip_compile_vulkan_shader(lighting.mc ${render_shader_directory}/lighting.frag SHCLIP_RENDER_METHOD_MC ${vulkan_render_features})
foreach(order RANGE 1 16)  # kMinimumShOrder..kMaximumShOrder (gl_deferred_renderer.h)
  shclip_compile_vulkan_shader(lighting.sh.${order} ${render_shader_directory}/lighting.frag SHCLIP_RENDER_METHOD_SH
                               SHCLIP_MAX_ORDER=${order} SHCLIP_INTEGRATOR_ZHF ${vulkan_render_brdf_sh_grid} ${vulkan_render_features})
  shclip_compile_vulkan_shader(lighting.sh-legendre.${order} ${render_shader_directory}/lighting.frag
                               SHCLIP_RENDER_METHOD_SH SHCLIP_MAX_ORDER=${order} SHCLIP_INTEGRATOR_LEGENDRE
                               ${vulkan_render_brdf_sh_grid} ${vulkan_render_features})
endforeach()
file(CONFIGURE OUTPUT ${render_generated}/vulkan_render_spirv_includes.inc CONTENT "${vulkan_render_spirv_includes}")
file(CONFIGURE OUTPUT ${render_generated}/vulkan_render_spirv_table.inc CONTENT "${vulkan_render_spirv_table}")

shclip_add_host_library(shclip_host_render_vulkan vulkan_deferred_renderer.cpp vulkan_render_shaders.cpp
                        ${vulkan_render_spirv_headers})
target_include_directories(shclip_host_render_vulkan PRIVATE ${render_generated})
target_link_libraries(shclip_host_render_vulkan PUBLIC shclip_host_render_common PRIVATE Vulkan::Vulkan)
string(REPLACE ";" " " vulkan_render_features_text "${vulkan_render_features}")
target_compile_definitions(shclip_host_render_vulkan PRIVATE ${vulkan_render_brdf_sh_grid}
                           SHCLIP_VULKAN_RENDER_FEATURE_DEFINES="${vulkan_render_features_text}")
# Vulkan structs are zero-initialised from their sType alone ({VK_STRUCTURE_TYPE_...}).
set_source_files_properties(vulkan_deferred_renderer.cpp PROPERTIES COMPILE_OPTIONS -Wno-missing-field-initializers)
target_link_libraries(shclip-render PRIVATE shclip_host_render_vulkan)
target_link_libraries(shclip-render-polygon-lights PRIVATE shclip_host_render_vulkan)
if(SHCLIP_BUILD_TESTS)
  add_executable(vulkan_deferred_renderer_test vulkan_deferred_renderer_test.cpp)
  target_link_libraries(vulkan_deferred_renderer_test PRIVATE shclip_host_render_vulkan shclip_host_render GTest::gtest_main)
  target_compile_definitions(vulkan_deferred_renderer_test PRIVATE SHCLIP_SCENES_DIRECTORY="${PROJECT_SOURCE_DIR}/assets/scenes")
  gtest_discover_tests(vulkan_deferred_renderer_test PROPERTIES LABELS render TIMEOUT 900 DISCOVERY_TIMEOUT 60)
endif()
