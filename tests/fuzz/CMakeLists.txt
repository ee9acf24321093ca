# Fuzzing (issue 4): the CLI's JSON-lines input path and the integrators on random and adversarial
# polygons (fuzz_checks.h). The checks are one library, built from the CLI's own sources; they run
#  - as libFuzzer targets shclip-fuzz-integrators and shclip-fuzz-cli when the compiler is clang
#    (with AddressSanitizer and UndefinedBehaviorSanitizer, the library under test instrumented),
#    each with a short ctest run (label fuzz); README.md gives the long run;
#  - as the randomized property test fuzz_property_test in every build (label unit), so GCC
#    builds and CI exercise the same checks (under sanitizers in scripts/run-tests.sh's pass).
if(NOT TARGET shclip-cli)
  message(STATUS "fuzz tests skipped: they build on the CLI's sources (SHCLIP_BUILD_TOOLS=OFF)")
  return()
endif()

set(SHCLIP_CLI_DIR ${PROJECT_SOURCE_DIR}/tools/shclip_cli)
set(SHCLIP_FUZZ_CHECK_SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/integrator_fuzz_checks.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/cli_fuzz_checks.cpp
  ${SHCLIP_CLI_DIR}/line_reader.cpp
  ${SHCLIP_CLI_DIR}/json_event_reader.cpp
  ${SHCLIP_CLI_DIR}/query_parser.cpp
  ${SHCLIP_CLI_DIR}/query_backend.cpp
  ${SHCLIP_CLI_DIR}/cpu_query_backend.cpp)
set(SHCLIP_FUZZ_INCLUDES ${CMAKE_CURRENT_SOURCE_DIR} ${SHCLIP_CLI_DIR} ${PROJECT_SOURCE_DIR}/cpu_reference)

add_library(shclip_fuzz_checks STATIC ${SHCLIP_FUZZ_CHECK_SOURCES})
target_include_directories(shclip_fuzz_checks PUBLIC ${SHCLIP_FUZZ_INCLUDES})
target_link_libraries(shclip_fuzz_checks PUBLIC shclip)

find_package(GTest REQUIRED)
include(GoogleTest)
add_executable(fuzz_property_test fuzz_property_test.cpp)
target_link_libraries(fuzz_property_test PRIVATE shclip_fuzz_checks GTest::gtest_main)
target_compile_definitions(fuzz_property_test PRIVATE SHCLIP_FUZZ_CLI_CORPUS="${CMAKE_CURRENT_SOURCE_DIR}/corpus/cli")
target_compile_options(fuzz_property_test PRIVATE -Wall -Wextra -Wpedantic)
gtest_discover_tests(fuzz_property_test PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  # The library under test, instrumented for libFuzzer's coverage and the sanitizers: its own
  # sources (the shclip target's), compiled again with these flags.
  set(SHCLIP_FUZZ_FLAGS -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  get_target_property(shclip_sources shclip SOURCES)
  get_target_property(shclip_source_dir shclip SOURCE_DIR)
  list(TRANSFORM shclip_sources PREPEND ${shclip_source_dir}/)
  add_library(shclip_fuzz_instrumented STATIC ${shclip_sources} ${SHCLIP_FUZZ_CHECK_SOURCES})
  target_include_directories(shclip_fuzz_instrumented PUBLIC ${shclip_source_dir}/include ${SHCLIP_FUZZ_INCLUDES})
  target_compile_features(shclip_fuzz_instrumented PUBLIC cxx_std_20)
  target_compile_options(shclip_fuzz_instrumented PRIVATE ${SHCLIP_FUZZ_FLAGS})
  foreach(kind integrators cli)
    add_executable(shclip-fuzz-${kind} libfuzzer_main.cpp)
    target_compile_definitions(shclip-fuzz-${kind} PRIVATE SHCLIP_FUZZ_CHECK=check_${kind}_on_input)
    target_compile_options(shclip-fuzz-${kind} PRIVATE -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all)
    target_link_options(shclip-fuzz-${kind} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_libraries(shclip-fuzz-${kind} PRIVATE shclip_fuzz_instrumented)
    # The short run: new inputs go to a corpus in the build tree; the CLI target also reads the
    # seed corpus of the source tree.
    set(corpus ${CMAKE_CURRENT_BINARY_DIR}/corpus_${kind})
    file(MAKE_DIRECTORY ${corpus})
    # The integrators' inputs mean little below ~40 bytes (a vertex takes up to 25), so that target
    # starts at the full length (-len_control=0) instead of growing it slowly; it runs ~30 inputs a
    # second under the sanitizers (order up to 40, every integrator), so 60 s bound its short run.
    set(seeds)
    set(options -runs=20000 -max_total_time=60 -seed=1 -max_len=4096)
    if(kind STREQUAL "cli")
      set(seeds ${CMAKE_CURRENT_SOURCE_DIR}/corpus/cli)
    else()
      list(APPEND options -len_control=0)
    endif()
    add_test(NAME fuzz_${kind}_short COMMAND shclip-fuzz-${kind} ${options} ${corpus} ${seeds})
    # COST: a fresh tree's ctest starts them first (scripts/run-tests.sh runs them beside the unit tests).
    set_tests_properties(fuzz_${kind}_short PROPERTIES LABELS fuzz TIMEOUT 300 COST 60)
  endforeach()
endif()
