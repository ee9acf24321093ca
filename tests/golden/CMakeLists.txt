# Golden images of the deferred renderer (label render): golden_image_test.cpp says what is
# compared and why the tolerances are what they are. `shclip-regenerate-goldens` rewrites
# tests/golden/images/ (run it only after a deliberate change of what a method computes).
if(NOT TARGET shclip_host_render OR NOT SHCLIP_BUILD_TESTS)
  message(STATUS "golden image tests skipped: host/render is not built")
  return()
endif()
find_package(GTest REQUIRED)
add_executable(golden_image_test golden_image_test.cpp)
target_link_libraries(golden_image_test PRIVATE shclip_host_render GTest::gtest_main)
target_compile_options(golden_image_test PRIVATE -Wall -Wextra -Wpedantic)
target_compile_definitions(golden_image_test PRIVATE
  SHCLIP_SCENES_DIRECTORY="${PROJECT_SOURCE_DIR}/assets/scenes"
  SHCLIP_GOLDEN_DIRECTORY="${CMAKE_CURRENT_SOURCE_DIR}/images")
# One process for every case, so each shader variant is compiled once per scene, not per case.
add_test(NAME golden_images COMMAND golden_image_test)
set_tests_properties(golden_images PROPERTIES LABELS render TIMEOUT 900 COST 300)
add_custom_target(shclip-regenerate-goldens
  COMMAND ${CMAKE_COMMAND} -E env SHCLIP_REGENERATE_GOLDENS=1 $<TARGET_FILE:golden_image_test>
          --gtest_filter=EveryAssetSceneAndMethod/*
  DEPENDS golden_image_test
  COMMENT "Rewriting the golden images in tests/golden/images"
  VERBATIM)
