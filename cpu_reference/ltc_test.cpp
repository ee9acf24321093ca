// Tests of the LTC baseline (ltc.h). Built twice:
//  - ltc_test (label unit): the grid, the form factor and the transformed-cosine integral against
//    the ground truth, sidedness and the F0 weighting, the committed table, its lookup, and the
//    loader's errors;
//  - ltc_accuracy_test (label accuracy, SHCLIP_LTC_ACCURACY_SUITE): LTC against the true GGX
//    integrated over polygon lights by the ground truth, per roughness band.
#include "shclip/ltc.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "shclip/errors.h"
#include "shclip/ggx_brdf.h"
#include "shclip/ground_truth.h"
#include "shclip/horizon_clipping.h"
#include "shclip/spherical_polygon.h"
#include "testing/random_polygons.h"

namespace shclip {
namespace {

using Long = long double;
constexpr double kPi = std::numbers::pi;

const LtcTable& committed_table() {
  static const LtcTable table = load_ltc_table(SHCLIP_LTC_TABLE_PATH);
  return table;
}

// The integrals of the value_count values of f over the part of the polygon with plane . l >= 0,
// by the ground truth (long double). The polygon lies in the open hemisphere around `apex` (so
// does its clipped part).
ground_truth::QuadratureResult ground_truth_over_clipped_polygon(const std::vector<Vector3<double>>& vertices,
                                                                 const Vector3<double>& apex,
                                                                 const Vector3<double>& plane,
                                                                 const ground_truth::Integrand& f, Long tolerance,
                                                                 int value_count = 1) {
  const SphericalPolygon<double> clipped =
      clip_polygon_to_hemisphere(make_spherical_polygon<double>(vertices), plane);
  if (clipped.empty()) return {std::vector<Long>(value_count, 0), 0, 0};
  std::vector<ground_truth::Direction> directions;
  ground_truth::Direction centroid;
  for (int k = 0; k < clipped.size; ++k) {
    directions.push_back(normalize(ground_truth::Direction(clipped[k])));
    centroid += directions.back();
  }
  // The fan apex: the clipped vertices' centroid when every vertex is on its side (then the fan
  // triangles barely overlap; from a far apex they would cancel, and the quadrature's error with
  // them), else the polygon's own pole.
  ground_truth::Direction fan_apex = normalize(centroid);
  for (const ground_truth::Direction& v : directions)
    if (!(dot(v, fan_apex) > 0)) fan_apex = ground_truth::Direction(apex);
  ground_truth::QuadratureOptions options;
  options.relative_tolerance = tolerance;
  return ground_truth::integrate_over_polygon(directions, fan_apex, value_count, f, options);
}

// Random polygons in an open hemisphere (no crowns), any orientation.
std::vector<testing::TestPolygon> random_hemisphere_polygons(int count, std::uint64_t seed) {
  testing::SplitMix64 random(seed);
  std::vector<testing::TestPolygon> polygons;
  while (static_cast<int>(polygons.size()) < count) {
    testing::TestPolygon polygon = testing::random_test_polygon(random, false);
    if (polygon.kind != "crown") polygons.push_back(polygon);
  }
  return polygons;
}

#ifndef SHCLIP_LTC_ACCURACY_SUITE

TEST(Ltc, GridCoordinates) {
  EXPECT_EQ(ltc_grid_roughness(0), 0.0);
  EXPECT_EQ(ltc_grid_roughness(63), 1.0);
  EXPECT_DOUBLE_EQ(ltc_grid_roughness(21), 1.0 / 3);
  EXPECT_EQ(ltc_grid_alpha(0), kLtcMinimumAlpha);
  EXPECT_EQ(ltc_grid_alpha(1), kLtcMinimumAlpha);  // (1/63)^2 = 2.5e-4 is below the floor
  EXPECT_DOUBLE_EQ(ltc_grid_alpha(2), 4.0 / (63 * 63));
  EXPECT_EQ(ltc_grid_alpha(63), 1.0);
  EXPECT_EQ(ltc_grid_cos_theta_view(0), 1.0);
  EXPECT_DOUBLE_EQ(ltc_grid_cos_theta_view(21), 1 - 1.0 / 9);
  EXPECT_EQ(ltc_grid_cos_theta_view(63), kLtcMinimumCosThetaView);
  EXPECT_THROW(ltc_grid_roughness(64), InvalidInput);
  EXPECT_THROW(ltc_grid_cos_theta_view(-1), InvalidInput);
}

// The edge formula against the ground truth of max(0, z) / pi over the polygon.
TEST(Ltc, FormFactorMatchesTheGroundTruth) {
  double worst = 0;
  for (const testing::TestPolygon& polygon : random_hemisphere_polygons(300, 101)) {
    const SphericalPolygon<double> p = make_spherical_polygon<double>(polygon.vertices);
    const double form_factor = polygon_clamped_cosine_form_factor(p);
    const ground_truth::QuadratureResult truth = ground_truth_over_clipped_polygon(
        polygon.vertices, polygon.fan_apex, {0, 0, 1},
        [](const ground_truth::Direction& l, Long* v) { v[0] = l.z / std::numbers::pi_v<long double>; }, 1e-16L);
    worst = std::fmax(worst, std::fabs(form_factor - static_cast<double>(truth.values[0])));
    EXPECT_NEAR(polygon_clamped_cosine_form_factor(reversed(p)), -form_factor, 1e-15);
    // Vertices are directions: scaling one changes nothing beyond rounding.
    std::vector<Vector3<double>> scaled = polygon.vertices;
    scaled[0] = scaled[0] * 3.0;
    EXPECT_NEAR(polygon_clamped_cosine_form_factor(make_spherical_polygon<double>(scaled)), form_factor, 1e-15);
    // Float: rounding of the float path.
    std::vector<Vector3<float>> float_vertices;
    for (const Vector3<double>& v : polygon.vertices) float_vertices.push_back(Vector3<float>(v));
    const float float_value = polygon_clamped_cosine_form_factor(make_spherical_polygon<float>(float_vertices));
    EXPECT_NEAR(float_value, form_factor, 2e-6);
  }
  std::printf("form factor: largest error against the ground truth %.2e\n", worst);
  EXPECT_LT(worst, 1e-15);
}

// The four octants of the upper hemisphere: (1/pi) integral of z over each is 1/4.
TEST(Ltc, FormFactorOfAnOctantIsAQuarter) {
  const Vector3<double> axes[4] = {{1, 0, 0}, {0, 1, 0}, {-1, 0, 0}, {0, -1, 0}};
  for (int q = 0; q < 4; ++q) {
    const std::vector<Vector3<double>> octant = {axes[q], {0, 0, 1}, axes[(q + 1) % 4]};
    EXPECT_NEAR(polygon_clamped_cosine_form_factor(make_spherical_polygon<double>(octant)), 0.25, 1e-16);
    const std::vector<Vector3<double>> below = {axes[q], {0, 0, -1}, axes[(q + 1) % 4]};
    EXPECT_EQ(polygon_clamped_cosine_form_factor(make_spherical_polygon<double>(below)), 0.0);
  }
}

// D(l) = max(0, (M^-1 l)_z) det M^-1 / (pi |M^-1 l|^4), written here from the definition of an LTC
// (Heitz et al. 2016): the clamped cosine at M^-1 l / |M^-1 l| times the Jacobian det M^-1 / |M^-1 l|^3.
Long ltc_density(const LtcCoefficients<double>& c, const ground_truth::Direction& l) {
  const ground_truth::Direction w(c.m00 * l.x + c.m02 * l.z, c.m11 * l.y, c.m20 * l.x + l.z);
  const Long length_squared = dot(w, w);
  const Long determinant = Long(c.m11) * (Long(c.m00) - Long(c.m02) * c.m20);
  return std::fmax(w.z, Long(0)) * determinant / (std::numbers::pi_v<long double> * length_squared * length_squared);
}

TEST(Ltc, TransformedCosineIntegralMatchesTheGroundTruth) {
  testing::SplitMix64 random(102);
  double worst = 0;
  for (const testing::TestPolygon& polygon : random_hemisphere_polygons(200, 103)) {
    // A cell of moderate roughness (alpha >= 0.05: the ground truth resolves its peak quickly).
    const LtcTableCell& cell = committed_table().cell(random.integer(14, 63), random.integer(0, 63));
    const LtcCoefficients<double>& c = cell.coefficients;
    const double value = integrate_ltc_distribution_over_polygon(make_spherical_polygon<double>(polygon.vertices), c);
    // D vanishes below the plane (M^-1 l)_z = 0, i.e. (m20, 0, 1) . l = 0: clip to it.
    const ground_truth::QuadratureResult truth = ground_truth_over_clipped_polygon(
        polygon.vertices, polygon.fan_apex, {c.m20, 0, 1},
        [&c](const ground_truth::Direction& l, Long* v) { v[0] = ltc_density(c, l); }, 1e-14L);
    const double error = std::fabs(value - static_cast<double>(truth.values[0]));
    worst = std::fmax(worst, error);
    EXPECT_LT(error, 1e-14) << "cell (" << cell.roughness_index << ", " << cell.view_index << "), ground truth "
                            << static_cast<double>(truth.values[0]) << " +- " << static_cast<double>(truth.error_estimate);
  }
  std::printf("LTC distribution over polygons: largest error against the ground truth %.2e\n", worst);
}

// The eight octants tile the sphere, so their LTC integrals sum to 1 for every cell (D is a
// distribution), and the identity matrix gives the clamped cosine itself.
TEST(Ltc, TransformedCosineIsADistribution) {
  const Vector3<double> axes[4] = {{1, 0, 0}, {0, 1, 0}, {-1, 0, 0}, {0, -1, 0}};
  double worst = 0;
  for (const LtcTableCell& cell : committed_table().cells()) {
    double sum = 0;
    for (int q = 0; q < 4; ++q)
      for (const double pole : {1.0, -1.0}) {
        std::vector<Vector3<double>> octant = {axes[q], {0, 0, pole}, axes[(q + 1) % 4]};
        if (pole < 0) std::reverse(octant.begin(), octant.end());
        sum += integrate_ltc_distribution_over_polygon(make_spherical_polygon<double>(octant), cell.coefficients);
      }
    worst = std::fmax(worst, std::fabs(sum - 1));
  }
  EXPECT_LT(worst, 1e-13);
  for (const testing::TestPolygon& polygon : random_hemisphere_polygons(50, 104)) {
    const SphericalPolygon<double> p = make_spherical_polygon<double>(polygon.vertices);
    EXPECT_EQ(integrate_ltc_distribution_over_polygon(p, LtcCoefficients<double>{}),
              polygon_clamped_cosine_form_factor(p));
  }
}

TEST(Ltc, SidednessAndFresnelWeighting) {
  const LtcCoefficients<double>& c = committed_table().cell(40, 30).coefficients;
  int front_faces = 0, back_faces = 0;
  for (const testing::TestPolygon& polygon : random_hemisphere_polygons(100, 105)) {
    const SphericalPolygon<double> p = make_spherical_polygon<double>(polygon.vertices);
    const double distribution = integrate_ltc_distribution_over_polygon(p, c);
    const double albedo = 0.3 * (c.magnitude - c.fresnel) + c.fresnel;
    const double one_sided = integrate_ltc_over_polygon(p, c, 0.3, LightSidedness::one_sided);
    const double two_sided = integrate_ltc_over_polygon(p, c, 0.3, LightSidedness::two_sided);
    if (distribution >= 0) {
      ++front_faces;
      EXPECT_EQ(one_sided, albedo * distribution);
    } else {
      ++back_faces;
      EXPECT_EQ(one_sided, 0.0);
    }
    EXPECT_EQ(two_sided, albedo * std::fabs(distribution));
    EXPECT_NEAR(integrate_ltc_over_polygon(reversed(p), c, 0.3, LightSidedness::two_sided), two_sided, 1e-15);
    // Diffuse (exact Lambert) + specular (LTC) per channel.
    const GgxMaterial<double> material = ggx_material_from_metallic_roughness(Vector3<double>(0.9, 0.5, 0.1), 0.4, 0.7);
    const Vector3<double> rgb = integrate_brdf_over_polygon_with_ltc(p, c, material, LightSidedness::two_sided);
    const double form_factor = std::fabs(polygon_clamped_cosine_form_factor(p));
    for (int k = 0; k < 3; ++k) {
      const double expected = material.diffuse_albedo[k] * form_factor +
                              integrate_ltc_over_polygon(p, c, material.f0[k], LightSidedness::two_sided);
      EXPECT_NEAR(rgb[k], expected, 1e-15);
    }
  }
  EXPECT_GT(front_faces, 10);
  EXPECT_GT(back_faces, 10);
}

TEST(Ltc, InvalidCoefficientsThrow) {
  const std::vector<Vector3<double>> triangle = {{0.1, 0, 1}, {0, 0.1, 1}, {-0.1, -0.1, 1}};
  const SphericalPolygon<double> p = make_spherical_polygon<double>(triangle);
  LtcCoefficients<double> c;
  c.m02 = std::nan("");
  EXPECT_THROW(integrate_ltc_distribution_over_polygon(p, c), InvalidInput);
  c = {};
  c.m02 = 2;
  c.m20 = 1;  // det = m11 (m00 - m02 m20) = -1
  try {
    integrate_ltc_over_polygon(p, c, 0.04, LightSidedness::one_sided);
    FAIL() << "no exception";
  } catch (const InvalidInput& error) {
    EXPECT_NE(std::string(error.what()).find("determinant"), std::string::npos) << error.what();
  }
  EXPECT_THROW(integrate_ltc_over_polygon(p, LtcCoefficients<double>{}, std::nan(""), LightSidedness::one_sided),
               InvalidInput);
}

TEST(Ltc, CommittedTableLoadsAndLooksUpBilinearly) {
  const LtcTable& table = committed_table();
  ASSERT_EQ(table.cells().size(), 64u * 64u);
  for (int j = 0; j < 64; j += 9) {
    for (int i = 0; i < 64; i += 7) {
      const LtcTableCell& cell = table.cell(j, i);
      EXPECT_EQ(cell.roughness_index, j);
      EXPECT_EQ(cell.view_index, i);
      // At a node: the cell itself (up to the rounding of the node's coordinates).
      const LtcCoefficients<double> node = table.lookup(cell.roughness, cell.cos_theta_view);
      if (i < 63) {  // the last view node sits at the cos floor, which the lookup clamps to 0
        EXPECT_NEAR(node.m00, cell.coefficients.m00, 1e-9 * std::fabs(cell.coefficients.m00));
        EXPECT_NEAR(node.magnitude, cell.coefficients.magnitude, 1e-9);
      }
      if (j < 63 && i < 63) {
        // Half-way in both coordinates: the average of the four cells.
        const double roughness = (j + 0.5) / 63, s = (i + 0.5) / 63;
        const LtcCoefficients<double> middle = table.lookup(roughness, 1 - s * s);
        const double average = 0.25 * (cell.coefficients.m02 + table.cell(j + 1, i).coefficients.m02 +
                                       table.cell(j, i + 1).coefficients.m02 +
                                       table.cell(j + 1, i + 1).coefficients.m02);
        EXPECT_NEAR(middle.m02, average, 1e-9 * (1 + std::fabs(average)));
      }
    }
  }
  // Clamped outside the grid; float lookups are the double ones rounded.
  const LtcCoefficients<double> far = table.lookup(2.0, -0.5);
  EXPECT_EQ(far.m11, table.cell(63, 63).coefficients.m11);
  EXPECT_EQ(table.lookup(0.37f, 0.61f).m00, static_cast<float>(table.lookup(double(0.37f), double(0.61f)).m00));
  EXPECT_THROW(table.lookup(std::nan(""), 0.5), InvalidInput);
  // Physical sanity of the fitted part: albedo with F = 1 at most 1, the Fresnel part below it.
  for (const LtcTableCell& cell : table.cells()) {
    EXPECT_LE(cell.coefficients.magnitude, 1.0);
    EXPECT_LE(cell.coefficients.fresnel, cell.coefficients.magnitude);
  }
}

std::string temporary_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("shclip_ltc_test_" + name)).string();
}

