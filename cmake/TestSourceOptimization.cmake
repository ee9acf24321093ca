# The test programs' own sources (NAME_test.cpp of an executable NAME_test) compiled at -O1.
#
# Why: a GoogleTest source expands every TEST and EXPECT into much code that -O3 optimises for
# nothing (the tests' work is in the libraries they link, which keep the build type's flags, and the
# GLSL-as-C++ shims and other helpers of a test program are not *_test.cpp files). On the project's
# 2-core VM the test sources are ~60% of a Release build's compile time (419 of 710 CPU-seconds,
# clean-clone .ci/run, 2026-12-21), and tests/cli/cli_test.cpp compiles in 14 s at -O1 against
# 23 s at -O3.
#
# A source's COMPILE_OPTIONS come after the build type's flags on the command line, so the -O1
# here is the one GCC and clang use.
function(shclip_compile_test_sources_at_o1 directory)
  get_property(targets DIRECTORY ${directory} PROPERTY BUILDSYSTEM_TARGETS)
  foreach(target IN LISTS targets)
    get_target_property(type ${target} TYPE)
    if(type STREQUAL "EXECUTABLE" AND target MATCHES "_test$")
      get_target_property(sources ${target} SOURCES)
      get_target_property(target_source_directory ${target} SOURCE_DIR)
      foreach(source IN LISTS sources)
        if(source MATCHES "(^|/)${target}\\.cpp$")
          # A relative source path names a file of the target's folder (here it would be read as
          # one of this function's caller's).
          cmake_path(ABSOLUTE_PATH source BASE_DIRECTORY ${target_source_directory})
          set_property(SOURCE ${source} TARGET_DIRECTORY ${target} APPEND PROPERTY COMPILE_OPTIONS -O1)
        endif()
      endforeach()
    endif()
  endforeach()
  get_property(subdirectories DIRECTORY ${directory} PROPERTY SUBDIRECTORIES)
  foreach(subdirectory IN LISTS subdirectories)
    shclip_compile_test_sources_at_o1(${subdirectory})
  endforeach()
endfunction()
