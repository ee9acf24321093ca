// Whether some triangle of a scene can shadow a lit receiver: the test behind the `shadows`
// feature (scene_features.h). It is conservative: it may report a shadow that the exact
// visibility would not have, never the reverse.
//
// A triangle T can block light travelling from a point p of light L (a polygon light or a
// portal, which is one-sided) to a point r of receiver
// triangle R only where T meets the segment pr, and every such segment lies in the convex hull
// of L and R. That hull lies in
//   - the box bounding L and R,
//   - the closed half-space in front of L's plane (both sides for a two-sided light),
//   - the closed half-space on R's lit side (its front; either side for a double-sided material).
// So `T shadows R from L` needs the part of T strictly inside both half-spaces (by more than
// kShadowingPlaneTolerance times the scene's size; T clipped against the two planes) to be
// non-empty with a box overlapping that box. And R is
// lit by L only if a vertex of R lies strictly in front of L and a vertex of L strictly on R's lit
// side. A pair passing every test is reported; a convex mesh alone (a sphere, a plane) has no
// pair, because no triangle lies strictly in front of another one's plane.
#pragma once

#include "scene.h"

namespace shclip::host {

// Relative to the diagonal of the box bounding every mesh vertex and light vertex.
inline constexpr double kShadowingPlaneTolerance = 1e-6;

// True when some (light, receiver, occluder) triple passes the tests above.
bool scene_has_possible_shadows(const Scene& scene);

}  // namespace shclip::host
