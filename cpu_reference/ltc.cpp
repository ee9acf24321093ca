// The LTC baseline: table grid, table file, lookup and polygon integration (ltc.h).
#include "shclip/ltc.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <numbers>
#include <sstream>
#include <string>
#include <string_view>

#include "shclip/errors.h"
#include "shclip/horizon_clipping.h"

namespace shclip {

namespace {

constexpr int kLastIndex = kLtcTableSize - 1;

void check_grid_index(int index, const char* name) {
  if (index < 0 || index > kLastIndex)
    throw InvalidInput(std::string("the LTC ") + name + " index must lie in 0.." + std::to_string(kLastIndex) +
                       ", got " + std::to_string(index));
}

std::string format_number(double value) {
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.17g", value);
  return buffer;
}

template <typename Real>
bool all_finite(const LtcCoefficients<Real>& c) {
  return std::isfinite(c.m00) && std::isfinite(c.m02) && std::isfinite(c.m11) && std::isfinite(c.m20) &&
         std::isfinite(c.magnitude) && std::isfinite(c.fresnel);
}

// The number of columns of the file and their names (the header line is these, comma-separated).
constexpr const char* kColumns[] = {"roughness_index", "view_index", "roughness", "alpha",
                                    "view_coordinate", "cos_theta_view", "m00", "m02", "m11", "m20",
                                    "magnitude", "fresnel", "l3_error", "l1_error"};
constexpr int kColumnCount = sizeof kColumns / sizeof kColumns[0];

std::string column_header() {
  std::string header;
  for (int k = 0; k < kColumnCount; ++k) {
    if (k > 0) header += ',';
    header += kColumns[k];
  }
  return header;
}

bool nearly_equal(double a, double b) { return std::fabs(a - b) <= 1e-12 * std::fmax(1.0, std::fabs(b)); }

std::string cell_name(const LtcTableCell& cell) {
  return "LTC table cell (roughness " + std::to_string(cell.roughness_index) + ", view " +
         std::to_string(cell.view_index) + ")";
}

void validate_cell(const LtcTableCell& cell) {
  const std::string name = cell_name(cell);
  if (!nearly_equal(cell.roughness, ltc_grid_roughness(cell.roughness_index)) ||
      !nearly_equal(cell.alpha, ltc_grid_alpha(cell.roughness_index)) ||
      !nearly_equal(cell.view_coordinate, ltc_grid_view_coordinate(cell.view_index)) ||
      !nearly_equal(cell.cos_theta_view, ltc_grid_cos_theta_view(cell.view_index)))
    throw InvalidInput(name + ": its grid coordinates are not those of the 64 x 64 grid of ltc.h");
  try {
    validate_ltc_coefficients(cell.coefficients);
  } catch (const InvalidInput& error) {
    throw InvalidInput(name + ": " + error.what());
  }
  const LtcCoefficients<double>& c = cell.coefficients;
  if (!(c.magnitude > 0 && c.magnitude <= 1))
    throw InvalidInput(name + ": the magnitude must lie in (0, 1], got " + format_number(c.magnitude));
  if (!(c.fresnel >= 0 && c.fresnel <= c.magnitude))
    throw InvalidInput(name + ": the Fresnel part must lie in [0, magnitude], got " + format_number(c.fresnel));
  if (!(cell.l3_error >= 0) || !(cell.l1_error >= 0) || !std::isfinite(cell.l3_error) ||
      !std::isfinite(cell.l1_error))
    throw InvalidInput(name + ": the fit errors must be finite and >= 0");
}

template <typename Real>
LtcCoefficients<Real> to_real(const LtcCoefficients<double>& c) {
  return {Real(c.m00), Real(c.m02), Real(c.m11), Real(c.m20), Real(c.magnitude), Real(c.fresnel)};
}

// Keeps, zeroes or flips a signed integral of a positive lobe by the light's sidedness (ltc.h).
template <typename Real>
Real apply_sidedness_to_signed_integral(Real signed_integral, LightSidedness sidedness) {
  if (signed_integral >= 0) return signed_integral;
  return sidedness == LightSidedness::one_sided ? Real(0) : -signed_integral;
}

}  // namespace

double ltc_grid_roughness(int roughness_index) {
  check_grid_index(roughness_index, "roughness");
  return static_cast<double>(roughness_index) / kLastIndex;
}

double ltc_grid_alpha(int roughness_index) {
  const double roughness = ltc_grid_roughness(roughness_index);
  return std::fmax(roughness * roughness, kLtcMinimumAlpha);
}

double ltc_grid_view_coordinate(int view_index) {
  check_grid_index(view_index, "view");
  return static_cast<double>(view_index) / kLastIndex;
}

double ltc_grid_cos_theta_view(int view_index) {
  const double s = ltc_grid_view_coordinate(view_index);
  return std::fmax(1 - s * s, kLtcMinimumCosThetaView);
}

template <typename Real>
void validate_ltc_coefficients(const LtcCoefficients<Real>& c) {
  if (!all_finite(c)) throw InvalidInput("an LTC coefficient is not finite");
  const Real determinant = c.m11 * (c.m00 - c.m02 * c.m20);
  if (!(determinant > 0))
    throw InvalidInput("the LTC inverse matrix must have a positive determinant m11 (m00 - m02 m20), got " +
                       format_number(static_cast<double>(determinant)));
}

LtcTable::LtcTable(std::vector<LtcTableCell> cells) {
  if (static_cast<int>(cells.size()) != kLtcTableSize * kLtcTableSize)
    throw InvalidInput("an LTC table needs " + std::to_string(kLtcTableSize * kLtcTableSize) + " cells, got " +
                       std::to_string(cells.size()));
  cells_.resize(cells.size());
  std::vector<bool> seen(cells.size(), false);
  for (const LtcTableCell& cell : cells) {
    check_grid_index(cell.roughness_index, "roughness");
    check_grid_index(cell.view_index, "view");
    const int index = cell.roughness_index * kLtcTableSize + cell.view_index;
    if (seen[index]) throw InvalidInput(cell_name(cell) + " appears twice");
    seen[index] = true;
    validate_cell(cell);
    cells_[index] = cell;
  }
}

const LtcTableCell& LtcTable::cell(int roughness_index, int view_index) const {
  check_grid_index(roughness_index, "roughness");
  check_grid_index(view_index, "view");
  return cells_[roughness_index * kLtcTableSize + view_index];
}

template <typename Real>
LtcCoefficients<Real> LtcTable::lookup(Real roughness, Real cos_theta_view) const {
  if (std::isnan(roughness) || std::isnan(cos_theta_view))
    throw InvalidInput("an LTC table lookup needs a roughness and a cos theta_view that are not NaN");
  // Continuous grid coordinates in cells, in double whatever Real is.
  const double x = std::clamp(static_cast<double>(roughness), 0.0, 1.0) * kLastIndex;
  const double cos_clamped = std::clamp(static_cast<double>(cos_theta_view), 0.0, 1.0);
  const double y = std::sqrt(1 - cos_clamped) * kLastIndex;
  const int j = std::min(static_cast<int>(x), kLastIndex - 1), i = std::min(static_cast<int>(y), kLastIndex - 1);
  const double tx = x - j, ty = y - i;
  const LtcCoefficients<double>& c00 = cell(j, i).coefficients;
  const LtcCoefficients<double>& c01 = cell(j, i + 1).coefficients;
  const LtcCoefficients<double>& c10 = cell(j + 1, i).coefficients;
  const LtcCoefficients<double>& c11 = cell(j + 1, i + 1).coefficients;
  auto mix = [&](double LtcCoefficients<double>::*field) {
    return (1 - tx) * ((1 - ty) * c00.*field + ty * c01.*field) + tx * ((1 - ty) * c10.*field + ty * c11.*field);
  };
  LtcCoefficients<double> result;
  result.m00 = mix(&LtcCoefficients<double>::m00);
  result.m02 = mix(&LtcCoefficients<double>::m02);
  result.m11 = mix(&LtcCoefficients<double>::m11);
  result.m20 = mix(&LtcCoefficients<double>::m20);
  result.magnitude = mix(&LtcCoefficients<double>::magnitude);
  result.fresnel = mix(&LtcCoefficients<double>::fresnel);
  return to_real<Real>(result);
}

const char* ltc_table_column_header() {
  static const std::string header = column_header();
  return header.c_str();
}

LtcTable load_ltc_table(const std::string& path) {
  std::ifstream file(path);
  if (!file) throw InvalidInput("cannot open the LTC table file '" + path + "'");
  std::vector<LtcTableCell> cells;
  std::string line;
  int line_number = 0;
  bool header_seen = false;
  while (std::getline(file, line)) {
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    const std::string where = "LTC table '" + path + "', line " + std::to_string(line_number);
    if (!header_seen) {
      if (line != ltc_table_column_header())
        throw InvalidInput(where + ": expected the column header '" + std::string(ltc_table_column_header()) +
                           "', got '" + line + "'");
      header_seen = true;
      continue;
    }
    double values[kColumnCount];
    std::string_view rest = line;
    for (int k = 0; k < kColumnCount; ++k) {
      const std::size_t comma = rest.find(',');
      if ((comma == std::string_view::npos) != (k == kColumnCount - 1))
        throw InvalidInput(where + ": expected " + std::to_string(kColumnCount) + " comma-separated fields");
      const std::string_view field = rest.substr(0, comma);
      const char* end = field.data() + field.size();
      const std::from_chars_result parsed = std::from_chars(field.data(), end, values[k]);
      if (field.empty() || parsed.ec != std::errc() || parsed.ptr != end)
        throw InvalidInput(where + ", column " + std::to_string(k + 1) + " (" + kColumns[k] + "): '" +
                           std::string(field) + "' is not a number");
      if (comma != std::string_view::npos) rest = rest.substr(comma + 1);
    }
    for (int k = 0; k < 2; ++k)
      if (values[k] != std::floor(values[k]) || std::fabs(values[k]) > kLtcTableSize)
        throw InvalidInput(where + ", column " + std::to_string(k + 1) + " (" + kColumns[k] +
                           "): an index must be an integer in 0.." + std::to_string(kLastIndex));
    LtcTableCell cell;
    cell.roughness_index = static_cast<int>(values[0]);
    cell.view_index = static_cast<int>(values[1]);
    cell.roughness = values[2];
    cell.alpha = values[3];
    cell.view_coordinate = values[4];
    cell.cos_theta_view = values[5];
    cell.coefficients = {values[6], values[7], values[8], values[9], values[10], values[11]};
    cell.l3_error = values[12];
    cell.l1_error = values[13];
    cells.push_back(cell);
  }
  if (!header_seen) throw InvalidInput("LTC table '" + path + "': no column header (empty file?)");
  try {
    return LtcTable(std::move(cells));
  } catch (const InvalidInput& error) {
    throw InvalidInput("LTC table '" + path + "': " + error.what());
  }
}

void write_ltc_table(const std::string& path, const LtcTable& table, const std::string& comment) {
  std::ofstream file(path);
  if (!file) throw InvalidInput("cannot write the LTC table file '" + path + "'");
  std::istringstream comment_lines(comment);
  for (std::string line; std::getline(comment_lines, line);) file << "# " << line << '\n';
  file << ltc_table_column_header() << '\n';
  for (const LtcTableCell& cell : table.cells()) {
    const LtcCoefficients<double>& c = cell.coefficients;
    const double numbers[] = {cell.roughness, cell.alpha, cell.view_coordinate, cell.cos_theta_view,
                              c.m00, c.m02, c.m11, c.m20, c.magnitude, c.fresnel, cell.l3_error, cell.l1_error};
    file << cell.roughness_index << ',' << cell.view_index;
    for (double number : numbers) file << ',' << format_number(number);
    file << '\n';
  }
  if (!file) throw InvalidInput("writing the LTC table file '" + path + "' failed");
}

template <typename Real>
Real polygon_clamped_cosine_form_factor(const SphericalPolygon<Real>& polygon) {
  const SphericalPolygon<Real> clipped = clip_polygon_to_hemisphere(polygon, Vector3<Real>(0, 0, 1));
  Real sum = 0;
  for (int e = 0; e < clipped.size; ++e) {
    const Vector3<Real>& a = clipped[e];
    const Vector3<Real>& b = clipped.next(e);
    const Vector3<Real> c = cross(a, b);
    const Real sin_length = length(c);  // |a||b| sin theta
    if (!(sin_length > 0)) continue;     // a zero-length edge contributes nothing
    // theta * (normalize(b x a)).z; b x a = -c: the library's positive orientation is det < 0.
    sum += std::atan2(sin_length, dot(a, b)) * (-c.z / sin_length);
  }
  return sum / (2 * std::numbers::pi_v<Real>);
}

template <typename Real>
Real integrate_ltc_distribution_over_polygon(const SphericalPolygon<Real>& polygon,
                                             const LtcCoefficients<Real>& coefficients) {
  validate_ltc_coefficients(coefficients);
  const LtcCoefficients<Real>& c = coefficients;
  SphericalPolygon<Real> transformed;
  transformed.size = polygon.size;
  for (int k = 0; k < polygon.size; ++k) {
    const Vector3<Real>& v = polygon[k];
    // M^-1 v with M^-1 = [[m00, 0, m02], [0, m11, 0], [m20, 0, 1]]; rescaled by a power of two
    // like every polygon vertex (the direction is what counts).
    transformed.vertices[k] = rescale_by_power_of_two(Vector3<Real>(c.m00 * v.x + c.m02 * v.z, c.m11 * v.y,
                                                                    c.m20 * v.x + v.z));
  }
  return polygon_clamped_cosine_form_factor(transformed);
}

template <typename Real>
Real integrate_ltc_over_polygon(const SphericalPolygon<Real>& polygon, const LtcCoefficients<Real>& coefficients,
                                Real f0, LightSidedness sidedness) {
  if (!std::isfinite(f0)) throw InvalidInput("F0 must be finite");
  const Real distribution_integral = integrate_ltc_distribution_over_polygon(polygon, coefficients);
  const Real albedo = f0 * (coefficients.magnitude - coefficients.fresnel) + coefficients.fresnel;
  return albedo * apply_sidedness_to_signed_integral(distribution_integral, sidedness);
}

template <typename Real>
Vector3<Real> integrate_brdf_over_polygon_with_ltc(const SphericalPolygon<Real>& polygon,
                                                   const LtcCoefficients<Real>& coefficients,
                                                   const GgxMaterial<Real>& material,
                                                   LightSidedness sidedness) {
  if (!is_finite(material.f0) || !is_finite(material.diffuse_albedo))
    throw InvalidInput("the material's F0 and diffuse albedo must be finite");
  const Real form_factor = apply_sidedness_to_signed_integral(polygon_clamped_cosine_form_factor(polygon), sidedness);
  const Real distribution_integral =
      apply_sidedness_to_signed_integral(integrate_ltc_distribution_over_polygon(polygon, coefficients), sidedness);
  const Real f0_weight = (coefficients.magnitude - coefficients.fresnel) * distribution_integral;
  const Real constant = coefficients.fresnel * distribution_integral;
  return {material.diffuse_albedo.x * form_factor + material.f0.x * f0_weight + constant,
          material.diffuse_albedo.y * form_factor + material.f0.y * f0_weight + constant,
          material.diffuse_albedo.z * form_factor + material.f0.z * f0_weight + constant};
}

#define SHCLIP_INSTANTIATE(Real)                                                                             \
  template void validate_ltc_coefficients<Real>(const LtcCoefficients<Real>&);                               \
  template LtcCoefficients<Real> LtcTable::lookup<Real>(Real, Real) const;                                   \
  template Real polygon_clamped_cosine_form_factor<Real>(const SphericalPolygon<Real>&);                     \
  template Real integrate_ltc_distribution_over_polygon<Real>(const SphericalPolygon<Real>&,                 \
                                                              const LtcCoefficients<Real>&);                 \
  template Real integrate_ltc_over_polygon<Real>(const SphericalPolygon<Real>&, const LtcCoefficients<Real>&, \
                                                 Real, LightSidedness);                                      \
  template Vector3<Real> integrate_brdf_over_polygon_with_ltc<Real>(                                         \
      const SphericalPolygon<Real>&, const LtcCoefficients<Real>&, const GgxMaterial<Real>&, LightSidedness);
SHCLIP_INSTANTIATE(float)
SHCLIP_INSTANTIATE(double)
#undef SHCLIP_INSTANTIATE

}  // namespace shclip
