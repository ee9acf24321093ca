# Tests of the GLSL library (label glsl):
#  - every include compiles stand-alone with glslangValidator, for Vulkan (-V) and OpenGL SPIR-V (-G);
#  - the example shaders compile for several SHCLIP_MAX_ORDER values and both integrators;
#  - the include resolver's output of the examples is self-contained (compiles with no include path);
#  - the generated tables match what shclip-generate-glsl-tables writes now;
#  - the library compiled as C++ (glsl_cpp_shim.h) matches the C++ reference numerically.
set(SHCLIP_GLSL_DIR ${PROJECT_SOURCE_DIR}/glsl)

find_program(SHCLIP_GLSLANG_VALIDATOR glslangValidator)
if(NOT SHCLIP_GLSLANG_VALIDATOR)
  find_package(Vulkan QUIET COMPONENTS glslangValidator)
  if(TARGET Vulkan::glslangValidator)
    get_target_property(SHCLIP_GLSLANG_VALIDATOR Vulkan::glslangValidator IMPORTED_LOCATION)
  endif()
endif()

set(SHCLIP_GLSL_INCLUDES
  constants.glsl math.glsl spherical_harmonics.glsl polygon.glsl solid_angle.glsl horizon_clipping.glsl
  polygon_edges.glsl lobe_directions.glsl zonal_integrals_legendre.glsl zonal_integrals_axial_moments.glsl
  small_polygon_cubature.glsl zonal_lobes.glsl shclip.glsl ggx_brdf.glsl ltc.glsl brdf_sh_table.glsl arvo_phong.glsl
  generated/zhf_tables.glsl generated/spherical_harmonics_tables.glsl generated/quadrature_tables.glsl)

