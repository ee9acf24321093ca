// Compensated (float-float) arithmetic: a value carried as an unevaluated sum high + low of two
// numbers of one precision, about twice as many digits as one of them. Built from the error-free
// transformations of Knuth (TwoSum: a + b = s + e exactly) and of the fused multiply-add (TwoProduct:
// a b = p + e exactly, e = fma(a, b, -p)); the operations are the usual double-word ones (Dekker
// 1971; Joldes, Muller & Popescu 2017, "Tight and rigorous error bounds for basic building blocks
// of double-word arithmetic", the "sloppy" forms, accurate to a few units of eps^2 where no
// catastrophic cancellation of the high parts occurs). Internal to cpu_reference.
//
// Used where float arithmetic alone loses what the result needs: the ZHF route's cosine-power
// moments in float, whose monomial weights (up to ~1e2..1e10) amplify every rounding error of the
// moments (zonal_integrals_axial_moments.cpp).
#pragma once

#include <cmath>

#include "shclip/vector3.h"

namespace shclip::compensated {

template <typename Real>
struct Pair {
  Real high = 0, low = 0;
};

// a + b = result.high + result.low exactly (Knuth's TwoSum, no condition on the magnitudes).
template <typename Real>
inline Pair<Real> two_sum(Real a, Real b) {
  const Real sum = a + b;
  const Real b_virtual = sum - a;
  return {sum, (a - (sum - b_virtual)) + (b - b_virtual)};
}

// a b = result.high + result.low exactly (with a correctly rounded fused multiply-add).
template <typename Real>
inline Pair<Real> two_product(Real a, Real b) {
  const Real product = a * b;
  return {product, std::fma(a, b, -product)};
}

// The pair (high, low) renormalised so that high = round(high + low).
template <typename Real>
inline Pair<Real> normalize(Real high, Real low) {
  return two_sum(high, low);
}

template <typename Real>
inline Pair<Real> add(Pair<Real> x, Pair<Real> y) {
  const Pair<Real> sum = two_sum(x.high, y.high);
  return normalize(sum.high, sum.low + (x.low + y.low));
}

template <typename Real>
inline Pair<Real> negate(Pair<Real> x) {
  return {-x.high, -x.low};
}

template <typename Real>
inline Pair<Real> multiply(Pair<Real> x, Pair<Real> y) {
  const Pair<Real> product = two_product(x.high, y.high);
  return normalize(product.high, product.low + (x.high * y.low + x.low * y.high));
}

template <typename Real>
inline Pair<Real> multiply(Pair<Real> x, Real y) {
  const Pair<Real> product = two_product(x.high, y);
  return normalize(product.high, product.low + x.low * y);
}

// x / divisor for a positive integer divisor exactly representable in Real: the quotient's
// remainder high - q divisor is exact (fma), and the low part adds to it.
template <typename Real>
inline Pair<Real> divide(Pair<Real> x, int divisor) {
  const Real d = Real(divisor);
  const Real quotient = x.high / d;
  const Real remainder = std::fma(-quotient, d, x.high);
  return normalize(quotient, (remainder + x.low) / d);
}

// a . b as a pair: three exact products summed with TwoSum.
template <typename Real>
inline Pair<Real> dot(const Vector3<Real>& a, const Vector3<Real>& b) {
  Pair<Real> sum = two_product(a.x, b.x);
  sum = add(sum, two_product(a.y, b.y));
  return add(sum, two_product(a.z, b.z));
}

}  // namespace shclip::compensated
