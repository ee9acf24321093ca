// Visibility of a segment against the scene's triangles: an any-hit traversal of the bounding
// volume hierarchy built on the host (host/raycast/triangle_bvh.h, a median-split binary tree of
// boxes with up to 4 triangles per leaf) and flattened by host/raycast/triangle_bvh_gpu_layout.h.
// Used by the Monte Carlo estimators for shadow rays (monte_carlo_lighting.glsl with
// SHCLIP_MC_INTEGRAND 1 or 2; host/features/README.md, "Shadows").
//
// The includer declares, before this include (storage buffers in a shader, arrays in C++):
//   vec4 shclip_bvh_nodes[]      two per node, node 0 the root: (lower.xyz, first), (upper.xyz, count);
//                                count > 0: a leaf with triangles first .. first + count - 1;
//                                count = 0: an interior node with children first and first + 1
//   vec4 shclip_bvh_triangles[]  three per triangle: its vertices in xyz
//   int shclip_bvh_node_count    0 for a scene without triangles (nothing is occluded)
//
// Query: shclip_trace_visibility(origin, direction, t_min, t_max): is there a triangle hit at
// origin + t direction for some t_min < t < t_max (either side of the triangle: no culling)?
// Triangle test: Moller & Trumbore 1997 ("Fast, Minimum Storage Ray/Triangle Intersection") in
// float, with the barycentric bounds widened by SHCLIP_VISIBILITY_BARYCENTRIC_TOLERANCE, so that a
// ray through the edge shared by two triangles of a mesh hits at least one of them despite
// rounding (the test is not watertight otherwise); a triangle is thereby larger by that fraction
// of its size. Box test: Kay & Kajiya's slabs; the host pads the boxes (kGpuBoxPadding) so the
// float test never rejects a box whose triangle the triangle test hits.
//
// Settings (#define before this include):
//   SHCLIP_VISIBILITY_STACK_SIZE             32 (host/raycast: kGpuBvhStackSize; deeper trees are
//                                            rejected on the host)
//   SHCLIP_VISIBILITY_MAX_STEPS              256: nodes visited per query at most (may be a uniform)
//   SHCLIP_VISIBILITY_BARYCENTRIC_TOLERANCE  1e-6
// At the step bound the query stops and reports `exhausted` with occluded = false: the caller
// counts the segment as unblocked (a bias towards light, only where the bound is reached;
// host/monte_carlo/README.md gives the steps measured on the asset scenes).
//
// Written for CPU drivers (glsl/README.md): one loop whose run-time condition ends it (no break or
// return inside), a straight-line body (the leaf's four triangle tests unrolled by hand), and at
// most SHCLIP_VISIBILITY_MAX_STEPS iterations per query, which is what the host budgets against
// llvmpipe's 65535 loop iterations per invocation. Tested on the CPU by compiling it as C++
// against host/raycast's double-precision BVH (triangle_bvh_visibility_test).
#ifndef SHCLIP_TRIANGLE_BVH_VISIBILITY
#define SHCLIP_TRIANGLE_BVH_VISIBILITY

#ifndef SHCLIP_VISIBILITY_STACK_SIZE
#define SHCLIP_VISIBILITY_STACK_SIZE 32
#endif
#ifndef SHCLIP_VISIBILITY_MAX_STEPS
#define SHCLIP_VISIBILITY_MAX_STEPS 256
#endif
#ifndef SHCLIP_VISIBILITY_BARYCENTRIC_TOLERANCE
#define SHCLIP_VISIBILITY_BARYCENTRIC_TOLERANCE 1e-6
#endif

struct ShclipVisibilityQuery {
  bool occluded;   // a triangle was hit inside the segment
  bool exhausted;  // the step bound stopped the traversal before it was decided (occluded false)
  int steps;       // nodes visited
};

// 1 / d with a zero component replaced by +-1e-30: the slab products stay finite (no 0 * inf).
float shclip_visibility_inverse(float d) {
  return (d < 0.0 ? -1.0 : 1.0) / max(abs(d), 1e-30);
}

// Whether origin + t direction meets the box for some t in [t_min, t_max] (slabs).
bool shclip_visibility_enters_box(vec3 origin, vec3 inverse_direction, vec4 lower, vec4 upper, float t_min,
                                  float t_max) {
  float x0 = (lower.x - origin.x) * inverse_direction.x, x1 = (upper.x - origin.x) * inverse_direction.x;
  float y0 = (lower.y - origin.y) * inverse_direction.y, y1 = (upper.y - origin.y) * inverse_direction.y;
  float z0 = (lower.z - origin.z) * inverse_direction.z, z1 = (upper.z - origin.z) * inverse_direction.z;
  float t_entry = max(t_min, max(min(x0, x1), max(min(y0, y1), min(z0, z1))));
  float t_exit = min(t_max, min(max(x0, x1), min(max(y0, y1), max(z0, z1))));
  return t_entry <= t_exit;
}

