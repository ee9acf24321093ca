// shclip GLSL library: the real spherical-harmonic basis (port of
// cpu_reference/spherical_harmonics.cpp, float path).
//
// Conventions (shared with the C++ reference): order N means bands l < N, N^2 coefficients,
// coefficient (l, m) at index l(l+1)+m; real SH with the Condon-Shortley phase (Sloan, "Stupid
// Spherical Harmonics Tricks", 2008):  y(1,-1) = -sqrt(3/4pi) y,  y(1,0) = sqrt(3/4pi) z,
// y(1,1) = -sqrt(3/4pi) x.
#include "math.glsl"
#include "generated/spherical_harmonics_tables.glsl"

// Index of coefficient (band, m) in an SH vector.
#ifndef SHCLIP_SPHERICAL_HARMONIC_INDEX
#define SHCLIP_SPHERICAL_HARMONIC_INDEX
int shclip_spherical_harmonic_index(int band, int m) {
  return band * (band + 1) + m;
}
#endif

// sum + weight * value; for four nodes (vec4) the four products are added one after the other, in
// the order x, y, z, w, so that every sum receives the nodes' terms in the order, and with the
// rounding, of four one-node calls.
#ifndef SHCLIP_ADD_WEIGHTED
#define SHCLIP_ADD_WEIGHTED
float shclip_add_weighted(float sum, float weight, float value) {
  return sum + weight * value;
}
float shclip_add_weighted(float sum, vec4 weight, vec4 value) {
  sum += weight.x * value.x;
  sum += weight.y * value.y;
  sum += weight.z * value.z;
  sum += weight.w * value.w;
  return sum;
}
#endif

// Adds weight * y_i(direction) to sums[i] for the order^2 basis functions (any non-zero length
// direction; it is normalised) and leaves the rest; an order outside 1..SHCLIP_MAX_ORDER adds
// nothing. Normalised associated-Legendre functions divided by sin^m(theta),
//   Q(l,m) = K(l,m) P(l,m)(z) / sin^m(theta), a polynomial in z = cos(theta):
//   Q(0,0) = 1/sqrt(4 pi),  Q(m,m) = -sqrt((2m+1)/(2m)) Q(m-1,m-1)  (Condon-Shortley sign),
//   Q(m+1,m) = sqrt(2m+3) z Q(m,m),
//   Q(l,m) = a(l,m) (z Q(l-1,m) - b(l,m) Q(l-2,m)),  a = sqrt((4l^2-1)/(l^2-m^2)),
//            b = sqrt(((l-1)^2-m^2)/(4(l-1)^2-1)),
// run about the nearer pole, as the C++ float path does (spherical_harmonics.cpp,
// legendre_column_about_the_pole, which derives it): near z = +-1 the recurrence in z loses ~l^2 eps
// and z itself is known only to ~eps. With |z| = 1 - w, w = (x^2 + y^2) / (1 + |z|),
// r = Q(l,m)(1) / Q(l-1,m)(1) and D(l) = Q(l,m) - r Q(l-1,m):
//   D(m+1) = -sqrt(2m+3) w Q(m,m),  Q(m+1,m) = sqrt(2m+3) Q(m,m) + D(m+1),
//   D(l) = (a - r) D(l-1) - a w Q(l-1,m),  Q(l,m) = r Q(l-1,m) + D(l),
// and Q(l,m)(z) = (-1)^(l+m) Q(l,m)(|z|) (the coefficients are generated tables);
// the azimuthal factors sin^m(theta) cos(m phi) and sin^m(theta) sin(m phi) are the real and
// imaginary parts of (x + i y)^m, so no trigonometric function is called. Summing in place
// (the small-polygon rule's nodes) saves a loop over the N^2 values per call, and the l loop takes
// SHCLIP_SPHERICAL_HARMONIC_STEPS_PER_LOOP_ITERATION bands per iteration (the same steps, in the
// same order, as one per iteration): both count on CPU drivers, whose loops stop after 65535
// iterations per invocation (small_polygon_cubature.glsl: SHCLIP_SMALL_POLYGON_LOOP_BUDGET).
//
// The sum is written once, as SHCLIP_SUM_WEIGHTED_SPHERICAL_HARMONICS(Real), for one direction
// (Real = float) and for four at once (Real = vec4: the small-polygon rule's nodes four per call,
// so its loops iterate a quarter as often; each lane computes what the one-direction sum computes).
// In scope: int order; Real x, y (the unit directions' components), distance_from_pole (w) and
// pole_sign (the sign of z, +-1), and weight; the sums.
#ifndef SHCLIP_ADD_WEIGHTED_SPHERICAL_HARMONICS
#define SHCLIP_ADD_WEIGHTED_SPHERICAL_HARMONICS
#define SHCLIP_SPHERICAL_HARMONIC_STEPS_PER_LOOP_ITERATION 4
// Band `band` of the (fixed) m: Q(band, m) and D(band) from Q(band - 1, m) and D(band - 1) (band >= m + 2),
// added with its azimuthal factors to the sums; nothing at or past the order.
#define SHCLIP_ADD_SPHERICAL_HARMONIC_BAND(Real, band)                                                 \
  if ((band) < order) {                                                                                \
    vec3 step = shclip_spherical_harmonic_recurrence[SHCLIP_SPHERICAL_HARMONIC_RECURRENCE_OFFSET(band) + m]; \
    difference = step.z * difference - step.x * distance_from_pole * current;                          \
    current = step.y * current + difference;                                                           \
    band_sign = band_sign * pole_sign;                                                                 \
    SHCLIP_ADD_SPHERICAL_HARMONIC_VALUES(Real, band)                                                   \
  }
