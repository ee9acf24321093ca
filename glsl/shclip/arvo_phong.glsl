// shclip GLSL library: the Arvo (1995) baseline, a Phong lobe times the receiver's cosine over a
// diffuse polygon emitter in closed form (port of cpu_reference/arvo_phong.cpp, float path; the
// formulas, the evaluation routes and their measured limits are documented in
// cpu_reference/include/shclip/arvo_phong.h).
//
// Arvo, "Applications of Irradiance Tensors to the Simulation of Non-Lambertian Phenomena",
// SIGGRAPH 1995. The BRDF: the physically normalised Phong lobe around the mirror direction r,
//     f(l) = (n + 2) / (2 pi) max(0, r . l)^n   (integer n >= 0; n = 0: 1/pi, Lambertian)
// (shclip_normalized_phong_brdf); a diffuse emitter of radiance L_e reflects L_e * brdf_times_cosine:
//   shclip_integrate_phong_over_polygon_light  brdf_times_cosine = integral over the light above the
//                                              horizon of f(u) (N . u); cosine_power = the integral
//                                              of max(0, r . u)^n there
//   shclip_clamped_axial_moments               the single- and double-axis moments of
//                                              max(0, w . u)^n (and times v . u) over a polygon
// Methods (SHCLIP_AXIAL_MOMENT_*): automatic (the guarded choice: the small-polygon rule for a
// region small against the lobe, the tail series when the whole region lies where t^n <
// eps^(1/8), else Arvo's forward recurrence), or one forced. Loop bounds are runtime ints: the cost
// is ~n steps per edge (up to ~9 n for the tail series), 16 steps per loop iteration (for the CPU
// drivers' loop limit, glsl/README.md). Bad input (n outside
// 0..SHCLIP_MAX_PHONG_EXPONENT, a zero or non-finite direction, an invalid polygon, an unknown
// method) gives 0, never NaN or Inf.
#include "polygon_edges.glsl"
#include "horizon_clipping.glsl"
#include "solid_angle.glsl"
#include "small_polygon_cubature.glsl"

#define SHCLIP_MAX_PHONG_EXPONENT 100000
#define SHCLIP_AXIAL_MOMENT_AUTOMATIC 0
#define SHCLIP_AXIAL_MOMENT_FORWARD_RECURRENCE 1
#define SHCLIP_AXIAL_MOMENT_TAIL_SERIES 2
#define SHCLIP_AXIAL_MOMENT_SMALL_POLYGON_CUBATURE 3
// Cubature pieces per side of a fan triangle at most (64 pieces), as kMaxSmallPolygonParts.
#define SHCLIP_ARVO_MAX_SMALL_POLYGON_PARTS 8
// A tail series longer than this many terms per unit of (n + 16) is not affordable.
#define SHCLIP_ARVO_TAIL_TERMS_PER_EXPONENT 64.0
// Recurrence steps per loop iteration of the edge sums (the loop bodies call the step 16 times): a
// CPU driver (llvmpipe, lavapipe) ends all loops of a SIMD group after 65535 iterations in all
// (glsl/README.md), and n = 10^4 takes up to ~9 n steps per edge.
#define SHCLIP_ARVO_STEPS_PER_LOOP_ITERATION 16
// The smallest normal float, 2^-126.
#define SHCLIP_FLOAT_MIN_NORMAL 1.17549435082228751e-38

#ifndef SHCLIP_CLAMPED_AXIAL_MOMENTS_TYPE
#define SHCLIP_CLAMPED_AXIAL_MOMENTS_TYPE
struct ShclipClampedAxialMoments {
  float cosine_power;               // integral over the region of max(0, w . u)^n
  float cosine_power_times_cosine;  // integral over the region of max(0, w . u)^n (v . u)
  int method_used;                  // SHCLIP_AXIAL_MOMENT_* (never automatic)
  float cancellation;               // terms over result of the boundary sums (1 for the cubature)
};
struct ShclipPhongPolygonLightIntegrals {
  float brdf_times_cosine;
  float cosine_power;
  int method_used;
};
// One edge seen from the lobe axis w: t(phi) = w . u(phi) = a cos(phi) + b sin(phi) along it, so
// t(0) = a, t'(0) = b, t(x) = end, t'(x) = -s, c^2 = a^2 + b^2 (the great circle's peak squared),
// peak = the largest |t| on the arc; inward_* = the directions' dot products with m_e = -g.
struct ShclipArvoEdge {
  float arc, sin_arc, one_minus_cos_arc;
  float a, b, s, end, c_squared, great_circle_peak, peak;
  float inward_axis, inward_second_axis;
};
// E_n and two sums of the E_j by parity (even, odd), which ones: see the two functions below.
struct ShclipArvoEdgeSums {
  float at_exponent;
  float even;
  float odd;
};
#endif

