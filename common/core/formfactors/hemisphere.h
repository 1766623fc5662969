// Nusselt's analogue (course step 2): project a polygon onto the unit hemisphere centred on the
// receiving point, then straight down (along the normal) onto the base disk; the form factor is
// the area of that projection over the disk's area, pi. All coordinates here are in the point's
// tangent frame: x = u, y = v on the base plane, z = n up.
#pragma once

#include "core/geometry/math.h"
#include "core/geometry/tangent_frame.h"

#include <vector>

namespace rad {

struct NusseltProjection {
    std::vector<vec3> onHemisphere; // the outline on the unit hemisphere (local frame), closed loop
    std::vector<vec2> onDisk;       // the same outline dropped onto the base disk: (x, y)
    double projectedArea = 0;       // exact area of the region on the disk
    double formFactor = 0;          // projectedArea / pi
};

// Projects the part of `polygon` in front of the tangent plane (front facing the point, as in
// Lambert's formula) onto the hemisphere and the disk. Each edge's great-circle arc is drawn with
// `pointsPerEdge` points. The area is exact: a great-circle arc of angle beta from a to b drops
// onto an ellipse arc that adds (1/2) beta (a x w).n to the area, w = unit(b - (a.b) a).
NusseltProjection projectNusselt(const TangentFrame& frame, const std::vector<point3>& polygon,
                                 int pointsPerEdge = 16);

// The course's counting estimate: an N x N grid of cells on the square [-1,1]^2 around the base
// disk; every cell whose centre lies on the disk is lifted to the hemisphere and its direction
// traced; the cells whose ray hits the polygon's front add up to the covered area; returns
// (covered area) / pi. Converges to the exact value as N grows (error ~ 1/N along the outline).
double nusseltGridEstimate(const TangentFrame& frame, const std::vector<point3>& polygon, int N);

} // namespace rad
