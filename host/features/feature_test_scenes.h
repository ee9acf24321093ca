// Small scenes built in code for the host/features tests: quads and triangles under one quad light.
#pragma once

#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "material.h"
#include "polygon_light.h"
#include "scene.h"

namespace shclip::host::testing {

// A scene with one matte material (index 0), a camera and no meshes or lights.
inline Scene empty_test_scene() {
  Scene scene;
  scene.materials.push_back(make_metallic_roughness_material("matte", glm::vec3(0.5f), 0.0f, 1.0f, false));
  return scene;
}

// Appends a one-triangle mesh (counter-clockwise seen from its front) of material 0.
inline void add_triangle(Scene& scene, glm::vec3 a, glm::vec3 b, glm::vec3 c) {
  TriangleMesh mesh;
  mesh.name = "triangle " + std::to_string(scene.meshes.size());
  mesh.positions = {a, b, c};
  const glm::vec3 normal = glm::normalize(glm::cross(b - a, c - a));
  mesh.normals = {normal, normal, normal};
  mesh.triangles = {glm::uvec3(0, 1, 2)};
  scene.meshes.push_back(mesh);
}

// Appends a horizontal square of half-size `half` at height y, facing up (+y) or down, as two
// triangles.
inline void add_horizontal_square(Scene& scene, float y, float half, bool facing_up) {
  const glm::vec3 p00(-half, y, -half), p10(half, y, -half), p11(half, y, half), p01(-half, y, half);
  if (facing_up) {  // counter-clockwise seen from above: x then -z
    add_triangle(scene, p01, p11, p10);
    add_triangle(scene, p01, p10, p00);
  } else {
    add_triangle(scene, p01, p10, p11);
    add_triangle(scene, p01, p00, p10);
  }
}

// Appends a 1 m square light at height y facing down.
inline void add_ceiling_light(Scene& scene, double y) {
  scene.lights.push_back(make_polygon_light(
      "light", {{-0.5, y, -0.5}, {0.5, y, -0.5}, {0.5, y, 0.5}, {-0.5, y, 0.5}}, glm::dvec3(1.0), false));
}

}  // namespace shclip::host::testing
