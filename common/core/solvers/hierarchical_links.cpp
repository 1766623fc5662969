// The links of hierarchical radiosity (core/solvers/hierarchical.h): how a link is estimated (its
// form factor, its spread and its visibility), how much it may get wrong, which end the oracle
// splits, and the open fraction of a node (the part of it not buried in a solid).
#include "core/base/parallel_for.h"
#include "core/base/random.h"
#include "core/formfactors/lambert.h"
#include "core/geometry/ray_caster.h"
#include "core/solvers/hierarchical.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace rad {

namespace {

// The rays' jitter is base/random.h's SplitMix64: each link seeds its own stream, so the result
// does not depend on the threads' order.

// A point uniform on a convex polygon (a triangle of its fan by area, then a point in it).
point3 pointOnPolygon(const Polygon& p, std::uint64_t& state) {
    const auto& v = p.vertices;
    double pick = uniform01(state) * 2 * p.area;
    size_t f = 1;
    for (; f + 2 < v.size(); ++f) {
        const double a = glm::length(glm::cross(v[f] - v[0], v[f + 1] - v[0]));
        if (pick < a) break;
        pick -= a;
    }
    const double r1 = std::sqrt(uniform01(state)), r2 = uniform01(state);
    return (1 - r1) * v[0] + r1 * (1 - r2) * v[f] + r1 * r2 * v[f + 1];
}

// Whether polygon a has vertices on both sides of the plane of `plane`.
bool crosses(const Polygon& a, const Polygon& plane) {
    const double tol = 1e-9 * std::sqrt(plane.area + a.area);
    bool front = false, back = false;
    for (const point3& v : a.vertices) {
        const double d = glm::dot(plane.normal, v - plane.centroid);
        front = front || d > tol;
        back = back || d < -tol;
    }
    return front && back;
}

// Receiver r to source s, unoccluded: Lambert's exact point-to-polygon factor at r's points
// (v_k + centre) / 2, averaged (exact for a factor linear over r); sets out.spread (largest minus
// smallest of them) and out.straddles.
double polygonFactor(const Polygon& r, const Polygon& s, HierarchicalLink& out) {
    double F = 0, lo = 1e300, hi = 0;
    for (const point3& v : r.vertices) {
        const double f = pointToPolygon(0.5 * (v + r.centroid), r.normal, s.vertices);
        F += f;
        lo = std::min(lo, f);
        hi = std::max(hi, f);
    }
    F /= double(r.vertices.size());
    // A node that crosses the other's plane: its part behind sends or receives nothing, yet its
    // mean radiosity (source) or the irradiance pushed to all its leaves (receiver) counts it as
    // a whole
    out.straddles = crosses(s, r) || crosses(r, s);
    if (crosses(r, s)) {
        // The 4 points may all lie behind the source's plane while part of the receiver is in
        // front of it (F = 0 there, yet not everywhere): points near the corners widen the
        // spread, so that the oracle splits the link instead of losing it
        for (const point3& v : r.vertices) {
            const double f = pointToPolygon(v + 0.05 * (r.centroid - v), r.normal, s.vertices);
            lo = std::min(lo, f);
            hi = std::max(hi, f);
        }
    }
    out.spread = float(hi - lo);
    return F;
}

// The area of a node projected toward the unit direction u (its polygons' A max(0, n.u) summed;
// for a cluster from its six facing areas: exact when its polygons' normals lie along the
// axes, an upper bound otherwise).
double projectedArea(const HierarchicalNode& n, const vec3& u) {
    if (!n.cluster()) return n.poly.area * std::max(0.0, glm::dot(n.poly.normal, u));
    double a = 0;
    for (int i = 0; i < 3; ++i)
        a += u[i] > 0 ? u[i] * n.facing[size_t(2 * i)] : -u[i] * n.facing[size_t(2 * i + 1)];
    return a;
}

// With a cluster at either end: A_source cos_r cos_s / (pi d²) between the centres, a cluster's
// cosine being the mean over its area of its polygons' cosines toward the other end (its
// projected area over its area): an oriented cluster, not an isotropic one.
double clusterFactor(const HierarchicalNode& r, const HierarchicalNode& s) {
    const vec3 d = s.poly.centroid - r.poly.centroid;
    const double d2 = glm::dot(d, d);
    if (!(d2 > 0)) return 0;
    const vec3 u = d / std::sqrt(d2);
    const double cr = projectedArea(r, u) / std::max(r.poly.area, 1e-300);
    const double cs = projectedArea(s, -u) / std::max(s.poly.area, 1e-300);
    return std::min(1.0, s.poly.area * cr * cs / (pi * d2));
}

} // namespace

