#include "scene_material_orders.h"

#include <algorithm>
#include <cstdio>

namespace shclip::host {

SceneMaterialOrders choose_scene_material_orders(const Scene& scene, const MaterialOrderTable& table, double budget,
                                                 int maximum_order) {
  SceneMaterialOrders result;
  result.budget = budget;
  result.orders.assign(scene.materials.size(), 1);
  result.choices.assign(scene.materials.size(), MaterialOrderChoice{});
  std::vector<bool> used(scene.materials.size(), false);
  for (const TriangleMesh& mesh : scene.meshes) used.at(static_cast<std::size_t>(mesh.material_index)) = true;
  for (std::size_t k = 0; k < scene.materials.size(); ++k) {
    if (!used[k]) continue;
    const Material& material = scene.materials[k];
    const std::array<double, 3> f0 = {material.specular_f0.x, material.specular_f0.y, material.specular_f0.z};
    const std::array<double, 3> albedo = {material.diffuse_color.x, material.diffuse_color.y, material.diffuse_color.z};
    result.choices[k] = table.choose(f0, albedo, material.roughness, budget, maximum_order);
    result.orders[k] = result.choices[k].order;
    result.maximum_order = std::max(result.maximum_order, result.orders[k]);
  }
  return result;
}

std::string describe_scene_material_orders(const Scene& scene, const SceneMaterialOrders& orders) {
  std::string text;
  for (std::size_t k = 0; k < scene.materials.size(); ++k) {
    const MaterialOrderChoice& choice = orders.choices[k];
    if (choice.order == 0) continue;
    char line[256];
    std::snprintf(line, sizeof line, "material '%s': roughness %.3g, order %d, estimated error %.3g%s\n",
                  scene.materials[k].name.c_str(), scene.materials[k].roughness, choice.order, choice.estimated_error,
                  choice.meets_budget ? "" : ", over the budget (the order with the least estimated error)");
    text += line;
  }
  return text;
}

}  // namespace shclip::host
