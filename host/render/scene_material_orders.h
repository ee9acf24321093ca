// The SH order of each material of a scene from an error budget (shclip-render --order auto): the
// lowest order whose estimated error meets the budget, by host/brdf_sh/material_order.h's table
// and bound, for the material's F0, diffuse albedo and roughness. The result feeds
// GlDeferredRendererOptions::material_orders; the render's order is the largest of them.
#pragma once

#include <string>
#include <vector>

#include "material_order.h"
#include "scene.h"

namespace shclip::host {

struct SceneMaterialOrders {
  std::vector<int> orders;                   // per scene material (1 for a material no mesh uses)
  std::vector<MaterialOrderChoice> choices;  // per scene material (order 0 where unused)
  int maximum_order = 1;                     // the largest order of a used material
  double budget = 0;
};

// Throws InvalidInput as MaterialOrderTable::choose (a bad budget or maximum order).
SceneMaterialOrders choose_scene_material_orders(const Scene& scene, const MaterialOrderTable& table, double budget,
                                                 int maximum_order);

// One line per used material: "material 'NAME': roughness R, order N, estimated error E" and
// ", over the budget (the order with the least estimated error)" where none met it.
std::string describe_scene_material_orders(const Scene& scene, const SceneMaterialOrders& orders);

}  // namespace shclip::host