// The BRDF: (n + 2) / (2 pi) max(0, r . l)^n (1/pi for n = 0); 0 for n outside 0..max.
#ifndef SHCLIP_NORMALIZED_PHONG_BRDF
#define SHCLIP_NORMALIZED_PHONG_BRDF
float shclip_normalized_phong_brdf(int n, float cos_angle_to_reflected_direction) {
  if (n < 0 || n > SHCLIP_MAX_PHONG_EXPONENT) return 0.0;
  float normalization = float(n + 2) / (2.0 * SHCLIP_PI);
  float t = min(cos_angle_to_reflected_direction, 1.0);
  return n == 0 ? normalization : (t > 0.0 ? normalization * pow(t, float(n)) : 0.0);
}
#endif

#ifndef SHCLIP_ARVO_EDGE
#define SHCLIP_ARVO_EDGE
ShclipArvoEdge shclip_arvo_edge(ShclipPolygonEdges edges, int e, vec3 w, vec3 perpendicular_second_axis) {
  ShclipArvoEdge edge;
  edge.arc = edges.arc[e];
  edge.sin_arc = edges.sin_arc[e];
  edge.one_minus_cos_arc = edges.one_minus_cos_arc[e];
  edge.a = shclip_dot(w, edges.start[e]);
  edge.b = shclip_dot(w, edges.tangent[e]);
  edge.s = edge.a * edges.sin_arc[e] - edge.b * edges.cos_arc[e];
  edge.end = edge.a * edges.cos_arc[e] + edge.b * edges.sin_arc[e];
  edge.c_squared = edge.a * edge.a + edge.b * edge.b;
  edge.great_circle_peak = sqrt(edge.c_squared);
  // t rises at the start and falls at the end: the great circle's peak lies inside the arc.
  bool peak_inside = edge.b > 0.0 && edge.s > 0.0;
  edge.peak = peak_inside ? edge.great_circle_peak : min(max(abs(edge.a), abs(edge.end)), edge.great_circle_peak);
  edge.inward_axis = -shclip_dot(w, edges.normal[e]);
  edge.inward_second_axis = -shclip_dot(perpendicular_second_axis, edges.normal[e]);
  return edge;
}
#endif

