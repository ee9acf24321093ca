# End-to-end tests of the shclip command-line tool: cli_test runs the built binary on prepared
# inputs and checks its output lines and exit codes.
if(NOT TARGET shclip-cli)
  message(STATUS "cli_test skipped: the shclip CLI is not built (SHCLIP_BUILD_TOOLS=OFF)")
  return()
endif()

find_package(GTest REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
include(GoogleTest)

add_executable(cli_test cli_test.cpp)
target_link_libraries(cli_test PRIVATE GTest::gtest_main nlohmann_json::nlohmann_json)
target_compile_options(cli_test PRIVATE -Wall -Wextra -Wpedantic)
target_compile_definitions(cli_test PRIVATE SHCLIP_CLI_PATH="$<TARGET_FILE:shclip-cli>")
if(TARGET shclip_gpu_compute AND SHCLIP_BUILD_GPU_BACKENDS)
  target_compile_definitions(cli_test PRIVATE SHCLIP_CLI_HAS_GPU_BACKENDS)
endif()
add_dependencies(cli_test shclip-cli)
gtest_discover_tests(cli_test PROPERTIES LABELS "cli" DISCOVERY_TIMEOUT 60)
