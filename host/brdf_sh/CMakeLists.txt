# shclip_host_brdf_sh: the BRDF's SH coefficient table of the `sh` method (assets/brdf_sh/), its
# loader and bilinear lookup; tools/generate_brdf_sh_table writes the table through it.
# material_order.h: the SH order per material from an error budget, by the table
# assets/brdf_sh/material_order_errors.csv (tools/bench's shclip-bench-material-order-table).
shclip_add_host_library(shclip_host_brdf_sh brdf_sh_table.cpp material_order.cpp)
add_library(shclip::host_brdf_sh ALIAS shclip_host_brdf_sh)
target_link_libraries(shclip_host_brdf_sh PUBLIC shclip)
target_compile_definitions(shclip_host_brdf_sh PRIVATE SHCLIP_ASSETS_DIRECTORY="${PROJECT_SOURCE_DIR}/assets")

shclip_add_host_unit_tests(shclip_host_brdf_sh brdf_sh_table_test material_order_test)
if(TARGET brdf_sh_table_test)
  target_compile_definitions(brdf_sh_table_test PRIVATE
    SHCLIP_BRDF_SH_TABLE_PATH="${PROJECT_SOURCE_DIR}/assets/brdf_sh/ggx_sh_table.bin")
endif()
if(TARGET material_order_test)
  target_compile_definitions(material_order_test PRIVATE SHCLIP_ASSETS_DIRECTORY="${PROJECT_SOURCE_DIR}/assets")
endif()

# glsl/shclip/brdf_sh_table.glsl compiled as C++ (the shim of tests/glsl) against the C++ lookup;
# label glsl like the other GLSL-as-C++ tests (needs GCC's -fsingle-precision-constant).
if(SHCLIP_BUILD_TESTS AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_executable(brdf_sh_table_glsl_test brdf_sh_table_glsl_test.cpp brdf_sh_table_glsl_shim.cpp)
  target_include_directories(brdf_sh_table_glsl_test PRIVATE ${PROJECT_SOURCE_DIR}/glsl ${PROJECT_SOURCE_DIR}/tests/glsl)
  set_source_files_properties(brdf_sh_table_glsl_shim.cpp PROPERTIES
    COMPILE_OPTIONS "-fsingle-precision-constant;-ffp-contract=off")
  target_compile_definitions(brdf_sh_table_glsl_test PRIVATE
    SHCLIP_BRDF_SH_TABLE_PATH="${PROJECT_SOURCE_DIR}/assets/brdf_sh/ggx_sh_table.bin")
  target_link_libraries(brdf_sh_table_glsl_test PRIVATE shclip_host_brdf_sh GTest::gtest_main)
  gtest_discover_tests(brdf_sh_table_glsl_test PROPERTIES LABELS glsl DISCOVERY_TIMEOUT 60)
endif()