// Q(band, m) (`current`, with its sign `band_sign`) times the azimuthal factors, added to the sums.
#define SHCLIP_ADD_SPHERICAL_HARMONIC_VALUES(Real, band)                                               \
  if (m == 0) {                                                                                        \
    int index = shclip_spherical_harmonic_index(band, 0);                                              \
    sums[index] = shclip_add_weighted(sums[index], weight, band_sign * current);                       \
  } else {                                                                                             \
    Real signed_value = band_sign * current;                                                           \
    Real cosine_value = SHCLIP_SQRT2 * signed_value * cos_part, sine_value = SHCLIP_SQRT2 * signed_value * sin_part; \
    int cosine_index = shclip_spherical_harmonic_index(band, m), sine_index = shclip_spherical_harmonic_index(band, -m); \
    sums[cosine_index] = shclip_add_weighted(sums[cosine_index], weight, cosine_value);               \
    sums[sine_index] = shclip_add_weighted(sums[sine_index], weight, sine_value);                     \
  }
#define SHCLIP_SUM_WEIGHTED_SPHERICAL_HARMONICS(Real)                                                  \
  Real cos_part = Real(1.0), sin_part = Real(0.0); /* (x + i y)^m */                                   \
  for (int m = 0; m < order; ++m) {                                                                    \
    float diagonal = shclip_spherical_harmonic_diagonal[m];                                            \
    if (m > 0) {                                                                                       \
      Real next_cos = cos_part * x - sin_part * y;                                                     \
      sin_part = cos_part * y + sin_part * x;                                                          \
      cos_part = next_cos;                                                                             \
    }                                                                                                  \
    /* Q(l,m) at |z| starting at l = m, D(l), (+-1)^(l-m) */                                          \
    Real current = Real(diagonal), difference = Real(0.0), band_sign = Real(1.0);                      \
    SHCLIP_ADD_SPHERICAL_HARMONIC_VALUES(Real, m)                                                      \
    if (m + 1 < order) {                                                                               \
      float first_off_diagonal = shclip_spherical_harmonic_first_off_diagonal[m];                      \
      difference = -first_off_diagonal * distance_from_pole * current;                                 \
      current = first_off_diagonal * current + difference;                                             \
      band_sign = band_sign * pole_sign;                                                               \
      SHCLIP_ADD_SPHERICAL_HARMONIC_VALUES(Real, m + 1)                                                \
    }                                                                                                  \
    for (int l = m + 2; l < order; l += SHCLIP_SPHERICAL_HARMONIC_STEPS_PER_LOOP_ITERATION) {          \
      SHCLIP_ADD_SPHERICAL_HARMONIC_BAND(Real, l)                                                      \
      SHCLIP_ADD_SPHERICAL_HARMONIC_BAND(Real, l + 1)                                                  \
      SHCLIP_ADD_SPHERICAL_HARMONIC_BAND(Real, l + 2)                                                  \
      SHCLIP_ADD_SPHERICAL_HARMONIC_BAND(Real, l + 3)                                                  \
    }                                                                                                  \
  }

