# shclip-fit-ltc: fits the LTC table of shclip's GGX (assets/ltc/ggx_ltc_64x64.csv, docs/ltc-fit.md).
# A tool run by hand (a few minutes), not in CI; ltc_fit_test checks the committed table against it.
add_library(shclip_ltc_fit STATIC ltc_fit.cpp)
target_include_directories(shclip_ltc_fit PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(shclip_ltc_fit PUBLIC shclip)
target_compile_options(shclip_ltc_fit PRIVATE -Wall -Wextra -Wpedantic)

add_executable(shclip-fit-ltc fit_ltc.cpp)
target_link_libraries(shclip-fit-ltc PRIVATE shclip_ltc_fit Threads::Threads)
target_compile_definitions(shclip-fit-ltc PRIVATE SHCLIP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_compile_options(shclip-fit-ltc PRIVATE -Wall -Wextra -Wpedantic)

if(SHCLIP_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_executable(ltc_fit_test ltc_fit_test.cpp)
  target_link_libraries(ltc_fit_test PRIVATE shclip_ltc_fit GTest::gtest_main)
  target_compile_definitions(ltc_fit_test PRIVATE
    SHCLIP_LTC_TABLE_PATH="${PROJECT_SOURCE_DIR}/assets/ltc/ggx_ltc_64x64.csv")
  gtest_discover_tests(ltc_fit_test PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
endif()
