// Which polygon light a camera ray sees itself (emitters are visible in every method's image).
//
// The rule, which the GPU renderers match by rasterising the light polygons with a depth test and
// back-face culling of one-sided lights:
//   - a ray sees a light where it meets the light's polygon (inside it by the even-odd rule in the
//     light's plane, so concave polygons work; a point exactly on an edge may go either way) at t
//     in (t_min, t_max) and nearer than the surface the G-buffer hit (or anywhere along the ray
//     when it hit none);
//   - a one-sided light is seen only from its front (the camera on the side front_normal points
//     to); from behind it is invisible (the ray goes on to what lies behind it). A two-sided light
//     is seen from both sides. A ray parallel to the light's plane (an edge-on light) misses it;
//   - the pixel then gets the light's radiance (its emission is uniform: the same from every
//     direction and on both faces of a two-sided light), instead of the surface's shading.
//   - of several lights the nearest one counts.
#pragma once

#include <optional>
#include <vector>

#include "polygon_light.h"
#include "ray.h"

namespace shclip::host {

struct EmitterHit {
  int light_index = 0;
  double t = 0.0;
};

// Where the ray (any t > 0, either face) meets the light's polygon: the t of the plane crossing
// when that point lies inside the polygon (the even-odd rule above), or nothing (also for a ray
// parallel to the plane).
std::optional<double> intersect_polygon_light(const PolygonLight& light, const Ray& ray);

// The nearest light the ray sees with t in (ray.t_min, min(ray.t_max, nearer_than)), nearer_than
// being the surface hit's t (+infinity for none), or nothing.
std::optional<EmitterHit> nearest_visible_emitter(const std::vector<PolygonLight>& lights, const Ray& ray,
                                                  double nearer_than);

}  // namespace shclip::host