std::vector<std::string> committed_lines() {
  std::ifstream file(SHCLIP_LTC_TABLE_PATH);
  std::vector<std::string> lines;
  for (std::string line; std::getline(file, line);) lines.push_back(line);
  return lines;
}

// The index of the first cell line (after the comments and the header).
std::size_t first_cell_line(const std::vector<std::string>& lines) {
  std::size_t k = 0;
  while (k < lines.size() && (lines[k].empty() || lines[k][0] == '#')) ++k;
  return k + 1;
}

std::string write_lines(const std::string& name, const std::vector<std::string>& lines) {
  const std::string path = temporary_path(name);
  std::ofstream file(path);
  for (const std::string& line : lines) file << line << '\n';
  return path;
}

// The message of the InvalidInput that loading `path` throws ("" if none).
std::string load_error(const std::string& path) {
  try {
    load_ltc_table(path);
  } catch (const InvalidInput& error) {
    return error.what();
  }
  return "";
}

TEST(Ltc, WriteAndLoadRoundTrip) {
  const std::string path = temporary_path("round_trip.csv");
  write_ltc_table(path, committed_table(), "a comment\nover two lines");
  const LtcTable reloaded = load_ltc_table(path);
  for (std::size_t k = 0; k < reloaded.cells().size(); ++k) {
    const LtcTableCell &a = reloaded.cells()[k], &b = committed_table().cells()[k];
    EXPECT_EQ(a.coefficients.m00, b.coefficients.m00);
    EXPECT_EQ(a.coefficients.m20, b.coefficients.m20);
    EXPECT_EQ(a.coefficients.fresnel, b.coefficients.fresnel);
    EXPECT_EQ(a.l1_error, b.l1_error);
  }
  std::filesystem::remove(path);
}

