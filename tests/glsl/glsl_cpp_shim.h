// A tiny GLSL-to-C++ shim: just enough of GLSL's vec2/vec3 and built-ins to compile the shclip
// GLSL library as C++ (tests/glsl/glsl_shim_instance.inc), so its numerics can be tested against
// the C++ reference without a GPU. Compile the including translation unit with
// -fsingle-precision-constant (GLSL literals are float) and -ffp-contract=off (like the reference).
// The library keeps to the subset this shim covers: structs are passed by value (`in`), only arrays
// are `out` parameters (a C++ array parameter is a pointer, so writes reach the caller).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstring>

namespace shclip_glsl_shim {

using uint = unsigned;

struct vec2 {
  float x = 0, y = 0;
  vec2() = default;
  explicit vec2(float s) : x(s), y(s) {}
  vec2(float x_, float y_) : x(x_), y(y_) {}
  vec2 operator-() const { return {-x, -y}; }
};

struct vec3 {
  float x = 0, y = 0, z = 0;
  vec3() = default;
  explicit vec3(float s) : x(s), y(s), z(s) {}
  vec3(float x_, float y_, float z_) : x(x_), y(y_), z(z_) {}
  vec3 operator+(const vec3& o) const { return {x + o.x, y + o.y, z + o.z}; }
  vec3 operator-(const vec3& o) const { return {x - o.x, y - o.y, z - o.z}; }
  vec3 operator-() const { return {-x, -y, -z}; }
  vec3 operator*(float s) const { return {x * s, y * s, z * s}; }
  vec3 operator/(float s) const { return {x / s, y / s, z / s}; }
  vec3& operator+=(const vec3& o) { x += o.x; y += o.y; z += o.z; return *this; }
};
inline vec3 operator*(float s, const vec3& v) { return v * s; }

// vec4: texels, and four small-polygon nodes at once (spherical_harmonics.glsl); component-wise
// arithmetic as in GLSL.
struct vec4 {
  float x = 0, y = 0, z = 0, w = 0;
  vec4() = default;
  explicit vec4(float s) : x(s), y(s), z(s), w(s) {}
  vec4(float x_, float y_, float z_, float w_) : x(x_), y(y_), z(z_), w(w_) {}
  vec4 operator+(const vec4& o) const { return {x + o.x, y + o.y, z + o.z, w + o.w}; }
  vec4 operator-(const vec4& o) const { return {x - o.x, y - o.y, z - o.z, w - o.w}; }
  vec4 operator*(const vec4& o) const { return {x * o.x, y * o.y, z * o.z, w * o.w}; }
  vec4 operator-() const { return {-x, -y, -z, -w}; }
  vec4 operator*(float s) const { return {x * s, y * s, z * s, w * s}; }
  vec4 operator/(float s) const { return {x / s, y / s, z / s, w / s}; }
};
inline vec4 operator*(float s, const vec4& v) { return v * s; }

inline float dot(const vec3& a, const vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline vec3 cross(const vec3& a, const vec3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline float abs(float x) { return std::fabs(x); }
inline float min(float a, float b) { return std::fmin(a, b); }
inline float max(float a, float b) { return std::fmax(a, b); }
inline int min(int a, int b) { return std::min(a, b); }
inline int max(int a, int b) { return std::max(a, b); }
inline float clamp(float x, float lo, float hi) { return std::fmin(std::fmax(x, lo), hi); }
inline float sqrt(float x) { return std::sqrt(x); }
inline float floor(float x) { return std::floor(x); }
inline float ceil(float x) { return std::ceil(x); }
inline float log(float x) { return std::log(x); }
inline float acosh(float x) { return std::acosh(x); }
inline float pow(float x, float y) { return std::pow(x, y); }
inline float frexp(float x, int& exponent) { return std::frexp(x, &exponent); }
inline float ldexp(float x, int exponent) { return std::ldexp(x, exponent); }
inline uint floatBitsToUint(float x) {
  uint bits;
  std::memcpy(&bits, &x, sizeof bits);
  return bits;
}

}  // namespace shclip_glsl_shim
