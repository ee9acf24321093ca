# shclip-generate-brdf-sh-table: projects shclip's GGX BRDF onto SH over a (roughness, view angle)
# grid and writes assets/brdf_sh/ggx_sh_table.bin and docs/brdf-sh-table.md. A tool run by hand
# (15 to 23 minutes on this project's 2-core VM), not in CI; brdf_sh_committed_table_test checks the committed table
# against it cell by cell.
add_library(shclip_brdf_sh_projection STATIC brdf_sh_projection.cpp)
target_include_directories(shclip_brdf_sh_projection PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(shclip_brdf_sh_projection PUBLIC shclip shclip_host_brdf_sh)
target_compile_options(shclip_brdf_sh_projection PRIVATE -Wall -Wextra -Wpedantic)

add_executable(shclip-generate-brdf-sh-table generate_brdf_sh_table.cpp)
target_link_libraries(shclip-generate-brdf-sh-table PRIVATE shclip_brdf_sh_projection Threads::Threads)
target_compile_definitions(shclip-generate-brdf-sh-table PRIVATE SHCLIP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_compile_options(shclip-generate-brdf-sh-table PRIVATE -Wall -Wextra -Wpedantic)

if(SHCLIP_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  foreach(test_name brdf_sh_projection_test brdf_sh_committed_table_test)
    add_executable(${test_name} ${test_name}.cpp)
    target_link_libraries(${test_name} PRIVATE shclip_brdf_sh_projection GTest::gtest_main)
    target_compile_definitions(${test_name} PRIVATE
      SHCLIP_BRDF_SH_TABLE_PATH="${PROJECT_SOURCE_DIR}/assets/brdf_sh/ggx_sh_table.bin")
    gtest_discover_tests(${test_name} PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
  endforeach()
endif()