TEST(Ltc, LoaderRejectsMissingAndMalformedFiles) {
  const std::string missing = temporary_path("does_not_exist.csv");
  EXPECT_NE(load_error(missing).find("cannot open the LTC table file '" + missing + "'"), std::string::npos);

  const std::vector<std::string> lines = committed_lines();
  const std::size_t first = first_cell_line(lines);
  ASSERT_GT(lines.size(), first + 100);
  struct Case {
    std::string name, expected;
    std::vector<std::string> lines;
  };
  std::vector<Case> cases;
  auto with = [&](std::size_t line, const std::string& text) {
    std::vector<std::string> edited = lines;
    edited[line] = text;
    return edited;
  };
  auto field_replaced = [&](std::size_t line, int field, const std::string& text) {
    std::vector<std::string> fields;
    std::stringstream stream(lines[line]);
    for (std::string f; std::getline(stream, f, ',');) fields.push_back(f);
    fields[field] = text;
    std::string joined;
    for (std::size_t k = 0; k < fields.size(); ++k) {
      if (k > 0) joined += ',';
      joined += fields[k];
    }
    return with(line, joined);
  };
  const std::string line_name = "line " + std::to_string(first + 6);  // 1-based line of lines[first + 5]
  cases.push_back({"header", "expected the column header", with(first - 1, "a,b,c")});
  cases.push_back({"not_a_number", line_name + ", column 7 (m00): 'abc' is not a number",
                   field_replaced(first + 5, 6, "abc")});
  cases.push_back({"empty_field", line_name + ", column 11 (magnitude): '' is not a number",
                   field_replaced(first + 5, 10, "")});
  cases.push_back({"field_count", line_name + ": expected 14 comma-separated fields", with(first + 5, "1,2,3")});
  cases.push_back({"index", "an index must be an integer", field_replaced(first + 5, 0, "2.5")});
  cases.push_back({"determinant", "positive determinant", field_replaced(first + 5, 8, "-1")});
  cases.push_back({"magnitude", "the magnitude must lie in (0, 1]", field_replaced(first + 5, 10, "1.5")});
  cases.push_back({"grid", "grid coordinates", field_replaced(first + 5, 5, "0.123")});
  std::vector<std::string> truncated(lines.begin(), lines.end() - 1);
  cases.push_back({"truncated", "needs 4096 cells, got 4095", truncated});
  std::vector<std::string> duplicated = lines;
  duplicated[first + 1] = duplicated[first];
  cases.push_back({"duplicate", "appears twice", duplicated});
  cases.push_back({"empty", "no column header", {"# only a comment"}});
  for (const Case& test_case : cases) {
    const std::string path = write_lines(test_case.name + ".csv", test_case.lines);
    const std::string message = load_error(path);
    EXPECT_NE(message.find(test_case.expected), std::string::npos) << test_case.name << ": '" << message << "'";
    EXPECT_NE(message.find(path), std::string::npos) << test_case.name << ": " << message;
    std::filesystem::remove(path);
  }
}