// Upwards (Arvo's direction): E_0 = x, E_1 = a sin x + b (1 - cos x),
// E_j = (a^{j-1} b + t(x)^{j-1} s + (j-1) c^2 E_{j-2}) / j. The sums are of E_j for j <= n, or with
// tail_series of E_j for j > n until both parities converge (E_{j+2} <= peak^2 E_j for t >= 0).
// The loop takes SHCLIP_ARVO_STEPS_PER_LOOP_ITERATION steps per iteration (the same steps, in the
// same order, as one per iteration): CPU drivers allow 65535 loop iterations per invocation.
#ifndef SHCLIP_ARVO_UPWARD_EDGE_SUMS
#define SHCLIP_ARVO_UPWARD_EDGE_SUMS
struct ShclipArvoUpwardState {
  vec2 even_sum, odd_sum;
  float even_before, odd_before;  // E_{j-2} by parity
  float start_power, end_power;   // a^{j-1}, t(x)^{j-1}
  float at_exponent;
  bool even_converged, odd_converged, done;
};
// The state after step j (unchanged once past `last` or converged).
ShclipArvoUpwardState shclip_arvo_upward_step(ShclipArvoUpwardState state, ShclipArvoEdge edge, int j, int n, bool tail_series,
                             int last, float ratio) {
  if (j <= last && !state.done) {
    bool even = j % 2 == 0;
    float value;
    if (j == 0) {
      value = edge.arc;
    } else if (j == 1) {
      value = edge.a * edge.sin_arc + edge.b * edge.one_minus_cos_arc;
    } else {
      state.start_power *= edge.a;
      state.end_power *= edge.end;
      value = (state.start_power * edge.b + state.end_power * edge.s +
               float(j - 1) * edge.c_squared * (even ? state.even_before : state.odd_before)) /
              float(j);
    }
    if (even) state.even_before = value;
    else state.odd_before = value;
    if (j == n) state.at_exponent = value;
    if (!tail_series || j > n) {
      if (even) state.even_sum = shclip_compensated_add(state.even_sum, value);
      else state.odd_sum = shclip_compensated_add(state.odd_sum, value);
    }
    if (tail_series && j > n) {
      float sum = even ? state.even_sum.x + state.even_sum.y : state.odd_sum.x + state.odd_sum.y;
      bool converged = abs(value) * ratio <= (1.0 - ratio) * SHCLIP_FLOAT_EPSILON * abs(sum);
      if (even) state.even_converged = converged;
      else state.odd_converged = converged;
      state.done = state.even_converged && state.odd_converged;
    }
  }
  return state;
}
ShclipArvoUpwardState shclip_arvo_upward_four_steps(ShclipArvoUpwardState state, ShclipArvoEdge edge, int j, int n,
                                                    bool tail_series, int last, float ratio) {
  state = shclip_arvo_upward_step(state, edge, j, n, tail_series, last, ratio);
  state = shclip_arvo_upward_step(state, edge, j + 1, n, tail_series, last, ratio);
  state = shclip_arvo_upward_step(state, edge, j + 2, n, tail_series, last, ratio);
  return shclip_arvo_upward_step(state, edge, j + 3, n, tail_series, last, ratio);
}
ShclipArvoEdgeSums shclip_arvo_upward_edge_sums(ShclipArvoEdge edge, int n, bool tail_series, int last_index) {
  ShclipArvoUpwardState state = ShclipArvoUpwardState(vec2(0.0, 0.0), vec2(0.0, 0.0), 0.0, 0.0, 1.0, 1.0, 0.0,
                                                      false, false, false);
  float ratio = edge.peak * edge.peak;
  int last = tail_series ? last_index : n;
  for (int j = 0; j <= last && !state.done; j += SHCLIP_ARVO_STEPS_PER_LOOP_ITERATION) {
    state = shclip_arvo_upward_four_steps(state, edge, j, n, tail_series, last, ratio);
    state = shclip_arvo_upward_four_steps(state, edge, j + 4, n, tail_series, last, ratio);
    state = shclip_arvo_upward_four_steps(state, edge, j + 8, n, tail_series, last, ratio);
    state = shclip_arvo_upward_four_steps(state, edge, j + 12, n, tail_series, last, ratio);
  }
  return ShclipArvoEdgeSums(state.at_exponent, state.even_sum.x + state.even_sum.y, state.odd_sum.x + state.odd_sum.y);
}
#endif

// base^k for k = first, first - 1, ... (base in [0, 1]): 0 while below the smallest normal float,
// pow() where it rises above it, then one division per step.
#ifndef SHCLIP_ARVO_DESCENDING_POWER
#define SHCLIP_ARVO_DESCENDING_POWER
int shclip_arvo_power_normal_from(float base, int first) {
  if (!(base > 0.0) || base >= 1.0) return first;
  float normal_exponent = log(SHCLIP_FLOAT_MIN_NORMAL) / log(base);
  return normal_exponent < float(first) ? int(normal_exponent) : first;
}
float shclip_arvo_power_first(float base, int first, int normal_from) {
  if (!(base > 0.0)) return 0.0;
  if (base >= 1.0) return 1.0;
  return first <= normal_from ? pow(base, float(first)) : 0.0;
}
// The power at `exponent`, one below that of `value`.
float shclip_arvo_power_step_down(float value, float base, int exponent, int normal_from) {
  if (value > 0.0) return value / base;
  return base > 0.0 && exponent <= normal_from ? pow(base, float(exponent)) : 0.0;
}
#endif

