// shclip host, the `mc` method: an unbiased Monte Carlo estimate of the direct (unshadowed)
// radiance that one polygon light sends off a surface point towards the viewer,
//
//   L_out = integral over the light's solid angle, above the horizon, of  L_light f(v, l) cos(theta_l) dl,
//
// with f the shared BRDF (glsl/shclip/ggx_brdf.glsl: Lambert + GGX). Averaged over frames it
// converges to the `reference` method's image (host/reference/polygon_light_integral.h). Each of
// the sample_count iterations takes one light sample and one BRDF sample and combines them with
// multiple importance sampling (Veach 1997, "Robust Monte Carlo Methods for Light Transport
// Simulation", PhD thesis, ch. 9; Veach & Guibas 1995):
//
//   light sampling   directions uniform in SOLID ANGLE over the light polygon clipped to the
//                    horizon (Arvo 1995, "Stratified Sampling of Spherical Triangles", SIGGRAPH),
//                    the polygon taken as a fan of spherical triangles, one picked with probability
//                    proportional to its solid angle: pdf = 1 / (total solid angle). Preferred over
//                    uniform AREA sampling of the planar polygon (pdf = d^2 / (A cos theta_light)),
//                    whose pdf blows up for lights close to the point or seen at grazing angles.
//   BRDF sampling    GGX visible normals for the specular lobe (Heitz 2018, "Sampling the GGX
//                    Distribution of Visible Normals", JCGT 7(4)) and cosine-weighted directions
//                    for the Lambert lobe (Malley's method), the lobe chosen with a probability
//                    proportional to its approximate albedo (shclip_mc_specular_lobe_probability);
//                    pdf = the mixture.
//   ray - polygon    a BRDF-sampled direction counts if the ray from the point along it hits the
//                    (clipped) light polygon: for a planar polygon and a point off its plane that is
//                    the direction lying in the cone over the polygon, tested on the same fan of
//                    triangles (three edge-plane signs per triangle).
//   MIS              the power heuristic with beta = 2 (Veach 1997, sec. 9.2.4) by default, or the
//                    balance heuristic with #define SHCLIP_MC_MIS_HEURISTIC 1.
//
// Sidedness follows host/scene/polygon_light.h: the light's front is the side from which its
// vertices run counter-clockwise (Newell normal), a one-sided light gives 0 to a point behind its
// plane, a two-sided light lights both sides; a point in the light's plane gets 0. The part of the
// light below the point's horizon contributes 0 (the polygon is clipped to it), and so does a view
// at or below the horizon. No shadows by default: the scene is unshadowed, like the reference;
// SHCLIP_MC_INTEGRAND 1 or 2 (below) multiplies each sample by its visibility V or by V - 1.
//
// Concave lights: the fan of a concave polygon has triangles of both orientations that overlap.
// Each fan triangle carries the sign s_t = +-1 of its winding relative to the polygon's, so that
// sum_t s_t 1_t(l) is exactly the polygon's indicator. The light estimate is s_t g(l) w / p and the
// BRDF estimate (sum_t s_t 1_t(l)) g(l) w / p: both unbiased. For MIS the light "pdf" at l is
// c(l) / Omega_total with c(l) the number of fan triangles containing l (1 inside a convex
// polygon); any weights that sum to 1 keep the combination unbiased (Veach 1997, sec. 9.2.2).
//
// Random numbers: a counter-based generator, no state: the number of dimension d of sample i is
// PCG-hash(d + PCG-hash(i + base)), base = PCG-hash(seed.z + PCG-hash(seed.y + PCG-hash(seed.x)))
// (the "pcg" hash of Jarzynski & Olano 2020, "Hash Functions for GPU Rendering", JCGT 9(3); the
// nested form is their recommended way to hash several inputs). A renderer passes
// seed = uvec3(pixel.x, pixel.y, frame * light_count + light_index): every (pixel, frame, light,
// sample, dimension) gets its own number, reproducibly.
//
// Entry point (directions and positions in world space; view need not be unit length):
//   vec3 shclip_mc_estimate_polygon_light(vec3 position, vec3 normal, vec3 view, ShclipGgxMaterial material,
//                                         vec3 light_vertices[SHCLIP_MC_MAX_LIGHT_VERTICES], int vertex_count,
//                                         vec3 radiance, bool two_sided, uvec3 seed, int sample_count)
// returns the mean of sample_count iterations (0 for sample_count <= 0). Include it with the
// library's glsl/ folder on the include path (it includes "shclip/ggx_brdf.glsl"), or resolve it
// with shclip-resolve-glsl-includes -I glsl.
//
// Written for CPU drivers too (glsl/README.md): loops have run-time bounds and no return, break or
// continue inside; only arrays would be out parameters (none here), structs are passed by value.
// Tested on the CPU by compiling it as C++ (host/monte_carlo/monte_carlo_glsl_shim.cpp).
#include "shclip/ggx_brdf.glsl"