if(SHCLIP_GLSLANG_VALIDATOR)
  set(vulkan_flags --quiet -V --target-env vulkan1.1)
  set(opengl_flags --quiet -G)
  # One wrapper compute shader per include; glslang checks every function body even if unused.
  foreach(include IN LISTS SHCLIP_GLSL_INCLUDES)
    string(MAKE_C_IDENTIFIER ${include} name)
    set(wrapper ${CMAKE_CURRENT_BINARY_DIR}/wrappers/${name}.comp)
    file(CONFIGURE OUTPUT ${wrapper} CONTENT
"#version 450
#extension GL_GOOGLE_include_directive : require
#include \"shclip/${include}\"
layout(local_size_x = 1) in;
void main() {}
")
    foreach(order 1 8)
      add_test(NAME glsl_compile_${name}_vulkan_order${order}
        COMMAND ${SHCLIP_GLSLANG_VALIDATOR} ${vulkan_flags} -DSHCLIP_MAX_ORDER=${order} -I${SHCLIP_GLSL_DIR}
                ${wrapper} -o ${CMAKE_CURRENT_BINARY_DIR}/wrappers/${name}_vulkan_${order}.spv)
      set_tests_properties(glsl_compile_${name}_vulkan_order${order} PROPERTIES LABELS glsl)
    endforeach()
    add_test(NAME glsl_compile_${name}_opengl
      COMMAND ${SHCLIP_GLSLANG_VALIDATOR} ${opengl_flags} -I${SHCLIP_GLSL_DIR}
              ${wrapper} -o ${CMAKE_CURRENT_BINARY_DIR}/wrappers/${name}_opengl.spv)
    set_tests_properties(glsl_compile_${name}_opengl PROPERTIES LABELS glsl)
  endforeach()

  # The examples, for several orders, both targets, both integrators.
  foreach(example integrate_polygon_light.frag integrate_queries.comp)
    string(MAKE_C_IDENTIFIER ${example} name)
    foreach(order 1 2 3 8 16 20)
      foreach(target vulkan opengl)
        add_test(NAME glsl_example_${name}_${target}_order${order}
          COMMAND ${SHCLIP_GLSLANG_VALIDATOR} ${${target}_flags} -DSHCLIP_MAX_ORDER=${order} -I${SHCLIP_GLSL_DIR}
                  ${SHCLIP_GLSL_DIR}/examples/${example}
                  -o ${CMAKE_CURRENT_BINARY_DIR}/${name}_${target}_${order}.spv)
        set_tests_properties(glsl_example_${name}_${target}_order${order} PROPERTIES LABELS glsl)
      endforeach()
    endforeach()
    foreach(order 3 8)
      add_test(NAME glsl_example_${name}_zhf_order${order}
        COMMAND ${SHCLIP_GLSLANG_VALIDATOR} ${vulkan_flags} -DSHCLIP_INTEGRATOR_ZHF -DSHCLIP_MAX_ORDER=${order}
                -I${SHCLIP_GLSL_DIR} ${SHCLIP_GLSL_DIR}/examples/${example}
                -o ${CMAKE_CURRENT_BINARY_DIR}/${name}_zhf_${order}.spv)
      set_tests_properties(glsl_example_${name}_zhf_order${order} PROPERTIES LABELS glsl)
    endforeach()
    # The resolver's output needs no include path: compiled with -G and as plain OpenGL GLSL.
    add_test(NAME glsl_resolved_${name}_is_self_contained
      COMMAND ${CMAKE_COMMAND} -DRESOLVER=$<TARGET_FILE:shclip-resolve-glsl-includes>
              -DVALIDATOR=${SHCLIP_GLSLANG_VALIDATOR} -DINPUT=${SHCLIP_GLSL_DIR}/examples/${example}
              -DOUTPUT_DIR=${CMAKE_CURRENT_BINARY_DIR}/resolved
              -P ${CMAKE_CURRENT_SOURCE_DIR}/check_resolved_shader.cmake)
    set_tests_properties(glsl_resolved_${name}_is_self_contained PROPERTIES LABELS glsl)
  endforeach()
else()
  message(WARNING "glslangValidator not found (Debian: glslang-tools): the GLSL compile tests are skipped")
endif()

# The committed tables are what the generator writes now.
if(TARGET shclip-generate-glsl-tables)
  add_test(NAME glsl_generated_tables_up_to_date
    COMMAND ${CMAKE_COMMAND} -DGENERATOR=$<TARGET_FILE:shclip-generate-glsl-tables>
            -DCOMMITTED_DIR=${SHCLIP_GLSL_DIR}/shclip/generated
            -DOUTPUT_DIR=${CMAKE_CURRENT_BINARY_DIR}/generated_tables
            -DBUILD_DIR=${PROJECT_BINARY_DIR}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/check_generated_tables.cmake)
  set_tests_properties(glsl_generated_tables_up_to_date PROPERTIES LABELS glsl)
endif()

# The GLSL compiled as C++ against the reference (needs GCC's -fsingle-precision-constant so that
# GLSL's float literals stay float).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_executable(glsl_as_cpp_test glsl_as_cpp_test.cpp glsl_shim_legendre.cpp glsl_shim_zhf.cpp)
  target_include_directories(glsl_as_cpp_test PRIVATE ${SHCLIP_GLSL_DIR} ${CMAKE_CURRENT_SOURCE_DIR})
  set_source_files_properties(glsl_shim_legendre.cpp glsl_shim_zhf.cpp PROPERTIES
    COMPILE_OPTIONS "-fsingle-precision-constant;-ffp-contract=off")
  target_link_libraries(glsl_as_cpp_test PRIVATE shclip_testing GTest::gtest_main)
  gtest_discover_tests(glsl_as_cpp_test PROPERTIES LABELS glsl DISCOVERY_TIMEOUT 60)
  # arvo_phong.glsl as C++ against the C++ Arvo baseline (float and double).
  add_executable(arvo_glsl_as_cpp_test arvo_glsl_as_cpp_test.cpp arvo_glsl_shim.cpp)
  target_include_directories(arvo_glsl_as_cpp_test PRIVATE ${SHCLIP_GLSL_DIR} ${CMAKE_CURRENT_SOURCE_DIR})
  set_source_files_properties(arvo_glsl_shim.cpp PROPERTIES COMPILE_OPTIONS "-fsingle-precision-constant;-ffp-contract=off")
  target_link_libraries(arvo_glsl_as_cpp_test PRIVATE shclip_testing GTest::gtest_main)
  gtest_discover_tests(arvo_glsl_as_cpp_test PROPERTIES LABELS glsl DISCOVERY_TIMEOUT 60)
  # ggx_brdf.glsl and ltc.glsl as C++ against the C++ BRDF and LTC.
  add_executable(ltc_glsl_as_cpp_test ltc_glsl_as_cpp_test.cpp ltc_glsl_shim.cpp)
  target_include_directories(ltc_glsl_as_cpp_test PRIVATE ${SHCLIP_GLSL_DIR} ${CMAKE_CURRENT_SOURCE_DIR})
  set_source_files_properties(ltc_glsl_shim.cpp PROPERTIES COMPILE_OPTIONS "-fsingle-precision-constant;-ffp-contract=off")
  target_compile_definitions(ltc_glsl_as_cpp_test PRIVATE
    SHCLIP_LTC_TABLE_PATH="${PROJECT_SOURCE_DIR}/assets/ltc/ggx_ltc_64x64.csv")
  target_link_libraries(ltc_glsl_as_cpp_test PRIVATE shclip_testing GTest::gtest_main)
  gtest_discover_tests(ltc_glsl_as_cpp_test PROPERTIES LABELS glsl DISCOVERY_TIMEOUT 60)
endif()
