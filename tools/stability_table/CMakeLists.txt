# shclip-stability-table: the stability suite's report (docs/stability.md, docs/stability.csv).
#
# shclip_stability_glsl: the suite's GLSL integrators. With GCC it compiles the GLSL library as C++
# through the shims of tests/glsl (glsl_shim_instance.inc, at SHCLIP_MAX_ORDER 24; the Arvo and LTC shims
# for the baselines); other compilers
# lack -fsingle-precision-constant (GLSL float literals), so there the GLSL columns are not run.
add_library(shclip_stability_glsl STATIC glsl_integrators.cpp glsl_baselines.cpp)
target_include_directories(shclip_stability_glsl PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(shclip_stability_glsl PUBLIC shclip_testing)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set(baseline_shims ${PROJECT_SOURCE_DIR}/tests/glsl/arvo_glsl_shim.cpp ${PROJECT_SOURCE_DIR}/tests/glsl/ltc_glsl_shim.cpp)
  target_sources(shclip_stability_glsl PRIVATE glsl_shim_legendre_order24.cpp glsl_shim_zhf_order24.cpp ${baseline_shims})
  target_include_directories(shclip_stability_glsl PRIVATE ${PROJECT_SOURCE_DIR}/glsl ${PROJECT_SOURCE_DIR}/tests/glsl)
  target_compile_definitions(shclip_stability_glsl PRIVATE SHCLIP_HAVE_GLSL_AS_CPP)
  set_source_files_properties(glsl_shim_legendre_order24.cpp glsl_shim_zhf_order24.cpp ${baseline_shims} PROPERTIES
    COMPILE_OPTIONS "-fsingle-precision-constant;-ffp-contract=off")
endif()

add_executable(shclip-stability-table stability_table.cpp baseline_report.cpp)
target_link_libraries(shclip-stability-table PRIVATE shclip_stability_glsl)
target_compile_definitions(shclip-stability-table PRIVATE SHCLIP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_compile_options(shclip-stability-table PRIVATE -Wall -Wextra -Wpedantic)

# Rewrites the committed docs/stability.md and docs/stability.csv (a few minutes).
add_custom_target(shclip-regenerate-stability-table
  COMMAND shclip-stability-table --markdown ${PROJECT_SOURCE_DIR}/docs/stability.md
                                 --csv ${PROJECT_SOURCE_DIR}/docs/stability.csv
                                 --baseline-csv ${PROJECT_SOURCE_DIR}/docs/stability-baselines.csv
  USES_TERMINAL
  COMMENT "Running the stability suite and writing docs/stability.md and docs/stability.csv")
