# shclip_host_scene: the Scene model (meshes, materials, polygon lights, camera) and its glTF 2.0
# loader (tinygltf; the SHCLIP_polygon_light extension is described in README.md).
find_package(TinyGLTF QUIET)
find_package(glm QUIET)
if(NOT TARGET TinyGLTF::TinyGLTF OR NOT TARGET glm::glm)
  message(STATUS "host/scene skipped: needs tinygltf (libtinygltf-dev) and GLM (libglm-dev)")
  return()
endif()

# Debian's tinygltf is a shared library with the implementation compiled in: never define
# TINYGLTF_IMPLEMENTATION here.
shclip_add_host_library(shclip_host_scene material.cpp polygon_light.cpp scene_effects.cpp camera.cpp scene.cpp gltf_scene_loader.cpp
  medium_region.cpp)
add_library(shclip::host_scene ALIAS shclip_host_scene)
target_link_libraries(shclip_host_scene PUBLIC shclip glm::glm PRIVATE TinyGLTF::TinyGLTF)

shclip_add_host_unit_tests(shclip_host_scene material_test polygon_light_test scene_effects_test camera_test)
# The loader test writes its malformed documents with nlohmann_json (tinygltf's own JSON library).
if(SHCLIP_BUILD_TESTS)
  find_package(nlohmann_json 3 QUIET)
  if(TARGET nlohmann_json::nlohmann_json)
    shclip_add_host_unit_tests(shclip_host_scene gltf_scene_loader_test)
    target_link_libraries(gltf_scene_loader_test PRIVATE nlohmann_json::nlohmann_json)
  else()
    message(STATUS "gltf_scene_loader_test skipped: needs nlohmann_json (nlohmann-json3-dev)")
  endif()
endif()