// Compile-time settings (#define before this include).
//   SHCLIP_MC_MAX_LIGHT_VERTICES   vertices a light may have (host/scene: at most 8). Default 8.
//   SHCLIP_MC_MIS_HEURISTIC        2 (default): power heuristic, beta = 2; 1: balance heuristic.
//   SHCLIP_MC_STRATEGY             0 (default): both strategies with MIS; 1: light sampling only;
//                                  2: BRDF sampling only (unbiased too, for comparisons and
//                                  debugging: README.md gives the variance of each).
//   SHCLIP_MC_EMISSION_FACTOR(light, l)
//                                  optional: a factor of the light's radiance along the sample
//                                  direction l (shading frame, towards the light; the world
//                                  direction is shclip_mc_world_direction(light, l)), for a
//                                  band-limited emission profile (host/render's lighting.frag);
//                                  undefined: uniform emission
//   SHCLIP_MC_INTEGRAND            0 (default): L f cos, unshadowed; 1: V L f cos, shadowed;
//                                  2: (V - 1) L f cos, the occluded residual of a control variate
//                                  (Belcour et al. 2018, Sec. 5.2, Eq. 17: the unshadowed integral
//                                  computed exactly plus this estimate is the shadowed radiance;
//                                  each sample's value is <= 0 and is kept as is, never clamped).
//                                  V is 1 when the segment from the point to the sample's point on
//                                  the light is unblocked, else 0. With 1 or 2 the includer defines
//                                  before this include
//                                    float shclip_mc_segment_visibility(vec3 origin, vec3 direction, float t_max)
//                                  (1 when nothing blocks origin + t direction for 0 < t < t_max;
//                                  direction unit, world space; e.g. triangle_bvh_visibility.glsl)
//                                  and SHCLIP_MC_VISIBILITY_EPSILON (a length, may be a uniform):
//                                  the segment starts at the point moved by epsilon along the
//                                  shading normal (off the receiver's own surface) and ends
//                                  epsilon (in t) before the light's plane (so neither the light
//                                  nor a surface in its plane blocks it).
#ifndef SHCLIP_MC_MAX_LIGHT_VERTICES
#define SHCLIP_MC_MAX_LIGHT_VERTICES 8
#endif
#ifndef SHCLIP_MC_MIS_HEURISTIC
#define SHCLIP_MC_MIS_HEURISTIC 2
#endif
#ifndef SHCLIP_MC_STRATEGY
#define SHCLIP_MC_STRATEGY 0
#endif
#ifndef SHCLIP_MC_INTEGRAND
#define SHCLIP_MC_INTEGRAND 0
#endif
// Clipping an n-gon to a plane keeps at most n vertices and adds two per run of kept ones, so at
// most 3n/2 vertices; a fan over them has at most that minus 2 triangles.
#define SHCLIP_MC_MAX_CLIPPED_VERTICES ((3 * SHCLIP_MC_MAX_LIGHT_VERTICES) / 2)
#define SHCLIP_MC_MAX_FAN_TRIANGLES (SHCLIP_MC_MAX_CLIPPED_VERTICES - 2)

// ---------------------------------------------------------------------------------------------
// Random numbers.

// The "pcg" hash: one step of a PCG-RXS-M-XS 32-bit generator applied to the input (Jarzynski &
// Olano 2020, "Hash Functions for GPU Rendering", JCGT 9(3); O'Neill 2014, "PCG").
#ifndef SHCLIP_MC_PCG_HASH
#define SHCLIP_MC_PCG_HASH
uint shclip_mc_pcg_hash(uint value) {
  uint state = value * 747796405u + 2891336453u;
  uint word = ((state >> ((state >> 28u) + 4u)) ^ state) * 277803737u;
  return (word >> 22u) ^ word;
}
// The per-call base of the generator from the caller's seed (see the header).
uint shclip_mc_random_base(uvec3 seed) {
  return shclip_mc_pcg_hash(seed.z + shclip_mc_pcg_hash(seed.y + shclip_mc_pcg_hash(seed.x)));
}
// A float in [0, 1): the top 24 bits of the hash of (sample, dimension), exactly representable.
float shclip_mc_random(uint base, int sample_index, int dimension) {
  uint bits = shclip_mc_pcg_hash(uint(dimension) + shclip_mc_pcg_hash(uint(sample_index) + base));
  return float(bits >> 8u) * (1.0 / 16777216.0);
}
#endif

// ---------------------------------------------------------------------------------------------
// Small helpers.

