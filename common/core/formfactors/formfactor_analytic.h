// Exact form factors to test against (course step 1; docs/ANALYTIC.md §1): the catalogue's closed
// forms, the area-to-area factor by Gauss-Legendre quadrature of Lambert's point-to-polygon
// formula over the sending patch (no occlusion), and the analytic row for the solvers.
#pragma once

#include "core/formfactors/formfactor_row.h"
#include "core/geometry/polygon.h"
#include "core/mesh/mesh.h"

#include <vector>

namespace rad {

// Howell B-3: point to a parallel a x b rectangle at height c, the normal through one corner.
double formFactorB3(double a, double b, double c);

// B-3 by superposition: point at the origin (normal +z) to the rectangle [x0,x1] x [y0,y1] at
// height c > 0, anywhere in its plane (it may straddle the axis). x0 <= x1, y0 <= y1.
double pointToParallelRectangle(double x0, double x1, double y0, double y1, double c);

// Howell C-11: two identical, parallel, directly opposed a x b rectangles at distance c.
double formFactorC11(double a, double b, double c);

// Howell C-14: from the l x w rectangle to the l x h rectangle sharing its edge l, at 90 degrees.
double formFactorC14(double l, double w, double h);

// Howell B-12: point to a parallel disk of radius r at distance h, normal through its centre.
double formFactorB12(double r, double h);

// Howell B-13: point on the axis of a disk (radius r, distance h), normal tilted by theta
// (radians) from the axis; valid while tan(theta) <= h / r (the disk wholly visible).
double formFactorB13(double r, double h, double theta);

// Point in a plane parallel to a disk (radius r, distance h), offset a from its axis.
double pointToDiskOffAxis(double r, double h, double a);

// Two coaxial parallel disks, radius r1 to radius r2, at distance L.
double formFactorCoaxialDisks(double r1, double r2, double L);

// The n nodes and weights of Gauss-Legendre quadrature on [-1, 1] (n >= 1).
void gaussLegendre(int n, std::vector<double>& nodes, std::vector<double>& weights);

struct QuadratureOptions {
    int order = 8;  // Gauss-Legendre points per direction in each cell
    int cells = 16; // the sending patch is cut into cells x cells pieces (a square grid or
                    // a triangle's collapsed square), each integrated with order x order points
};

// F(from -> to) without occlusion: (1/A_from) times the integral over `from` of Lambert's exact
// point-to-polygon factor. Both polygons convex; `to`'s front must face `from`'s to count.
double areaToAreaUnoccluded(const Polygon& from, const Polygon& to,
                            const QuadratureOptions& q = {});

// The analytic row: Lambert's exact point value at each of the shooter's sample points,
// weighted by the points' shares of its area. No occlusion: every receiver in front counts.
class AnalyticRow : public FormFactorRow {
  public:
    explicit AnalyticRow(std::vector<Polygon> receivers);
    explicit AnalyticRow(const Mesh& mesh) : AnalyticRow(elementPolygons(mesh)) {}

    size_t receiverCount() const override { return receivers_.size(); }
    void computeRow(const Shooter& shooter, std::vector<double>& row) override;
    const char* name() const override { return "analytic"; }

  private:
    std::vector<Polygon> receivers_;
};

} // namespace rad
