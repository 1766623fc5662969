// Shading normals: the normal a curved surface had before it was cut into flat polygons, given at
// each polygon's vertices (OBJ `vn`, or a built-in sphere's exact normals) and interpolated over
// the polygon, so that mirrors and glass reflect and refract as the smooth surface would. The
// polygon stays flat for everything else (radiosity, ray offsets, the side a ray meets).
#pragma once

#include "core/geometry/math.h"

#include <vector>

namespace rad {

// Barycentric weights of x in triangle (a, b, c) about unit normal n (x on the triangle's plane);
// a third each for a triangle of no area.
glm::dvec3 barycentric(const point3& x, const point3& a, const point3& b, const point3& c,
                       const vec3& n);

// The unit normal at x (a point of the convex polygon's plane) interpolated from the unit
// `normals` at its `vertices` (one each, same order): barycentric in the fan triangle
// (0, k, k + 1) that holds x (the nearest one when x lies just outside, weights clamped), so the
// normal is continuous across the fan's diagonals and across polygons that share a vertex's
// normal. `geometric` (the polygon's unit normal) is returned when `normals` is empty or the
// interpolation is shorter than 1e-6 (opposed normals cancelling).
vec3 interpolatedNormal(const std::vector<point3>& vertices, const std::vector<vec3>& normals,
                        const vec3& geometric, const point3& x);

// The smallest fan-barycentric weight of x in the polygon: >= 0 inside (for choosing, among
// coplanar polygons, the one that holds a point).
double fanInsideness(const std::vector<point3>& vertices, const vec3& geometric, const point3& x);

} // namespace rad
