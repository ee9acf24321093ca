// Zonal integrals S_l(w) = integral over a polygon of P_l(w . u) du, for many lobe directions w and
// all bands l < order at once, from the polygon's edges. Two routes behind one signature:
//
//  - zonal_integrals_legendre: a three-term Legendre recurrence along each edge (Wang & Ramamoorthi
//    2018, "Analytic Spherical Harmonic Coefficients for Polygonal Area Lights"). Stable to high
//    order: no monomials, no difference of large terms beyond the inherent boundary cancellation.
//  - zonal_integrals_axial_moments: the paper's route (Belcour et al. 2018, Eq. 10-11): cosine-power
//    integrals tau_k(w) by Arvo's (1995) axial moments, then S_l = sum_k p_lk tau_k with the monomial
//    coefficients of P_l. It loses accuracy quickly with order (numerics.md); kept as the baseline.
//
// Both write S[l * stride + d] for l < order and d < lobe_count, with S_0 = solid_angle, and follow
// the library's orientation (counter-clockwise seen from the centre is positive).
// Formulas: ../shared/math-notes.md, restated beside the code.
#pragma once

#include "shclip/spherical_polygon.h"

// The per-lobe loops vectorise; with GCC on x86-64 the kernels are also compiled for AVX2 + FMA
// and the best version is picked at load time (function multi-versioning), so one binary runs on
// every x86-64 CPU and uses the wide units where they exist. Clang and sanitizer builds compile one
// baseline version. The fused multiply-adds change the float rounding: the thin-polygon rule's
// error prediction (small_polygon_cubature.h) is measured with and without them.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && !defined(__SANITIZE_ADDRESS__)
#define SHCLIP_VECTORIZED_KERNEL __attribute__((target_clones("arch=x86-64-v3", "default")))
#else
#define SHCLIP_VECTORIZED_KERNEL
#endif

namespace shclip {

// Per-edge geometry shared by every lobe and band (the only transcendental work: one atan2 per edge).
template <typename Real>
struct PolygonEdges {
  struct Edge {
    Vector3<Real> start;     // v_i, unit
    Vector3<Real> normal;    // g = normalize(v_i x v_i+1)
    Vector3<Real> tangent;   // g' = g x v_i: the edge is u(phi) = cos(phi) v_i + sin(phi) g'
    Real arc = 0;            // x = angle from v_i to v_i+1
    Real sin_arc = 0, cos_arc = 1, one_minus_cos_arc = 0;
  };
  std::array<Edge, kMaxClippedPolygonVertices> edges{};
  int count = 0;  // zero-length edges are dropped: they contribute nothing
};

template <typename Real>
PolygonEdges<Real> prepare_polygon_edges(const SphericalPolygon<Real>& polygon);

template <typename Real>
void zonal_integrals_legendre(const PolygonEdges<Real>& edges, Real solid_angle,
                              const Vector3<Real>* lobe_directions, int lobe_count, int order,
                              Real* zonal_integrals, int stride);

template <typename Real>
void zonal_integrals_axial_moments(const PolygonEdges<Real>& edges, Real solid_angle,
                                   const Vector3<Real>* lobe_directions, int lobe_count, int order,
                                   Real* zonal_integrals, int stride);

// Cosine-power integrals tau_k(w) = integral over the polygon of (w . u)^k for k < power_count
// (Arvo 1995, axial moments), written to moments[k * stride + d].
template <typename Real>
void cosine_power_integrals(const PolygonEdges<Real>& edges, Real solid_angle,
                            const Vector3<Real>* lobe_directions, int lobe_count, int power_count,
                            Real* moments, int stride);

// The same in compensated (float-float) arithmetic: tau_k = moments[k * stride + d] +
// moments_low[k * stride + d] to ~eps^2 of the boundary terms (several times the time of the plain
// float kernel). zonal_integrals_axial_moments<float> and the float ZHF route of
// ZonalHarmonicExpansion use it (zonal_integrals_axial_moments.cpp says why).
void compensated_cosine_power_integrals(const PolygonEdges<float>& edges, float solid_angle,
                                        const Vector3<float>* lobe_directions, int lobe_count, int power_count,
                                        float* moments, float* moments_low, int stride);

// Monomial coefficients of the Legendre polynomials: P_l(t) = sum_k p[l][k] t^k, l, k < kMaxOrder.
template <typename Real>
const Real* legendre_monomial_coefficients(int band);
// Their rounding errors: p[l][k] + low[l][k] equals the exact rational to ~eps^2 relative.
template <typename Real>
const Real* legendre_monomial_coefficients_low(int band);

}  // namespace shclip
