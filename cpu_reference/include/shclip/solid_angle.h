// The solid angle of a spherical polygon, signed by the library's orientation convention.
#pragma once

#include "shclip/spherical_polygon.h"

namespace shclip {

// Solid angle in steradians: positive for a polygon counter-clockwise seen from the centre, negative
// when reversed; for a polygon that fits in no open hemisphere, the area of the region it encloses
// counter-clockwise seen from the centre, in (0, 4 pi) (see spherical_polygon.h, "Regions").
//
// Method: a fan of triangles (apex, v_i, v_i+1), each by the formula of Van Oosterom & Strackee (1983),
//   tan(Omega/2) = det[a,b,c] / (|a||b||c| + (a.b)|c| + (b.c)|a| + (c.a)|b|),
// evaluated with atan2 so it is signed and right for triangles above pi, and with det computed as
// det[a, b-a, c-a] so tiny triangles (1e-10 sr) keep full relative precision. (Sums of interior
// angles, as in the paper's code, lose everything for tiny polygons and break above pi.) The apex
// is v0, or for a polygon in no open hemisphere the direction of its vector area (from v0 an exact
// hemisphere would be a fan of degenerate triangles). A triangle with two nearly antipodal
// vertices (cosine < -0.9), where the denominator cancels, takes Girard's excess instead, its
// interior angles from cross products formed in a wider type (solid_angle.cpp).
// An empty polygon (fewer than 3 vertices) has solid angle 0.
template <typename Real>
Real polygon_solid_angle(const SphericalPolygon<Real>& polygon);

// The signed solid angle of one spherical triangle (same convention and formula).
template <typename Real>
Real triangle_solid_angle(const Vector3<Real>& a, const Vector3<Real>& b, const Vector3<Real>& c);

}  // namespace shclip
