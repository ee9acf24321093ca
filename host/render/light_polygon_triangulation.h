// Triangles that cover a polygon light exactly (concave lights too), for rasterising emitters.
//
// Ear clipping (Meisters 1975, "Polygons have ears") in the light's plane: the vertices are
// projected onto the two axes orthogonal to front_normal, and an ear is a convex corner (turning
// counter-clockwise seen from the front) whose triangle holds no other vertex. A simple polygon
// with n vertices always has an ear, so n - 2 triangles come out. Every triangle keeps the light's
// winding (counter-clockwise seen from the front), so a rasteriser's back-face culling hides a
// one-sided light seen from behind, as host/reference/emitter_visibility.h prescribes.
#pragma once

#include <array>
#include <vector>

#include "polygon_light.h"

namespace shclip::host {

// Vertex-index triples into light.vertices. Lights made by make_polygon_light (simple, planar,
// 3 to 8 vertices) always triangulate; a polygon where no ear is found (not simple) throws
// InvalidInput naming the light.
std::vector<std::array<int, 3>> triangulate_polygon_light(const PolygonLight& light);

}  // namespace shclip::host