#else  // SHCLIP_LTC_ACCURACY_SUITE

// A planar rectangular light seen from the shading point, in the shading frame: centre at
// distance 1 in a random direction of elevation [-0.3, 1.45] rad (some lights cross the
// horizon), half-sizes in [0.05, 0.8], facing the shading point within 60 degrees, counter-
// clockwise seen from it (its front).
struct PolygonLight {
  std::vector<Vector3<double>> vertices;
  Vector3<double> centre;
};

PolygonLight random_polygon_light(testing::SplitMix64& random) {
  const double elevation = random.uniform(-0.3, 1.45), azimuth = random.uniform(0, 2 * kPi);
  const Vector3<double> centre(std::cos(elevation) * std::cos(azimuth), std::cos(elevation) * std::sin(azimuth),
                               std::sin(elevation));
  // The light's normal: towards the shading point, tilted.
  const Vector3<double> tilt = testing::random_unit_vector(random) * random.uniform(0, 0.85);
  const Vector3<double> facing = normalize(-centre + tilt);
  const Vector3<double> helper = std::fabs(facing.x) < 0.6 ? Vector3<double>(1, 0, 0) : Vector3<double>(0, 1, 0);
  const Vector3<double> e1 = normalize(cross(helper, facing)), e2 = cross(facing, e1);
  const double width = random.uniform(0.05, 0.8), height = random.uniform(0.05, 0.8);
  PolygonLight light;
  light.centre = centre;
  for (const auto& [u, v] : std::vector<std::pair<double, double>>{{-1, -1}, {1, -1}, {1, 1}, {-1, 1}})
    light.vertices.push_back(centre + e1 * (u * width) + e2 * (v * height));
  // Counter-clockwise seen from the shading point: det[v0, v1, v2] < 0.
  if (determinant(light.vertices[0], light.vertices[1], light.vertices[2]) > 0)
    std::reverse(light.vertices.begin(), light.vertices.end());
  return light;
}

