#include "stability_cases.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <mutex>
#include <numbers>
#include <span>
#include <thread>

#include "shclip/ground_truth.h"
#include "shclip/horizon_clipping.h"
#include "shclip/lobe_directions.h"
#include "shclip/polygon_integrator.h"
#include "shclip/solid_angle.h"
#include "shclip/spherical_harmonics.h"
#include "shclip/spherical_polygon.h"
#include "test_geometry.h"

namespace shclip::testing {

namespace {

using V = Vector3<double>;
constexpr double kPi = std::numbers::pi;

// ------------------------------------------------------------------------------------------------
// Geometry helpers (test_geometry.h). Every vertex is rounded to float at the end (float_exact), so
// float and double integrators see the same polygon.

using Frame = DirectionFrame;

struct CaseBuilder {
  std::vector<StabilityCase> cases;

  // Adds a projection case; vertices are rounded to float. The apex defaults to the vertex centroid.
  StabilityCase& add(const std::string& name, const std::string& category, const std::string& description,
                     const std::vector<V>& vertices, std::optional<V> apex = std::nullopt) {
    StabilityCase c;
    c.name = name;
    c.category = category;
    c.description = description;
    for (const V& v : vertices) c.vertices.push_back(float_exact(v));
    c.fan_apex = normalize(apex ? *apex : centroid_direction(c.vertices));
    cases.push_back(c);
    return cases.back();
  }

