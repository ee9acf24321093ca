# shclip_gpu_compute: runs glsl/examples/integrate_queries.comp on OpenGL 4.5 (EGL, surfaceless or
# device platform; no libGL is linked) or Vulkan 1.1, plus the query packing both share.
#
# Shaders are built in: for OpenGL the resolver's self-contained source of integrate_queries.comp
# (the driver compiles it at run time, with SHCLIP_MAX_ORDER and the integrator inserted after
# #version); for Vulkan SPIR-V compiled by glslangValidator at build time (one module per
# integrator), embedded as uint32 arrays.
find_package(OpenGL QUIET COMPONENTS EGL)
find_package(Vulkan QUIET COMPONENTS glslangValidator)
find_program(SHCLIP_GPU_GLSLANG_VALIDATOR glslangValidator)
if(NOT SHCLIP_GPU_GLSLANG_VALIDATOR AND TARGET Vulkan::glslangValidator)
  get_target_property(SHCLIP_GPU_GLSLANG_VALIDATOR Vulkan::glslangValidator IMPORTED_LOCATION)
endif()
if(NOT TARGET OpenGL::EGL OR NOT TARGET Vulkan::Vulkan OR NOT SHCLIP_GPU_GLSLANG_VALIDATOR
   OR NOT EXISTS /usr/include/GL/glcorearb.h AND NOT EXISTS ${OPENGL_INCLUDE_DIR}/GL/glcorearb.h)
  message(STATUS "shclip_gpu_compute skipped: needs EGL (libegl-dev), GL/glcorearb.h (libgl-dev), "
                 "Vulkan (libvulkan-dev) and glslangValidator (glslang-tools)")
  return()
endif()