// Downwards, for an edge whose peak p is at an end, below the great circle's peak c (Miller's
// backward recurrence in Ehat_j = E_j / p^j, started from 0 at J = n + 2 + ln(eps) / ln(p / c)):
//   Ehat_j = ((j+2) Ehat_{j+2} - ((a/p)^{j+1} b + (t(x)/p)^{j+1} s) / p) / ((j+1) c^2 / p^2).
// The sums are of E_j for j > n (the tail series), by Horner's rule in p^2 on the way down.
// SHCLIP_ARVO_STEPS_PER_LOOP_ITERATION steps per loop iteration, as upwards.
#ifndef SHCLIP_ARVO_DOWNWARD_EDGE_SUMS
#define SHCLIP_ARVO_DOWNWARD_EDGE_SUMS
struct ShclipArvoDownwardState {
  float start_power, end_power;  // (a/p)^{j+1}, (t(x)/p)^{j+1}
  float even_after, odd_after;   // Ehat_{j+2} by parity
  float even_tail, odd_tail;
  float value;
};
// What every step of one edge shares.
struct ShclipArvoDownwardEdge {
  float b, s, peak, scaled_c_squared, ratio, start_base, end_base;
  int start_normal_from, end_normal_from;
};
// The state after step j (unchanged below n).
ShclipArvoDownwardState shclip_arvo_downward_step(ShclipArvoDownwardState state, ShclipArvoDownwardEdge edge, int j, int n) {
  if (j >= n) {
    bool even = j % 2 == 0;
    float boundary = (state.start_power * edge.b + state.end_power * edge.s) / edge.peak;
    state.value = (float(j + 2) * (even ? state.even_after : state.odd_after) - boundary) /
                  (float(j + 1) * edge.scaled_c_squared);
    if (even) state.even_after = state.value;
    else state.odd_after = state.value;
    if (j > n) {
      if (even) state.even_tail = state.even_tail * edge.ratio + state.value;
      else state.odd_tail = state.odd_tail * edge.ratio + state.value;
    }
    state.start_power = shclip_arvo_power_step_down(state.start_power, edge.start_base, j, edge.start_normal_from);
    state.end_power = shclip_arvo_power_step_down(state.end_power, edge.end_base, j, edge.end_normal_from);
  }
  return state;
}
ShclipArvoDownwardState shclip_arvo_downward_four_steps(ShclipArvoDownwardState state, ShclipArvoDownwardEdge edge,
                                                        int j, int n) {
  state = shclip_arvo_downward_step(state, edge, j, n);
  state = shclip_arvo_downward_step(state, edge, j - 1, n);
  state = shclip_arvo_downward_step(state, edge, j - 2, n);
  return shclip_arvo_downward_step(state, edge, j - 3, n);
}
ShclipArvoEdgeSums shclip_arvo_downward_edge_sums(ShclipArvoEdge edge, int n) {
  float peak = edge.peak;
  float rho = peak / edge.great_circle_peak;
  int extra = int(ceil(log(SHCLIP_FLOAT_EPSILON) / log(rho)));
  int top = n + 2 + extra;
  ShclipArvoDownwardEdge downward_edge;
  downward_edge.b = edge.b;
  downward_edge.s = edge.s;
  downward_edge.peak = peak;
  downward_edge.scaled_c_squared = edge.c_squared / (peak * peak);
  downward_edge.ratio = peak * peak;
  downward_edge.start_base = min(edge.a / peak, 1.0);
  downward_edge.end_base = min(edge.end / peak, 1.0);
  downward_edge.start_normal_from = shclip_arvo_power_normal_from(downward_edge.start_base, top + 1);
  downward_edge.end_normal_from = shclip_arvo_power_normal_from(downward_edge.end_base, top + 1);
  ShclipArvoDownwardState state = ShclipArvoDownwardState(
      shclip_arvo_power_first(downward_edge.start_base, top + 1, downward_edge.start_normal_from),
      shclip_arvo_power_first(downward_edge.end_base, top + 1, downward_edge.end_normal_from), 0.0, 0.0, 0.0, 0.0, 0.0);
  for (int j = top; j >= n; j -= SHCLIP_ARVO_STEPS_PER_LOOP_ITERATION) {
    state = shclip_arvo_downward_four_steps(state, downward_edge, j, n);
    state = shclip_arvo_downward_four_steps(state, downward_edge, j - 4, n);
    state = shclip_arvo_downward_four_steps(state, downward_edge, j - 8, n);
    state = shclip_arvo_downward_four_steps(state, downward_edge, j - 12, n);
  }
  float scale = pow(peak, float(n));  // p^n
  bool n_even = n % 2 == 0;
  // E_n; the tail of parity n + 1 starts at p^(n+1), that of parity n at p^(n+2).
  float next_parity_tail = scale * peak * (n_even ? state.odd_tail : state.even_tail);
  float same_parity_tail = scale * downward_edge.ratio * (n_even ? state.even_tail : state.odd_tail);
  return ShclipArvoEdgeSums(scale * state.value, n_even ? same_parity_tail : next_parity_tail,
                            n_even ? next_parity_tail : same_parity_tail);
}
#endif