// Whether the segment hits triangle `triangle` at some t_min < t < t_max (Moller & Trumbore 1997,
// Cramer's rule on o + t d = v0 + u e1 + v e2; either side).
bool shclip_visibility_hits_triangle(vec3 origin, vec3 direction, int triangle, float t_min, float t_max) {
  vec4 a = shclip_bvh_triangles[3 * triangle];
  vec4 b = shclip_bvh_triangles[3 * triangle + 1];
  vec4 c = shclip_bvh_triangles[3 * triangle + 2];
  vec3 v0 = vec3(a.x, a.y, a.z);
  vec3 edge1 = vec3(b.x, b.y, b.z) - v0;
  vec3 edge2 = vec3(c.x, c.y, c.z) - v0;
  vec3 p = cross(direction, edge2);
  float determinant = dot(edge1, p);
  float inverse_determinant = 1.0 / (determinant != 0.0 ? determinant : 1.0);
  vec3 s = origin - v0;
  float u = dot(s, p) * inverse_determinant;
  vec3 q = cross(s, edge1);
  float v = dot(direction, q) * inverse_determinant;
  float t = dot(edge2, q) * inverse_determinant;
  float tolerance = SHCLIP_VISIBILITY_BARYCENTRIC_TOLERANCE;
  return determinant != 0.0 && u >= -tolerance && v >= -tolerance && u + v <= 1.0 + tolerance && t > t_min &&
         t < t_max;
}

ShclipVisibilityQuery shclip_trace_visibility(vec3 origin, vec3 direction, float t_min, float t_max) {
  vec3 inverse_direction = vec3(shclip_visibility_inverse(direction.x), shclip_visibility_inverse(direction.y),
                                shclip_visibility_inverse(direction.z));
  int stack[SHCLIP_VISIBILITY_STACK_SIZE];
  int stack_size = 0;
  stack[0] = 0;
  if (shclip_bvh_node_count > 0 && t_min < t_max &&
      shclip_visibility_enters_box(origin, inverse_direction, shclip_bvh_nodes[0], shclip_bvh_nodes[1], t_min, t_max))
    stack_size = 1;
  bool occluded = false;
  bool overflow = false;
  int steps = 0;
  // Every node on the stack has been entered; a leaf tests its triangles, an interior node pushes
  // the children the segment enters.
  for (; stack_size > 0 && !occluded && steps < SHCLIP_VISIBILITY_MAX_STEPS; ++steps) {
    stack_size -= 1;
    int node = stack[stack_size];
    vec4 lower = shclip_bvh_nodes[2 * node];
    vec4 upper = shclip_bvh_nodes[2 * node + 1];
    int first = int(lower.w);
    int count = int(upper.w);
    // A leaf (count 1 to 4, host/raycast: TriangleBvh::kMaximumLeafTriangles).
    occluded = occluded || (count > 0 && shclip_visibility_hits_triangle(origin, direction, first, t_min, t_max));
    occluded = occluded || (count > 1 && shclip_visibility_hits_triangle(origin, direction, first + 1, t_min, t_max));
    occluded = occluded || (count > 2 && shclip_visibility_hits_triangle(origin, direction, first + 2, t_min, t_max));
    occluded = occluded || (count > 3 && shclip_visibility_hits_triangle(origin, direction, first + 3, t_min, t_max));
    // An interior node.
    bool interior = count == 0 && !occluded;
    bool enter_left = interior && shclip_visibility_enters_box(origin, inverse_direction, shclip_bvh_nodes[2 * first],
                                                               shclip_bvh_nodes[2 * first + 1], t_min, t_max);
    bool enter_right = interior && shclip_visibility_enters_box(origin, inverse_direction,
                                                                shclip_bvh_nodes[2 * first + 2],
                                                                shclip_bvh_nodes[2 * first + 3], t_min, t_max);
    overflow = overflow || stack_size + 2 > SHCLIP_VISIBILITY_STACK_SIZE;
    if (enter_left && stack_size < SHCLIP_VISIBILITY_STACK_SIZE) {
      stack[stack_size] = first;
      stack_size += 1;
    }
    if (enter_right && stack_size < SHCLIP_VISIBILITY_STACK_SIZE) {
      stack[stack_size] = first + 1;
      stack_size += 1;
    }
  }
  ShclipVisibilityQuery query;
  query.occluded = occluded;
  query.exhausted = !occluded && (stack_size > 0 || overflow);
  query.steps = steps;
  return query;
}

#endif
