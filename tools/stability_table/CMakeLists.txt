# shclip-stability-table: the stability suite's report (docs/stability.md, docs/stability.csv).
#
# shclip_stability_glsl: the suite's GLSL integrators (as C++, and on the GPU drivers). With GCC it
# compiles the GLSL library as C++ through the shims of tests/glsl (glsl_shim_instance.inc, at
# SHCLIP_MAX_ORDER 24; the Arvo and LTC shims for the baselines); other compilers lack
# -fsingle-precision-constant (GLSL float literals), so there the GLSL columns are not run.
add_library(shclip_stability_glsl STATIC glsl_integrators.cpp glsl_baselines.cpp gpu_integrators.cpp)
target_include_directories(shclip_stability_glsl PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(shclip_stability_glsl PUBLIC shclip_testing)
# The GPU columns (gpu_integrators.h) through host/gpu_compute's backends, where it is built (EGL,
# Vulkan, glslangValidator); without it they are listed as not run.
if(TARGET shclip_gpu_compute)
  target_link_libraries(shclip_stability_glsl PRIVATE shclip_gpu_compute)
  target_compile_definitions(shclip_stability_glsl PRIVATE SHCLIP_HAVE_GPU_COMPUTE)
endif()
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

# Bad GPU options are rejected at once with a message naming the problem, exit code 2 (label cli).
if(SHCLIP_BUILD_TESTS)
  add_test(NAME stability_table_rejects_bad_gpu_options
    COMMAND sh -c "\"$0\" --gpu-backends metal 2>bad_backends.txt; test $? -eq 2 || exit 1; \
grep -q 'gpu-backends takes gl, vulkan or gl,vulkan' bad_backends.txt || exit 1; \
\"$0\" --gpu-max-order 25 2>bad_order.txt; test $? -eq 2 || exit 1; grep -q 'gpu-max-order must be 1..24' bad_order.txt"
            $<TARGET_FILE:shclip-stability-table>
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(stability_table_rejects_bad_gpu_options PROPERTIES LABELS cli)
endif()
