# GPU parity (label parity): the OpenGL and Vulkan compute backends (host/gpu_compute) against the
# C++ reference in double on random float-exact polygons. Runs on llvmpipe/lavapipe in CI; skips
# only when a backend cannot start and SHCLIP_REQUIRE_GPU_BACKENDS is unset.
if(NOT TARGET shclip_gpu_compute)
  message(STATUS "parity tests skipped: shclip_gpu_compute is not built")
  return()
endif()
find_package(GTest REQUIRED)
include(GoogleTest)
add_executable(gpu_parity_test gpu_parity_test.cpp)
target_link_libraries(gpu_parity_test PRIVATE shclip_gpu_compute shclip_testing GTest::gtest_main)
target_compile_options(gpu_parity_test PRIVATE -Wall -Wextra -Wpedantic)
# One process for every case (the shaders are compiled once per backend and tier); the first run
# on a machine compiles them (minutes on 2 cores), Mesa's disk cache makes later runs fast.
add_test(NAME gpu_parity COMMAND gpu_parity_test --gtest_filter=GpuParity.*)
set_tests_properties(gpu_parity PROPERTIES LABELS parity TIMEOUT 1500 ENVIRONMENT "LP_NUM_THREADS=2")
# The queries where a CPU driver misses the target (gpu_parity_test.cpp, kParityKnownGaps), each
# alone, the figure reached asserted.
add_test(NAME gpu_parity_known_gap COMMAND gpu_parity_test --gtest_filter=KnownGap.*)
set_tests_properties(gpu_parity_known_gap PROPERTIES LABELS known-gap DEPENDS gpu_parity TIMEOUT 1500
                     ENVIRONMENT "LP_NUM_THREADS=2")