struct BandResult {
  double worst_own = 0, mean_own = 0, worst_dielectric = 0, median_relative = 0, ground_truth_error = 0;
  int cases = 0;
};

// LTC against the true GGX over polygon lights (its own target: the lobe with F = 1, F0 = 1, and
// the dielectric F0 = 0.04, where the Fresnel factor is also approximated). Error of a case:
// |LTC - truth| / (the lobe's directional albedo): the share of the lobe's energy that is wrong.
BandResult measure_band(double lowest_roughness, double highest_roughness, int cases, std::uint64_t seed) {
  testing::SplitMix64 random(seed);
  BandResult band;
  std::vector<double> relative;
  for (int k = 0; k < cases; ++k) {
    const double roughness = random.uniform(lowest_roughness, highest_roughness);
    const double alpha = roughness * roughness;
    const double cos_theta_view = random.uniform(0.05, 1.0);
    const Vector3<double> view(std::sqrt(1 - cos_theta_view * cos_theta_view), 0, cos_theta_view);
    PolygonLight light = random_polygon_light(random);
    while (!(light.centre.z > -0.2 && !clip_polygon_to_hemisphere(make_spherical_polygon<double>(light.vertices),
                                                                  Vector3<double>(0, 0, 1)).empty()))
      light = random_polygon_light(random);
    const LtcCoefficients<double> c = committed_table().lookup(roughness, cos_theta_view);
    const SphericalPolygon<double> polygon = make_spherical_polygon<double>(light.vertices);
    const ground_truth::Direction o(view);
    // The true integrals of f_spec cos_i with F0 = 1 and F0 = 0.04.
    const ground_truth::QuadratureResult truth = ground_truth_over_clipped_polygon(
        light.vertices, light.centre, {0, 0, 1},
        [&](const ground_truth::Direction& l, Long* v) {
          const GgxSpecularParts<Long> parts = ggx_cosine_weighted_specular_parts(Long(alpha), o, l);
          v[0] = parts.f0_part + parts.constant_part;
          v[1] = Long(0.04) * parts.f0_part + parts.constant_part;
        },
        1e-10L, 2);
    const double own = integrate_ltc_over_polygon(polygon, c, 1.0, LightSidedness::one_sided);
    const double dielectric = integrate_ltc_over_polygon(polygon, c, 0.04, LightSidedness::one_sided);
    const double own_error = std::fabs(own - static_cast<double>(truth.values[0])) / c.magnitude;
    const double dielectric_albedo = 0.04 * (c.magnitude - c.fresnel) + c.fresnel;
    const double dielectric_error = std::fabs(dielectric - static_cast<double>(truth.values[1])) / dielectric_albedo;
    band.worst_own = std::fmax(band.worst_own, own_error);
    band.mean_own += own_error / cases;
    band.worst_dielectric = std::fmax(band.worst_dielectric, dielectric_error);
    band.ground_truth_error = std::fmax(band.ground_truth_error, static_cast<double>(truth.error_estimate));
    if (truth.values[0] > 0.1 * c.magnitude)
      relative.push_back(std::fabs(own - static_cast<double>(truth.values[0])) / static_cast<double>(truth.values[0]));
  }
  band.cases = cases;
  if (!relative.empty()) {
    std::sort(relative.begin(), relative.end());
    band.median_relative = relative[relative.size() / 2];
  }
  return band;
}

