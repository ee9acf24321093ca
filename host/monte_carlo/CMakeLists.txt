# The `mc` method's estimator: host/monte_carlo/shaders/monte_carlo_lighting.glsl, the GLSL a
# lighting fragment shader includes (README.md). Its tests compile the GLSL as C++ with the shim
# of tests/glsl (GCC: -fsingle-precision-constant) and compare it with the `reference` method's
# exact integral (host/reference); glslangValidator checks that it is valid GLSL for Vulkan and
# OpenGL.

if(NOT SHCLIP_BUILD_TESTS)
  return()
endif()

find_program(SHCLIP_MC_GLSLANG_VALIDATOR glslangValidator)
if(SHCLIP_MC_GLSLANG_VALIDATOR)
  foreach(target vulkan opengl)
    if(target STREQUAL "vulkan")
      set(flags --quiet -V --target-env vulkan1.1)
    else()
      set(flags --quiet -G)
    endif()
    # The default, the balance heuristic, each strategy alone, and the shadowed and residual
    # integrands (with the BVH traversal).
    foreach(setting DEFAULT SHCLIP_MC_MIS_HEURISTIC=1 SHCLIP_MC_STRATEGY=1 SHCLIP_MC_STRATEGY=2 SHCLIP_MC_INTEGRAND=1
                    SHCLIP_MC_INTEGRAND=2)
      string(MAKE_C_IDENTIFIER ${setting} name)
      add_test(NAME monte_carlo_lighting_glsl_compiles_${target}_${name}
        COMMAND ${SHCLIP_MC_GLSLANG_VALIDATOR} ${flags} -D${setting}
                -I${PROJECT_SOURCE_DIR}/glsl -I${CMAKE_CURRENT_SOURCE_DIR}
                ${CMAKE_CURRENT_SOURCE_DIR}/shaders/monte_carlo_lighting_compile_check.frag
                -o ${CMAKE_CURRENT_BINARY_DIR}/monte_carlo_lighting_${target}_${name}.spv)
      set_tests_properties(monte_carlo_lighting_glsl_compiles_${target}_${name} PROPERTIES LABELS glsl)
    endforeach()
  endforeach()
else()
  message(STATUS "host/monte_carlo: glslangValidator not found, the GLSL compile checks are skipped")
endif()

if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "GNU" OR NOT TARGET shclip_host_reference)
  message(STATUS "host/monte_carlo: the GLSL-as-C++ tests need GCC and host/reference; skipped")
  return()
endif()

# The GLSL compiled as C++ (test-only), with the reference it is checked against.
add_library(shclip_host_monte_carlo_glsl_shim STATIC monte_carlo_glsl_shim.cpp visibility_glsl_shim.cpp)
target_include_directories(shclip_host_monte_carlo_glsl_shim
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
  PRIVATE ${PROJECT_SOURCE_DIR}/glsl ${PROJECT_SOURCE_DIR}/tests/glsl)
target_compile_features(shclip_host_monte_carlo_glsl_shim PUBLIC cxx_std_20)
target_compile_options(shclip_host_monte_carlo_glsl_shim PRIVATE
  -fsingle-precision-constant -ffp-contract=off -Wall -Wextra)
target_link_libraries(shclip_host_monte_carlo_glsl_shim PUBLIC shclip_host_reference)
# The same estimator with other compile-time settings, for the variance comparison.
foreach(variant "light_sampling_only;SHCLIP_MC_STRATEGY=1" "brdf_sampling_only;SHCLIP_MC_STRATEGY=2"
                "balance_heuristic;SHCLIP_MC_MIS_HEURISTIC=1")
  list(GET variant 0 name)
  list(GET variant 1 definition)
  add_library(shclip_host_monte_carlo_glsl_${name} OBJECT monte_carlo_glsl_variant_shim.cpp)
  target_include_directories(shclip_host_monte_carlo_glsl_${name} PRIVATE
    ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/glsl ${PROJECT_SOURCE_DIR}/tests/glsl)
  target_compile_features(shclip_host_monte_carlo_glsl_${name} PRIVATE cxx_std_20)
  target_compile_definitions(shclip_host_monte_carlo_glsl_${name} PRIVATE ${definition}
    SHCLIP_MC_VARIANT_NAMESPACE=${name})
  target_compile_options(shclip_host_monte_carlo_glsl_${name} PRIVATE -fsingle-precision-constant -ffp-contract=off)
  target_sources(shclip_host_monte_carlo_glsl_shim PRIVATE $<TARGET_OBJECTS:shclip_host_monte_carlo_glsl_${name}>)
endforeach()

# Fast tests (label unit): the samplers and densities, the estimator's mean within 4 standard
# errors of the exact value, and the shadow rays' BVH traversal against host/raycast's.
shclip_add_host_unit_tests(shclip_host_monte_carlo_glsl_shim monte_carlo_sampling_test monte_carlo_estimator_test
                           triangle_bvh_visibility_test)

# Slow test (label accuracy): the error falls like 1 / sqrt(samples), and the variance figures of
# README.md.
find_package(GTest REQUIRED)
include(GoogleTest)
add_executable(monte_carlo_convergence_test monte_carlo_convergence_test.cpp)
target_link_libraries(monte_carlo_convergence_test PRIVATE shclip_host_monte_carlo_glsl_shim GTest::gtest_main)
gtest_discover_tests(monte_carlo_convergence_test PROPERTIES LABELS accuracy DISCOVERY_TIMEOUT 60)
