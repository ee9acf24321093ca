// The BRDF SH table: grid, file format, loader and lookup (brdf_sh_table.h has the definitions).
#include "brdf_sh_table.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>

#include "shclip/errors.h"
#include "shclip/spherical_harmonics.h"

namespace shclip::host {

namespace {

constexpr std::array<char, 8> kMagic = {'S', 'H', 'C', 'L', 'I', 'P', 'S', 'H'};
constexpr std::uint32_t kFormatVersion = 1;
constexpr std::size_t kHeaderSize = 64;
constexpr std::uint32_t kPartsPerCell = 2;

std::string describe(double value) {
  std::ostringstream stream;
  stream.precision(17);
  stream << value;
  return stream.str();
}

void check_finite(double value, const char* name) {
  if (!std::isfinite(value)) throw InvalidInput(std::string(name) + " must be finite, got " + describe(value));
}

// Little-endian 32-bit words, independent of the host's byte order.
void put_word(std::vector<std::byte>& bytes, std::size_t offset, std::uint32_t word) {
  for (int k = 0; k < 4; ++k) bytes[offset + k] = static_cast<std::byte>((word >> (8 * k)) & 0xffu);
}
std::uint32_t get_word(std::span<const std::byte> bytes, std::size_t offset) {
  std::uint32_t word = 0;
  for (int k = 0; k < 4; ++k) word |= std::to_integer<std::uint32_t>(bytes[offset + k]) << (8 * k);
  return word;
}
std::uint32_t float_bits(float value) {
  std::uint32_t bits;
  std::memcpy(&bits, &value, sizeof bits);
  return bits;
}
float bits_float(std::uint32_t bits) {
  float value;
  std::memcpy(&value, &bits, sizeof value);
  return value;
}

std::size_t expected_value_count(const BrdfShGrid& grid, int order) {
  return static_cast<std::size_t>(order) + static_cast<std::size_t>(grid.roughness_count) * grid.view_count *
                                                kPartsPerCell * brdf_sh_packed_count(order);
}

}  // namespace

void BrdfShGrid::validate() const {
  if (roughness_count < 2 || view_count < 2)
    throw InvalidInput("the BRDF SH grid needs at least 2 x 2 nodes, got " + std::to_string(roughness_count) +
                       " x " + std::to_string(view_count));
  if (!(minimum_roughness > 0 && minimum_roughness < 1))
    throw InvalidInput("the BRDF SH grid's minimum roughness must lie in (0, 1), got " + describe(minimum_roughness));
  if (!(minimum_cos_theta_view > 0 && minimum_cos_theta_view < 1))
    throw InvalidInput("the BRDF SH grid's minimum cos theta_view must lie in (0, 1), got " +
                       describe(minimum_cos_theta_view));
}

double BrdfShGrid::roughness(int roughness_index) const {
  if (roughness_index < 0 || roughness_index >= roughness_count)
    throw InvalidInput("roughness index " + std::to_string(roughness_index) + " is outside 0.." +
                       std::to_string(roughness_count - 1));
  if (roughness_index == 0) return minimum_roughness;
  if (roughness_index == roughness_count - 1) return 1;
  return roughness_at(roughness_index);
}

double BrdfShGrid::roughness_at(double roughness_coordinate) const {
  if (!(roughness_coordinate >= 0 && roughness_coordinate <= roughness_count - 1))
    throw InvalidInput("roughness coordinate " + describe(roughness_coordinate) + " is outside [0, " +
                       std::to_string(roughness_count - 1) + "]");
  const double s_min = std::sqrt(static_cast<double>(minimum_roughness));
  const double s = s_min + (1 - s_min) * roughness_coordinate / (roughness_count - 1);
  return s * s;
}

double BrdfShGrid::maximum_view_angle() const { return std::acos(static_cast<double>(minimum_cos_theta_view)); }

double BrdfShGrid::cos_theta_view(int view_index) const {
  if (view_index < 0 || view_index >= view_count)
    throw InvalidInput("view index " + std::to_string(view_index) + " is outside 0.." +
                       std::to_string(view_count - 1));
  if (view_index == 0) return 1;
  if (view_index == view_count - 1) return minimum_cos_theta_view;
  return cos_theta_view_at(view_index);
}

double BrdfShGrid::cos_theta_view_at(double view_coordinate) const {
  if (!(view_coordinate >= 0 && view_coordinate <= view_count - 1))
    throw InvalidInput("view coordinate " + describe(view_coordinate) + " is outside [0, " +
                       std::to_string(view_count - 1) + "]");
  return std::cos(maximum_view_angle() * view_coordinate / (view_count - 1));
}

double BrdfShGrid::roughness_coordinate(double roughness) const {
  check_finite(roughness, "roughness");
  const double s_min = std::sqrt(static_cast<double>(minimum_roughness));
  const double r = std::clamp(roughness, static_cast<double>(minimum_roughness), 1.0);
  return std::clamp((roughness_count - 1) * (std::sqrt(r) - s_min) / (1 - s_min), 0.0, roughness_count - 1.0);
}

double BrdfShGrid::view_coordinate(double cos_theta_view) const {
  check_finite(cos_theta_view, "cos theta_view");
  const double c = std::clamp(cos_theta_view, static_cast<double>(minimum_cos_theta_view), 1.0);
  return std::min<double>((view_count - 1) * std::acos(c) / maximum_view_angle(), view_count - 1);
}

BrdfShTable::BrdfShTable(const BrdfShGrid& grid, int order, std::vector<float> diffuse_zonal,
                         std::vector<float> cell_values)
    : grid_(grid), order_(order) {
  grid.validate();
  validate_order(order);
  if (diffuse_zonal.size() != static_cast<std::size_t>(order))
    throw InvalidInput("the BRDF SH table needs " + std::to_string(order) + " diffuse coefficients, got " +
                       std::to_string(diffuse_zonal.size()));
  if (order + cell_values.size() != expected_value_count(grid, order))
    throw InvalidInput("the BRDF SH table's cells need " + std::to_string(expected_value_count(grid, order) - order) +
                       " values, got " + std::to_string(cell_values.size()));
  values_ = std::move(diffuse_zonal);
  values_.insert(values_.end(), cell_values.begin(), cell_values.end());
  const auto bad = std::find_if(values_.begin(), values_.end(), [](float v) { return !std::isfinite(v); });
  if (bad != values_.end())
    throw InvalidInput("the BRDF SH table's value " + std::to_string(bad - values_.begin()) + " is not finite");
}

BrdfShTable BrdfShTable::parse(std::span<const std::byte> bytes, const std::string& source) {
  auto fail = [&](const std::string& problem) -> InvalidInput {
    return InvalidInput(source + ": " + problem);
  };
  if (bytes.size() < kHeaderSize)
    throw fail("not a BRDF SH table: " + std::to_string(bytes.size()) + " bytes, shorter than the 64-byte header");
  if (!std::equal(kMagic.begin(), kMagic.end(), bytes.begin(),
                  [](char c, std::byte b) { return static_cast<std::byte>(c) == b; }))
    throw fail("not a BRDF SH table: the file does not start with \"SHCLIPSH\"");
  const std::uint32_t version = get_word(bytes, 8);
  if (version != kFormatVersion)
    throw fail("format version " + std::to_string(version) + ", this reader knows version 1");
  if (get_word(bytes, 12) != kHeaderSize)
    throw fail("header size " + std::to_string(get_word(bytes, 12)) + ", expected 64");
  const std::uint32_t parts = get_word(bytes, 28);
  if (parts != kPartsPerCell) throw fail(std::to_string(parts) + " parts per cell, expected 2");
  for (std::size_t offset = 44; offset < kHeaderSize; offset += 4)
    if (get_word(bytes, offset) != 0) throw fail("the header's reserved bytes 44..63 are not zero");
  const std::uint32_t roughness_count = get_word(bytes, 16), view_count = get_word(bytes, 20);
  const std::uint32_t order = get_word(bytes, 24), value_count = get_word(bytes, 40);
  // Bound the counts before any product can overflow.
  if (roughness_count > 4096 || view_count > 4096)
    throw fail("grid of " + std::to_string(roughness_count) + " x " + std::to_string(view_count) +
               " nodes is too large (at most 4096 x 4096)");
  if (order < 1 || order > static_cast<std::uint32_t>(kMaxOrder))
    throw fail("order " + std::to_string(order) + " is outside 1.." + std::to_string(kMaxOrder));
  BrdfShGrid grid;
  grid.roughness_count = static_cast<int>(roughness_count);
  grid.view_count = static_cast<int>(view_count);
  grid.minimum_roughness = bits_float(get_word(bytes, 32));
  grid.minimum_cos_theta_view = bits_float(get_word(bytes, 36));
  try {
    grid.validate();
  } catch (const InvalidInput& error) {
    throw fail(error.what());
  }
  const std::size_t expected = expected_value_count(grid, static_cast<int>(order));
  if (value_count != expected)
    throw fail("header says " + std::to_string(value_count) + " values, a " + std::to_string(roughness_count) +
               " x " + std::to_string(view_count) + " grid of order " + std::to_string(order) + " has " +
               std::to_string(expected));
  if (bytes.size() != kHeaderSize + 4 * expected)
    throw fail(std::to_string(bytes.size()) + " bytes, the header describes " + std::to_string(kHeaderSize + 4 * expected));
  std::vector<float> diffuse(order), cells(expected - order);
  for (std::size_t k = 0; k < expected; ++k) {
    const float value = bits_float(get_word(bytes, kHeaderSize + 4 * k));
    (k < order ? diffuse[k] : cells[k - order]) = value;
  }
  try {
    return BrdfShTable(grid, static_cast<int>(order), std::move(diffuse), std::move(cells));
  } catch (const InvalidInput& error) {
    throw fail(error.what());
  }
}

BrdfShTable BrdfShTable::load(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw InvalidInput(path + ": cannot open the BRDF SH table (does the file exist?)");
  std::vector<char> characters((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  if (file.bad()) throw InvalidInput(path + ": read error");
  std::vector<std::byte> bytes(characters.size());
  std::memcpy(bytes.data(), characters.data(), characters.size());
  return parse(bytes, path);
}

std::vector<std::byte> BrdfShTable::serialize() const {
  std::vector<std::byte> bytes(kHeaderSize + 4 * values_.size(), std::byte{0});
  for (std::size_t k = 0; k < kMagic.size(); ++k) bytes[k] = static_cast<std::byte>(kMagic[k]);
  put_word(bytes, 8, kFormatVersion);
  put_word(bytes, 12, kHeaderSize);
  put_word(bytes, 16, static_cast<std::uint32_t>(grid_.roughness_count));
  put_word(bytes, 20, static_cast<std::uint32_t>(grid_.view_count));
  put_word(bytes, 24, static_cast<std::uint32_t>(order_));
  put_word(bytes, 28, kPartsPerCell);
  put_word(bytes, 32, float_bits(grid_.minimum_roughness));
  put_word(bytes, 36, float_bits(grid_.minimum_cos_theta_view));
  put_word(bytes, 40, static_cast<std::uint32_t>(values_.size()));
  for (std::size_t k = 0; k < values_.size(); ++k) put_word(bytes, kHeaderSize + 4 * k, float_bits(values_[k]));
  return bytes;
}

void BrdfShTable::write(const std::string& path) const {
  const std::vector<std::byte> bytes = serialize();
  std::ofstream file(path, std::ios::binary | std::ios::trunc);
  file.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  if (!file) throw InvalidInput(path + ": cannot write the BRDF SH table");
}

std::span<const float> BrdfShTable::cell(int roughness_index, int view_index, BrdfShPart part) const {
  if (roughness_index < 0 || roughness_index >= grid_.roughness_count || view_index < 0 ||
      view_index >= grid_.view_count)
    throw InvalidInput("cell (" + std::to_string(roughness_index) + ", " + std::to_string(view_index) +
                       ") is outside the " + std::to_string(grid_.roughness_count) + " x " +
                       std::to_string(grid_.view_count) + " grid");
  const std::size_t packed = brdf_sh_packed_count(order_);
  const std::size_t cell_index = static_cast<std::size_t>(roughness_index) * grid_.view_count + view_index;
  const std::size_t offset = order_ + (cell_index * kPartsPerCell + static_cast<std::size_t>(part)) * packed;
  return std::span<const float>(values_).subspan(offset, packed);
}

std::span<const float> BrdfShTable::diffuse_zonal() const {
  return std::span<const float>(values_).first(order_);
}

BrdfShCoefficients BrdfShTable::lookup(double roughness, double cos_theta_view, int order) const {
  if (order < 1 || order > order_)
    throw InvalidInput("order " + std::to_string(order) + " is outside the BRDF SH table's 1.." +
                       std::to_string(order_));
  const double x = grid_.roughness_coordinate(roughness);
  const double y = grid_.view_coordinate(cos_theta_view);
  BrdfShCoefficients result;
  result.order = order;
  const std::size_t count = static_cast<std::size_t>(order) * order;
  result.f0_part.assign(count, 0.0);
  result.constant_part.assign(count, 0.0);
  result.diffuse_part.assign(count, 0.0);
  if (!(cos_theta_view > 0)) return result;
  // The lower corner of the grid cell holding (x, y), and the weights of the upper neighbours.
  const int j = std::min(static_cast<int>(std::floor(x)), grid_.roughness_count - 2);
  const int i = std::min(static_cast<int>(std::floor(y)), grid_.view_count - 2);
  const double fx = x - j, fy = y - i;
  const double weights[4] = {(1 - fx) * (1 - fy), fx * (1 - fy), (1 - fx) * fy, fx * fy};
  const int corners[4][2] = {{j, i}, {j + 1, i}, {j, i + 1}, {j + 1, i + 1}};
  for (int part = 0; part < 2; ++part) {
    std::vector<double>& out = part == 0 ? result.f0_part : result.constant_part;
    for (int corner = 0; corner < 4; ++corner) {
      const std::span<const float> stored =
          cell(corners[corner][0], corners[corner][1], static_cast<BrdfShPart>(part));
      for (int band = 0; band < order; ++band)
        for (int m = 0; m <= band; ++m)
          out[spherical_harmonic_index(band, m)] += weights[corner] * stored[brdf_sh_packed_index(band, m)];
    }
  }
  for (int band = 0; band < order; ++band)
    result.diffuse_part[spherical_harmonic_index(band, 0)] = diffuse_zonal()[band];
  return result;
}

}  // namespace shclip::host
