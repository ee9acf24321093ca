# make_scenes.py writes assets/scenes/*.gltf (Python 3 standard library only). The test checks
# that the committed files are exactly what the script writes now.
find_package(Python3 COMPONENTS Interpreter)
if(NOT Python3_Interpreter_FOUND)
  message(STATUS "scene_assets_up_to_date skipped: needs a Python 3 interpreter")
  return()
endif()
if(SHCLIP_BUILD_TESTS)
  add_test(NAME scene_assets_up_to_date
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/make_scenes.py
            --check ${PROJECT_SOURCE_DIR}/assets/scenes)
  set_tests_properties(scene_assets_up_to_date PROPERTIES LABELS unit)
endif()
# Rewrites the committed scenes: cmake --build BUILD --target shclip-regenerate-scenes
add_custom_target(shclip-regenerate-scenes
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/make_scenes.py
          --output-dir ${PROJECT_SOURCE_DIR}/assets/scenes
  COMMENT "Writing assets/scenes/*.gltf"
  VERBATIM)