// True if the polygon's region contains the direction w: the winding number of its boundary about
// w, from the vertices' azimuths about w (each edge, a minor arc not through w or -w, turns by less
// than pi).
#ifndef SHCLIP_ARVO_REGION_CONTAINS_DIRECTION
#define SHCLIP_ARVO_REGION_CONTAINS_DIRECTION
bool shclip_arvo_region_contains_direction(ShclipPolygon polygon, vec3 w) {
  vec3 helper = abs(w.x) < 0.6 ? vec3(1.0, 0.0, 0.0) : vec3(0.0, 1.0, 0.0);
  vec3 e1 = shclip_normalize(cross(helper, w)), e2 = cross(w, e1);
  vec3 last = polygon.vertices[polygon.size - 1];
  float total = 0.0, previous = shclip_atan2(shclip_dot(last, e2), shclip_dot(last, e1));
  for (int i = 0; i < polygon.size; ++i) {
    float current = shclip_atan2(shclip_dot(polygon.vertices[i], e2), shclip_dot(polygon.vertices[i], e1));
    float turn = current - previous;
    if (turn > SHCLIP_PI) turn -= 2.0 * SHCLIP_PI;
    if (turn < -SHCLIP_PI) turn += 2.0 * SHCLIP_PI;
    total += turn;
    previous = current;
  }
  return abs(total) > SHCLIP_PI;
}
#endif

// Cubature pieces per side of each fan triangle for t^n (v . u) on the region (0: none), as
// small_polygon_parts in the C++ reference: the smallest parts in 1, 2, 4, 8 with
// (N + 4) r / parts <= 4, N = n tan(theta_max) + sqrt(n) + 2 (more than 1 only for r <= 0.3;
// across the lobe's horizon only while n + 2 <= 11, with N = n + 2).
#ifndef SHCLIP_ARVO_SMALL_POLYGON_PARTS
#define SHCLIP_ARVO_SMALL_POLYGON_PARTS
int shclip_arvo_small_polygon_parts(ShclipPolygon region, vec3 w, int n) {
  float radius = shclip_polygon_radius_about_first_vertex(region);
  float smallest_cosine = 1.0;
  for (int i = 0; i < region.size; ++i)
    smallest_cosine = min(smallest_cosine, shclip_dot(w, shclip_normalize(region.vertices[i])));
  float degree = float(n);
  bool possible = true;
  if (smallest_cosine > 0.0) {
    float tangent = sqrt(max(1.0 - smallest_cosine * smallest_cosine, 0.0)) / smallest_cosine;
    degree = float(n) * tangent + sqrt(float(n));
  } else {
    possible = n + 2 <= 2 * SHCLIP_SMALL_POLYGON_GAUSS_POINTS - 1;
  }
  float size = (degree + float(2 + SHCLIP_SMALL_POLYGON_ORDER_OFFSET)) * radius;
  int parts = 0;
  for (int p = 1; p <= SHCLIP_ARVO_MAX_SMALL_POLYGON_PARTS; p *= 2)
    if (parts == 0 && size <= SHCLIP_SMALL_POLYGON_THRESHOLD * float(p))
      parts = p == 1 || radius <= SHCLIP_SMALL_POLYGON_SPLIT_MAX_RADIUS ? p : -1;
  return possible ? max(parts, 0) : 0;
}
#endif