#ifndef SHCLIP_MC_HELPERS
#define SHCLIP_MC_HELPERS
vec3 shclip_mc_multiply(vec3 a, vec3 b) {
  return vec3(a.x * b.x, a.y * b.y, a.z * b.z);
}
// v - (v . unit_axis) unit_axis, normalised: the unit vector orthogonal to unit_axis in the plane
// of both (pbrt-v4's GramSchmidt). A v (nearly) parallel to the axis gives a non-finite vector,
// which the callers reject.
vec3 shclip_mc_orthonormal_part(vec3 v, vec3 unit_axis) {
  return shclip_normalize(v - unit_axis * shclip_dot(v, unit_axis));
}
float shclip_mc_max_component(vec3 v) {
  return max(v.x, max(v.y, v.z));
}
#endif

// ---------------------------------------------------------------------------------------------
// Light sampling: uniform directions in a spherical triangle.

// The solid angle of the spherical triangle of the unit vectors a, b, c (either orientation):
// tan(Omega / 2) = |det[a, b, c]| / (1 + a.b + b.c + c.a) (Van Oosterom & Strackee 1983, "The Solid
// Angle of a Plane Triangle", IEEE Trans. Biomed. Eng.); atan2 keeps it right above pi, and
// shclip_atan2 keeps full relative precision for tiny triangles (where alpha + beta + gamma - pi
// would cancel).
#ifndef SHCLIP_MC_SPHERICAL_TRIANGLE_SOLID_ANGLE
#define SHCLIP_MC_SPHERICAL_TRIANGLE_SOLID_ANGLE
float shclip_mc_spherical_triangle_solid_angle(vec3 a, vec3 b, vec3 c) {
  float determinant = abs(shclip_determinant(a, b, c));
  float denominator = 1.0 + shclip_dot(a, b) + shclip_dot(b, c) + shclip_dot(c, a);
  return 2.0 * shclip_atan2(determinant, denominator);
}
#endif

// A direction uniform in solid angle over the spherical triangle of the unit vectors a, b, c (of
// solid angle `solid_angle`, either orientation) from two uniform numbers. Arvo 1995, "Stratified
// Sampling of Spherical Triangles" (SIGGRAPH), in the form of pbrt-v4 (SampleSphericalTriangle):
//  1. u1 picks the sub-triangle (a, b, c') of area A' = u1 A, c' on the arc from a to c. With the
//     angle alpha at a, s = sin(A' - alpha), t = cos(A' - alpha), u = t - cos alpha,
//     v = s + sin alpha cos c (cos c = a . b), Arvo's eq. gives
//       cos b' = a . c' = ((v t - u s) cos alpha - v) / ((v s + u t) sin alpha).
//  2. u2 picks the point on the arc from b to c' with cos theta = 1 - u2 (1 - c'.b), which makes
//     the density uniform (the area swept grows linearly in 1 - cos theta).
// pbrt-v4 (SampleSphericalTriangle) writes the same with A' + pi and k1 = -u, k2 = -v. The angle
// alpha between the planes (a, b) and (a, c) is taken from the plane normals as cos and sin
// directly, never as an angle, so no acos is needed. Degenerate (zero-area) triangles give a
// non-finite result, which callers reject; they are never picked (probability 0) anyway.
// Precision: cos b' is near 1 for small u1, so in float sin b' = sqrt(1 - cos^2 b') is only good to
// about sqrt(epsilon) = 3e-4 rad there: samples within that angle of the edge (a, b) land on it.
// They stay in the triangle; the effect on an estimate (a few 1e-4 rad of displacement for a
// fraction of about 1e-3 of the samples) is far below the noise: 4 million iterations per
// configuration showed no bias at the 5e-5 relative level (host/monte_carlo/README.md).
#ifndef SHCLIP_MC_SAMPLE_SPHERICAL_TRIANGLE
#define SHCLIP_MC_SAMPLE_SPHERICAL_TRIANGLE
vec3 shclip_mc_sample_spherical_triangle(vec3 a, vec3 b, vec3 c, float solid_angle, float u1, float u2) {
  vec3 normal_ab = shclip_normalize(cross(a, b));
  vec3 normal_ca = shclip_normalize(cross(c, a));
  // alpha = the angle between normal_ab and -normal_ca.
  float cos_alpha = -shclip_dot(normal_ab, normal_ca);
  float sin_alpha = shclip_length(cross(normal_ab, normal_ca));
  float sub_area = u1 * solid_angle;  // A'
  float sin_sub_area = sin(sub_area), cos_sub_area = cos(sub_area);
  float s = sin_sub_area * cos_alpha - cos_sub_area * sin_alpha;  // sin(A' - alpha)
  float t = cos_sub_area * cos_alpha + sin_sub_area * sin_alpha;  // cos(A' - alpha)
  float u = t - cos_alpha;
  float v = s + sin_alpha * shclip_dot(a, b);
  float cos_b_prime = ((v * t - u * s) * cos_alpha - v) / ((v * s + u * t) * sin_alpha);
  cos_b_prime = clamp(cos_b_prime, -1.0, 1.0);
  float sin_b_prime = sqrt(max(0.0, 1.0 - cos_b_prime * cos_b_prime));
  vec3 c_prime = a * cos_b_prime + shclip_mc_orthonormal_part(c, a) * sin_b_prime;
  float cos_theta = 1.0 - u2 * (1.0 - shclip_dot(c_prime, b));
  float sin_theta = sqrt(max(0.0, 1.0 - cos_theta * cos_theta));
  return b * cos_theta + shclip_mc_orthonormal_part(c_prime, b) * sin_theta;
}
#endif

