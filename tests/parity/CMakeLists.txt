# GPU parity (label parity): the OpenGL and Vulkan compute backends (host/gpu_compute) and the same
# queries in a fragment shader on both APIs, against the C++ reference in double on random
# float-exact polygons, and OpenGL against Vulkan. On lavapipe the full set's Vulkan compute test
# skips (lavapipe compiles compute shaders slowly: glsl/README.md) and the fragment tests cover
# Vulkan; the quick set runs both stages.
#   gpu_parity_quick   1,024 queries, orders 1..8, one shader tier per backend, the compute and
#                      fragment shaders of both APIs: in every test run (about a minute on 2 cores
#                      with cold caches and GALLIVM_PERF=nopt, as scripts/run-tests.sh runs it;
#                      about 8 without); a backend that cannot start FAILS it.
#   gpu_parity         the full set (10,240 queries, orders 1..16, two tiers per backend): in every
#                      test run of a default build (-DSHCLIP_BUILD_GPU_BACKENDS=ON); on this
#                      project's 2-core VM, cold and with GALLIVM_PERF=nopt, 746 s of one core
#                      (2026-12-21: OpenGL compute 93 s, fragment 82 s, Vulkan fragment 537 s of
#                      which 475 s lavapipe's compile of the order-16 tier, ZHF 18 s); a backend that
#                      cannot start FAILS it.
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
# on a machine compiles them, Mesa's disk cache makes later runs fast. COST: ctest starts it first,
# so that the other tests run beside its single-threaded compiles.
add_test(NAME gpu_parity COMMAND gpu_parity_test --gtest_filter=GpuParity.*)
set_tests_properties(gpu_parity PROPERTIES LABELS parity TIMEOUT 2400 COST 2000
                     ENVIRONMENT "LP_NUM_THREADS=2;SHCLIP_REQUIRE_GPU_BACKENDS=1")