// The cubature: each fan triangle (v0, v_i, v_i+1) cut into parts^2 triangles in its own plane (the
// central projection maps them onto the spherical fan triangle), each with the 6 x 6 rule.
#ifndef SHCLIP_ARVO_CUBATURE_MOMENTS
#define SHCLIP_ARVO_CUBATURE_MOMENTS
ShclipClampedAxialMoments shclip_arvo_cubature_moments(ShclipPolygon region, vec3 w, vec3 v, int n, int parts) {
  vec2 power_sum = vec2(0.0, 0.0), times_cosine_sum = vec2(0.0, 0.0);
  float part = 1.0 / float(parts);
  ShclipSmallPolygonPiece whole = ShclipSmallPolygonPiece(vec2(0.0, 0.0), vec2(1.0, 0.0), vec2(0.0, 1.0));
  int node_count = shclip_small_polygon_node_count(n + 2);
  vec3 apex = region.vertices[0];
  for (int i = 1; i + 1 < region.size; ++i) {
    vec3 edge1 = region.vertices[i] - apex, edge2 = region.vertices[i + 1] - apex;
    for (int piece = 0; piece < parts * parts; ++piece) {
      // Row a, position k along it: k even -> the upright triangle at (a, k/2), odd -> the reversed one.
      int a = 0, k = piece;
      for (int row = 0; row < parts; ++row) {
        int in_row = 2 * (parts - row) - 1;
        if (k >= in_row && a == row) {
          k -= in_row;
          a = row + 1;
        }
      }
      int b = k / 2;
      vec3 p0, p1, p2;
      if (k % 2 == 0) {
        p0 = apex + (float(a) * part) * edge1 + (float(b) * part) * edge2;
        p1 = apex + (float(a + 1) * part) * edge1 + (float(b) * part) * edge2;
        p2 = apex + (float(a) * part) * edge1 + (float(b + 1) * part) * edge2;
      } else {
        p0 = apex + (float(a + 1) * part) * edge1 + (float(b) * part) * edge2;
        p1 = apex + (float(a + 1) * part) * edge1 + (float(b + 1) * part) * edge2;
        p2 = apex + (float(a) * part) * edge1 + (float(b + 1) * part) * edge2;
      }
      float orientation = shclip_fan_triangle_orientation(p0, p1, p2);
      int count = orientation != 0.0 ? node_count : 0;
      for (int node_index = 0; node_index < count; ++node_index) {
        ShclipCubatureNode node = shclip_small_polygon_node(p0, p1 - p0, p2 - p0, orientation, whole, 1.0,
                                                            node_index / SHCLIP_SMALL_POLYGON_GAUSS_POINTS,
                                                            node_index % SHCLIP_SMALL_POLYGON_GAUSS_POINTS);
        float t = max(shclip_dot(w, node.direction), 0.0);
        float power = n == 0 ? node.weight : (t > 0.0 ? node.weight * pow(t, float(n)) : 0.0);
        power_sum = shclip_compensated_add(power_sum, power);
        times_cosine_sum = shclip_compensated_add(times_cosine_sum, power * shclip_dot(v, node.direction));
      }
    }
  }
  return ShclipClampedAxialMoments(power_sum.x + power_sum.y, times_cosine_sum.x + times_cosine_sum.y,
                                   SHCLIP_AXIAL_MOMENT_SMALL_POLYGON_CUBATURE, 1.0);
}
#endif

// The magnitude of the terms over that of the sum (1 for a sum of zeros; a large finite number
// for a zero sum of non-zero terms, where the C++ reference has infinity).
#ifndef SHCLIP_ARVO_CANCELLATION_RATIO
#define SHCLIP_ARVO_CANCELLATION_RATIO
float shclip_arvo_cancellation_ratio(float magnitude, float value) {
  if (magnitude == 0.0) return 1.0;
  return abs(value) > 0.0 ? magnitude / abs(value) : 3.4e38;
}
#endif