// ---------------------------------------------------------------------------------------------
// The light as the samplers see it: the polygon relative to the point, in the shading frame,
// clipped to the horizon z >= 0, as a fan (vertex 0, i + 1, i + 2) of spherical triangles.

#ifndef SHCLIP_MC_PREPARED_LIGHT
#define SHCLIP_MC_PREPARED_LIGHT
struct ShclipMcPreparedLight {
  vec3 vertices[SHCLIP_MC_MAX_CLIPPED_VERTICES];       // unit directions, shading frame
  float solid_angles[SHCLIP_MC_MAX_FAN_TRIANGLES];     // |Omega_t| of fan triangle t
  float winding_signs[SHCLIP_MC_MAX_FAN_TRIANGLES];    // s_t: +1 winds like the polygon, -1 against
  int triangle_count;                                   // 0: the light contributes nothing
  float total_solid_angle;                              // sum of |Omega_t|
  // The light's plane relative to the point in the shading frame: dot(plane_normal, p) =
  // plane_offset for its points p (the Newell normal and its product with the vertex mean), and
  // the point and its shading frame in world space (set by shclip_mc_estimate_polygon_light):
  // what a shadow ray needs (SHCLIP_MC_INTEGRAND 1 and 2).
  vec3 plane_normal;
  float plane_offset;
  vec3 world_position;
  ShclipShadingFrame frame;
};

// vertices: the light's vertices relative to the point, in the shading frame (any lengths).
// Returns triangle_count 0 when the point is behind a one-sided light, in the light's plane, or
// nothing of the light is above the horizon.
ShclipMcPreparedLight shclip_mc_prepare_light(vec3 vertices[SHCLIP_MC_MAX_LIGHT_VERTICES], int vertex_count,
                                              bool two_sided) {
  ShclipMcPreparedLight light;
  int count = clamp(vertex_count, 0, SHCLIP_MC_MAX_LIGHT_VERTICES);
  // The side of the plane: the Newell normal (2 x the vector area, towards the front) against the
  // centroid (the vertex mean). Positive: the point is behind the light.
  vec3 newell = vec3(0.0);
  vec3 vertex_sum = vec3(0.0);
  for (int i = 0; i < count; ++i) {
    newell += cross(vertices[i], vertices[i + 1 < count ? i + 1 : 0]);
    vertex_sum += vertices[i];
  }
  vec3 centroid_direction = count > 0 ? vertex_sum / float(count) : vec3(0.0);
  float side = shclip_dot(newell, centroid_direction);
  light.plane_normal = newell;
  light.plane_offset = side;
  light.world_position = vec3(0.0);
  light.frame = shclip_make_shading_frame(vec3(0.0, 0.0, 1.0), vec3(0.0, 0.0, 1.0));
  // side / (|newell| |centroid|) is the distance to the plane over the distance to the centroid;
  // below 64 float epsilons the point is in the plane within rounding (the fan's windings would be
  // noise): 0, as for a point exactly in the plane.
  float in_plane_threshold = 64.0 * SHCLIP_FLOAT_EPSILON * shclip_length(newell) * shclip_length(centroid_direction);
  if (!(abs(side) > in_plane_threshold)) side = 0.0;
  bool lit = (side < 0.0 || (two_sided && side > 0.0)) && shclip_is_finite(side);
  // Sutherland & Hodgman (1974) against the plane z = 0 (a general loop, convex or concave: a
  // concave polygon may come out as pieces joined along the horizon; their fan triangles cancel).
  int size = 0;
  int clip_count = lit ? count : 0;
  for (int i = 0; i < clip_count; ++i) {
    vec3 a = vertices[i];
    vec3 b = vertices[i + 1 < clip_count ? i + 1 : 0];
    if (a.z >= 0.0) {
      if (size < SHCLIP_MC_MAX_CLIPPED_VERTICES) light.vertices[size] = shclip_normalize(a);
      ++size;
    }
    if ((a.z > 0.0 && b.z < 0.0) || (a.z < 0.0 && b.z > 0.0)) {
      vec3 crossing = a + (b - a) * (a.z / (a.z - b.z));
      crossing.z = 0.0;  // exactly on the horizon
      if (size < SHCLIP_MC_MAX_CLIPPED_VERTICES) light.vertices[size] = shclip_normalize(crossing);
      ++size;
    }
  }
  size = size < 3 || size > SHCLIP_MC_MAX_CLIPPED_VERTICES ? 0 : size;
  // The fan. det[v0, v_t+1, v_t+2] has the sign of (the triangle's planar winding relative to the
  // polygon's) x (the side), so s_t = sign(det side).
  light.triangle_count = size > 2 ? size - 2 : 0;
  light.total_solid_angle = 0.0;
  for (int t = 0; t < light.triangle_count; ++t) {
    vec3 a = light.vertices[0], b = light.vertices[t + 1], c = light.vertices[t + 2];
    float solid_angle = shclip_mc_spherical_triangle_solid_angle(a, b, c);
    light.solid_angles[t] = shclip_is_finite(solid_angle) ? solid_angle : 0.0;
    light.winding_signs[t] = shclip_determinant(a, b, c) * side > 0.0 ? 1.0 : -1.0;
    light.total_solid_angle += light.solid_angles[t];
  }
  if (!(light.total_solid_angle > 0.0) || !shclip_is_finite(light.total_solid_angle)) light.triangle_count = 0;
  return light;
}
#endif

