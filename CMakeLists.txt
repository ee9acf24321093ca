# shclip: integrate spherical-harmonic expansions over spherical polygons.
# One top-level build for the C++ reference library, its tools and its tests.
cmake_minimum_required(VERSION 3.25)
project(shclip VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Integrating clipped spherical harmonics expansions over polygons")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SHCLIP_BUILD_TESTS "Build the GoogleTest suites" ON)
option(SHCLIP_BUILD_TOOLS "Build the shclip CLI and the table generators" ON)
option(SHCLIP_BUILD_BENCHMARKS "Build the Google Benchmark targets" ON)
option(SHCLIP_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
# The compute backends of the CLI (--backend gl|vulkan) and the full GPU parity set (tests/parity:
# 10,240 queries, orders 1..16; on the software rasterizers about 12 minutes of one core with
# GALLIVM_PERF=nopt, as scripts/run-tests.sh runs it). Each part skips itself when EGL, Vulkan or
# glslang are missing. The renderer (host/render) is built either way.
option(SHCLIP_BUILD_GPU_BACKENDS "Give the CLI its OpenGL/Vulkan compute backends; build the parity tests" ON)
# The stability suite's GPU columns (tests/stability, stability_gpu): opt-in, since lavapipe
# compiles their order-16, 32-vertex shader tiers for about 8 minutes each even with
# GALLIVM_PERF=nopt (docs/stability.md).
option(SHCLIP_BUILD_GPU_STABILITY_TESTS "Build the stability suite's OpenGL/Vulkan columns (needs SHCLIP_BUILD_GPU_BACKENDS)" OFF)

if(SHCLIP_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

include(GNUInstallDirs)
# Threads::Threads for every folder (the tools and the test support link it): found here, at the
# top, so that its imported target is visible in all of them, tests on or off.
find_package(Threads REQUIRED)
if(SHCLIP_BUILD_TESTS)
  enable_testing()  # before any add_subdirectory, so every folder's tests register with ctest
endif()
add_subdirectory(cpu_reference)
add_subdirectory(glsl)
add_subdirectory(host)  # the CLI's compute backends stay behind SHCLIP_BUILD_GPU_BACKENDS

if(SHCLIP_BUILD_TOOLS)
  add_subdirectory(tools)
endif()

if(SHCLIP_BUILD_TESTS)
  add_subdirectory(tests)
endif()

# The tests' own sources at -O1 (cmake/TestSourceOptimization.cmake: they are most of the compile
# time, and their work is in the libraries, which keep the build type's flags).
option(SHCLIP_TEST_SOURCES_AT_O1 "Compile the test programs' NAME_test.cpp at -O1 in optimised builds" ON)
if(SHCLIP_BUILD_TESTS AND SHCLIP_TEST_SOURCES_AT_O1 AND CMAKE_BUILD_TYPE MATCHES "^(Release|RelWithDebInfo)$")
  include(cmake/TestSourceOptimization.cmake)
  shclip_compile_test_sources_at_o1(${PROJECT_SOURCE_DIR})
endif()

# Installation: headers, the static library and a CMake package for find_package(shclip).
include(CMakePackageConfigHelpers)
install(TARGETS shclip EXPORT shclipTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY cpu_reference/include/shclip DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT shclipTargets NAMESPACE shclip:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/shclip)
configure_package_config_file(cmake/shclipConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/shclipConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/shclip)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/shclipConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/shclipConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/shclipConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/shclip)
