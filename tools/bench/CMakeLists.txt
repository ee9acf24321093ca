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
