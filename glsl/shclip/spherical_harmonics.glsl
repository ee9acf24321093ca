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

// Adds weight * y_i(direction) to sums[i] for the order^2 basis functions (any non-zero length
// direction; it is normalised) and leaves the rest; an order outside 1..SHCLIP_MAX_ORDER adds
// nothing. Normalised associated-Legendre functions divided by sin^m(theta),
//   Q(l,m) = K(l,m) P(l,m)(z) / sin^m(theta), a polynomial in z = cos(theta):
//   Q(0,0) = 1/sqrt(4 pi),  Q(m,m) = -sqrt((2m+1)/(2m)) Q(m-1,m-1)  (Condon-Shortley sign),
//   Q(m+1,m) = sqrt(2m+3) z Q(m,m),
//   Q(l,m) = a(l,m) (z Q(l-1,m) - b(l,m) Q(l-2,m)),  a = sqrt((4l^2-1)/(l^2-m^2)),
//            b = sqrt(((l-1)^2-m^2)/(4(l-1)^2-1))   (the coefficients are generated tables);
// the azimuthal factors sin^m(theta) cos(m phi) and sin^m(theta) sin(m phi) are the real and
// imaginary parts of (x + i y)^m, so no trigonometric function is called. Summing in place
// (the small-polygon rule's nodes) saves a loop over the N^2 values per call, and the l loop takes
// SHCLIP_SPHERICAL_HARMONIC_STEPS_PER_LOOP_ITERATION bands per iteration (the same steps, in the
// same order, as one per iteration): both count on CPU drivers, whose loops stop after 65535
// iterations per invocation (small_polygon_cubature.glsl: SHCLIP_SMALL_POLYGON_LOOP_BUDGET).
#ifndef SHCLIP_ADD_WEIGHTED_SPHERICAL_HARMONICS
#define SHCLIP_ADD_WEIGHTED_SPHERICAL_HARMONICS
#define SHCLIP_SPHERICAL_HARMONIC_STEPS_PER_LOOP_ITERATION 4
// Band `band` of the (fixed) m: Q(band, m) from Q(band - 1, m) and Q(band - 2, m) (band >= m + 2),
// added with its azimuthal factors to the sums; nothing at or past the order.
#define SHCLIP_ADD_SPHERICAL_HARMONIC_BAND(band)                                                       \
  if ((band) < order) {                                                                                \
    vec2 ab = shclip_spherical_harmonic_recurrence[SHCLIP_SPHERICAL_HARMONIC_RECURRENCE_OFFSET(band) + m]; \
    float next = ab.x * (z * current - ab.y * previous);                                               \
    previous = current;                                                                                \
    current = next;                                                                                    \
    SHCLIP_ADD_SPHERICAL_HARMONIC_VALUES(band)                                                         \
  }
// Q(band, m) (`current`) times the azimuthal factors, added to the sums.
#define SHCLIP_ADD_SPHERICAL_HARMONIC_VALUES(band)                                                     \
  if (m == 0) {                                                                                        \
    sums[shclip_spherical_harmonic_index(band, 0)] += weight * current;                                \
  } else {                                                                                             \
    float cosine_value = SHCLIP_SQRT2 * current * cos_part, sine_value = SHCLIP_SQRT2 * current * sin_part; \
    sums[shclip_spherical_harmonic_index(band, m)] += weight * cosine_value;                           \
    sums[shclip_spherical_harmonic_index(band, -m)] += weight * sine_value;                            \
  }
void shclip_add_weighted_spherical_harmonics(int order, vec3 direction, float weight,
                                             inout float sums[SHCLIP_MAX_COEFFICIENT_COUNT]) {
  if (!(order >= 1 && order <= SHCLIP_MAX_ORDER)) return;
  vec3 u = shclip_normalize(direction);
  float z = u.z;
  float cos_part = 1.0, sin_part = 0.0;  // (x + i y)^m
  for (int m = 0; m < order; ++m) {
    float diagonal = shclip_spherical_harmonic_diagonal[m];
    if (m > 0) {
      float next_cos = cos_part * u.x - sin_part * u.y;
      sin_part = cos_part * u.y + sin_part * u.x;
      cos_part = next_cos;
    }
    float previous = 0.0, current = diagonal;  // Q(l-1,m), Q(l,m) starting at l = m
    SHCLIP_ADD_SPHERICAL_HARMONIC_VALUES(m)
    if (m + 1 < order) {
      previous = current;
      current = shclip_spherical_harmonic_first_off_diagonal[m] * z * previous;
      SHCLIP_ADD_SPHERICAL_HARMONIC_VALUES(m + 1)
    }
    for (int l = m + 2; l < order; l += SHCLIP_SPHERICAL_HARMONIC_STEPS_PER_LOOP_ITERATION) {
      SHCLIP_ADD_SPHERICAL_HARMONIC_BAND(l)
      SHCLIP_ADD_SPHERICAL_HARMONIC_BAND(l + 1)
      SHCLIP_ADD_SPHERICAL_HARMONIC_BAND(l + 2)
      SHCLIP_ADD_SPHERICAL_HARMONIC_BAND(l + 3)
    }
  }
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
