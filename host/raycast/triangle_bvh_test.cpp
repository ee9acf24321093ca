#include "triangle_bvh.h"

#include <cmath>
#include <random>
#include <vector>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "gltf_scene_loader.h"
#include "scene_ray_caster.h"

namespace shclip::host {
namespace {

using glm::dvec3;

dvec3 random_point(std::mt19937_64& random, double low, double high) {
  std::uniform_real_distribution<double> uniform(low, high);
  return {uniform(random), uniform(random), uniform(random)};
}

dvec3 random_direction(std::mt19937_64& random) {
  std::normal_distribution<double> normal;
  dvec3 d;
  do d = {normal(random), normal(random), normal(random)};
  while (glm::length(d) < 1e-6);
  return glm::normalize(d);
}

// Compares the BVH with testing every triangle, on random rays from inside and around the
// triangles' box; some rays are axis-aligned (zero direction components). Returns the hit count.
int expect_bvh_matches_brute_force(const TriangleBvh& bvh, int ray_count, std::uint64_t seed, double extent) {
  std::mt19937_64 random(seed);
  int hits = 0;
  for (int i = 0; i < ray_count; ++i) {
    Ray ray;
    ray.origin = random_point(random, -1.5 * extent, 1.5 * extent);
    ray.direction = random_direction(random);
    if (i % 7 == 0) ray.direction = dvec3(0.0);
    if (i % 7 == 0) ray.direction[i % 3] = (i % 2 == 0) ? 1.0 : -1.0;
    if (i % 11 == 0) ray.t_max = extent * 0.5;
    const auto fast = bvh.intersect(ray);
    const auto slow = bvh.intersect_brute_force(ray);
    EXPECT_EQ(fast.has_value(), slow.has_value()) << "ray " << i;
    if (!fast || !slow) continue;
    ++hits;
    EXPECT_EQ(fast->triangle_index, slow->triangle_index) << "ray " << i;
    EXPECT_EQ(fast->hit.t, slow->hit.t) << "ray " << i;
    EXPECT_EQ(fast->hit.front_face, slow->hit.front_face) << "ray " << i;
  }
  return hits;
}

TEST(TriangleBvh, RandomTrianglesGiveExactlyTheBruteForceHits) {
  std::mt19937_64 random(20261214);
  std::vector<BvhTriangle> triangles;
  for (int i = 0; i < 3000; ++i) {
    const dvec3 centre = random_point(random, -10, 10);
    triangles.push_back({centre + random_point(random, -1, 1), centre + random_point(random, -1, 1),
                         centre + random_point(random, -1, 1), i % 3 == 0});
  }
  const TriangleBvh bvh(triangles);
  // Median split halves the triangles per level: depth <= log2(3000 / 4) + 2.
  EXPECT_LE(bvh.depth(), static_cast<int>(std::ceil(std::log2(3000.0 / TriangleBvh::kMaximumLeafTriangles))) + 2);
  const int hits = expect_bvh_matches_brute_force(bvh, 20000, 7, 10.0);
  EXPECT_GT(hits, 20000 / 10);  // the comparison is not vacuous (measured: 4796 hits)
  EXPECT_LT(hits, 20000);
}

TEST(TriangleBvh, AxisAlignedFlatGeometryAndSharedEdges) {
  // The room scene: axis-aligned floor and wall (flat boxes) and spheres with shared edges.
  const LoadedScene loaded = load_gltf_scene(std::string(SHCLIP_SCENES_DIRECTORY) + "/room_spheres.gltf");
  const SceneRayCaster caster(loaded.scene);
  // Many origins lie behind the single-sided floor and wall, whose back faces are culled.
  const int hits = expect_bvh_matches_brute_force(caster.bvh(), 5000, 11, 3.0);
  EXPECT_GT(hits, 5000 / 10);
}

TEST(TriangleBvh, EmptyAndSingleTriangle) {
  Ray ray;
  ray.origin = dvec3(0.2, 0.2, 1);
  ray.direction = dvec3(0, 0, -1);
  EXPECT_FALSE(TriangleBvh({}).intersect(ray));
  const TriangleBvh one({{dvec3(0, 0, 0), dvec3(1, 0, 0), dvec3(0, 1, 0), false}});
  ASSERT_TRUE(one.intersect(ray));
  EXPECT_DOUBLE_EQ(one.intersect(ray)->hit.t, 1.0);
}

TEST(TriangleBvh, EqualDistancesGoToTheLowerTriangleIndex) {
  // Two copies of one triangle (indices 4 and 5) that the median split puts in different
  // subtrees: four flat triangles left of them (x near -9.5) and four tall ones right (x near
  // 9.5). The ray enters the right subtree's box first (its box contains the origin), finds copy
  // 5 there, and must still visit the left subtree, entered at the same t, to return copy 4.
  std::vector<BvhTriangle> triangles;
  for (int i = 0; i < 4; ++i) triangles.push_back({dvec3(-10, 0, -0.5), dvec3(-9, 0, -0.5), dvec3(-9.5, 1, 0), false});
  triangles.push_back({dvec3(0, 0, 0), dvec3(1, 0, 0), dvec3(0, 1, 0), false});
  triangles.push_back({dvec3(0, 0, 0), dvec3(1, 0, 0), dvec3(0, 1, 0), false});
  for (int i = 0; i < 4; ++i) triangles.push_back({dvec3(9, 0, 0), dvec3(10, 0, 0), dvec3(9.5, 1, 5), false});
  const TriangleBvh bvh(triangles);
  Ray ray;
  ray.origin = dvec3(0.2, 0.2, 1);
  ray.direction = dvec3(0, 0, -1);
  const auto hit = bvh.intersect(ray);
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->triangle_index, 4u);
  EXPECT_EQ(bvh.intersect_brute_force(ray)->triangle_index, 4u);
}

}  // namespace
}  // namespace shclip::host