# The largest order the shaders are compiled for: the generated tables' limit.
set(SHCLIP_GPU_MAX_ORDER 24)
set(glsl_dir ${SHCLIP_GLSL_INCLUDE_DIR})
file(GLOB_RECURSE glsl_files CONFIGURE_DEPENDS ${glsl_dir}/shclip/*.glsl)
set(generated ${CMAKE_CURRENT_BINARY_DIR}/generated)
file(MAKE_DIRECTORY ${generated})

# OpenGL: the resolved sources of the compute shader and of the same queries in a fragment shader
# (the fragment-stage parity check), embedded as strings.
foreach(stage comp frag)
  set(source ${glsl_dir}/examples/integrate_queries.${stage})
  set(embedded ${generated}/integrate_queries_${stage}_gl_source.cpp)
  set(symbol kIntegrateQueriesGlslSource)
  if(stage STREQUAL "frag")
    set(symbol kIntegrateQueriesFragmentGlslSource)
  endif()
  add_custom_command(
    OUTPUT ${embedded}
    COMMAND $<TARGET_FILE:shclip-resolve-glsl-includes> -I ${glsl_dir} ${source}
            -o ${generated}/integrate_queries.resolved.${stage}
    COMMAND ${CMAKE_COMMAND} -DINPUT=${generated}/integrate_queries.resolved.${stage}
            -DOUTPUT=${embedded} -DNAME=${symbol} -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_text.cmake
    DEPENDS ${source} ${glsl_dir}/examples/integrate_query.glsl ${glsl_files} shclip-resolve-glsl-includes
            ${CMAKE_CURRENT_SOURCE_DIR}/embed_text.cmake
    COMMENT "Resolving the includes of integrate_queries.${stage} for OpenGL"
    VERBATIM)
endforeach()

# Vulkan: SPIR-V per integrator and shader tier (SHCLIP_MAX_ORDER x SHCLIP_MAX_POLYGON_VERTICES), as
# C arrays (glslangValidator --vn). A CPU driver's compile time (llvmpipe/lavapipe) grows with both
# (measured on 2 cores, OpenGL, after the loop restructuring of glsl/: ~20 s CPU at order 8 with 8
# vertices, ~33 s with 32, ~75 s at order 16 with 32), so the backends compile the smallest tier
# that covers a batch, lazily (shader_tier() in shaders.cpp).
#
# With SHCLIP_GPU_OPTIMISE_SPIRV each module then goes through spirv-opt (Debian: spirv-tools, a
# dependency of glslang-tools) with SHCLIP_GPU_SPIRV_OPT_FLAGS before it is embedded
# (embed_spirv.cmake). Off by default: it does not make lavapipe's compile cheaper (measured in
# glsl/README.md, "Vulkan (lavapipe): where the time goes, and spirv-opt"). Without spirv-opt the
# option is skipped, with a message.
option(SHCLIP_GPU_OPTIMISE_SPIRV "Run spirv-opt on the Vulkan query shaders before embedding them" OFF)
set(SHCLIP_GPU_SPIRV_OPT_FLAGS -O CACHE STRING "spirv-opt passes for the Vulkan query shaders")
set(SHCLIP_GPU_SPIRV_OPT "")
if(SHCLIP_GPU_OPTIMISE_SPIRV)
  find_program(SHCLIP_GPU_SPIRV_OPT_PROGRAM spirv-opt)
  if(SHCLIP_GPU_SPIRV_OPT_PROGRAM)
    set(SHCLIP_GPU_SPIRV_OPT ${SHCLIP_GPU_SPIRV_OPT_PROGRAM})
  else()
    message(STATUS "SHCLIP_GPU_OPTIMISE_SPIRV: spirv-opt not found (Debian: spirv-tools); the Vulkan query "
                   "shaders are embedded as glslangValidator writes them")
  endif()
endif()
set(SHCLIP_GPU_ORDER_TIERS 8 16 24)
set(SHCLIP_GPU_VERTEX_TIERS 8 32)
set(spirv_headers)
set(spirv_table "")
set(spirv_includes "")
# Both stages: integrate_queries.comp for the compute backend and integrate_queries.frag for the
# fragment backend (vulkan_fragment.cpp), which lavapipe compiles without the coroutine cost of its
# compute shaders (glsl/README.md, "Vulkan (lavapipe): where the time goes").
foreach(stage comp frag)
foreach(variant legendre zhf)
  foreach(tier IN LISTS SHCLIP_GPU_ORDER_TIERS)
    foreach(vertices IN LISTS SHCLIP_GPU_VERTEX_TIERS)
      set(shader ${glsl_dir}/examples/integrate_queries.${stage})
      set(defines -DSHCLIP_MAX_ORDER=${tier} -DSHCLIP_MAX_POLYGON_VERTICES=${vertices})
      set(method IntegrationMethod::legendre)
      if(variant STREQUAL "zhf")
        list(APPEND defines -DSHCLIP_INTEGRATOR_ZHF)
        set(method IntegrationMethod::zonal_harmonic_factorization)
      endif()
      set(stage_value QueryShaderStage::compute)
      set(name integrate_queries_${variant}_${tier}_${vertices})
      if(stage STREQUAL "frag")
        set(stage_value QueryShaderStage::fragment)
        set(name integrate_queries_fragment_${variant}_${tier}_${vertices})
      endif()
      set(header ${generated}/${name}_spv.h)
      if(SHCLIP_GPU_SPIRV_OPT)
        add_custom_command(
          OUTPUT ${header}
          COMMAND ${SHCLIP_GPU_GLSLANG_VALIDATOR} --quiet -V --target-env vulkan1.1 ${defines} -I${glsl_dir}
                  --depfile ${generated}/${name}_spv.d ${shader} -o ${generated}/${name}.spv
          COMMAND ${SHCLIP_GPU_SPIRV_OPT} ${SHCLIP_GPU_SPIRV_OPT_FLAGS} --target-env=vulkan1.1
                  ${generated}/${name}.spv -o ${generated}/${name}.optimised.spv
          COMMAND ${CMAKE_COMMAND} -DINPUT=${generated}/${name}.optimised.spv -DOUTPUT=${header}
                  -DNAME=k_${name}_spv -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_spirv.cmake
          DEPENDS ${shader} ${CMAKE_CURRENT_SOURCE_DIR}/embed_spirv.cmake
          DEPFILE ${generated}/${name}_spv.d
          COMMENT "Compiling integrate_queries.${stage} to SPIR-V and optimising it (${variant}, order ${tier}, ${vertices} vertices)"
          VERBATIM)
      else()
        add_custom_command(
          OUTPUT ${header}
          COMMAND ${SHCLIP_GPU_GLSLANG_VALIDATOR} --quiet -V --target-env vulkan1.1 ${defines} -I${glsl_dir}
                  --depfile ${generated}/${name}_spv.d --vn k_${name}_spv ${shader} -o ${header}
          DEPENDS ${shader}
          DEPFILE ${generated}/${name}_spv.d
          COMMENT "Compiling integrate_queries.${stage} to SPIR-V (${variant}, order ${tier}, ${vertices} vertices)"
          VERBATIM)
      endif()
      list(APPEND spirv_headers ${header})
      string(APPEND spirv_includes "#include \"${name}_spv.h\"\n")
      string(APPEND spirv_table "  {${stage_value}, ${method}, ${tier}, ${vertices}, k_${name}_spv, sizeof k_${name}_spv / sizeof(uint32_t)},\n")
    endforeach()
  endforeach()
endforeach()
endforeach()
# The fragment backend's full-screen triangle.
set(triangle_header ${generated}/full_screen_triangle_vert_spv.h)
add_custom_command(
  OUTPUT ${triangle_header}
  COMMAND ${SHCLIP_GPU_GLSLANG_VALIDATOR} --quiet -V --target-env vulkan1.1
          --vn k_full_screen_triangle_vert_spv ${CMAKE_CURRENT_SOURCE_DIR}/full_screen_triangle.vert -o ${triangle_header}
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/full_screen_triangle.vert
  COMMENT "Compiling full_screen_triangle.vert to SPIR-V"
  VERBATIM)
list(APPEND spirv_headers ${triangle_header})
string(APPEND spirv_includes "#include \"full_screen_triangle_vert_spv.h\"\n")
file(CONFIGURE OUTPUT ${generated}/spirv_includes.inc CONTENT "${spirv_includes}")
file(CONFIGURE OUTPUT ${generated}/spirv_table.inc CONTENT "${spirv_table}")
string(REPLACE ";" "," vertex_tier_list "${SHCLIP_GPU_VERTEX_TIERS}")
string(REPLACE ";" "," tier_list "${SHCLIP_GPU_ORDER_TIERS}")

add_library(shclip_gpu_compute STATIC
  query_packing.cpp
  gl_compute.cpp
  vulkan_context.cpp
  vulkan_compute.cpp
  vulkan_fragment.cpp
  vulkan_query_pipeline.cpp
  shaders.cpp
  ${generated}/integrate_queries_comp_gl_source.cpp
  ${generated}/integrate_queries_frag_gl_source.cpp
  ${spirv_headers})
add_library(shclip::gpu_compute ALIAS shclip_gpu_compute)
target_include_directories(shclip_gpu_compute PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} PRIVATE ${generated})
target_compile_features(shclip_gpu_compute PUBLIC cxx_std_20)
target_compile_options(shclip_gpu_compute PRIVATE -Wall -Wextra -Wpedantic)
# Vulkan structs are zero-initialised from their sType alone ({VK_STRUCTURE_TYPE_...}).
set_source_files_properties(vulkan_context.cpp vulkan_compute.cpp vulkan_fragment.cpp vulkan_query_pipeline.cpp PROPERTIES COMPILE_OPTIONS -Wno-missing-field-initializers)
target_compile_definitions(shclip_gpu_compute PUBLIC SHCLIP_GPU_MAX_ORDER=${SHCLIP_GPU_MAX_ORDER}
                           PRIVATE "SHCLIP_GPU_ORDER_TIERS=${tier_list}" "SHCLIP_GPU_VERTEX_TIERS=${vertex_tier_list}")
# EGL only: GL entry points come from eglGetProcAddress (never link -lGL: toolchain.md).
target_link_libraries(shclip_gpu_compute PUBLIC shclip PRIVATE OpenGL::EGL Vulkan::Vulkan ${CMAKE_DL_LIBS})
set_target_properties(shclip_gpu_compute PROPERTIES POSITION_INDEPENDENT_CODE ON)

# The fragment backend on this machine's OpenGL driver (llvmpipe in CI): a regression test of a
# driver problem the thin-polygon rule once hit (see the test's comment). Label render: it needs an
# OpenGL driver, like the renderer's tests.
if(SHCLIP_BUILD_TESTS)
  find_package(GTest REQUIRED)
  add_executable(fragment_simd_group_test fragment_simd_group_test.cpp)
  target_link_libraries(fragment_simd_group_test PRIVATE shclip_gpu_compute GTest::gtest_main)
  target_compile_options(fragment_simd_group_test PRIVATE -Wall -Wextra -Wpedantic)
  add_test(NAME fragment_simd_group COMMAND fragment_simd_group_test)
  set_tests_properties(fragment_simd_group PROPERTIES LABELS render TIMEOUT 900 COST 160 ENVIRONMENT "LP_NUM_THREADS=2")
endif()

# Arvo's closed form at high Phong exponents in one SIMD group (arvo_queries.comp, resolved and
# embedded like the query shaders): a regression test of the same loop limit. Label render.
if(SHCLIP_BUILD_TESTS)
  set(arvo_embedded ${generated}/arvo_queries_gl_source.cpp)
  add_custom_command(
    OUTPUT ${arvo_embedded}
    COMMAND $<TARGET_FILE:shclip-resolve-glsl-includes> -I ${glsl_dir} ${CMAKE_CURRENT_SOURCE_DIR}/arvo_queries.comp
            -o ${generated}/arvo_queries.resolved.comp
    COMMAND ${CMAKE_COMMAND} -DINPUT=${generated}/arvo_queries.resolved.comp -DOUTPUT=${arvo_embedded}
            -DNAME=kArvoQueriesGlslSource -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_text.cmake
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/arvo_queries.comp ${glsl_files} shclip-resolve-glsl-includes
            ${CMAKE_CURRENT_SOURCE_DIR}/embed_text.cmake
    COMMENT "Resolving the includes of arvo_queries.comp for OpenGL"
    VERBATIM)
  add_executable(arvo_loop_limit_test arvo_loop_limit_test.cpp ${arvo_embedded})
  target_include_directories(arvo_loop_limit_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(arvo_loop_limit_test PRIVATE shclip_gpu_compute GTest::gtest_main)
  target_compile_options(arvo_loop_limit_test PRIVATE -Wall -Wextra -Wpedantic)
  add_test(NAME arvo_loop_limit COMMAND arvo_loop_limit_test)
  set_tests_properties(arvo_loop_limit PROPERTIES LABELS render TIMEOUT 900 COST 160 ENVIRONMENT "LP_NUM_THREADS=2")
endif()
