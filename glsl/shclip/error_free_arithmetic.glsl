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
