# GPU parity (label parity): the OpenGL and Vulkan compute backends (host/gpu_compute) and the same
# queries in a fragment shader on both APIs, against the C++ reference in double on random
# float-exact polygons, and OpenGL against Vulkan. On lavapipe the full set's Vulkan compute test
# skips (lavapipe compiles compute shaders slowly: glsl/README.md) and the fragment tests cover
# Vulkan; the quick set runs both stages.
#   gpu_parity_quick   1,024 queries, orders 1..8, one shader tier per backend, the compute and
#                      fragment shaders of both APIs: in every test run (about a minute on 2 cores
#                      with cold caches and GALLIVM_PERF=nopt, as scripts/run-tests.sh runs it;
#                      about 8 without); a backend that cannot start FAILS it.
#   gpu_parity, ...    the full set (10,240 queries, orders 1..16, two tiers per backend): with
#                      -DSHCLIP_BUILD_GPU_BACKENDS=ON only, since the CPU drivers' cold compiles take
#                      most of an hour; a test skips when a backend cannot start and
#                      SHCLIP_REQUIRE_GPU_BACKENDS is unset.
if(NOT TARGET shclip_gpu_compute)
  message(STATUS "parity tests skipped: shclip_gpu_compute is not built")
  return()
endif()
find_package(GTest REQUIRED)
include(GoogleTest)
add_executable(gpu_parity_test gpu_parity_test.cpp)
target_link_libraries(gpu_parity_test PRIVATE shclip_gpu_compute shclip_testing GTest::gtest_main)
target_compile_options(gpu_parity_test PRIVATE -Wall -Wextra -Wpedantic)
add_test(NAME gpu_parity_quick COMMAND gpu_parity_test --gtest_filter=QuickParity.*)
set_tests_properties(gpu_parity_quick PROPERTIES LABELS parity TIMEOUT 1200 COST 500
                     ENVIRONMENT "LP_NUM_THREADS=2;SHCLIP_REQUIRE_GPU_BACKENDS=1")
# The Vulkan backend's choice of shader stage (seconds: nothing is compiled).
add_test(NAME gpu_vulkan_backend_choice COMMAND gpu_parity_test --gtest_filter=VulkanBackendChoice.*)
set_tests_properties(gpu_vulkan_backend_choice PROPERTIES LABELS parity TIMEOUT 120)
if(NOT SHCLIP_BUILD_GPU_BACKENDS)
  return()
endif()
# One process for every case (the shaders are compiled once per backend and tier); the first run
# on a machine compiles them (minutes on 2 cores), Mesa's disk cache makes later runs fast.
add_test(NAME gpu_parity COMMAND gpu_parity_test --gtest_filter=GpuParity.*)
set_tests_properties(gpu_parity PROPERTIES LABELS parity TIMEOUT 1500 ENVIRONMENT "LP_NUM_THREADS=2")
# The queries where a CPU driver misses the target (gpu_parity_test.cpp, kParityKnownGaps), each
# alone, the figure reached asserted.
add_test(NAME gpu_parity_known_gap COMMAND gpu_parity_test --gtest_filter=KnownGap.*)
set_tests_properties(gpu_parity_known_gap PROPERTIES LABELS known-gap DEPENDS gpu_parity TIMEOUT 1500
                     ENVIRONMENT "LP_NUM_THREADS=2")