// The bounds are the figures this test measured (printed; rounded up by under 10%): LTC is an
// approximation, and these are its errors, not targets. The ground truth's own error estimate
// (its worst case per band) is bounded too: below roughness 0.1 the lobe's peak limits it to
// ~1e-3 of the albedo, so that band's largest LTC error (1.3e-2) is resolved but not its mean.
TEST(LtcAccuracy, AgainstTheGroundTruthPerRoughnessBand) {
  struct Band {
    double low, high;
    double worst_own_bound, mean_own_bound, worst_dielectric_bound, ground_truth_bound;
  };
  const Band bands[] = {
      {0.05, 0.1, 0.014, 1.3e-4, 0.029, 1e-3},
      {0.1, 0.3, 0.14, 0.0021, 0.25, 1e-4},
      {0.3, 0.5, 0.13, 0.0085, 0.32, 1e-5},
      {0.5, 0.7, 0.095, 0.0076, 0.30, 1e-6},
      {0.7, 1.0, 0.042, 0.0030, 0.28, 1e-8},
  };
  std::printf("LTC (committed table, bilinear lookup) against the ground truth: 1000 quad lights per band, "
              "cos theta_v in [0.05, 1]\n"
              "error = |LTC - truth| / directional albedo; relative = |LTC - truth| / truth where truth > 10%% of it\n"
              "| roughness | cases | max error, F0 = 1 | mean error, F0 = 1 | max error, F0 = 0.04 | median relative, "
              "F0 = 1 | ground-truth error |\n|---|---:|---:|---:|---:|---:|---:|\n");
  std::uint64_t seed = 2026;
  for (const Band& band : bands) {
    const BandResult result = measure_band(band.low, band.high, 1000, seed++);
    std::printf("| %.2f-%.2f | %d | %.3g | %.3g | %.3g | %.3g | %.1e |\n", band.low, band.high, result.cases,
                result.worst_own, result.mean_own, result.worst_dielectric, result.median_relative,
                result.ground_truth_error);
    EXPECT_LE(result.worst_own, band.worst_own_bound) << band.low;
    EXPECT_LE(result.mean_own, band.mean_own_bound) << band.low;
    EXPECT_LE(result.worst_dielectric, band.worst_dielectric_bound) << band.low;
    EXPECT_LT(result.ground_truth_error, band.ground_truth_bound) << band.low;
  }
}

#endif  // SHCLIP_LTC_ACCURACY_SUITE

}  // namespace
}  // namespace shclip
