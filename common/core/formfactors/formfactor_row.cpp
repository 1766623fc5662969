#include "core/formfactors/formfactor_row.h"

#include "core/base/check.h"

namespace rad {

namespace {
double triangleArea(const point3& a, const point3& b, const point3& c) {
    return 0.5 * glm::length(glm::cross(b - a, c - a));
}

void sampleTriangle(const point3& a, const point3& b, const point3& c, int k, double share,
                    std::vector<SamplePoint>& out) {
    // k² sub-triangles of equal area (k(k+1)/2 upright, k(k-1)/2 inverted); their centroids.
    auto at = [&](double i, double j) { return a + (i / k) * (b - a) + (j / k) * (c - a); };
    double w = share / (double(k) * k);
    for (int i = 0; i < k; ++i)
        for (int j = 0; i + j < k; ++j) {
            out.push_back({(at(i, j) + at(i + 1, j) + at(i, j + 1)) / 3.0, w});
            if (i + j + 1 < k)
                out.push_back({(at(i + 1, j) + at(i + 1, j + 1) + at(i, j + 1)) / 3.0, w});
        }
}
} // namespace

std::vector<SamplePoint> shooterPoints(const Shooter& shooter) {
    return shooter.points.empty() ? samplePoints(shooter.polygon, shooter.samples) : shooter.points;
}

std::vector<SamplePoint> samplePoints(const Polygon& polygon, int k) {
    RAD_CHECK(k >= 1, "at least one sample point");
    const auto& v = polygon.vertices;
    if (k == 1) return {{polygon.centroid, 1.0}};
    std::vector<SamplePoint> pts;
    if (v.size() == 4) {
        auto at = [&](double s, double t) {
            return (1 - s) * (1 - t) * v[0] + s * (1 - t) * v[1] + s * t * v[2] +
                   (1 - s) * t * v[3];
        };
        double total = 0;
        for (int i = 0; i < k; ++i)
            for (int j = 0; j < k; ++j) {
                double s0 = double(i) / k, s1 = double(i + 1) / k, t0 = double(j) / k,
                       t1 = double(j + 1) / k;
                point3 c00 = at(s0, t0), c10 = at(s1, t0), c11 = at(s1, t1), c01 = at(s0, t1);
                double area = triangleArea(c00, c10, c11) + triangleArea(c00, c11, c01);
                pts.push_back({at(0.5 * (s0 + s1), 0.5 * (t0 + t1)), area});
                total += area;
            }
        for (auto& p : pts) p.weight /= total;
        return pts;
    }
    double total = 0;
    for (size_t f = 1; f + 1 < v.size(); ++f) total += triangleArea(v[0], v[f], v[f + 1]);
    for (size_t f = 1; f + 1 < v.size(); ++f)
        sampleTriangle(v[0], v[f], v[f + 1], k, triangleArea(v[0], v[f], v[f + 1]) / total, pts);
    return pts;
}

} // namespace rad
