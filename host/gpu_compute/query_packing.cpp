#include <cmath>
#include <cstring>
#include <exception>
#include <stdexcept>
#include <string_view>

#include "gpu_compute.h"
#include "shclip/errors.h"
#include "shclip/horizon_clipping.h"
#include "shclip/spherical_harmonics.h"
#include "shclip/spherical_polygon.h"

namespace shclip::gpu {
namespace {

constexpr std::size_t kHeaderBytes = 16;

// As the CPU float backend: rescale by a power of two in double (exact), then round to float.
Vector3<float> to_float_direction(const std::array<double, 3>& d) {
  return Vector3<float>(rescale_by_power_of_two(Vector3<double>(d[0], d[1], d[2])));
}

std::string library_message(const std::exception& ex) {
  std::string message = ex.what();
  constexpr std::string_view prefix = "shclip: ";
  if (message.starts_with(prefix)) message.erase(0, prefix.size());
  return message;
}

void store(float out[4], const Vector3<float>& v) {
  out[0] = v.x;
  out[1] = v.y;
  out[2] = v.z;
  out[3] = 0;
}

// The checks of the CPU float path (cpu_query_backend.cpp's answer_query and the library calls it
// makes), in the same order, so the first failing one gives the same message.
void validate_and_pack(const QueryInput& query, const std::string& backend_name, PackedQuery& packed,
                       std::vector<float>& coefficients) {
  Vector3<float> vertices[kMaxPolygonVertices];
  const std::size_t vertex_count = query.polygon.size();
  const std::size_t stored = vertex_count < std::size_t(kMaxPolygonVertices) ? vertex_count : kMaxPolygonVertices;
  for (std::size_t i = 0; i < stored; ++i) vertices[i] = to_float_direction(query.polygon[i]);
  if (vertex_count > std::size_t(kMaxPolygonVertices)) {
    // Let the library word the error (it only looks at the count here).
    std::vector<Vector3<float>> all;
    for (const auto& d : query.polygon) all.push_back(to_float_direction(d));
    (void)make_spherical_polygon<float>(std::span<const Vector3<float>>(all));
  }
  SphericalPolygon<float> polygon = make_spherical_polygon<float>(std::span<const Vector3<float>>(vertices, stored));
  Vector3<float> normal;
  if (query.normal) {
    normal = to_float_direction(*query.normal);
    polygon = clip_polygon_to_hemisphere(polygon, normal);  // throws for a zero normal
  }
  validate_order(query.order);
  if (query.order > kShaderMaxOrder)
    throw InvalidInput("order " + std::to_string(query.order) + " is above the " + backend_name +
                       " backend's maximum order " + std::to_string(kShaderMaxOrder) +
                       " (its shader is compiled with SHCLIP_MAX_ORDER " + std::to_string(kShaderMaxOrder) +
                       "); use --backend cpu for orders up to " + std::to_string(kMaxOrder));

  std::memset(&packed, 0, sizeof packed);
  for (std::size_t i = 0; i < stored; ++i) store(packed.vertices[i], vertices[i]);
  packed.vertex_count = static_cast<std::int32_t>(stored);
  packed.order = query.order;
  if (query.normal) {
    store(packed.normal, normal);
    packed.flags |= kFlagClipToNormal;
  }
  const int count = spherical_harmonic_count(query.order);
  if (query.has_coefficients) {
    if (query.coefficients.size() != static_cast<std::size_t>(count))
      throw InvalidInput("order " + std::to_string(query.order) + " needs " + std::to_string(count) +
                         " coefficients, got " + std::to_string(query.coefficients.size()));
    const std::size_t offset = coefficients.size();
    for (int i = 0; i < count; ++i) {
      const float coefficient = static_cast<float>(query.coefficients[i]);
      if (!std::isfinite(coefficient)) {
        coefficients.resize(offset);
        throw InvalidInput("coeffs[" + std::to_string(i) + "] overflows float");
      }
      coefficients.push_back(coefficient);
    }
    packed.flags |= kFlagHasCoefficients;
    packed.coefficient_offset = static_cast<std::int32_t>(offset);
  } else if (query.lobe) {
    const LobeShape<float> shape{query.lobe->kind, static_cast<float>(query.lobe->exponent),
                                 static_cast<float>(query.lobe->g)};
    // integrate_zonal_lobe_over_polygon's checks, in its order and words.
    try {
      validate_lobe_shape(shape);
    } catch (const std::invalid_argument& error) {
      throw InvalidInput(error.what());
    }
    const Vector3<float> axis = to_float_direction(query.lobe->axis);
    if (!std::isfinite(axis.x) || !std::isfinite(axis.y) || !std::isfinite(axis.z) ||
        (axis.x == 0 && axis.y == 0 && axis.z == 0))
      throw InvalidInput("the lobe axis must be finite and non-zero");
    const bool clamped_polynomial = shape.kind == LobeKind::clamped_cosine ||
                                    (shape.kind == LobeKind::phong && shape.exponent == std::floor(shape.exponent));
    if (clamped_polynomial) {
      const int power = shape.kind == LobeKind::clamped_cosine ? 1 : static_cast<int>(shape.exponent);
      if (query.order < power + 1)
        throw InvalidInput("a clamped cos^" + std::to_string(power) + " lobe needs order >= " +
                           std::to_string(power + 1) + ", got " + std::to_string(query.order));
    }
    store(packed.lobe_axis, axis);
    packed.flags |= kFlagHasLobe;
    packed.lobe_kind = static_cast<std::int32_t>(shape.kind);
    packed.lobe_exponent = shape.exponent;
    packed.lobe_asymmetry = shape.asymmetry;
  }
}

std::size_t result_count(int order) {
  const int n = order < 0 ? 0 : (order > 32 ? 32 : order);
  return static_cast<std::size_t>(n * n + 3);
}

}  // namespace

QueryBatch::QueryBatch(std::string backend_name) : backend_name_(std::move(backend_name)) { clear(); }

void QueryBatch::clear() {
  queries_.assign(kHeaderBytes, std::byte{0});
  coefficients_.clear();
  results_.clear();
  query_count_ = 0;
  max_order_ = 1;
  max_vertex_count_ = 3;
}

int QueryBatch::add(const QueryInput& query, std::string& error) {
  PackedQuery packed;
  const std::size_t coefficient_mark = coefficients_.size();
  try {
    validate_and_pack(query, backend_name_, packed, coefficients_);
  } catch (const std::exception& ex) {
    coefficients_.resize(coefficient_mark);
    error = library_message(ex);
    return -1;
  }
  return add_packed_validated(packed);
}

int QueryBatch::add_packed(const PackedQuery& query, std::span<const float> coefficients) {
  PackedQuery packed = query;
  if (!coefficients.empty()) {
    packed.coefficient_offset = static_cast<std::int32_t>(coefficients_.size());
    coefficients_.insert(coefficients_.end(), coefficients.begin(), coefficients.end());
  }
  return add_packed_validated(packed);
}

int QueryBatch::add_packed_validated(PackedQuery& packed) {
  packed.result_offset = static_cast<std::int32_t>(results_.size());
  if (packed.order > max_order_) max_order_ = packed.order < kShaderMaxOrder ? packed.order : kShaderMaxOrder;
  if (packed.vertex_count > max_vertex_count_) max_vertex_count_ = packed.vertex_count;
  results_.resize(results_.size() + result_count(packed.order), 0.0f);
  const std::size_t at = queries_.size();
  queries_.resize(at + sizeof(PackedQuery));
  std::memcpy(queries_.data() + at, &packed, sizeof packed);
  const auto index = static_cast<std::int32_t>(query_count_++);
  const std::int32_t count = index + 1;
  std::memcpy(queries_.data(), &count, sizeof count);
  return index;
}

std::span<const std::byte> QueryBatch::query_buffer() const { return queries_; }

std::span<const float> QueryBatch::coefficient_buffer() const {
  static const float padding[4] = {0, 0, 0, 0};
  if (coefficients_.empty()) return std::span<const float>(padding, 4);
  return coefficients_;
}

const PackedQuery& QueryBatch::packed(std::size_t i) const {
  return *reinterpret_cast<const PackedQuery*>(queries_.data() + kHeaderBytes + i * sizeof(PackedQuery));
}

std::span<const float> QueryBatch::basis(std::size_t i) const {
  const PackedQuery& q = packed(i);
  const std::size_t n = result_count(q.order) - 3;
  return std::span<const float>(results_.data() + q.result_offset, n);
}

float QueryBatch::coefficient_integral(std::size_t i) const {
  const PackedQuery& q = packed(i);
  return results_[q.result_offset + result_count(q.order) - 3];
}

float QueryBatch::lobe_integral(std::size_t i) const {
  const PackedQuery& q = packed(i);
  return results_[q.result_offset + result_count(q.order) - 2];
}

float QueryBatch::solid_angle(std::size_t i) const {
  const PackedQuery& q = packed(i);
  return results_[q.result_offset + result_count(q.order) - 1];
}

}  // namespace shclip::gpu
