# The stability suite (issue 4): one test binary, run as two ctests so that the suite is computed
# once per label: stability_test (label stability: every target outside the known gaps) and
# stability_known_gap_test (label known-gap: the figures reached where a target is not met).
if(NOT TARGET shclip_stability_glsl)
  message(STATUS "stability_test skipped: it needs tools/stability_table (SHCLIP_BUILD_TOOLS=OFF)")
  return()
endif()
find_package(GTest REQUIRED)
add_executable(stability_test stability_test.cpp)
target_link_libraries(stability_test PRIVATE shclip_stability_glsl GTest::gtest_main)
target_compile_options(stability_test PRIVATE -Wall -Wextra -Wpedantic)
add_test(NAME stability_test COMMAND stability_test --gtest_filter=-KnownGap.*)
set_tests_properties(stability_test PROPERTIES LABELS stability TIMEOUT 600)
add_test(NAME stability_known_gap_test COMMAND stability_test --gtest_filter=KnownGap.*)
set_tests_properties(stability_known_gap_test PROPERTIES LABELS known-gap TIMEOUT 600)