// The single- and double-axis moments of max(0, w . u)^n over the polygon (clipped to w's
// hemisphere for n >= 1), signed by its orientation; axis and second_axis any non-zero length.
#ifndef SHCLIP_CLAMPED_AXIAL_MOMENTS
#define SHCLIP_CLAMPED_AXIAL_MOMENTS
ShclipClampedAxialMoments shclip_clamped_axial_moments(ShclipPolygon polygon, vec3 axis, int n, vec3 second_axis,
                                                       int method) {
  ShclipClampedAxialMoments result = ShclipClampedAxialMoments(0.0, 0.0, SHCLIP_AXIAL_MOMENT_FORWARD_RECURRENCE, 1.0);
  bool valid = n >= 0 && n <= SHCLIP_MAX_PHONG_EXPONENT && method >= SHCLIP_AXIAL_MOMENT_AUTOMATIC &&
               method <= SHCLIP_AXIAL_MOMENT_SMALL_POLYGON_CUBATURE && shclip_is_finite(axis) &&
               shclip_is_finite(second_axis) && !(axis.x == 0.0 && axis.y == 0.0 && axis.z == 0.0) &&
               !(second_axis.x == 0.0 && second_axis.y == 0.0 && second_axis.z == 0.0) && polygon.size >= 0 &&
               polygon.size <= SHCLIP_MAX_CLIPPED_POLYGON_VERTICES;
  int size = valid ? polygon.size : 0;
  for (int i = 0; i < size; ++i) {
    vec3 vertex = polygon.vertices[i];
    valid = valid && shclip_is_finite(vertex) && !(vertex.x == 0.0 && vertex.y == 0.0 && vertex.z == 0.0);
  }
  if (!valid) return result;
  vec3 w = shclip_normalize(axis), v = shclip_normalize(second_axis);
  // max(0, t)^n is t^n on the lobe's hemisphere (n >= 1); n = 0 is the constant 1 everywhere.
  ShclipPolygon region = n == 0 ? polygon : shclip_clip_polygon_to_hemisphere(polygon, w);
  if (shclip_polygon_is_empty(region)) return result;

  int parts = shclip_arvo_small_polygon_parts(region, w, n);
  if (method == SHCLIP_AXIAL_MOMENT_SMALL_POLYGON_CUBATURE || (method == SHCLIP_AXIAL_MOMENT_AUTOMATIC && parts > 0))
    return shclip_arvo_cubature_moments(region, w, v, n, max(parts, 1));

  float axis_dot_second = shclip_dot(w, v);
  vec3 perpendicular = v - axis_dot_second * w;
  ShclipPolygonEdges edges = shclip_prepare_polygon_edges(region);
  float region_peak = 0.0;  // t_max over the boundary (and over the region unless it contains w)
  for (int e = 0; e < edges.count; ++e) region_peak = max(region_peak, shclip_arvo_edge(edges, e, w, perpendicular).peak);
  region_peak = min(region_peak, 1.0);
  if (n > 0 && !(region_peak > 0.0)) return result;  // the region lies on the lobe's horizon

  // The tail series: asked for, or t_max^n < eps^(1/8); possible for t_max < 1 and w outside the
  // region, and used when its length is affordable.
  float log_epsilon = log(SHCLIP_FLOAT_EPSILON);
  bool tail = false;
  int tail_last_index = n;
  if (n > 0 && region_peak < 1.0 && method != SHCLIP_AXIAL_MOMENT_FORWARD_RECURRENCE &&
      (method == SHCLIP_AXIAL_MOMENT_TAIL_SERIES || float(n) * log(region_peak) < log_epsilon / 8.0)) {
    float ratio = region_peak * region_peak;
    float terms = max(log(SHCLIP_FLOAT_EPSILON * (1.0 - ratio) / ratio) / log(ratio), 0.0);
    if (terms <= SHCLIP_ARVO_TAIL_TERMS_PER_EXPONENT * float(n + 16) &&
        !shclip_arvo_region_contains_direction(region, w)) {
      tail = true;
      tail_last_index = n + 4 + 2 * int(ceil(terms));
    }
  }
  // (n+1) tau_n, (n+2) tau_{n+1} and (n+2) times the v_perp part, compensated, with the sums of
  // the magnitudes of their terms.
  bool n_even = n % 2 == 0;
  vec2 power_sum = vec2(0.0, 0.0), next_power_sum = vec2(0.0, 0.0), second_sum = vec2(0.0, 0.0);
  float power_magnitude = 0.0, next_power_magnitude = 0.0, second_magnitude = 0.0;
  if (!tail) {
    float solid_angle = shclip_polygon_solid_angle(region);
    if (n_even) {
      power_sum = shclip_compensated_add(power_sum, solid_angle);
      power_magnitude += abs(solid_angle);
    } else {
      next_power_sum = shclip_compensated_add(next_power_sum, solid_angle);
      next_power_magnitude += abs(solid_angle);
    }
  }
  for (int e = 0; e < edges.count; ++e) {
    ShclipArvoEdge edge = shclip_arvo_edge(edges, e, w, perpendicular);
    ShclipArvoEdgeSums sums = ShclipArvoEdgeSums(0.0, 0.0, 0.0);
    float tail_sign = 1.0;
    // One call of each edge sum, so that a CPU driver runs one upward loop for the lanes of a SIMD
    // group on either route, not one after the other. (In the tail, t = 0 along the whole edge
    // gives E_j = 0 for j >= 1.)
    bool downward = tail && edge.peak > 0.0 && edge.peak < edge.great_circle_peak &&
                    float(n) * log(edge.great_circle_peak / region_peak) > -log_epsilon / 8.0;
    if (!tail || edge.peak > 0.0) {
      sums = downward ? shclip_arvo_downward_edge_sums(edge, n)
                      : shclip_arvo_upward_edge_sums(edge, n, tail, tail ? tail_last_index : n);
      tail_sign = tail ? -1.0 : 1.0;
    }
    float power_term = tail_sign * edge.inward_axis * (n_even ? sums.odd : sums.even);
    float next_power_term = tail_sign * edge.inward_axis * (n_even ? sums.even : sums.odd);
    float second_term = edge.inward_second_axis * sums.at_exponent;
    power_sum = shclip_compensated_add(power_sum, power_term);
    next_power_sum = shclip_compensated_add(next_power_sum, next_power_term);
    second_sum = shclip_compensated_add(second_sum, second_term);
    power_magnitude += abs(power_term);
    next_power_magnitude += abs(next_power_term);
    second_magnitude += abs(second_term);
  }
  float power = power_sum.x + power_sum.y, next_power = next_power_sum.x + next_power_sum.y;
  result.cosine_power = power / float(n + 1);
  result.cosine_power_times_cosine = (axis_dot_second * next_power + (second_sum.x + second_sum.y)) / float(n + 2);
  result.method_used = tail ? SHCLIP_AXIAL_MOMENT_TAIL_SERIES : SHCLIP_AXIAL_MOMENT_FORWARD_RECURRENCE;
  result.cancellation =
      max(max(shclip_arvo_cancellation_ratio(power_magnitude, power),
              shclip_arvo_cancellation_ratio(next_power_magnitude, next_power)),
          shclip_arvo_cancellation_ratio(abs(axis_dot_second) * next_power_magnitude + second_magnitude,
                                         float(n + 2) * result.cosine_power_times_cosine));
  return result;
}
#endif

