# CPU micro-benchmarks of the polygon integrators (Google Benchmark 1.7.1). See README.md.
find_package(benchmark REQUIRED)

add_executable(shclip-bench-cpu integrator_benchmark.cpp)
target_link_libraries(shclip-bench-cpu PRIVATE shclip benchmark::benchmark)
target_compile_options(shclip-bench-cpu PRIVATE -Wall -Wextra -Wpedantic)

# The accuracy-vs-time report (tools/bench/run, accuracy_vs_time/). bench_report_canned: the
# report generator on canned inputs (a few seconds; needs python3-matplotlib for the charts).
# bench_run_quick: `tools/bench/run --quick` on this build's binaries into the build tree (about 2-3
# minutes; the renderer section is "not measured" when shclip-render is not built).
add_test(NAME bench_report_canned
         COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/python-with-matplotlib.sh
                 ${CMAKE_CURRENT_SOURCE_DIR}/accuracy_vs_time/test_report.py)
set_tests_properties(bench_report_canned PROPERTIES LABELS "unit;bench-smoke" TIMEOUT 120)
add_test(NAME bench_run_quick
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run --quick --skip-build --build-dir ${CMAKE_BINARY_DIR}
                 --out-dir ${CMAKE_CURRENT_BINARY_DIR}/bench_run_quick)
set_tests_properties(bench_run_quick PROPERTIES LABELS "bench" TIMEOUT 600)

# The per-roughness, per-order error table behind the per-material SH order (host/brdf_sh/
# material_order.h): writes assets/brdf_sh/material_order_errors.csv (see README.md). The test
# recomputes it (about 2 s) and fails if the committed file differs.
add_executable(shclip-bench-material-order-table material_order_table.cpp)
target_link_libraries(shclip-bench-material-order-table PRIVATE shclip_brdf_sh_projection Threads::Threads)
target_compile_definitions(shclip-bench-material-order-table PRIVATE SHCLIP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_compile_options(shclip-bench-material-order-table PRIVATE -Wall -Wextra -Wpedantic)
if(SHCLIP_BUILD_TESTS)
  add_test(NAME material_order_table_up_to_date
    COMMAND bash -c "\"$0\" --threads 2 --output \"$1\" && cmp \"$1\" \"$2\""
            $<TARGET_FILE:shclip-bench-material-order-table> ${CMAKE_CURRENT_BINARY_DIR}/material_order_errors.csv
            ${PROJECT_SOURCE_DIR}/assets/brdf_sh/material_order_errors.csv)
  set_tests_properties(material_order_table_up_to_date PROPERTIES LABELS unit TIMEOUT 120)
endif()
