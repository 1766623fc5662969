// Form-factor rows for solver tests, independent of the program's own sources (hemicube,
// Monte Carlo): Lambert's exact point-to-polygon factor (docs/ANALYTIC.md §1(e)) averaged over the
// shooter's sample points, optionally with the visibility of each receiver's centre tested by a
// segment against the scene's polygons (the library's ray test, core/geometry/ray_polygon.h);
// and the exact face-to-face factors of the unit cube (§1(b), §1(c)) for one element per face.
#pragma once

#include "core/formfactors/formfactor_row.h"
#include "core/formfactors/lambert.h"
#include "core/geometry/polygon_shapes.h"
#include "core/mesh/mesh.h"
#include "core/scene/scene.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace radtest {

using namespace rad;

class ExactRow : public FormFactorRow {
  public:
    // occluders: polygons that may block a receiver's centre (none: an unoccluded row).
    explicit ExactRow(const Mesh& mesh, std::vector<Polygon> occluders = {})
        : mesh_(mesh), occluders_(std::move(occluders)) {}
    size_t receiverCount() const override { return mesh_.elements.size(); }
    const char* name() const override { return "exact-test"; }
    void computeRow(const Shooter& shooter, std::vector<double>& row) override {
        row.assign(mesh_.elements.size(), 0.0);
        std::vector<char> skip(row.size(), 0);
        for (int s : shooter.skipReceivers) skip[size_t(s)] = 1;
        const double lift = 1e-7 * std::sqrt(shooter.polygon.area);
        for (const SamplePoint& sp : samplePoints(shooter.polygon, shooter.samples)) {
            for (size_t j = 0; j < row.size(); ++j) {
                if (skip[j]) continue;
                const Element& e = mesh_.elements[j];
                std::vector<point3> outline;
                for (int k = 0; k < e.cornerCount; ++k)
                    outline.push_back(mesh_.vertices[size_t(e.corners[size_t(k)])]);
                double f = pointToPolygon(sp.position, shooter.polygon.normal, outline);
                if (f <= 0) continue;
                if (!occluders_.empty()) {
                    const point3 from = sp.position + lift * shooter.polygon.normal;
                    const point3 to = e.centre + lift * e.normal;
                    for (const Polygon& o : occluders_)
                        if (segmentCrossesPolygon(from, to, o)) {
                            f = 0;
                            break;
                        }
                }
                row[j] += sp.weight * f;
            }
        }
    }

  private:
    const Mesh& mesh_;
    std::vector<Polygon> occluders_;
};

inline std::vector<Polygon> allPolygons(const Scene& scene) {
    std::vector<Polygon> out;
    for (auto& s : scene.surfaces) out.insert(out.end(), s.polygons.begin(), s.polygons.end());
    return out;
}

// Howell C-11 and C-14 for unit squares (docs/ANALYTIC.md §1(b), §1(c)).
inline double opposedUnitSquares() {
    const double X = 1, Y = 1;
    return 2 / (pi * X * Y) *
           (std::log(std::sqrt((1 + X * X) * (1 + Y * Y) / (1 + X * X + Y * Y))) +
            X * std::sqrt(1 + Y * Y) * std::atan(X / std::sqrt(1 + Y * Y)) +
            Y * std::sqrt(1 + X * X) * std::atan(Y / std::sqrt(1 + X * X)) - X * std::atan(X) -
            Y * std::atan(Y));
}
inline double adjacentUnitSquares() {
    const double H = 1, W = 1, S = H * H + W * W;
    return 1 / (pi * W) *
           (W * std::atan(1 / W) + H * std::atan(1 / H) -
            std::sqrt(S) * std::atan(1 / std::sqrt(S)) +
            0.25 * std::log((1 + W * W) * (1 + H * H) / (1 + S) *
                            std::pow(W * W * (1 + S) / ((1 + W * W) * S), W * W) *
                            std::pow(H * H * (1 + S) / ((1 + H * H) * S), H * H)));
}

// The unit cube with one element per face: the exact face-to-face factors.
class CubeFaceRow : public FormFactorRow {
  public:
    explicit CubeFaceRow(const Mesh& mesh) : mesh_(mesh) {}
    size_t receiverCount() const override { return mesh_.elements.size(); }
    const char* name() const override { return "cube-faces"; }
    void computeRow(const Shooter& shooter, std::vector<double>& row) override {
        row.assign(mesh_.elements.size(), 0.0);
        for (size_t j = 0; j < row.size(); ++j) {
            const double c = glm::dot(shooter.polygon.normal, mesh_.elements[j].normal);
            if (c < -0.5)
                row[j] = opposedUnitSquares(); // facing each other
            else if (std::abs(c) < 0.5)
                row[j] = adjacentUnitSquares(); // at 90 degrees
        }
    }

  private:
    const Mesh& mesh_;
};

} // namespace radtest
