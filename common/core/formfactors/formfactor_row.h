// The interface between form factors and the solvers (docs/DESIGN.md §2): "the row of form
// factors from one shooting patch to every receiving element". The hemicube renderer is one
// implementation; the exact point-to-polygon formula (no occlusion) and Monte Carlo (with
// occlusion) are others. A solver sees nothing else, so it is tested without any GL context.
#pragma once

#include "core/geometry/polygon.h"

#include <vector>

namespace rad {

// A point on a patch and the share of the patch's area it stands for (the weights sum to 1).
struct SamplePoint {
    point3 position;
    double weight;
};

// Where a row starts from: a convex planar patch, sampled at k x k points (k = 1: its centre,
// the course's "first approximation" F_ij ~ F_dAi->Aj).
struct Shooter {
    Polygon polygon;                // the shooting patch (vertices, normal, area, centroid)
    int samples = 1;                // k: k x k sample points on the patch, averaged
    std::vector<int> skipReceivers; // receivers never counted (the shooter's own elements)
    // When not empty: shoot from these points (weights summing to 1) instead of the k x k grid,
    // e.g. where a patch's unshot energy actually is.
    std::vector<SamplePoint> points = {};
    // When not empty: the unshot power (dB A, bands summed) of each of skipReceivers, the
    // patch's elements, for a row that starts its rays where the energy is
    // (core/render/specular_paths.h); empty: the patch shoots uniformly.
    std::vector<double> elementPower = {};
};

class FormFactorRow {
  public:
    virtual ~FormFactorRow() = default;
    // Number of receivers: a row has one form factor per receiver.
    virtual size_t receiverCount() const = 0;
    // Fills row[j] = F(shooter -> receiver j), j < receiverCount(). Resizes row.
    virtual void computeRow(const Shooter& shooter, std::vector<double>& row) = 0;
    // A short name for messages and JSON ("hemicube", "analytic", "montecarlo").
    virtual const char* name() const = 0;
};

// The sample points of a convex polygon: k = 1 gives its centroid; otherwise the centres of the
// cells of a k x k grid (bilinear on a quad, k² sub-triangles on a triangle, a fan of those for
// other polygons), each weighted by its cell's area.
std::vector<SamplePoint> samplePoints(const Polygon& polygon, int k);

// The points a row is computed from: Shooter::points if given, else samplePoints(polygon, k).
std::vector<SamplePoint> shooterPoints(const Shooter& shooter);

} // namespace rad