// The fraction of a polygon open to the room, at 16 stratified points. A point is inside a solid
// when every ray of three from it first meets the back of a polygon (a point of the floor under
// a block meets the block's faces from inside whichever way it looks); one ray that meets a
// front, or nothing, puts it in the open (a point under a table top, one-sided and seen from
// below, is not hidden: a slanted ray passes beside it). The rays: the normal and two at 60
// degrees from it, tilted a little so that none runs along an edge of the scene.
double HierarchicalSolver::exposedFraction(const Polygon& poly, int polygon) const {
    const auto& v = poly.vertices;
    const vec3 n = poly.normal;
    const vec3 t = glm::normalize(v[1] - v[0]), b = glm::cross(n, t);
    const std::array<vec3, 3> dirs = {rayLength_ * glm::normalize(n + 0.0123 * t + 0.0071 * b),
                                      rayLength_ * glm::normalize(0.5 * n + 0.866 * t + 0.0093 * b),
                                      rayLength_ * glm::normalize(0.5 * n - 0.433 * t + 0.75 * b)};
    constexpr int side = 4;
    int open = 0;
    for (int i = 0; i < side; ++i)
        for (int j = 0; j < side; ++j) {
            const double u = (i + 0.5) / side, w = (j + 0.5) / side;
            point3 p;
            if (v.size() == 3) {
                const double r = std::sqrt(u); // uniform by area over the triangle
                p = (1 - r) * v[0] + r * (1 - w) * v[1] + r * w * v[2];
            } else
                p = (1 - u) * ((1 - w) * v[0] + w * v[1]) + u * ((1 - w) * v[3] + w * v[2]);
            for (const vec3& dir : dirs) {
                const auto hit = caster_->intersect(p, dir, 1e-7, 1, polygon);
                if (!hit || glm::dot(normalOf_[size_t(hit->polygon)], dir) < 0) {
                    ++open;
                    break;
                }
            }
        }
    return double(open) / (side * side);
}

// The nodes split since the last call: their children's fractions (in parallel), then each
// split node's and its ancestors' fractions as area means of their children's, so that a tree
// counts the same open area at every level (what a node gathers per open m² is pushed down).
void HierarchicalSolver::settleExposure() {
    if (splitNodes_.empty()) return;
    std::vector<int> fresh;
    for (int p : splitNodes_)
        for (int c = 0; c < nodes_[size_t(p)].childCount; ++c)
            if (nodes_[size_t(nodes_[size_t(p)].child[size_t(c)])].exposed < 0)
                fresh.push_back(nodes_[size_t(p)].child[size_t(c)]);
    parallelFor(fresh.size(), [&](size_t i) {
        HierarchicalNode& n = nodes_[size_t(fresh[i])];
        n.exposed = exposedFraction(n.poly, n.polygon);
    });
    for (int p : splitNodes_)
        for (int a = p; a >= 0; a = nodes_[size_t(a)].parent) {
            HierarchicalNode& n = nodes_[size_t(a)];
            double open = 0, area = 0;
            for (int c = 0; c < n.childCount; ++c) {
                const HierarchicalNode& k = nodes_[size_t(n.child[size_t(c)])];
                open += k.poly.area * k.exposed;
                area += k.poly.area;
            }
            n.exposed = area > 0 ? open / area : 1;
        }
    splitNodes_.clear();
}

point3 HierarchicalSolver::randomPoint(int node, std::uint64_t& state, vec3& normal) const {
    // Down a cluster by area, then a point on the polygon
    while (nodes_[size_t(node)].cluster()) {
        const auto& n = nodes_[size_t(node)];
        const double a0 = nodes_[size_t(n.child[0])].poly.area;
        node = uniform01(state) * n.poly.area < a0 ? n.child[0] : n.child[1];
    }
    normal = nodes_[size_t(node)].poly.normal;
    return pointOnPolygon(nodes_[size_t(node)].poly, state);
}

// The link's form factor (unoccluded: polygonFactor or clusterFactor) and its visibility.
void HierarchicalSolver::estimate(const Candidate& c, HierarchicalLink& out) const {
    const HierarchicalNode& r = nodes_[size_t(c.receiver)];
    const HierarchicalNode& s = nodes_[size_t(c.source)];
    out.receiver = c.receiver;
    out.source = c.source;
    const bool polygons = !r.cluster() && !s.cluster();
    const double F = polygons ? polygonFactor(r.poly, s.poly, out) : clusterFactor(r, s);
    if (!polygons) {
        // A polygon whose plane passes through the cluster's sphere sees part of it and not the
        // rest, whatever the centres say (a block's face and a cluster of the floor around the
        // block): the cluster must be opened, and the link is kept until it is (a spread)
        auto cuts = [](const HierarchicalNode& a, const HierarchicalNode& b) {
            return !a.cluster() &&
                   std::fabs(glm::dot(a.poly.normal, b.centre - a.poly.centroid)) < b.radius;
        };
        out.straddles = cuts(r, s) || cuts(s, r);
        if (out.straddles) out.spread = float(std::max(F, 1e-12));
    }
    out.F = float(F);
    out.visibility = F > 0 ? visibility(c) : 0.0f;
}

