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
