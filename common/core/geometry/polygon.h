// A planar polygon: the unit a scene is made of. Its front is where light leaves it; the
// normal follows the right-hand rule on the vertex order (counter-clockwise seen from the front).
#pragma once

#include "core/geometry/math.h"

#include <array>
#include <vector>

namespace rad {

struct Polygon {
    std::vector<point3> vertices; // at least 3, in order, counter-clockwise seen from the front

    // Derived by init(): do not set by hand.
    vec3 normal{0, 0, 0}; // unit, by Newell's method
    double area = 0;      // in scene units²
    point3 centroid{0, 0, 0};

    void init();
    // Largest distance of a vertex from the polygon's mean plane.
    double planarityError() const;
    bool isConvex() const; // assumes planar
};

// Newell's normal of a vertex loop, not normalised: its length is twice the area.
vec3 newellNormal(const std::vector<point3>& vertices);

// The triangles of a convex polygon, none of them flat: the fan from vertex 0 where each of its
// triangles has an angle at vertex 0 of more than 1e-9 radians, else the fan from the centroid
// (strictly inside), whose triangles all have area where no two neighbouring vertices coincide.
// A vertex lying on a straight edge (a T-vertex, where a neighbour's corner meets the edge) makes
// the first fan hold a flat triangle, of no area and no normal. Each triangle keeps the polygon's
// orientation. At most vertices.size() triangles.
std::vector<std::array<point3, 3>> convexTriangles(const std::vector<point3>& vertices);

// Splits a simple planar polygon (convex or concave) into triangles by ear clipping, keeping
// the orientation. Returns vertex indices, three per triangle.
std::vector<int> triangulate(const std::vector<point3>& vertices);

// Makes a list of convex planar polygons from any simple polygon: itself when it is convex and
// planar within `tolerance`, else its triangles.
std::vector<Polygon> convexPieces(const std::vector<point3>& vertices, double tolerance);

} // namespace rad