#ifndef SHCLIP_MC_LIGHT_SAMPLE
#define SHCLIP_MC_LIGHT_SAMPLE
struct ShclipMcLightSample {
  vec3 direction;       // unit, shading frame
  int triangle;         // the fan triangle it came from (-1: no sample)
  float winding_sign;   // s_t of that triangle
};

// Picks fan triangle t with probability Omega_t / Omega_total by u0 (inverting the running sum;
// the last triangle of non-zero solid angle when rounding runs past the end) and a direction
// uniform in it by (u1, u2): density 1 / Omega_total over the (convex) polygon.
ShclipMcLightSample shclip_mc_sample_light(ShclipMcPreparedLight light, float u0, float u1, float u2) {
  float target = u0 * light.total_solid_angle;
  float running_sum = 0.0;
  int chosen = -1;
  int last_nonempty = -1;
  for (int t = 0; t < light.triangle_count; ++t) {
    running_sum += light.solid_angles[t];
    if (chosen < 0 && target < running_sum && light.solid_angles[t] > 0.0) chosen = t;
    if (light.solid_angles[t] > 0.0) last_nonempty = t;
  }
  if (chosen < 0) chosen = last_nonempty;
  ShclipMcLightSample result;
  result.triangle = chosen;
  result.winding_sign = 0.0;
  result.direction = vec3(0.0, 0.0, 1.0);
  if (chosen >= 0) {
    result.winding_sign = light.winding_signs[chosen];
    result.direction = shclip_mc_sample_spherical_triangle(light.vertices[0], light.vertices[chosen + 1],
                                                            light.vertices[chosen + 2], light.solid_angles[chosen], u1,
                                                            u2);
    if (!shclip_is_finite(result.direction)) result.triangle = -1;
  }
  return result;
}
#endif

// The ray from the point along l against the light: x = the signed coverage sum_t s_t 1_t(l) (1 if
// the ray hits the polygon, 0 if it misses), y = the number of fan triangles containing l, at least
// 1 for the triangle `known_triangle` the direction was sampled from (-1 for none), so that
// rounding cannot put a light sample outside its own triangle. For a planar polygon and a point off
// its plane, "the ray hits the polygon" is "l lies in the cone over it", so the test is on the fan:
// l is in triangle (v0, b, c) if it is on the inner side of its three edge planes. Each diagonal's
// plane value d_k = (v0 x v_k) . l is computed once and used with opposite signs by the two
// triangles sharing it, with the edge (v0, b) open and (c, v0) closed, so that a direction on a
// diagonal counts in exactly one of them, whatever the rounding.
#ifndef SHCLIP_MC_LIGHT_COVERAGE
#define SHCLIP_MC_LIGHT_COVERAGE
vec2 shclip_mc_light_coverage(ShclipMcPreparedLight light, vec3 l, int known_triangle) {
  float signed_coverage = 0.0;
  float count = 0.0;
  vec3 v0 = light.vertices[0];
  float diagonal = light.triangle_count > 0 ? shclip_dot(cross(v0, light.vertices[1]), l) : 0.0;
  for (int t = 0; t < light.triangle_count; ++t) {
    vec3 b = light.vertices[t + 1], c = light.vertices[t + 2];
    float next_diagonal = shclip_dot(cross(v0, c), l);
    float s = shclip_determinant(v0, b, c) > 0.0 ? 1.0 : -1.0;
    bool inside = t == known_triangle ||
                  (s * diagonal > 0.0 && s * shclip_dot(cross(b, c), l) >= 0.0 && -s * next_diagonal >= 0.0);
    if (inside && light.solid_angles[t] > 0.0) {
      signed_coverage += light.winding_signs[t];
      count += 1.0;
    }
    diagonal = next_diagonal;
  }
  return vec2(signed_coverage, count);
}
#endif

