// check_integrators_on_input (fuzz_checks.h): decode a polygon and the integrators' arguments from
// arbitrary bytes, run every public integrator, and check the results.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "fuzz_checks.h"
#include "shclip/errors.h"
#include "shclip/horizon_clipping.h"
#include "shclip/polygon_integrator.h"
#include "shclip/solid_angle.h"
#include "shclip/spherical_harmonics.h"
#include "shclip/spherical_polygon.h"
#include "shclip/zonal_lobes.h"
#include "testing/random_polygons.h"

namespace shclip::fuzz {
namespace {

using V = Vector3<double>;

// Reads the input front to back; past the end every read gives zeros.
class ByteReader {
 public:
  ByteReader(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  std::uint8_t byte() { return position_ < size_ ? data_[position_++] : 0; }
  template <typename T>
  T raw() {
    std::array<unsigned char, sizeof(T)> bytes{};
    const std::size_t available = position_ < size_ ? std::min(sizeof(T), size_ - position_) : 0;
    if (available > 0) std::memcpy(bytes.data(), data_ + position_, available);
    position_ += available;
    T value;
    std::memcpy(&value, bytes.data(), sizeof(T));
    return value;
  }
  std::int8_t small() { return static_cast<std::int8_t>(byte()); }

 private:
  const std::uint8_t* data_;
  std::size_t size_, position_ = 0;
};

// One vertex (or normal, or axis): a tag picks how it is made from the bytes and the previous one.
V decode_direction(ByteReader& in, const V& previous) {
  switch (in.byte() % 8) {
    case 0: {  // raw floats: NaN, infinities, subnormals, huge and tiny values
      const float x = in.raw<float>(), y = in.raw<float>(), z = in.raw<float>();
      return V(x, y, z);
    }
    case 1: {  // raw doubles
      const double x = in.raw<double>(), y = in.raw<double>(), z = in.raw<double>();
      return V(x, y, z);
    }
    case 2:  // a duplicate
      return previous;
    case 3:  // the antipode
      return -previous;
    case 4: {  // a near-duplicate: an offset of 2^-k times small integers
      const int k = in.byte() % 64;
      const double x = in.small(), y = in.small(), z = in.small();
      return previous + std::ldexp(1.0, -k) * V(x, y, z);
    }
    case 5: {  // a small integer grid: exactly collinear and coplanar vertices, zero vectors
      const double x = in.small() % 4, y = in.small() % 4, z = in.small() % 4;
      return V(x, y, z);
    }
    case 6:  // the previous one scaled by 2^e: huge and tiny lengths (and overflow to infinity)
      return std::ldexp(1.0, in.small() * 9) * previous;
    default: {  // a well spread direction
      const double polar = std::numbers::pi * in.raw<std::uint16_t>() / 65535.0;
      const double azimuth = 2 * std::numbers::pi * in.raw<std::uint16_t>() / 65535.0;
      return V(std::sin(polar) * std::cos(azimuth), std::sin(polar) * std::sin(azimuth), std::cos(polar));
    }
  }
}

struct Input {
  bool single_precision = false;
  IntegrationMethod method = IntegrationMethod::legendre;
  int order = 1;
  std::vector<V> vertices;
  bool clip = false;
  V normal;
  std::vector<double> coefficients;  // order^2 values, or one more or one fewer
  LobeShape<double> lobe;
  int lobe_kind_value = 0;  // the raw enumerator value (7: outside the enumeration)
  V axis;
};

Input decode(const std::uint8_t* data, std::size_t size) {
  ByteReader in(data, size);
  Input input;
  const std::uint8_t flags = in.byte();
  input.single_precision = flags & 1;
  input.method = flags & 2 ? IntegrationMethod::zonal_harmonic_factorization : IntegrationMethod::legendre;
  input.clip = flags & 4;
  input.order = in.byte() % 44 - 1;  // -1 .. 42: 1 .. 40 valid
  const int count = in.byte() % 36;  // 0 .. 35: 3 .. 32 valid
  V previous(0.3, 0.4, 0.87);
  for (int i = 0; i < count; ++i) input.vertices.push_back(previous = decode_direction(in, previous));
  if (input.clip) input.normal = decode_direction(in, previous);
  // The SH vector: pseudo-random values from a seed byte, the count off by one now and then.
  const std::uint8_t seed = in.byte();
  const int count_offset = (flags >> 3) % 8 == 7 ? 1 : ((flags >> 3) % 8 == 6 ? -1 : 0);
  const int coefficient_count = std::max(0, input.order) * std::max(0, input.order) + count_offset;
  testing::SplitMix64 random(seed);
  for (int i = 0; i < std::max(0, coefficient_count); ++i) input.coefficients.push_back(random.uniform(-1, 1));
  // The lobe: a kind (or a value outside the enumeration), a parameter raw or small.
  const std::uint8_t lobe_byte = in.byte();
  input.lobe_kind_value = lobe_byte % 5 == 4 ? 7 : lobe_byte % 5;
  input.lobe.kind = static_cast<LobeKind>(input.lobe_kind_value);
  const bool raw_parameter = lobe_byte & 0x80;
  input.lobe.exponent = raw_parameter ? double(in.raw<float>()) : double(in.byte() % 48) / ((lobe_byte & 0x40) ? 2 : 1);
  input.lobe.asymmetry = raw_parameter ? double(in.raw<float>()) : in.small() / 128.0;
  input.axis = decode_direction(in, previous);
  return input;
}

bool finite_and_nonzero(const V& v) { return is_finite(v) && !(v.x == 0 && v.y == 0 && v.z == 0); }

struct Checker {
  std::string failure;
  double tolerance;  // relative slack for rounding in the precision under test
  void require(bool condition, const std::string& what) {
    if (!condition && failure.empty()) failure = what;
  }
  // A value that must be finite and within +-bound (with slack).
  void bounded(double value, double bound, const std::string& what) {
    require(std::isfinite(value), what + " is not finite");
    require(std::fabs(value) <= bound * (1 + tolerance) + tolerance,
            what + " = " + std::to_string(value) + " exceeds its bound " + std::to_string(bound));
  }
};

// Runs `call`; InvalidInput is allowed only when `may_reject`. Returns true if it returned.
template <typename Call>
bool run(Checker& check, bool may_reject, const std::string& what, Call&& call) {
  try {
    call();
    return true;
  } catch (const InvalidInput& error) {
    check.require(may_reject, what + " rejected valid input: " + error.what());
    check.require(std::strlen(error.what()) > 0, what + ": empty error message");
  } catch (const std::exception& error) {
    check.require(false, what + " threw something other than InvalidInput: " + error.what());
  }
  return false;
}

template <typename Real>
std::string check(const Input& input) {
  Checker check{{}, sizeof(Real) == sizeof(float) ? 1e-3 : 1e-9};
  const double sqrt_four_pi = std::sqrt(4 * std::numbers::pi);
  const int count = int(input.vertices.size());
  bool valid_vertices = count >= 3 && count <= kMaxPolygonVertices;
  std::vector<Vector3<Real>> vertices;
  for (const V& v : input.vertices) {
    // Converted as the CLI does: rescaled by a power of two in double first (exact), so huge and
    // tiny doubles neither overflow nor vanish in float.
    const Vector3<Real> converted(is_finite(v) && finite_and_nonzero(v) ? rescale_by_power_of_two(v) : v);
    vertices.push_back(converted);
    valid_vertices = valid_vertices && finite_and_nonzero(V(converted));
  }
  SphericalPolygon<Real> polygon;
  // Antipodal consecutive vertices are also rejected: the polygon may be refused even when every
  // vertex is valid, but never accepted with a bad vertex.
  if (!run(check, true, "make_spherical_polygon", [&] { polygon = make_spherical_polygon<Real>(vertices); }))
    return check.failure;
  check.require(valid_vertices, "make_spherical_polygon accepted a bad vertex or count");
  if (input.clip) {
    const bool valid_normal = finite_and_nonzero(input.normal);
    const Vector3<Real> normal(valid_normal ? rescale_by_power_of_two(input.normal) : input.normal);
    if (!run(check, true, "clip_polygon_to_hemisphere", [&] { polygon = clip_polygon_to_hemisphere(polygon, normal); }))
      return check.failure;
    check.require(valid_normal && finite_and_nonzero(V(normal)), "clipping accepted a bad normal");
  }
  // The region of a self-intersecting polygon counts parts of the sphere several times: it is a
  // signed sum of its size - 2 fan triangles (ground_truth.h), so every bound is scaled by size.
  const double windings = std::max(1, polygon.size);
  const double solid_angle = polygon_solid_angle(polygon);
  check.bounded(solid_angle, windings * 4 * std::numbers::pi, "the solid angle");

  const bool valid_order = input.order >= 1 && input.order <= kMaxOrder;
  const int order = input.order;
  std::vector<Real> basis(spherical_harmonic_count(kMaxOrder));
  if (run(check, !valid_order, "project_polygon_onto_spherical_harmonics",
          [&] { project_polygon_onto_spherical_harmonics(polygon, order, basis.data(), input.method); })) {
    check.require(valid_order, "an order outside 1..40 was accepted");
    for (int i = 0; i < order * order; ++i)
      check.bounded(basis[i], windings * sqrt_four_pi, "basis integral " + std::to_string(i));
  }
  if (run(check, !valid_order, "project_polygon_by_boundary_formulas",
          [&] { project_polygon_by_boundary_formulas(polygon, order, basis.data(), input.method); }))
    for (int i = 0; i < order * order; ++i)
      check.require(std::isfinite(basis[i]), "unguarded basis integral " + std::to_string(i) + " is not finite");

  // An SH vector: |integral of f| <= sqrt(4 pi) |f|_2.
  std::vector<Real> coefficients(input.coefficients.begin(), input.coefficients.end());
  double norm = 0, absolute_sum = 0;
  for (Real c : coefficients) norm += double(c) * double(c), absolute_sum += std::fabs(double(c));
  norm = std::sqrt(norm);
  const bool valid_vector = valid_order && int(coefficients.size()) == order * order;
  Real value = 0;
  if (run(check, !valid_vector, "integrate_spherical_harmonics_over_polygon", [&] {
        value = integrate_spherical_harmonics_over_polygon<Real>(polygon, order, coefficients, input.method);
      })) {
    check.require(valid_vector, "a wrong coefficient count or order was accepted");
    check.bounded(value, windings * sqrt_four_pi * norm + check.tolerance * absolute_sum,
                  "the integral of the SH vector");
  }
  if (valid_vector) {
    run(check, false, "ZonalHarmonicExpansion", [&] {
      const ZonalHarmonicExpansion<Real> expansion(order, coefficients);
      check.bounded(expansion.integrate(polygon, input.method),
                    windings * sqrt_four_pi * norm + check.tolerance * absolute_sum, "ZonalHarmonicExpansion::integrate");
      check.require(std::isfinite(expansion.integrate_unguarded(polygon, input.method)),
                    "ZonalHarmonicExpansion::integrate_unguarded is not finite");
    });
  }

  // One zonal lobe: any bad parameter, axis or order may be rejected; an accepted one is bounded
  // by its profile (clamped cosine <= pi, normalised Phong <= 1 over any region) or, truncated,
  // by sqrt(4 pi) |c|_2.
  const LobeShape<Real> shape{input.lobe.kind, Real(input.lobe.exponent), Real(input.lobe.asymmetry)};
  const Vector3<Real> axis(finite_and_nonzero(input.axis) ? rescale_by_power_of_two(input.axis) : input.axis);
  if (run(check, true, "integrate_zonal_lobe_over_polygon",
          [&] { value = integrate_zonal_lobe_over_polygon(polygon, shape, axis, order, input.method); })) {
    check.require(valid_order && finite_and_nonzero(V(axis)) && input.lobe_kind_value <= 3,
                  "a bad lobe order, axis or kind was accepted");
    // The clamped lobes clip the polygon once more (at most 3/2 as many vertices).
    const double bound = (windings * 3 / 2 + 1) * zonal_lobe_integral_bound(
        LobeShape<double>{shape.kind, double(shape.exponent), double(shape.asymmetry)}, order);
    check.bounded(value, bound, std::string("the ") + lobe_kind_name(shape.kind) + " lobe integral");
  }
  return check.failure;
}

}  // namespace

double zonal_lobe_integral_bound(const LobeShape<double>& shape, int order) {
  if (shape.kind == LobeKind::clamped_cosine) return std::numbers::pi;
  if (shape.kind == LobeKind::phong && shape.exponent == std::floor(shape.exponent)) return 1;
  std::vector<double> c(order);
  zonal_lobe_coefficients(shape, order, c.data());
  double sum = 0;
  for (double x : c) sum += x * x;
  return std::sqrt(4 * std::numbers::pi * sum);
}

std::string check_integrators_on_input(const std::uint8_t* data, std::size_t size) {
  const Input input = decode(data, size);
  return input.single_precision ? check<float>(input) : check<double>(input);
}

}  // namespace shclip::fuzz
