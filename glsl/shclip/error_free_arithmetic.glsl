// shclip GLSL library: error-free transformations in float (C++: the reference forms the same
// quantities in the next wider type instead). Used where a result is a small difference of large
// products: the orientation of slivers (small_polygon_cubature.glsl) and the cross product of
// nearly antipodal vertices (solid_angle.glsl).
// Error-free transformations in float: a + b = s + e exactly (Knuth's TwoSum) and a b = p + e
// exactly (Dekker's TwoProduct with Veltkamp's split, no fma needed). `precise` keeps the
// compiler from reassociating or fusing them (the C++ shim compiles them with strict IEEE float).
#if defined(__cplusplus)
#define SHCLIP_PRECISE
#else
#define SHCLIP_PRECISE precise
#endif
#ifndef SHCLIP_TWO_SUM
#define SHCLIP_TWO_SUM
vec2 shclip_two_sum(float a, float b) {
  SHCLIP_PRECISE float s = a + b;
  SHCLIP_PRECISE float z = s - a;
  SHCLIP_PRECISE float e = (a - (s - z)) + (b - z);
  return vec2(s, e);
}
vec2 shclip_veltkamp_split(float a) {
  SHCLIP_PRECISE float c = 4097.0 * a;  // 2^12 + 1: halves of 12 bits
  SHCLIP_PRECISE float high = c - (c - a);
  SHCLIP_PRECISE float low = a - high;
  return vec2(high, low);
}
vec2 shclip_two_product(float a, float b) {
  SHCLIP_PRECISE float p = a * b;
  vec2 x = shclip_veltkamp_split(a), y = shclip_veltkamp_split(b);
  SHCLIP_PRECISE float e = ((x.x * y.x - p) + x.x * y.y + x.y * y.x) + x.y * y.y;
  return vec2(p, e);
}
// Neumaier's compensated summation: sum.x the running sum, sum.y the accumulated corrections.
vec2 shclip_compensated_add(vec2 sum, float x) {
  SHCLIP_PRECISE float t = sum.x + x;
  SHCLIP_PRECISE float correction = abs(sum.x) >= abs(x) ? (sum.x - t) + x : (x - t) + sum.x;
  return vec2(t, sum.y + correction);
}
#endif

// Compensated (float-float) pairs: a value carried as x + y of a vec2, about twice the digits of a
// float (port of cpu_reference/compensated_arithmetic.h; the "sloppy" double-word forms of Joldes,
// Muller & Popescu 2017). The zonal integrals of the ZHF route keep their cosine-power moments in
// them (zonal_integrals_axial_moments.glsl).
#ifndef SHCLIP_PAIR_ARITHMETIC
#define SHCLIP_PAIR_ARITHMETIC
vec2 shclip_pair_add(vec2 x, vec2 y) {
  vec2 sum = shclip_two_sum(x.x, y.x);
  SHCLIP_PRECISE float low = sum.y + (x.y + y.y);
  return shclip_two_sum(sum.x, low);
}
vec2 shclip_pair_multiply(vec2 x, vec2 y) {
  vec2 product = shclip_two_product(x.x, y.x);
  SHCLIP_PRECISE float low = product.y + (x.x * y.y + x.y * y.x);
  return shclip_two_sum(product.x, low);
}
vec2 shclip_pair_scale(vec2 x, float y) {
  vec2 product = shclip_two_product(x.x, y);
  SHCLIP_PRECISE float low = product.y + x.y * y;
  return shclip_two_sum(product.x, low);
}
// x / divisor for a positive integer divisor (exact in float): the remainder x.x - q divisor is
// exact (q divisor = p + e exactly, and x.x - p is exact by Sterbenz's lemma, q being x.x / divisor
// rounded).
vec2 shclip_pair_divide(vec2 x, int divisor) {
  float d = float(divisor);
  SHCLIP_PRECISE float quotient = x.x / d;
  vec2 product = shclip_two_product(quotient, d);
  SHCLIP_PRECISE float remainder = (x.x - product.x) - product.y;
  SHCLIP_PRECISE float low = (remainder + x.y) / d;
  return shclip_two_sum(quotient, low);
}
vec2 shclip_pair_dot(vec3 a, vec3 b) {
  vec2 sum = shclip_pair_add(shclip_two_product(a.x, b.x), shclip_two_product(a.y, b.y));
  return shclip_pair_add(sum, shclip_two_product(a.z, b.z));
}
#endif