// ---------------------------------------------------------------------------------------------
// BRDF sampling (shading frame: normal +z, view unit with view.z > 0).

// The probability of sampling the specular lobe: its approximate albedo over the sum of both,
// specular = mean over RGB of Schlick's F at the view's angle, F0 + (1 - F0)(1 - cos_o)^5 (the
// directional albedo of the GGX lobe without its masking loss), diffuse = mean of the Lambert
// albedo. 0 without a GGX lobe (alpha not > 0), 1 without a diffuse one, 1/2 for a black material.
#ifndef SHCLIP_MC_SPECULAR_LOBE_PROBABILITY
#define SHCLIP_MC_SPECULAR_LOBE_PROBABILITY
float shclip_mc_specular_lobe_probability(ShclipGgxMaterial material, vec3 view) {
  float w = shclip_schlick_fresnel_weight(view.z);
  float specular = ((material.f0.x + material.f0.y + material.f0.z) * (1.0 - w) + 3.0 * w) / 3.0;
  float diffuse = (material.diffuse_albedo.x + material.diffuse_albedo.y + material.diffuse_albedo.z) / 3.0;
  specular = shclip_ggx_alpha_is_valid(material.alpha) && shclip_is_finite(specular) ? max(specular, 0.0) : 0.0;
  diffuse = shclip_is_finite(diffuse) ? max(diffuse, 0.0) : 0.0;
  float sum = specular + diffuse;
  return sum > 0.0 ? specular / sum : (shclip_ggx_alpha_is_valid(material.alpha) ? 0.5 : 0.0);
}
#endif

// A GGX visible normal for the view, from two uniform numbers: Heitz 2018, "Sampling the GGX
// Distribution of Visible Normals", JCGT 7(4), listing 1 (isotropic alpha): stretch the view to the
// hemisphere configuration, sample the projected disk (warped onto the visible half), unstretch.
#ifndef SHCLIP_MC_SAMPLE_GGX_VISIBLE_NORMAL
#define SHCLIP_MC_SAMPLE_GGX_VISIBLE_NORMAL
vec3 shclip_mc_sample_ggx_visible_normal(float alpha, vec3 view, float u1, float u2) {
  vec3 stretched_view = shclip_normalize(vec3(alpha * view.x, alpha * view.y, view.z));
  float length_squared = stretched_view.x * stretched_view.x + stretched_view.y * stretched_view.y;
  vec3 t1 = length_squared > 0.0 ? vec3(-stretched_view.y, stretched_view.x, 0.0) / sqrt(length_squared)
                                 : vec3(1.0, 0.0, 0.0);
  vec3 t2 = cross(stretched_view, t1);
  float r = sqrt(u1);
  float phi = 2.0 * SHCLIP_PI * u2;
  float p1 = r * cos(phi);
  float p2 = r * sin(phi);
  float s = 0.5 * (1.0 + stretched_view.z);
  p2 = (1.0 - s) * sqrt(max(0.0, 1.0 - p1 * p1)) + s * p2;
  vec3 stretched_normal = t1 * p1 + t2 * p2 + stretched_view * sqrt(max(0.0, 1.0 - p1 * p1 - p2 * p2));
  return shclip_normalize(vec3(alpha * stretched_normal.x, alpha * stretched_normal.y, max(0.0, stretched_normal.z)));
}
#endif

// The density (per solid angle) of light = reflect(-view, visible normal): D_v(h) / (4 v.h) with
// D_v(h) = G1(v) max(0, v.h) D(h) / v.z (Heitz 2018, eq. 1 and sec. 2), i.e. G1(v) D(h) / (4 v.z),
// h = normalize(view + light), for any light direction (also below the horizon).
#ifndef SHCLIP_MC_GGX_VISIBLE_REFLECTION_PDF
#define SHCLIP_MC_GGX_VISIBLE_REFLECTION_PDF
float shclip_mc_ggx_visible_reflection_pdf(float alpha, vec3 view, vec3 light) {
  vec3 sum = view + light;
  float length_of_sum = shclip_length(sum);
  if (!(length_of_sum > 0.0) || !(view.z > 0.0)) return 0.0;
  vec3 half_vector = sum / length_of_sum;
  return shclip_ggx_smith_masking(alpha, view) * shclip_ggx_normal_distribution(alpha, half_vector) / (4.0 * view.z);
}
#endif