// The fraction of the exchange between two nodes that no polygon stops: rays between random
// points of both ends.
float HierarchicalSolver::visibility(const Candidate& c) const {
    const HierarchicalNode& r = nodes_[size_t(c.receiver)];
    const HierarchicalNode& s = nodes_[size_t(c.source)];
    std::uint64_t state = options_.seed ^ (std::uint64_t(c.receiver) * 0x9e3779b97f4a7c15ull) ^
                          (std::uint64_t(c.source) * 0xc2b2ae3d27d4eb4full);
    // Only pairs of points that face each other count: a point of the source behind the
    // receiver's plane (or the reverse) sends nothing whatever lies between, and the ray through
    // a solid block from there would count as a shadow the form factor never had.
    // Each ray weighs what its pair of points exchanges (cos cos / r², a cluster's point with the
    // cosine of the polygon it lies on):
    // the rays that a block stops are mostly the long, grazing ones, and an unweighted count
    // would take the shadow for larger than it is.
    double open = 0, weight = 0;
    int valid = 0;
    const int ix = r.cluster() ? -1 : r.polygon, iy = s.cluster() ? -1 : s.polygon;
    for (int k = 0; k < 4 * options_.visibilityRays && valid < options_.visibilityRays; ++k) {
        vec3 nx, ny; // the normals of the polygons the points lie on (in a cluster: one of its)
        const point3 x = randomPoint(c.receiver, state, nx), y = randomPoint(c.source, state, ny);
        const vec3 d = y - x;
        const double d2 = glm::dot(d, d);
        const double cx = glm::dot(nx, d), cy = -glm::dot(ny, d);
        if (cx <= 0 || cy <= 0 || d2 <= 0) continue;
        ++valid;
        const double w = cx * cy / (d2 * d2);
        weight += w;
        // From cluster points the polygons they lie on are unknown: a short margin skips them
        const double margin = 1e-5;
        if (!caster_->occluded(x, d, margin, 1 - margin, ix, iy)) open += w;
    }
    return weight > 0 ? float(open / weight) : 1.0f;
}

// The error a link may make, in watts: the power it carries (BF refinement) with two more terms,
// the spread of the form factor over the receiver's points and the spread of the radiosity over
// the source's leaves (a source half in shadow sends its mean, not what the receiver sees).
double HierarchicalSolver::linkPower(int receiver, int source, const HierarchicalLink& l) const {
    const HierarchicalNode& r = nodes_[size_t(receiver)];
    const HierarchicalNode& s = nodes_[size_t(source)];
    const double rho = r.cluster() ? maxRho_ : maxBand(rhoOf(receiver));
    const double F = double(l.F), spread = double(l.spread);
    const double error = maxBand(s.B) * (F * (l.straddles ? 2 : 1) + 2 * spread) +
                         F * std::max(0.0, s.bHigh - s.bLow);
    return rho * error * r.poly.area * areaScale_;
}

// Which end of the link to split (-1: keep it). Clusters whose spheres overlap, or whose sphere
// the plane of the polygon at the other end crosses, are always opened (their estimate from the
// centres means nothing there); else the oracle: linkPower, taken
// unoccluded (a link seen as shadowed by a few rays may be lit at a finer level), against
// epsilon x the emitted power. The larger end that can still be split is split.
int HierarchicalSolver::decide(int receiver, int source, const HierarchicalLink& link) const {
    const HierarchicalNode& r = nodes_[size_t(receiver)];
    const HierarchicalNode& s = nodes_[size_t(source)];
    auto bigger = [&](bool rOk, bool sOk) {
        if (rOk && sOk) return r.poly.area >= s.poly.area ? receiver : source;
        return rOk ? receiver : sOk ? source : -1;
    };
    if (r.cluster() || s.cluster()) {
        const double d = glm::length(r.centre - s.centre);
        if (receiver == source || d <= r.radius + s.radius || link.straddles)
            return bigger(r.cluster(), s.cluster());
    }
    const bool rOk = r.cluster() || r.childCount > 0 || r.poly.area > minArea_;
    const bool sOk = s.cluster() || s.childCount > 0 || s.poly.area > minArea_;
    if (options_.oracle == HierarchicalOracle::formFactor) {
        // The largest F over the receiver's points, and the reverse factor by reciprocity: the
        // end the other sees too large is split (the source when F_rs is the larger)
        const double Frs = double(link.F) + double(link.spread);
        const double Fsr = Frs * r.poly.area / std::max(s.poly.area, 1e-300);
        if (std::max(Frs, Fsr) <= options_.epsilon) return -1;
        if (Frs >= Fsr) return sOk ? source : rOk ? receiver : -1;
        return rOk ? receiver : sOk ? source : -1;
    }
    const double power = linkPower(receiver, source, link);
    if (power <= threshold_) return -1;
    return bigger(rOk, sOk);
}

} // namespace rad
