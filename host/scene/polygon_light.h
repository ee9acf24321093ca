// A planar polygon light with uniform radiance, in world space.
//
// Front face: the side from which the vertices run counter-clockwise (a shading point in front
// of the light sees them counter-clockwise, which is shclip's positive orientation). front_normal
// points to that side. A one-sided light emits only from its front; a two-sided light from both.
//
// make_polygon_light checks the polygon a light needs (host/scene/README.md): 3 to 8 finite
// vertices, planar, simple (no two edges meet except consecutive ones at their shared vertex;
// concave is fine), with non-zero area, and a finite radiance >= 0. The tolerances are relative
// to the polygon's diameter D (its largest vertex-to-vertex distance):
//   planar       every vertex within kPlanarityTolerance * D of the plane through the centroid
//                with the Newell normal;
//   zero area    area <= kZeroAreaTolerance * D^2;
//   coincident   two vertices closer than kCoincidentVertexTolerance * D;
//   crossing     edge-edge tests in the plane, with orientation values below
//                kCollinearTolerance * D^2 treated as collinear (touching counts as crossing).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

namespace shclip::host {

inline constexpr std::size_t kMinimumLightVertices = 3;
inline constexpr std::size_t kMaximumLightVertices = 8;
inline constexpr double kPlanarityTolerance = 1e-5;
inline constexpr double kZeroAreaTolerance = 1e-10;
inline constexpr double kCoincidentVertexTolerance = 1e-9;
inline constexpr double kCollinearTolerance = 1e-12;

struct PolygonLight {
  std::string name;
  std::vector<glm::dvec3> vertices;  // world space, counter-clockwise seen from the front
  glm::dvec3 radiance{0.0};          // W / (m^2 sr), per linear RGB channel
  bool two_sided = false;
  glm::dvec3 front_normal{0.0};      // unit, towards the front side
  glm::dvec3 centroid{0.0};          // vertex average (a point on the plane)
  double area = 0.0;                 // m^2
  // The band-limited angular emission (scene_effects.h): Legendre coefficients of the profile
  // about front_normal; empty for a uniform (diffuse) emitter.
  std::vector<double> emission_profile;
};

// Validates the polygon (see above) and computes its normal, centroid and area. Throws
// shclip::InvalidInput with a message naming the problem (and the vertex or edge indices).
PolygonLight make_polygon_light(std::string name, std::vector<glm::dvec3> vertices,
                                glm::dvec3 radiance, bool two_sided);

}  // namespace shclip::host