// The mixture density of shclip_mc_sample_brdf at `light` (per solid angle).
#ifndef SHCLIP_MC_BRDF_PDF
#define SHCLIP_MC_BRDF_PDF
float shclip_mc_brdf_pdf(ShclipGgxMaterial material, vec3 view, vec3 light, float specular_probability) {
  float specular = specular_probability > 0.0 ? shclip_mc_ggx_visible_reflection_pdf(material.alpha, view, light) : 0.0;
  float diffuse = max(light.z, 0.0) / SHCLIP_PI;
  return specular_probability * specular + (1.0 - specular_probability) * diffuse;
}

// A direction from the mixture: u_lobe < specular_probability reflects the view about a GGX
// visible normal (u1, u2), otherwise a cosine-weighted direction (Malley's method: uniform on the
// unit disk, r = sqrt(u1), lifted to the hemisphere). The reflection may point below the horizon
// (it then contributes 0).
vec3 shclip_mc_sample_brdf(ShclipGgxMaterial material, vec3 view, float specular_probability, float u_lobe, float u1,
                           float u2) {
  vec3 light;
  if (u_lobe < specular_probability) {
    vec3 h = shclip_mc_sample_ggx_visible_normal(material.alpha, view, u1, u2);
    light = h * (2.0 * shclip_dot(view, h)) - view;
  } else {
    float r = sqrt(u1);
    float phi = 2.0 * SHCLIP_PI * u2;
    light = vec3(r * cos(phi), r * sin(phi), sqrt(max(0.0, 1.0 - u1)));
  }
  return light;
}
#endif

// The MIS weight of a strategy of density `pdf` against the other's `other_pdf` (one sample of
// each): balance p / (p + q) or power p^2 / (p^2 + q^2) (Veach 1997, sec. 9.2).
#ifndef SHCLIP_MC_MIS_WEIGHT
#define SHCLIP_MC_MIS_WEIGHT
float shclip_mc_mis_weight(float pdf, float other_pdf) {
#if SHCLIP_MC_STRATEGY != 0
  // One strategy alone: its weight is 1 (the other one is not taken).
  return 1.0;
#else
#if SHCLIP_MC_MIS_HEURISTIC == 1
  float a = pdf, b = other_pdf;
#else
  float a = pdf * pdf, b = other_pdf * other_pdf;
#endif
  return a > 0.0 ? a / (a + b) : 0.0;
#endif
}
#endif

// ---------------------------------------------------------------------------------------------
// Shadows (SHCLIP_MC_INTEGRAND 1 and 2).

// The factor of a sample in direction l (unit, shading frame, towards the light): V shadowed,
// V - 1 for the occluded residual (unshadowed, SHCLIP_MC_INTEGRAND 0, multiplies by nothing). The
// shadow ray starts at the point moved by epsilon along the normal (z) and ends epsilon before the
// light's plane, where the ray from that origin meets it: t = (plane_offset - epsilon
// plane_normal.z) / (plane_normal . l).
#ifndef SHCLIP_MC_WORLD_DIRECTION
#define SHCLIP_MC_WORLD_DIRECTION
// A direction of the point's shading frame in world space.
vec3 shclip_mc_world_direction(ShclipMcPreparedLight light, vec3 l) {
  return light.frame.tangent * l.x + light.frame.bitangent * l.y + light.frame.normal * l.z;
}
#endif

#if !defined(SHCLIP_MC_INTEGRAND_FACTOR) && SHCLIP_MC_INTEGRAND != 0
#define SHCLIP_MC_INTEGRAND_FACTOR
float shclip_mc_integrand_factor(ShclipMcPreparedLight light, vec3 l) {
  float epsilon = SHCLIP_MC_VISIBILITY_EPSILON;
  float t_plane = (light.plane_offset - epsilon * light.plane_normal.z) / shclip_dot(light.plane_normal, l);
  vec3 origin = light.world_position + light.frame.normal * epsilon;
  vec3 direction = shclip_mc_world_direction(light, l);
  float visibility = shclip_is_finite(t_plane) && t_plane > epsilon
                         ? shclip_mc_segment_visibility(origin, direction, t_plane - epsilon)
                         : 1.0;
#if SHCLIP_MC_INTEGRAND == 1
  return visibility;
#else
  return visibility - 1.0;
#endif
}
#endif

// ---------------------------------------------------------------------------------------------
// The estimator.

