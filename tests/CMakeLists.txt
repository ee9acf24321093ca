# Tests that cross components. Unit tests live beside the code (cpu_reference/*_test.cpp).
add_subdirectory(cli)
add_subdirectory(glsl)
add_subdirectory(stability)  # the stability suite (label stability)
add_subdirectory(golden)     # golden images of the deferred renderer (label render)
add_subdirectory(fuzz)       # libFuzzer targets with clang (label fuzz); the property test (unit)
add_subdirectory(parity)      # GPU parity (label parity): the quick and the full set

# The installed CMake package works: install into a scratch prefix, then configure, build and run a
# small project that calls find_package(shclip) and links shclip::shclip.
add_test(NAME install_and_find_package
  COMMAND ${CMAKE_COMMAND}
    -DSHCLIP_BUILD_DIR=${PROJECT_BINARY_DIR}
    -DCONSUMER_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/install_consumer
    -DSCRATCH_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_consumer_scratch
    -DGENERATOR=${CMAKE_GENERATOR}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/install_consumer/run_install_consumer.cmake)
set_tests_properties(install_and_find_package PROPERTIES LABELS "install" TIMEOUT 300)
