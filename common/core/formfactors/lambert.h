// The exact point-to-polygon form factor, by Lambert's contour formula (docs/ANALYTIC.md §1(e)):
//   F(dA -> A) = 1/(2 pi) * sum_k  n . Gamma_k,   Gamma_k = beta_k * unit(R_k x R_k+1)
// No occlusion. The polygon is first clipped to the half-space in front of the point.
#pragma once

#include "core/geometry/math.h"

#include <vector>

namespace rad {

// Form factor from a differential area at p (unit normal n) to a planar polygon whose front
// faces p. Returns 0 when the polygon's back faces p or it lies behind p's tangent plane.
double pointToPolygon(const point3& p, const vec3& n, const std::vector<point3>& polygon);

// Clips a polygon to the half-space dot(x - p, n) >= 0 (Sutherland-Hodgman, one plane).
std::vector<point3> clipToHalfSpace(const std::vector<point3>& polygon, const point3& p,
                                    const vec3& n);

} // namespace rad