#ifndef SHCLIP_MC_ESTIMATE_POLYGON_LIGHT
#define SHCLIP_MC_ESTIMATE_POLYGON_LIGHT
// One iteration's estimate in the shading frame (light prepared, view unit with view.z > 0): one
// light sample (dimensions 0-2) and one BRDF sample (dimensions 3-5) with MIS weights.
vec3 shclip_mc_estimate_one_sample(ShclipMcPreparedLight light, ShclipGgxMaterial material, vec3 view, vec3 radiance,
                                   float specular_probability, uint random_base, int sample_index) {
  vec3 estimate = vec3(0.0);
  bool take_light_sample = SHCLIP_MC_STRATEGY != 2;
  bool take_brdf_sample = SHCLIP_MC_STRATEGY != 1;
  // Light sampling: weight s_t f cos / p_L x w_L, p_L = c(l) / Omega_total for MIS.
  ShclipMcLightSample light_sample = shclip_mc_sample_light(light, shclip_mc_random(random_base, sample_index, 0),
                                                            shclip_mc_random(random_base, sample_index, 1),
                                                            shclip_mc_random(random_base, sample_index, 2));
  if (take_light_sample && light_sample.triangle >= 0 && light_sample.direction.z > 0.0) {
    vec3 l = light_sample.direction;
    vec2 coverage = shclip_mc_light_coverage(light, l, light_sample.triangle);
    float light_pdf = coverage.y / light.total_solid_angle;
    float brdf_pdf = shclip_mc_brdf_pdf(material, view, l, specular_probability);
    float weight =
        light_sample.winding_sign * l.z * shclip_mc_mis_weight(light_pdf, brdf_pdf) * light.total_solid_angle;
    vec3 contribution = shclip_evaluate_brdf(material, view, l) * weight;
#if defined(SHCLIP_MC_EMISSION_FACTOR)
    contribution = contribution * SHCLIP_MC_EMISSION_FACTOR(light, l);
#endif
#if SHCLIP_MC_INTEGRAND != 0
    if (weight != 0.0 && shclip_is_finite(contribution)) contribution = contribution * shclip_mc_integrand_factor(light, l);
#endif
    if (shclip_is_finite(contribution)) estimate += contribution;
  }
  // BRDF sampling: weight (sum_t s_t 1_t(l)) f cos / p_B x w_B.
  vec3 l = shclip_mc_sample_brdf(material, view, specular_probability, shclip_mc_random(random_base, sample_index, 3),
                                 shclip_mc_random(random_base, sample_index, 4),
                                 shclip_mc_random(random_base, sample_index, 5));
  if (take_brdf_sample && l.z > 0.0 && shclip_is_finite(l)) {
    l = shclip_normalize(l);
    vec2 coverage = shclip_mc_light_coverage(light, l, -1);
    float brdf_pdf = shclip_mc_brdf_pdf(material, view, l, specular_probability);
    if (coverage.y > 0.0 && brdf_pdf > 0.0) {
      float light_pdf = coverage.y / light.total_solid_angle;
      float weight = coverage.x * l.z * shclip_mc_mis_weight(brdf_pdf, light_pdf) / brdf_pdf;
      vec3 contribution = shclip_evaluate_brdf(material, view, l) * weight;
#if defined(SHCLIP_MC_EMISSION_FACTOR)
      contribution = contribution * SHCLIP_MC_EMISSION_FACTOR(light, l);
#endif
#if SHCLIP_MC_INTEGRAND != 0
      if (weight != 0.0 && shclip_is_finite(contribution)) contribution = contribution * shclip_mc_integrand_factor(light, l);
#endif
      if (shclip_is_finite(contribution)) estimate += contribution;
    }
  }
  return shclip_mc_multiply(estimate, radiance);
}

vec3 shclip_mc_estimate_polygon_light(vec3 position, vec3 normal, vec3 view, ShclipGgxMaterial material,
                                      vec3 light_vertices[SHCLIP_MC_MAX_LIGHT_VERTICES], int vertex_count,
                                      vec3 radiance, bool two_sided, uvec3 seed, int sample_count) {
  ShclipShadingFrame frame = shclip_make_shading_frame(normal, view);
  vec3 local_view = shclip_is_finite(view) && shclip_length(view) > 0.0
                        ? shclip_to_shading_frame(frame, shclip_normalize(view))
                        : vec3(0.0);
  vec3 local_vertices[SHCLIP_MC_MAX_LIGHT_VERTICES];
  int count = clamp(vertex_count, 0, SHCLIP_MC_MAX_LIGHT_VERTICES);
  for (int i = 0; i < count; ++i) local_vertices[i] = shclip_to_shading_frame(frame, light_vertices[i] - position);
  ShclipMcPreparedLight light = shclip_mc_prepare_light(local_vertices, count, two_sided);
  light.world_position = position;
  light.frame = frame;
  float specular_probability = shclip_mc_specular_lobe_probability(material, local_view);
  uint random_base = shclip_mc_random_base(seed);
  bool lit_and_visible = frame.cos_theta_view > 0.0 && light.triangle_count > 0;
  int iterations = lit_and_visible ? max(sample_count, 0) : 0;
  vec3 sum = vec3(0.0);
  for (int i = 0; i < iterations; ++i) {
    sum += shclip_mc_estimate_one_sample(light, material, local_view, radiance, specular_probability, random_base, i);
  }
  return iterations > 0 ? sum / float(iterations) : vec3(0.0);
}
#endif
