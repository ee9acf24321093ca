# The stability suite (issue 4): every case x integrator x precision x order against the ground
# truth, the targets asserted on every case (label stability).
if(NOT TARGET shclip_stability_glsl)
  message(STATUS "stability_test skipped: it needs tools/stability_table (SHCLIP_BUILD_TOOLS=OFF)")
  return()
endif()
find_package(GTest REQUIRED)
add_executable(stability_test stability_test.cpp)
target_link_libraries(stability_test PRIVATE shclip_stability_glsl GTest::gtest_main)
target_compile_options(stability_test PRIVATE -Wall -Wextra -Wpedantic)
add_test(NAME stability_test COMMAND stability_test)
set_tests_properties(stability_test PROPERTIES LABELS stability TIMEOUT 600)

# The baselines' part (Arvo, LTC): cpu_reference/testing/baseline_stability.h (label stability).
add_executable(baseline_stability_test baseline_stability_test.cpp)
target_link_libraries(baseline_stability_test PRIVATE shclip_stability_glsl GTest::gtest_main)
target_compile_definitions(baseline_stability_test PRIVATE
  SHCLIP_LTC_TABLE_PATH="${PROJECT_SOURCE_DIR}/assets/ltc/ggx_ltc_64x64.csv")
target_compile_options(baseline_stability_test PRIVATE -Wall -Wextra -Wpedantic)
add_test(NAME baseline_stability_test COMMAND baseline_stability_test)
set_tests_properties(baseline_stability_test PROPERTIES LABELS stability TIMEOUT 300)

# The GPU columns (GLSL on OpenGL and Vulkan, Legendre and ZHF, orders 1..16), opt-in with
# -DSHCLIP_BUILD_GPU_STABILITY_TESTS=ON: on CPU drivers the shader compiles take most of its time
# (lavapipe more than 15 minutes on 2 busy cores for the order-16, 32-vertex tier; with
# GALLIVM_PERF=nopt 505 s for the Legendre and 468 s for the ZHF shader, cold, README), too
# long for CI beside the full parity set. Label gpu, stability. (Its known gaps, three long slivers on the CPU drivers, closed
# when the small-polygon rule began summing its nodes four at a time: glsl/README.md.)
if(TARGET shclip_gpu_compute AND SHCLIP_BUILD_GPU_BACKENDS AND SHCLIP_BUILD_GPU_STABILITY_TESTS)
  add_executable(stability_gpu_test stability_gpu_test.cpp)
  target_link_libraries(stability_gpu_test PRIVATE shclip_stability_glsl GTest::gtest_main)
  target_compile_options(stability_gpu_test PRIVATE -Wall -Wextra -Wpedantic)
  add_test(NAME stability_gpu COMMAND stability_gpu_test --gtest_filter=StabilityGpu.*)
  set_tests_properties(stability_gpu PROPERTIES LABELS "gpu;stability" TIMEOUT 3600 ENVIRONMENT "LP_NUM_THREADS=2")
endif()