// The Phong lobe of exponent n around reflected_direction, times the cosine to normal, over a
// polygon light (clipped to the normal's hemisphere): brdf_times_cosine and cosine_power, both >= 0
// for a light facing the point; a light seen from behind gives 0 if one-sided, the value of its
// front if two-sided (the sign of its solid angle decides).
#ifndef SHCLIP_INTEGRATE_PHONG_OVER_POLYGON_LIGHT
#define SHCLIP_INTEGRATE_PHONG_OVER_POLYGON_LIGHT
ShclipPhongPolygonLightIntegrals shclip_integrate_phong_over_polygon_light(ShclipPolygon light, vec3 normal,
                                                                           vec3 reflected_direction, int n,
                                                                           bool two_sided, int method) {
  ShclipPhongPolygonLightIntegrals result = ShclipPhongPolygonLightIntegrals(0.0, 0.0, SHCLIP_AXIAL_MOMENT_FORWARD_RECURRENCE);
  bool valid = shclip_is_finite(normal) && !(normal.x == 0.0 && normal.y == 0.0 && normal.z == 0.0) &&
               light.size >= 0 && light.size <= SHCLIP_MAX_CLIPPED_POLYGON_VERTICES;
  if (!valid || shclip_polygon_is_empty(light)) return result;
  float facing = shclip_polygon_solid_angle(light);
  ShclipClampedAxialMoments moments = shclip_clamped_axial_moments(
      shclip_clip_polygon_to_hemisphere(light, normal), reflected_direction, n, normal, method);
  float facing_sign = facing >= 0.0 ? 1.0 : (two_sided ? -1.0 : 0.0);
  float normalization = float(n + 2) / (2.0 * SHCLIP_PI);
  result.brdf_times_cosine = facing_sign * (normalization * moments.cosine_power_times_cosine);
  result.cosine_power = facing_sign * moments.cosine_power;
  result.method_used = moments.method_used;
  return result;
}
ShclipPhongPolygonLightIntegrals shclip_integrate_phong_over_polygon_light(ShclipPolygon light, vec3 normal,
                                                                           vec3 reflected_direction, int n,
                                                                           bool two_sided) {
  return shclip_integrate_phong_over_polygon_light(light, normal, reflected_direction, n, two_sided,
                                                   SHCLIP_AXIAL_MOMENT_AUTOMATIC);
}
#endif
