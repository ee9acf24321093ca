// Where a scene's homogeneous medium (scene_effects.h, SHCLIP_medium) is, and its phase lobe, as
// every renderer that draws it uses them (host/reference/README.md, "The medium").
//
// Region: the medium fills the axis-aligned bounding box of the scene's meshes, lights and portals
// (the "scene"), not all space: a camera ray is attenuated and scatters only along the part of it that
// lies in the box, so a ray that hits nothing has a finite in-scattering segment (up to its exit
// from the box), and light travelling from a light to a point in the box stays in it (the box is
// convex and holds both; the light through a portal is attenuated from the portal on).
//
// Phase lobe: the phase function as a zonal lobe (shclip/zonal_lobes.h) about the eye ray's
// direction d (from the camera into the scene): light arriving at a point from direction w (w
// pointing from the point to the light) travels along -w and leaves towards the camera along -d,
// so the cosine of the scattering angle is (-w) . (-d) = w . d. Isotropic is Henyey-Greenstein with
// g = 0 (1 / (4 pi)); forward scattering (g or k > 0) is brightest where the light lies ahead on
// the ray.
#pragma once

#include <optional>

#include <glm/vec3.hpp>

#include "scene.h"
#include "shclip/zonal_lobes.h"

namespace shclip::host {

struct AxisAlignedBox {
  glm::dvec3 lower{0.0}, upper{0.0};
};

// The bounding box of every mesh position, light vertex and portal vertex (a box of zero size at
// the origin for a scene with none).
AxisAlignedBox medium_region(const Scene& scene);

// The part [enter, exit] of the ray origin + t * direction (direction unit length), 0 <= t <=
// max_distance, inside the box (slab test); nullopt where the ray misses it or the part is empty.
struct RaySegment {
  double enter = 0.0, exit = 0.0;
};
std::optional<RaySegment> ray_segment_in_box(const AxisAlignedBox& box, const glm::dvec3& origin,
                                             const glm::dvec3& direction, double max_distance);

// The phase function as a lobe shape (isotropic: Henyey-Greenstein with g = 0).
LobeShape<double> phase_lobe_shape(const HomogeneousMedium& medium);
// p(cos of the scattering angle), integrating to 1 over the sphere.
double phase_function(const HomogeneousMedium& medium, double cos_angle);

}  // namespace shclip::host