  // Adds a horizon case: the float-exact polygon clipped to normal . x >= 0 in double, then rounded
  // to float again. A polygon clipped away entirely becomes a zero-area case.
  StabilityCase& add_clipped(const std::string& name, const std::string& category, const std::string& description,
                             const std::vector<V>& vertices, const V& normal) {
    std::vector<V> exact;
    for (const V& v : vertices) exact.push_back(float_exact(v));
    const SphericalPolygon<double> clipped =
        clip_polygon_to_hemisphere(make_spherical_polygon<double>(exact), float_exact(normal));
    std::vector<V> clipped_vertices(clipped.vertices.begin(), clipped.vertices.begin() + clipped.size);
    StabilityCase& c = add(name, category, description, clipped_vertices,
                           clipped.empty() ? std::optional<V>(float_exact(normal)) : std::nullopt);
    c.unclipped_vertices = exact;
    c.horizon_normal = float_exact(normal);
    c.zero_area = clipped.empty();
    return c;
  }
};

void add_tiny_cases(CaseBuilder& b) {
  // An equilateral triangle of circumradius rho has solid angle ~ (3 sqrt(3) / 4) rho^2.
  const Frame frame(V(0.36, 0.48, 0.8));
  const auto radius_for = [](double solid_angle) { return std::sqrt(solid_angle / (0.75 * std::sqrt(3.0))); };
  b.add("tiny_triangle_1e-10_sr", "tiny", "equilateral triangle of 1e-10 sr",
        regular_polygon(frame, radius_for(1e-10), 3));
  b.add("tiny_triangle_1e-8_sr", "tiny", "equilateral triangle of 1e-8 sr", regular_polygon(frame, radius_for(1e-8), 3));
  // Exact coordinates: (+-2^-17, +-2^-17, 1), a square of 2.3e-10 sr around the pole.
  const double e = std::ldexp(1.0, -17);
  b.add("tiny_square_at_pole_2e-10_sr", "tiny", "square (+-2^-17, +-2^-17, 1) around the z axis, 2.3e-10 sr",
        {{e, e, 1}, {e, -e, 1}, {-e, -e, 1}, {-e, e, 1}}, V(0, 0, 1));
  b.add("tiny_concave_star_1e-8_sr", "tiny", "concave 8-pointed star of about 1e-8 sr", [&] {
    std::vector<V> star;
    const double r = radius_for(1e-8);
    for (int i = 0; i < 8; ++i) star.push_back(frame.at(i % 2 ? 0.35 * r : r, -2 * kPi * i / 8));
    return star;
  }());
}

void add_huge_cases(CaseBuilder& b) {
  const Frame tilted(V(0.2, -0.3, 0.93));
  b.add("hemisphere_minus_1e-3", "huge", "regular 32-gon 1e-3 rad inside a hemisphere (tilted axis)",
        regular_polygon(tilted, kPi / 2 - 1e-3, 32), tilted.centre);
  b.add("hemisphere_4_vertices_on_horizon", "huge",
        "exactly the upper hemisphere: 4 vertices on the great circle z = 0 (fits in no open hemisphere)",
        {{1, 0, 0}, {0, -1, 0}, {-1, 0, 0}, {0, 1, 0}}, V(0, 0, 1));
  b.add("hemisphere_8_vertices_on_horizon", "huge", "exactly the upper hemisphere: 8 vertices on z = 0",
        [] {
          std::vector<V> octagon;  // z exactly 0 (cos(pi/2) would leave 6e-17)
          for (int i = 0; i < 8; ++i) octagon.push_back(V(std::cos(-kPi * i / 4), std::sin(-kPi * i / 4), 0));
          return octagon;
        }(), V(0, 0, 1));
  b.add("quad_light_1e3_wide", "huge", "square light (+-1000, +-1000, 1): corners 7e-4 rad above the horizon",
        {{1000, 1000, 1}, {1000, -1000, 1}, {-1000, -1000, 1}, {-1000, 1000, 1}}, V(0, 0, 1));
  // A polygon whose vertices fit in an open hemisphere bounds the region inside it (README,
  // "Regions"): this 16-gon 2.2 rad from +z, counter-clockwise around +z, is the cap around -z
  // seen clockwise, -2.55 sr. Only a polygon that fits in no open hemisphere (a crown) can enclose
  // more than 2 pi.
  b.add("cap_clockwise_around_minus_z", "huge", "16-gon 2.2 rad from +z: the 2.55 sr cap around -z, clockwise",
        regular_polygon(Frame(V(0, 0, 1)), 2.2, 16), V(0, 0, -1));
  const auto crown = [](int count, double upper, double lower) {
    std::vector<V> vertices;
    const Frame frame(V(0, 0, 1));
    for (int i = 0; i < count; ++i) vertices.push_back(frame.at(i % 2 ? lower : upper, -2 * kPi * i / count));
    return vertices;
  };
  b.add("crown_above_2pi", "huge", "unclipped portal: 8-vertex crown alternating 1.0 and 2.4 rad from +z",
        crown(8, 1.0, 2.4), V(0, 0, 1));
  b.add("deep_crown_above_2pi", "huge", "unclipped portal: 16-vertex crown alternating 0.3 and 2.9 rad from +z",
        crown(16, 0.3, 2.9), V(0, 0, 1));
}

void add_sliver_cases(CaseBuilder& b) {
  // A triangle with a base of length `length` along a great circle and the third vertex at angular
  // distance `height` from the base's point at fraction `at` of its length.
  const Frame frame(V(0.3, 0.5, 0.81));
  const auto sliver = [&](double length, double height, double at) {
    const V start = frame.at(length / 2, 0), end = frame.at(length / 2, kPi);
    const V foot = frame.at((at - 0.5) * length, kPi);  // on the base's great circle
    const V apex = std::cos(height) * foot + std::sin(height) * frame.e2;
    return counter_clockwise({start, end, apex});
  };
  StabilityCase* c;
  c = &b.add("sliver_1e-4_rad", "sliver", "triangle 0.5 rad long, third vertex 1e-4 rad from the opposite edge",
             sliver(0.5, 1e-4, 0.5));
  c->thin_sliver = true;
  c = &b.add("sliver_1e-6_rad", "sliver", "triangle 0.5 rad long, third vertex 1e-6 rad from the opposite edge",
             sliver(0.5, 1e-6, 0.5));
  c->thin_sliver = true;
  c = &b.add("needle_1e-6_rad", "sliver",
             "triangle 0.5 rad long, third vertex 1e-6 rad from the opposite edge near its end (at 0.95)",
             sliver(0.5, 1e-6, 0.95));
  c->thin_sliver = true;
  c = &b.add("long_sliver_1e-5_rad", "sliver", "triangle 1.5 rad long, third vertex 1e-5 rad from the opposite edge",
             sliver(1.5, 1e-5, 0.5));
  c->thin_sliver = true;
  c = &b.add("sliver_quad_1e-5_rad", "sliver", "rectangle 0.8 rad x 1e-5 rad", [&] {
    const double h = 1e-5, l = 0.4;
    const V a = frame.at(l, 0), d = frame.at(l, kPi);
    return counter_clockwise({a, d, std::cos(h) * d + std::sin(h) * frame.e2, std::cos(h) * a + std::sin(h) * frame.e2});
  }());
  c->thin_sliver = true;
  b.add("sliver_3e-3_rad", "sliver", "triangle 0.5 rad long, 3e-3 rad high (not thinner than 1e-3: target 1e-4)",
        sliver(0.5, 3e-3, 0.5));
}

void add_edge_cases(CaseBuilder& b) {
  const Frame frame(V(-0.4, 0.2, 0.89));
  // A fat quad (v0, v1, v2, v3) whose vertex v1 sits `offset` rad outside the arc v0 -> v2.
  const auto flat_vertex_quad = [&](double offset) {
    const V v0 = frame.at(0.5, 0.0), v2 = frame.at(0.5, -2.0), v3 = frame.at(0.45, -4.2);
    const V middle = normalize(v0 + v2);
    // Off the great circle of v0 and v2, away from the polygon's interior (around the centre).
    V outward = normalize(cross(v2, v0));
    if (dot(outward, frame.centre) > 0) outward = -outward;
    const V v1 = std::cos(offset) * middle + std::sin(offset) * outward;
    return counter_clockwise({v0, v1, v2, v3});
  };
  b.add("nearly_collinear_1e-7_rad", "collinear", "quad whose second vertex is ~1e-7 rad off the arc of its neighbours",
        flat_vertex_quad(1e-7));
  b.add("collinear_exact", "collinear", "(1,0,0), (1,1,0), (0,1,0) exactly on one great circle, plus (1,1,2)",
        counter_clockwise({{1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {1, 1, 2}}), V(0.6, 0.6, 0.5));
  // A triangle whose edge from a to b is pi - gap long (through +y), closed above by (0, 0.5, 0.85).
  const auto long_edge = [](double gap) {
    const double t = std::tan(gap / 2);
    return counter_clockwise({{1, t, 0}, {-1, t, 0}, {0, 0.5, 0.85}});
  };
  b.add("edge_pi_minus_1e-3", "long-edge", "triangle with an edge of pi - 1e-3 rad", long_edge(1e-3), V(0, 1, 0.3));
  b.add("edge_pi_minus_1e-5", "long-edge", "triangle with an edge of pi - 1e-5 rad", long_edge(1e-5), V(0, 1, 0.3));
}

void add_duplicate_and_distance_cases(CaseBuilder& b) {
  const Frame frame(V(0.7, -0.1, 0.7));
  const std::vector<V> quad = regular_polygon(frame, 0.4, 4);
  b.add("duplicate_consecutive_vertex", "duplicate", "quad with its second vertex repeated (a zero-length edge)",
        {quad[0], quad[1], quad[1], quad[2], quad[3]});
  b.add("duplicate_closing_vertex", "duplicate", "quad whose last vertex repeats the first",
        {quad[0], quad[1], quad[2], quad[3], quad[0]});
  b.add("every_vertex_doubled", "duplicate", "triangle with every vertex given twice",
        {quad[0], quad[0], quad[1], quad[1], quad[2], quad[2]});
  // The extra vertex sits on the circle through the quad's vertices, 1e-7 rad before the second.
  b.add("near_duplicate_1e-7_rad", "duplicate", "quad with a fifth vertex ~1e-7 rad before the second",
        {quad[0], frame.at(0.4, 0.3 - kPi / 2 + 1e-7 / std::sin(0.4)), quad[1], quad[2], quad[3]});
  // The same directions at distances 1e-3, 1, 1e3 and 31.6 from the shading point.
  const double scales[4] = {1e-3, 1.0, 1e3, 31.6};
  std::vector<V> scaled;
  for (int i = 0; i < 4; ++i) scaled.push_back(scales[i] * quad[i]);
  b.add("vertex_distances_1e-3_to_1e3", "distance", "quad with vertices at distances 1e-3, 1, 1e3, 31.6", scaled);
  const std::vector<V> small = regular_polygon(frame, 1e-4, 4);
  std::vector<V> small_scaled;
  for (int i = 0; i < 4; ++i) small_scaled.push_back(scales[i] * small[i]);
  b.add("tiny_quad_distances_1e-3_to_1e3", "distance", "2e-8 sr quad with vertices at distances 1e-3 to 1e3",
        small_scaled);
}

void add_axis_and_lobe_direction_cases(CaseBuilder& b) {
  b.add("octant_vertices_on_axes", "axis", "the octant (1,0,0), (0,0,1), (0,1,0)", {{1, 0, 0}, {0, 0, 1}, {0, 1, 0}});
  b.add("vertex_on_z_axis", "axis", "triangle with a vertex exactly at (0,0,1)",
        counter_clockwise({{0, 0, 1}, {0.5, 0.2, 0.8}, {0.1, 0.6, 0.75}}));
  // The ZHF lobe directions the integrators use (float-exact rounding of the double table).
  const auto& lobes = zonal_lobe_directions<double>();
  const auto lobe_frame = [&](int d) { return Frame(lobes[d]); };
  for (int d : {0, 39}) {
    const Frame f = lobe_frame(d);
    b.add("vertex_on_lobe_direction_" + std::to_string(d), "lobe-direction",
          "triangle with a vertex on ZHF lobe direction " + std::to_string(d) + " (first used by band " +
              std::to_string((d + 1) / 2) + ")",
          counter_clockwise({lobes[d], f.at(0.4, 0.2), f.at(0.5, -0.9)}));
  }
  {
    // Lobe 5 on the great circle of an edge, outside the edge: v0 and v1 at 0.4 and 0.9 rad from it.
    const Frame f = lobe_frame(5);
    b.add("lobe_direction_in_edge_plane", "lobe-direction",
          "ZHF lobe direction 5 lies in the plane of an edge (beyond its end)",
          counter_clockwise({f.at(0.4, 0), f.at(0.9, 0), f.at(0.7, 0.6)}));
  }
  {
    // Lobe 7 on an edge's arc, inside it.
    const Frame f = lobe_frame(7);
    b.add("lobe_direction_on_edge", "lobe-direction", "ZHF lobe direction 7 lies on an edge (0.2 and 0.3 rad from its ends)",
          counter_clockwise({f.at(0.2, kPi), f.at(0.3, 0), f.at(0.4, 1.3)}));
  }
  {
    // An edge on the great circle perpendicular to lobe 3: w . u = 0 along the edge.
    const Frame f = lobe_frame(3);
    b.add("lobe_direction_is_edge_pole", "lobe-direction",
          "an edge lies on the equator of ZHF lobe direction 3 (the lobe is the edge's pole)",
          counter_clockwise({f.at(kPi / 2, 0), f.at(kPi / 2, 0.6), f.at(1.1, 0.3)}));
  }
  {
    // Lobe 9 equidistant from both ends of an edge: perpendicular to the edge's chord.
    const Frame f = lobe_frame(9);
    b.add("lobe_direction_perpendicular_to_edge", "lobe-direction",
          "ZHF lobe direction 9 is perpendicular to an edge's chord (equidistant from its ends)",
          counter_clockwise({f.at(0.6, 0.4), f.at(0.6, -0.4), f.at(1.0, 0)}));
  }
}

void add_horizon_cases(CaseBuilder& b) {
  const V up(0, 0, 1);
  b.add_clipped("horizon_crossing_vertex_1e-7_below", "horizon",
                "quad above the horizon but for one vertex 1e-7 below it (clipped: a 1e-7 edge on the horizon)",
                counter_clockwise({{0.8, 0.1, 0.6}, {0.3, 0.9, -1e-7}, {-0.4, 0.5, 0.5}, {0.1, -0.2, 0.9}}), up);
  b.add_clipped("horizon_crossing_vertex_1e-7_above", "horizon",
                "quad crossing the horizon with one vertex 1e-7 above it (clipped next to it)",
                counter_clockwise({{0.8, 0.1, 0.6}, {0.3, 0.9, 1e-7}, {-0.4, 0.5, -0.4}, {0.1, -0.2, 0.9}}), up);
  b.add_clipped("horizon_large_crossing", "horizon", "quad light straddling the horizon, half clipped",
                counter_clockwise({{-2, 1, -1}, {2, 1, -1}, {2, 1, 1}, {-2, 1, 1}}), up);
  b.add_clipped("vertex_exactly_on_horizon", "horizon", "triangle above the horizon with a vertex exactly on it",
                counter_clockwise({{0.6, 0.7, 0}, {0.1, 0.3, 0.9}, {0.7, -0.2, 0.5}}), up);
  b.add_clipped("below_horizon", "below-horizon", "quad entirely below the horizon (clipped away: zero)",
                counter_clockwise({{0.8, 0.1, -0.6}, {0.3, 0.9, -0.2}, {-0.4, 0.5, -0.5}, {0.1, -0.2, -0.9}}), up);
  b.add_clipped("below_horizon_touching", "below-horizon",
                "triangle below the horizon touching it at one vertex (clipped away: zero)",
                counter_clockwise({{0.6, 0.7, 0}, {0.1, 0.3, -0.9}, {0.7, -0.2, -0.5}}), up);
}

void add_in_plane_cases(CaseBuilder& b) {
  StabilityCase& flat = b.add("shading_point_in_light_plane", "in-plane",
                              "light polygon in a plane through the shading point (on the great circle z = 0)",
                              {{1, 0, 0}, {0.6, 0.8, 0}, {0, 1, 0}, {-0.6, 0.8, 0}}, V(0, 1, 0));
  flat.zero_area = true;
  StabilityCase& near = b.add("shading_point_1e-6_off_light_plane", "in-plane",
                              "quad light (x in +-1, y in 1..3) in the plane z = 1e-6: a 5e-7 rad wide band",
                              counter_clockwise({{-1, 1, 1e-6}, {1, 1, 1e-6}, {1, 3, 1e-6}, {-1, 3, 1e-6}}));
  near.thin_sliver = true;
}

void add_grazing_lobe_cases(CaseBuilder& b) {
  // A view direction 1e-3 rad above the horizon of the normal +z, mirrored: the lobe axis of a
  // view-dependent lobe (Phong around the reflection) at grazing incidence. The light is a tilted
  // quad crossing the horizon (clipped to it) and the lobe's own horizon x = z tan(1e-3) (the
  // clamped lobes clip again there).
  const double elevation = 1e-3;
  const V axis = float_exact(V(-std::cos(elevation), 0, std::sin(elevation)));
  const std::vector<V> light =
      counter_clockwise({{-1, -0.5, -0.2}, {-1, 0.5, -0.2}, {0.5, 0.5, 0.4}, {0.5, -0.5, 0.4}});
  const struct { const char* name; LobeShape<double> shape; int min_order; } lobes[] = {
      {"grazing_phong_8", {LobeKind::phong, 8, 0}, 9},
      {"grazing_phong_20", {LobeKind::phong, 20, 0}, 21},
      {"grazing_henyey_greenstein_0.9", {LobeKind::henyey_greenstein, 1, 0.9}, 1},
  };
  for (const auto& lobe : lobes) {
    StabilityCase& c = b.add_clipped(lobe.name, "grazing-lobe",
                                     std::string("zonal lobe ") + lobe_kind_name(lobe.shape.kind) +
                                         (lobe.shape.kind == LobeKind::phong
                                              ? " n = " + std::to_string(int(lobe.shape.exponent))
                                              : " g = 0.9") +
                                         " around the mirror of a view 1e-3 rad above the horizon",
                                     light, V(0, 0, 1));
    c.lobe = StabilityLobe{lobe.shape, axis};
    c.min_order = lobe.min_order;
  }
}

bool is_clamped_lobe(const StabilityLobe& lobe) {
  return lobe.shape.kind == LobeKind::clamped_cosine || lobe.shape.kind == LobeKind::phong;
}

// ------------------------------------------------------------------------------------------------
// The ground truth.

// Quadrature settings: a tolerance of 1e-15 of each triangle's solid angle times max |f| keeps the
// error estimate below 4e-16 of Omega on every case (the suite requires 1e-14). Tighter costs far
// more than it gains: at 1e-16 the hemispheres at order 40 ran for minutes. The depth limit is the
// accuracy study's (deeper only costs time; every estimate is checked).
constexpr long double kGroundTruthTolerance = 1e-15L;
constexpr int kGroundTruthMaxDepth = 6;

ground_truth::QuadratureResult integrate_region(const std::vector<V>& vertices, const V& apex, int value_count,
                                                const ground_truth::Integrand& f) {
  std::vector<ground_truth::Direction> long_vertices;
  for (const V& v : vertices) long_vertices.push_back(ground_truth::Direction(v));
  return ground_truth::integrate_over_polygon(long_vertices, ground_truth::Direction(apex), value_count, f,
                                              ground_truth::QuadratureOptions{kGroundTruthTolerance,
                                                                              kGroundTruthMaxDepth});
}

// ------------------------------------------------------------------------------------------------
// The C++ integrators.

template <typename Real>
std::vector<Vector3<Real>> to_real(const std::vector<V>& vertices) {
  std::vector<Vector3<Real>> result;
  for (const V& v : vertices) result.push_back(Vector3<Real>(v));
  return result;
}

// The case's polygon in Real. A clipped-away case is clipped again here, in Real.
template <typename Real>
SphericalPolygon<Real> case_polygon(const StabilityCase& c) {
  if (!c.vertices.empty()) return make_spherical_polygon<Real>(to_real<Real>(c.vertices));
  const SphericalPolygon<Real> unclipped = make_spherical_polygon<Real>(to_real<Real>(c.unclipped_vertices));
  return clip_polygon_to_hemisphere(unclipped, Vector3<Real>(*c.horizon_normal));
}

enum class Route { public_api, boundary_formulas };

template <typename Real>
StabilityIntegrator cpu_integrator(const std::string& name, IntegrationMethod method, Route route) {
  StabilityIntegrator integrator;
  integrator.name = name;
  integrator.precision = sizeof(Real) == sizeof(float) ? "float" : "double";
  integrator.max_order = sizeof(Real) == sizeof(float) ? kStabilityMaxOrderCppFloat : kStabilityMaxOrderDouble;
  integrator.evaluate = [method, route](const StabilityCase& c, int order, double* values) {
    const SphericalPolygon<Real> polygon = case_polygon<Real>(c);
    if (c.lobe) {
      if (route == Route::boundary_formulas) return false;  // no such entry point for one lobe
      const LobeShape<Real> shape{c.lobe->shape.kind, Real(c.lobe->shape.exponent), Real(c.lobe->shape.asymmetry)};
      values[0] = double(integrate_zonal_lobe_over_polygon(polygon, shape, Vector3<Real>(c.lobe->axis), order, method));
      return true;
    }
    std::vector<Real> basis(spherical_harmonic_count(order));
    if (route == Route::public_api)
      project_polygon_onto_spherical_harmonics(polygon, order, basis.data(), method);
    else
      project_polygon_by_boundary_formulas(polygon, order, basis.data(), method);
    for (size_t i = 0; i < basis.size(); ++i) values[i] = double(basis[i]);
    return true;
  };
  return integrator;
}

}  // namespace

// ------------------------------------------------------------------------------------------------

std::vector<StabilityCase> stability_cases() {
  CaseBuilder builder;
  add_tiny_cases(builder);
  add_huge_cases(builder);
  add_sliver_cases(builder);
  add_edge_cases(builder);
  add_duplicate_and_distance_cases(builder);
  add_axis_and_lobe_direction_cases(builder);
  add_horizon_cases(builder);
  add_in_plane_cases(builder);
  add_grazing_lobe_cases(builder);
  return builder.cases;
}

StabilityReference compute_stability_reference(const StabilityCase& c) {
  const auto start = std::chrono::steady_clock::now();
  StabilityReference reference;
  const long double sqrt_four_pi = std::sqrt(4 * std::numbers::pi_v<long double>);
  const int value_count = c.lobe ? (is_clamped_lobe(*c.lobe) ? 1 : kStabilityMaxOrderDouble)
                                 : spherical_harmonic_count(kStabilityMaxOrderDouble);
  reference.values.assign(value_count, 0.0L);
  if (!c.vertices.empty()) {
    ground_truth::QuadratureResult result;
    if (!c.lobe) {
      // The basis in long double: no slower here (the quadrature's accumulation dominates) and
      // free of double rounding.
      const auto basis = [](const ground_truth::Direction& u, long double* values) {
        evaluate_spherical_harmonics(kStabilityMaxOrderDouble, u, values);
      };
      result = integrate_region(c.vertices, c.fan_apex, value_count, basis);
      reference.solid_angle = double(result.values[0] * sqrt_four_pi);
    } else {
      // The axis is float-exact, hence not exactly unit: the integrators normalise it, and so must this.
      const ground_truth::Direction axis = normalize(ground_truth::Direction(c.lobe->axis));
      const auto area = integrate_region(c.vertices, c.fan_apex, 1,
                                         [](const ground_truth::Direction&, long double* values) { values[0] = 1; });
      reference.solid_angle = double(area.values[0]);
      if (is_clamped_lobe(*c.lobe)) {
        // (n + 1) / (2 pi) (axis . u)^n (or axis . u for the cosine) over the part of the region
        // in the lobe's hemisphere (clipped in double: the clip points' rounding, ~1e-16, is far
        // below the 1e-10 target).
        const SphericalPolygon<double> clipped =
            clip_polygon_to_hemisphere(make_spherical_polygon<double>(c.vertices), c.lobe->axis);
        const std::vector<V> lobe_region(clipped.vertices.begin(), clipped.vertices.begin() + clipped.size);
        const int power = c.lobe->shape.kind == LobeKind::phong ? int(c.lobe->shape.exponent) : 1;
        const long double normalisation =
            c.lobe->shape.kind == LobeKind::phong ? (power + 1) / (2 * std::numbers::pi_v<long double>) : 1.0L;
        if (!clipped.empty())
          result = integrate_region(lobe_region, centroid_direction(lobe_region), 1,
                                    [&](const ground_truth::Direction& u, long double* values) {
                                      values[0] = normalisation * std::pow(dot(axis, u), power);
                                    });
        else
          result.values.assign(1, 0.0L);
      } else {
        result = integrate_region(c.vertices, c.fan_apex, value_count,
                                  [&](const ground_truth::Direction& u, long double* values) {
                                    const long double t = dot(axis, u);
                                    long double previous = 1, current = t;
                                    values[0] = 1;
                                    values[1] = t;
                                    for (int l = 2; l < kStabilityMaxOrderDouble; ++l) {
                                      const long double next = ((2 * l - 1) * t * current - (l - 1) * previous) / l;
                                      previous = current;
                                      current = next;
                                      values[l] = current;
                                    }
                                  });
      }
      result.error_estimate = std::fmax(result.error_estimate, area.error_estimate);
      result.integrand_evaluations += area.integrand_evaluations;
    }
    reference.values = result.values;
    reference.error_estimate = double(result.error_estimate);
    reference.integrand_evaluations = result.integrand_evaluations;
  }
  if (c.zero_area) reference.solid_angle = 0;
  reference.relative_error_estimate =
      c.zero_area ? reference.error_estimate : reference.error_estimate / std::fabs(reference.solid_angle);
  reference.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return reference;
}

long double expected_lobe_value(const StabilityCase& c, const StabilityReference& reference, int order) {
  if (is_clamped_lobe(*c.lobe)) return reference.values[0];
  // A truncated lobe: sum over l < order of c_l sqrt((2l+1)/(4 pi)) S_l(axis).
  std::vector<long double> coefficients(order);
  const LobeShape<long double> shape{c.lobe->shape.kind, c.lobe->shape.exponent, c.lobe->shape.asymmetry};
  zonal_lobe_coefficients(shape, order, coefficients.data());
  long double sum = 0;
  for (int l = 0; l < order; ++l)
    sum += coefficients[l] * std::sqrt((2 * l + 1) / (4 * std::numbers::pi_v<long double>)) * reference.values[l];
  return sum;
}

std::vector<StabilityIntegrator> cpu_stability_integrators() {
  std::vector<StabilityIntegrator> integrators;
  const auto add_both = [&](const std::string& name, IntegrationMethod method, Route route) {
    integrators.push_back(cpu_integrator<double>(name, method, route));
    integrators.push_back(cpu_integrator<float>(name, method, route));
  };
  add_both("legendre", IntegrationMethod::legendre, Route::public_api);
  add_both("legendre, boundary formulas only", IntegrationMethod::legendre, Route::boundary_formulas);
  add_both("zhf, boundary formulas (unguarded)", IntegrationMethod::zonal_harmonic_factorization,
           Route::boundary_formulas);
  add_both("zhf (public route, guarded)", IntegrationMethod::zonal_harmonic_factorization, Route::public_api);
  return integrators;
}

std::vector<StabilityTarget> stability_targets(const std::vector<std::string>& glsl_legendre_names) {
  std::vector<StabilityTarget> targets;
  targets.push_back({"Legendre double <= 1e-10 for N <= 30", "legendre", "double", 30,
                     [](const StabilityCase&) { return 1e-10; }});
  const auto float_bound = [](const StabilityCase& c) { return c.thin_sliver ? 1e-2 : 1e-4; };
  const std::string float_description =
      "Legendre float <= 1e-4 for N <= 16 (slivers thinner than 1e-3 rad: <= 1e-2)";
  targets.push_back({float_description, "legendre", "float", 16, float_bound});
  for (const std::string& name : glsl_legendre_names)
    targets.push_back({float_description, name, "float", 16, float_bound});
  return targets;
}

double max_error_up_to(const std::vector<StabilityMeasurement>& series, int max_order) {
  double largest = 0;
  for (const StabilityMeasurement& m : series)
    if (m.order <= max_order) largest = std::fmax(largest, m.error);
  return largest;
}

bool any_failure_up_to(const std::vector<StabilityMeasurement>& series, int max_order) {
  for (const StabilityMeasurement& m : series)
    if (m.order <= max_order && (m.non_finite || !m.rejected.empty())) return true;
  return false;
}

bool judges_order_limits(const StabilitySuite& suite, const StabilityCaseResult& result, const std::string& precision) {
  const StabilityCase& c = *result.stability_case;
  if (c.thin_sliver || c.zero_area || c.lobe || std::fabs(result.reference.solid_angle) < 1e-3) return false;
  const int legendre = suite.index_of("legendre", precision);
  if (legendre < 0) return false;
  const auto& series = result.measurements[legendre];
  return !series.empty() && series.front().order == 1 && series.front().error <= (precision == "float" ? 1e-4 : 1e-10);
}

int StabilitySuite::index_of(const std::string& integrator_name, const std::string& precision) const {
  for (size_t i = 0; i < integrators.size(); ++i)
    if (integrators[i].name == integrator_name && integrators[i].precision == precision) return int(i);
  return -1;
}

namespace {

std::vector<StabilityMeasurement> measure(const StabilityCase& c, const StabilityReference& reference,
                                          const StabilityIntegrator& integrator) {
  std::vector<StabilityMeasurement> series;
  if (!integrator.not_run_reason.empty()) return series;
  std::vector<double> values(spherical_harmonic_count(kStabilityMaxOrderDouble));
  for (int order = c.min_order; order <= integrator.max_order; ++order) {
    StabilityMeasurement m;
    m.order = order;
    const int count = c.lobe ? 1 : spherical_harmonic_count(order);
    try {
      if (!integrator.evaluate(c, order, values.data())) return {};
    } catch (const std::exception& error) {
      m.rejected = error.what();
    }
    if (m.rejected.empty()) {
      double error = 0;
      for (int i = 0; i < count; ++i) {
        if (!std::isfinite(values[i])) m.non_finite = true;
        const long double exact = c.lobe ? expected_lobe_value(c, reference, order) : reference.values[i];
        error = std::fmax(error, double(std::fabs(values[i] - exact)));
      }
      m.error = c.zero_area ? error : error / std::fabs(reference.solid_angle);
    }
    if (m.non_finite || !m.rejected.empty() || std::isnan(m.error)) m.error = INFINITY;
    series.push_back(m);
  }
  return series;
}

}  // namespace

StabilitySuite run_stability_suite(std::vector<StabilityCase> cases, std::vector<StabilityIntegrator> integrators,
                                   const StabilitySuiteOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  StabilitySuite suite;
  if (options.case_filter)
    std::erase_if(cases, [&](const StabilityCase& c) { return !options.case_filter(c); });
  suite.cases = std::move(cases);
  suite.integrators = std::move(integrators);
  suite.results.resize(suite.cases.size());
  // The huge cases take longest: start them first.
  std::vector<int> schedule(suite.cases.size());
  for (size_t i = 0; i < schedule.size(); ++i) schedule[i] = int(i);
  std::stable_sort(schedule.begin(), schedule.end(), [&](int a, int b) {
    return (suite.cases[a].category == "huge") > (suite.cases[b].category == "huge");
  });
  std::atomic<int> next{0}, done{0};
  std::mutex progress_mutex;
  auto worker = [&]() {
    for (int k = next++; k < int(schedule.size()); k = next++) {
      const int index = schedule[k];
      const StabilityCase& c = suite.cases[index];
      StabilityCaseResult& result = suite.results[index];
      result.stability_case = &c;
      result.reference = compute_stability_reference(c);
      for (const StabilityIntegrator& integrator : suite.integrators)
        result.measurements.push_back(measure(c, result.reference, integrator));
      const int finished = ++done;
      if (options.show_progress) {
        std::lock_guard<std::mutex> lock(progress_mutex);
        std::fprintf(stderr, "stability suite: %d / %zu cases (%s: reference %.1f s, %lld evaluations)\n", finished,
                     suite.cases.size(), c.name.c_str(), result.reference.seconds,
                     result.reference.integrand_evaluations);
      }
    }
  };
  const int thread_count =
      options.threads > 0 ? options.threads : std::max(1, int(std::thread::hardware_concurrency()));
  std::vector<std::thread> threads;
  for (int t = 0; t < thread_count; ++t) threads.emplace_back(worker);
  for (auto& thread : threads) thread.join();
  suite.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return suite;
}

}  // namespace shclip::testing
