#include "shclip/spherical_harmonics.h"

#include <cmath>
#include <numbers>
#include <string>
#include <type_traits>

#include "shclip/errors.h"

namespace shclip {

void validate_order(int order) {
  if (order < 1 || order > kMaxOrder)
    throw InvalidInput("order " + std::to_string(order) + " is outside 1.." +
                       std::to_string(kMaxOrder));
}

namespace {
// The recurrence coefficients, computed once in long double (thread-safe static initialisation):
// evaluating them per call (a square root and a division per coefficient) costs more than the
// recurrence itself.
template <typename Real>
struct RecurrenceTables {
  Real a[kMaxOrder][kMaxOrder]{}, b[kMaxOrder][kMaxOrder]{};  // [l][m], used for l >= m + 2
  // The recurrence about the pole (float): r(l,m) and a(l,m) - r(l,m), used for l >= m + 2.
  Real ratio_at_pole[kMaxOrder][kMaxOrder]{}, a_minus_ratio_at_pole[kMaxOrder][kMaxOrder]{};
  Real diagonal[kMaxOrder]{};     // Q(m,m)
  Real first_off_diagonal[kMaxOrder]{};  // sqrt(2m+3)
  RecurrenceTables() {
    for (int m = 0; m < kMaxOrder; ++m) {
      diagonal[m] = static_cast<Real>(spherical_harmonic_diagonal(m));
      first_off_diagonal[m] = static_cast<Real>(std::sqrt(static_cast<long double>(2 * m + 3)));
      for (int l = m + 2; l < kMaxOrder; ++l) {
        const SphericalHarmonicRecurrenceStep step = spherical_harmonic_recurrence_step(l, m);
        a[l][m] = static_cast<Real>(step.a);
        b[l][m] = static_cast<Real>(step.b);
        ratio_at_pole[l][m] = static_cast<Real>(step.ratio_at_pole);
        a_minus_ratio_at_pole[l][m] = static_cast<Real>(step.a_minus_ratio_at_pole);
      }
    }
  }
};
template <typename Real>
const RecurrenceTables<Real>& recurrence_tables() {
  static const RecurrenceTables<Real> tables;
  return tables;
}

// Q(l,m) for m <= l < order at the unit direction u, one m, by the recurrence in z:
//   Q(m+1,m) = sqrt(2m+3) z Q(m,m),  Q(l,m) = a(l,m) (z Q(l-1,m) - b(l,m) Q(l-2,m)).
// Calls write(l, Q(l,m)).
template <typename Real, typename Write>
void legendre_column_in_z(const RecurrenceTables<Real>& tables, int order, int m, Real z, Write write) {
  Real previous = 0, current = tables.diagonal[m];  // Q(l-1,m), Q(l,m) starting at l = m
  write(m, current);
  for (int l = m + 1; l < order; ++l) {
    const Real next = l == m + 1 ? tables.first_off_diagonal[m] * z * current
                                 : tables.a[l][m] * (z * current - tables.b[l][m] * previous);
    previous = current;
    current = next;
    write(l, current);
  }
}

// The same column by the recurrence about the nearer pole (float). Near z = +-1 the recurrence in z
// loses ~l^2 eps (its two solutions meet there: for m = 0 they are 1 and the harmonic number H_l,
// so an error made at band k grows ~k log(l / k)), and z itself is known only to ~eps there while
// the direction is known to ~eps sin(theta). With |z| = 1 - w, w = (x^2 + y^2) / (1 + |z|) (to a
// few ulp of w), r(l,m) = Q(l,m)(1) / Q(l-1,m)(1) = sqrt((2l+1)(l+m) / ((2l-1)(l-m))) and
// D(l) = Q(l,m) - r(l,m) Q(l-1,m), the recurrence in z becomes
//   D(l) = (a - r) D(l-1) - a w Q(l-1,m),  Q(l,m) = r Q(l-1,m) + D(l),   D(m+1) = -sqrt(2m+3) w Q(m,m),
// (a - r = r (l-m-1) / (l+m)): D is ~w Q, so rounding errors no longer excite the second solution.
// For z < 0, Q(l,m)(z) = (-1)^(l+m) Q(l,m)(-z). The float SH evaluation's worst error where
// |z| > 0.9 went from 2.05e-5 to 1.4e-6 at order 20 and from 1.2e-4 to 2.0e-6 at order 40
// (spherical_harmonics_test's FloatKeepsItsAccuracyNearThePoles prints it).
template <typename Real, typename Write>
void legendre_column_about_the_pole(const RecurrenceTables<Real>& tables, int order, int m,
                                    Real distance_from_pole, Real pole_sign, Write write) {
  const Real w = distance_from_pole;
  Real current = tables.diagonal[m], difference = 0, band_sign = 1;  // Q(l,m), D(l), (+-1)^(l-m)
  write(m, current);
  for (int l = m + 1; l < order; ++l) {
    if (l == m + 1) {
      difference = -tables.first_off_diagonal[m] * w * current;
      current = tables.first_off_diagonal[m] * current + difference;
    } else {
      difference = tables.a_minus_ratio_at_pole[l][m] * difference - tables.a[l][m] * w * current;
      current = tables.ratio_at_pole[l][m] * current + difference;
    }
    band_sign *= pole_sign;
    write(l, band_sign * current);
  }
}
}  // namespace

long double spherical_harmonic_diagonal(int m) {
  long double q = 1 / std::sqrt(4 * std::numbers::pi_v<long double>);
  for (int k = 1; k <= m; ++k) q *= -std::sqrt(static_cast<long double>(2 * k + 1) / static_cast<long double>(2 * k));
  return q;
}

SphericalHarmonicRecurrenceStep spherical_harmonic_recurrence_step(int band, int m) {
  using Long = long double;
  const Long l = band, l2 = l * l, m2 = Long(m) * m, lm1 = l - 1;
  SphericalHarmonicRecurrenceStep step;
  step.a = std::sqrt((4 * l2 - 1) / (l2 - m2));
  step.b = std::sqrt((lm1 * lm1 - m2) / (4 * lm1 * lm1 - 1));
  step.ratio_at_pole = std::sqrt((2 * l + 1) * (l + m) / ((2 * l - 1) * (l - m)));
  step.a_minus_ratio_at_pole = step.ratio_at_pole * (l - m - 1) / (l + m);
  return step;
}

template <typename Real>
void evaluate_spherical_harmonics(int order, const Vector3<Real>& direction, Real* values) {
  const RecurrenceTables<Real>& tables = recurrence_tables<Real>();
  const Vector3<Real> u = normalize(direction);
  // Normalised associated Legendre functions divided by sin^m(theta):
  //   Q(l,m) = K(l,m) P(l,m)(z) / sin^m(theta), a polynomial in z.
  // Q(0,0) = 1/sqrt(4 pi);  Q(m,m) = -sqrt((2m+1)/(2m)) Q(m-1,m-1)   (Condon-Shortley sign);
  // Q(m+1,m) = sqrt(2m+3) z Q(m,m);
  // Q(l,m) = a(l,m) (z Q(l-1,m) - b(l,m) Q(l-2,m)), a = sqrt((4l^2-1)/(l^2-m^2)),
  //          b = sqrt(((l-1)^2-m^2)/(4(l-1)^2-1))   (standard recurrence for fully normalised P(l,m)).
  // Float (the GLSL port's precision) runs it about the nearer pole (legendre_column_about_the_pole);
  // double and long double keep it in z: their loss near the poles, ~l^2 eps, stays far below
  // double's targets (2.8e-13 at order 40: spherical_harmonics_test), and the tables generated in
  // double and long double (lobe directions, ZHF matrices, BRDF projections) stay computed by a
  // route independent of the float one they check.
  // The azimuthal factors sin^m(theta) cos(m phi) and sin^m(theta) sin(m phi) are the real and
  // imaginary parts of (x + i y)^m.
  constexpr bool kAboutThePole = std::is_same_v<Real, float>;
  const Real abs_z = std::fabs(u.z);
  const Real distance_from_pole = (u.x * u.x + u.y * u.y) / (1 + abs_z);
  const Real pole_sign = u.z < 0 ? Real(-1) : Real(1);
  const Real sqrt2 = std::numbers::sqrt2_v<Real>;
  Real cos_part = 1, sin_part = 0;  // (x + i y)^m
  for (int m = 0; m < order; ++m) {
    if (m > 0) {
      const Real next_cos = cos_part * u.x - sin_part * u.y;
      sin_part = cos_part * u.y + sin_part * u.x;
      cos_part = next_cos;
    }
    const auto write = [&](int l, Real q) {
      if (m == 0) {
        values[spherical_harmonic_index(l, 0)] = q;
      } else {
        values[spherical_harmonic_index(l, m)] = sqrt2 * q * cos_part;
        values[spherical_harmonic_index(l, -m)] = sqrt2 * q * sin_part;
      }
    };
    if constexpr (kAboutThePole)
      legendre_column_about_the_pole(tables, order, m, distance_from_pole, pole_sign, write);
    else
      legendre_column_in_z(tables, order, m, u.z, write);
  }
}

template <typename Real>
Real legendre_polynomial(int band, Real t) {
  if (band == 0) return Real(1);
  Real previous = 1, current = t;
  for (int k = 2; k <= band; ++k) {
    const Real next = (Real(2 * k - 1) * t * current - Real(k - 1) * previous) / Real(k);
    previous = current;
    current = next;
  }
  return current;
}

#define SHCLIP_INSTANTIATE(Real)                                                          \
  template void evaluate_spherical_harmonics<Real>(int, const Vector3<Real>&, Real*); \
  template Real legendre_polynomial<Real>(int, Real);
SHCLIP_INSTANTIATE(float)
SHCLIP_INSTANTIATE(double)
SHCLIP_INSTANTIATE(long double)
#undef SHCLIP_INSTANTIATE

}  // namespace shclip