// 1 - |z| of a unit direction, as (x^2 + y^2) / (1 + |z|): to a few ulp of itself near the poles.
float shclip_distance_from_pole(vec3 unit_direction) {
  return (unit_direction.x * unit_direction.x + unit_direction.y * unit_direction.y) / (1.0 + abs(unit_direction.z));
}
// The sign of z, +-1 (+1 at z = 0).
float shclip_pole_sign(vec3 unit_direction) { return unit_direction.z < 0.0 ? -1.0 : 1.0; }

void shclip_add_weighted_spherical_harmonics(int order, vec3 direction, float weight,
                                             inout float sums[SHCLIP_MAX_COEFFICIENT_COUNT]) {
  if (!(order >= 1 && order <= SHCLIP_MAX_ORDER)) return;
  vec3 u = shclip_normalize(direction);
  float x = u.x, y = u.y, distance_from_pole = shclip_distance_from_pole(u), pole_sign = shclip_pole_sign(u);
  SHCLIP_SUM_WEIGHTED_SPHERICAL_HARMONICS(float)
}

// The same for four directions at once: sums[i] += weight.x y_i(direction0) + ... + weight.w
// y_i(direction3), added in that order (the four one-direction calls' results, bit for bit where
// the compiler fuses no multiply-add differently).
void shclip_add_weighted_spherical_harmonics_of_four(int order, vec3 direction0, vec3 direction1, vec3 direction2,
                                                     vec3 direction3, vec4 weight,
                                                     inout float sums[SHCLIP_MAX_COEFFICIENT_COUNT]) {
  if (!(order >= 1 && order <= SHCLIP_MAX_ORDER)) return;
  vec3 u0 = shclip_normalize(direction0), u1 = shclip_normalize(direction1);
  vec3 u2 = shclip_normalize(direction2), u3 = shclip_normalize(direction3);
  vec4 x = vec4(u0.x, u1.x, u2.x, u3.x), y = vec4(u0.y, u1.y, u2.y, u3.y);
  vec4 distance_from_pole = vec4(shclip_distance_from_pole(u0), shclip_distance_from_pole(u1),
                                 shclip_distance_from_pole(u2), shclip_distance_from_pole(u3));
  vec4 pole_sign = vec4(shclip_pole_sign(u0), shclip_pole_sign(u1), shclip_pole_sign(u2), shclip_pole_sign(u3));
  SHCLIP_SUM_WEIGHTED_SPHERICAL_HARMONICS(vec4)
}
#endif

// Writes the order^2 basis functions at `direction` to values[0 .. order^2 - 1] and 0 to the
// rest (all zeros for an order outside 1..SHCLIP_MAX_ORDER): the sums above from zero, weight 1.
#ifndef SHCLIP_EVALUATE_SPHERICAL_HARMONICS
#define SHCLIP_EVALUATE_SPHERICAL_HARMONICS
void shclip_evaluate_spherical_harmonics(int order, vec3 direction,
                                         out float values[SHCLIP_MAX_COEFFICIENT_COUNT]) {
  for (int i = 0; i < SHCLIP_MAX_COEFFICIENT_COUNT; ++i) values[i] = 0.0;
  shclip_add_weighted_spherical_harmonics(order, direction, 1.0, values);
}
#endif

// Legendre polynomial P_band(t) by Bonnet's three-term recurrence.
#ifndef SHCLIP_LEGENDRE_POLYNOMIAL
#define SHCLIP_LEGENDRE_POLYNOMIAL
float shclip_legendre_polynomial(int band, float t) {
  if (band == 0) return 1.0;
  float previous = 1.0, current = t;
  for (int k = 2; k <= band; ++k) {
    float next = (float(2 * k - 1) * t * current - float(k - 1) * previous) / float(k);
    previous = current;
    current = next;
  }
  return current;
}
#endif
