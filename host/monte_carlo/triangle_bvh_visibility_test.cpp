// The shadow rays' BVH traversal (shaders/triangle_bvh_visibility.glsl, compiled as C++ in float)
// against host/raycast's TriangleBvh (double, nearest hit) and an exact per-triangle
// classification: random segments and shadow rays from surfaces to the light on the asset scenes,
// rays grazing an edge, rays through a shared edge, segments ending just before a triangle or
// starting just after one, and the receiver's own surface under the epsilon rule.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "gltf_scene_loader.h"
#include "triangle_bvh.h"
#include "triangle_bvh_gpu_layout.h"
#include "visibility_glsl_shim.h"

namespace {

using shclip::host::BvhTriangle;
using shclip::host::Ray;
using shclip::host::TriangleBvh;
using visibility_glsl::Float3;
using visibility_glsl::GlslVisibility;

constexpr int kLargeStepBound = 1 << 20;  // never reached: the traversal's full answer

shclip::host::Scene load_scene(const std::string& name) {
  return shclip::host::load_gltf_scene(std::string(SHCLIP_SCENES_DIRECTORY) + "/" + name).scene;
}

// The exact answer for the segment origin + t direction, t_min < t < t_max (double), with a margin:
// a triangle is decisively hit when its barycentrics are all above `margin` and t is more than
// margin x t_max inside the range, decisively missed when a barycentric is below -margin or t is
// that far outside; otherwise (within float rounding of an edge or an end) the segment is ambiguous.
enum class Expected { visible, occluded, ambiguous };
Expected classify(const std::vector<BvhTriangle>& triangles, const glm::dvec3& origin, const glm::dvec3& direction,
                  double t_min, double t_max, double margin) {
  bool ambiguous = false;
  const double t_margin = margin * t_max;
  for (const BvhTriangle& triangle : triangles) {
    const glm::dvec3 edge1 = triangle.v1 - triangle.v0, edge2 = triangle.v2 - triangle.v0;
    const glm::dvec3 p = glm::cross(direction, edge2);
    const double determinant = glm::dot(edge1, p);
    const double scale = glm::length(edge1) * glm::length(edge2) * glm::length(direction);
    const glm::dvec3 s = origin - triangle.v0;
    if (std::abs(determinant) <= 1e-12 * scale) {
      // (Nearly) parallel to the plane: ambiguous only if the segment lies in it.
      const glm::dvec3 normal = glm::normalize(glm::cross(edge1, edge2));
      if (std::abs(glm::dot(s, normal)) < margin * glm::length(edge1)) ambiguous = true;
      continue;
    }
    const double u = glm::dot(s, p) / determinant;
    const glm::dvec3 q = glm::cross(s, edge1);
    const double v = glm::dot(direction, q) / determinant;
    const double t = glm::dot(edge2, q) / determinant;
    const double inside = std::min({u, v, 1.0 - u - v});
    const bool in_range = t > t_min + t_margin && t < t_max - t_margin;
    const bool out_of_range = t < t_min - t_margin || t > t_max + t_margin;
    if (inside > margin && in_range) return Expected::occluded;
    if (inside < -margin || out_of_range) continue;
    ambiguous = true;
  }
  return ambiguous ? Expected::ambiguous : Expected::visible;
}

Float3 to_float3(const glm::dvec3& v) { return {static_cast<float>(v.x), static_cast<float>(v.y), static_cast<float>(v.z)}; }
glm::dvec3 to_dvec3(const Float3& v) { return {v[0], v[1], v[2]}; }

struct Agreement {
  int decided = 0, ambiguous = 0, occluded = 0, glsl_mismatches = 0, cpu_mismatches = 0, exhausted = 0;
  int max_steps = 0;
  std::vector<int> steps;
};

// One segment (the float ray both sides see): the GLSL's and the CPU BVH's answers against the
// exact classification.
void check_segment(const std::vector<BvhTriangle>& triangles, const TriangleBvh& bvh, const GlslVisibility& glsl,
                   const Float3& origin, const Float3& direction, float t_min, float t_max, Agreement& agreement) {
  const visibility_glsl::VisibilityQuery query = glsl.trace(origin, direction, t_min, t_max, kLargeStepBound);
  agreement.max_steps = std::max(agreement.max_steps, query.steps);
  agreement.steps.push_back(query.steps);
  agreement.exhausted += query.exhausted;
  const Expected expected = classify(triangles, to_dvec3(origin), to_dvec3(direction), t_min, t_max, 1e-4);
  if (expected == Expected::ambiguous) {
    ++agreement.ambiguous;
    return;
  }
  ++agreement.decided;
  const bool occluded = expected == Expected::occluded;
  agreement.occluded += occluded;
  agreement.glsl_mismatches += query.occluded != occluded;
  // The CPU BVH's nearest hit in (t_min, t_max] (its own rules; t_max excluded here by the margin).
  Ray ray;
  ray.origin = to_dvec3(origin);
  ray.direction = to_dvec3(direction);
  ray.t_min = t_min;
  ray.t_max = t_max;
  agreement.cpu_mismatches += bvh.intersect(ray).has_value() != occluded;
}

// The 95th percentile of the steps.
int percentile_95(std::vector<int> steps) {
  if (steps.empty()) return 0;
  std::sort(steps.begin(), steps.end());
  return steps[steps.size() * 95 / 100];
}

// An asset scene's occluders: the triangles, the CPU BVH and the GLSL's view of it.
struct SceneOccluders {
  explicit SceneOccluders(const std::string& name)
      : scene(load_scene(name)),
        triangles(shclip::host::scene_occluder_triangles(scene)),
        bvh(triangles),
        glsl(shclip::host::make_triangle_bvh_gpu_layout(bvh)) {}
  shclip::host::Scene scene;
  std::vector<BvhTriangle> triangles;
  TriangleBvh bvh;
  GlslVisibility glsl;
};

// Random segments between random points of a cube around the scene's box.
TEST(TriangleBvhVisibility, RandomSegmentsAgreeWithTheCpuBvh) {
  for (const char* name : {"room_spheres.gltf", "polygon_lights.gltf"}) {
    const SceneOccluders occluders(name);
    glm::dvec3 lower(INFINITY), upper(-INFINITY);
    for (const BvhTriangle& triangle : occluders.triangles)
      for (const glm::dvec3& v : {triangle.v0, triangle.v1, triangle.v2}) {
        lower = glm::min(lower, v);
        upper = glm::max(upper, v);
      }
    // A cube around the box's centre, so that the floors (the scenes' largest triangles) are crossed
    // by about half of the segments.
    const glm::dvec3 centre = 0.5 * (lower + upper);
    const glm::dvec3 extent = upper - lower;
    const glm::dvec3 half(0.55 * std::max({extent.x, extent.y, extent.z}));
    std::mt19937 random(7);
    std::uniform_real_distribution<double> uniform(-1.0, 1.0);
    const auto point = [&] { return centre + glm::dvec3(uniform(random), uniform(random), uniform(random)) * half; };
    Agreement agreement;
    for (int i = 0; i < 4000; ++i) {
      const Float3 from = to_float3(point()), to = to_float3(point());
      const glm::dvec3 delta = to_dvec3(to) - to_dvec3(from);
      const double length = glm::length(delta);
      if (!(length > 1e-3)) continue;
      check_segment(occluders.triangles, occluders.bvh, occluders.glsl, from, to_float3(delta / length), 0.0f, static_cast<float>(length), agreement);
    }
    std::printf("%s: %d triangles, BVH depth %d, %zu nodes; random segments: %d decided (%d occluded), %d ambiguous; "
                "GLSL mismatches %d, CPU BVH mismatches %d; nodes visited: max %d, 95th percentile %d\n",
                name, static_cast<int>(occluders.triangles.size()), occluders.bvh.depth(), occluders.bvh.node_count(), agreement.decided,
                agreement.occluded, agreement.ambiguous, agreement.glsl_mismatches, agreement.cpu_mismatches,
                agreement.max_steps, percentile_95(agreement.steps));
    EXPECT_EQ(agreement.glsl_mismatches, 0) << name;
    EXPECT_EQ(agreement.cpu_mismatches, 0) << name;
    EXPECT_EQ(agreement.exhausted, 0) << name;
    // Both answers are common, and rays within rounding of an edge are rare.
    EXPECT_GT(agreement.occluded, agreement.decided / 10) << name;
    EXPECT_LT(agreement.occluded, agreement.decided * 9 / 10) << name;
    EXPECT_LT(agreement.ambiguous, agreement.decided / 100 + 1) << name;
  }
}

// Shadow rays as the renderer casts them: from points of the meshes' front faces, moved by the
// epsilon along the face normal, to points of each light ending epsilon before it; the steps they
// take are what the CPU drivers' loop budget must cover (host/render/shadow_rays.h).
TEST(TriangleBvhVisibility, ShadowRaysFromSurfacesToLightsAgreeAndStayWithinTheStepBound) {
  for (const char* name : {"room_spheres.gltf", "polygon_lights.gltf"}) {
    const SceneOccluders occluders(name);
    const double epsilon = 1e-3;  // ~1e-4 of these scenes' diagonals (shadow_ray_epsilon)
    std::mt19937 random(11);
    std::uniform_real_distribution<double> uniform(0.0, 1.0);
    std::uniform_int_distribution<std::size_t> pick_triangle(0, occluders.triangles.size() - 1);
    Agreement agreement;
    int exhausted_at_64 = 0, rays = 0;
    for (int i = 0; i < 3000; ++i) {
      const BvhTriangle& receiver = occluders.triangles[pick_triangle(random)];
      double a = uniform(random), b = uniform(random);
      if (a + b > 1.0) a = 1.0 - a, b = 1.0 - b;
      const glm::dvec3 surface = receiver.v0 + a * (receiver.v1 - receiver.v0) + b * (receiver.v2 - receiver.v0);
      const glm::dvec3 normal = glm::normalize(glm::cross(receiver.v1 - receiver.v0, receiver.v2 - receiver.v0));
      const shclip::host::PolygonLight& light = occluders.scene.lights[i % occluders.scene.lights.size()];
      // A point of the light: a random convex combination of its vertices' fan triangle.
      const std::size_t k = 1 + static_cast<std::size_t>(uniform(random) * (light.vertices.size() - 2));
      double c = uniform(random), d = uniform(random);
      if (c + d > 1.0) c = 1.0 - c, d = 1.0 - d;
      const glm::dvec3 on_light = light.vertices[0] + c * (light.vertices[k] - light.vertices[0]) +
                                  d * (light.vertices[k + 1] - light.vertices[0]);
      const glm::dvec3 origin = surface + normal * epsilon;
      const glm::dvec3 delta = on_light - origin;
      const double length = glm::length(delta);
      if (!(length > 10 * epsilon) || glm::dot(delta, normal) <= 0.0) continue;
      const Float3 o = to_float3(origin), direction = to_float3(delta / length);
      const float t_max = static_cast<float>(length - epsilon);
      check_segment(occluders.triangles, occluders.bvh, occluders.glsl, o, direction, 0.0f, t_max, agreement);
      exhausted_at_64 += occluders.glsl.trace(o, direction, 0.0f, t_max, 64).exhausted;
      ++rays;
    }
    std::printf("%s: %d shadow rays: %d decided (%d occluded), %d ambiguous; GLSL mismatches %d, CPU BVH mismatches "
                "%d; nodes visited: max %d, 95th percentile %d; exhausted at a bound of 64 steps: %d\n",
                name, rays, agreement.decided, agreement.occluded, agreement.ambiguous, agreement.glsl_mismatches,
                agreement.cpu_mismatches, agreement.max_steps, percentile_95(agreement.steps), exhausted_at_64);
    EXPECT_EQ(agreement.glsl_mismatches, 0) << name;
    EXPECT_EQ(agreement.cpu_mismatches, 0) << name;
    EXPECT_GT(agreement.occluded, 0) << name;
    // The renderer's bound (kShadowRayMaximumSteps = 1024) is never reached on these scenes.
    EXPECT_LT(agreement.max_steps, 1024) << name;
  }
}

// Two triangles making the unit square in z = 0 (the diagonal from (1, 0) to (0, 1) shared).
std::vector<BvhTriangle> unit_square() {
  return {{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, false}, {{1, 0, 0}, {1, 1, 0}, {0, 1, 0}, false}};
}

TEST(TriangleBvhVisibility, GrazingEdgesSharedEdgesAndSegmentEnds) {
  const std::vector<BvhTriangle> square = unit_square();
  const TriangleBvh bvh(square);
  const GlslVisibility glsl(shclip::host::make_triangle_bvh_gpu_layout(bvh));
  const Float3 down{0.0f, 0.0f, -1.0f}, up{0.0f, 0.0f, 1.0f};
  // Vertical rays from z = 1 through points 1e-4 inside and outside the square's edge x = 0 and
  // its corner region: the same answers as the exact rule (either side of the triangles).
  for (const double y : {0.1, 0.5, 0.9}) {
    EXPECT_TRUE(glsl.trace(to_float3({1e-4, y, 1.0}), down, 0.0f, 2.0f, kLargeStepBound).occluded) << y;
    EXPECT_FALSE(glsl.trace(to_float3({-1e-4, y, 1.0}), down, 0.0f, 2.0f, kLargeStepBound).occluded) << y;
    EXPECT_TRUE(glsl.trace(to_float3({1e-4, y, -1.0}), up, 0.0f, 2.0f, kLargeStepBound).occluded) << y;  // back side
    EXPECT_FALSE(glsl.trace(to_float3({1.0 + 1e-4, y, -1.0}), up, 0.0f, 2.0f, kLargeStepBound).occluded) << y;
  }
  // Rays through the shared diagonal (x + y = 1), vertical and slanted: at least one of its
  // triangles is hit (the barycentric tolerance), so no light leaks through a mesh's edges.
  std::mt19937 random(3);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  int leaks = 0;
  for (int i = 0; i < 2000; ++i) {
    const double s = uniform(random);
    const glm::dvec3 on_edge(s, 1.0 - s, 0.0);
    const glm::dvec3 direction = glm::normalize(glm::dvec3(uniform(random) - 0.5, uniform(random) - 0.5, -1.0));
    leaks += !glsl.trace(to_float3(on_edge - 1.5 * direction), to_float3(direction), 0.0f, 3.0f, kLargeStepBound).occluded;
  }
  EXPECT_EQ(leaks, 0);
  // A segment ending just before the square (t = 1 at the hit) is unblocked, one ending just after
  // it is blocked; one starting just after it (the receiver behind the origin) is unblocked.
  const Float3 above = to_float3({0.3, 0.3, 1.0});
  EXPECT_FALSE(glsl.trace(above, down, 0.0f, 1.0f - 1e-4f, kLargeStepBound).occluded);
  EXPECT_TRUE(glsl.trace(above, down, 0.0f, 1.0f + 1e-4f, kLargeStepBound).occluded);
  EXPECT_FALSE(glsl.trace(above, down, 1.0f + 1e-4f, 3.0f, kLargeStepBound).occluded);
  // The epsilon rule of the renderer: from a point of the square moved 1e-4 up, rays leaving at
  // elevations down to 1e-3 rad never hit the square itself.
  int self_hits = 0;
  for (int i = 0; i < 2000; ++i) {
    const double phi = 2.0 * 3.14159265358979 * uniform(random), elevation = 1e-3 + 0.5 * uniform(random);
    const glm::dvec3 direction(std::cos(elevation) * std::cos(phi), std::cos(elevation) * std::sin(phi),
                               std::sin(elevation));
    const glm::dvec3 origin(0.2 + 0.6 * uniform(random), 0.1 + 0.3 * uniform(random), 1e-4);
    self_hits += glsl.trace(to_float3(origin), to_float3(direction), 0.0f, 10.0f, kLargeStepBound).occluded;
  }
  EXPECT_EQ(self_hits, 0);
}

TEST(TriangleBvhVisibility, EmptySceneAndStepBound) {
  const TriangleBvh empty(std::vector<BvhTriangle>{});
  const shclip::host::TriangleBvhGpuLayout layout = shclip::host::make_triangle_bvh_gpu_layout(empty);
  EXPECT_EQ(layout.node_count, 0);
  const GlslVisibility nothing(layout);
  const visibility_glsl::VisibilityQuery query = nothing.trace({0, 0, 0}, {0, 0, 1}, 0.0f, 1e9f, 16);
  EXPECT_FALSE(query.occluded);
  EXPECT_FALSE(query.exhausted);
  // At the bound the query stops undecided: exhausted, not occluded (the caller counts it as
  // unblocked). room_spheres' spheres below the light need more than one node.
  const shclip::host::Scene scene = load_scene("room_spheres.gltf");
  const TriangleBvh bvh(shclip::host::scene_occluder_triangles(scene));
  const GlslVisibility glsl(shclip::host::make_triangle_bvh_gpu_layout(bvh));
  const glm::dvec3 light_centre = 0.25 * (scene.lights[0].vertices[0] + scene.lights[0].vertices[1] +
                                          scene.lights[0].vertices[2] + scene.lights[0].vertices[3]);
  const Float3 origin = to_float3(light_centre - glm::dvec3(0.0, 0.01, 0.0)), down{0.0f, -1.0f, 0.0f};
  const visibility_glsl::VisibilityQuery full = glsl.trace(origin, down, 0.0f, 100.0f, kLargeStepBound);
  ASSERT_GT(full.steps, 1);
  const visibility_glsl::VisibilityQuery cut = glsl.trace(origin, down, 0.0f, 100.0f, 1);
  EXPECT_EQ(cut.steps, 1);
  EXPECT_TRUE(cut.exhausted);
  EXPECT_FALSE(cut.occluded);
}

}  // namespace
