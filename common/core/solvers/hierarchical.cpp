#include "core/solvers/hierarchical.h"

#include "core/base/error.h"
#include "core/base/parallel_for.h"
#include "core/base/stopwatch.h"
#include "core/formfactors/lambert.h"
#include "core/geometry/ray_caster.h"
#include "core/geometry/weld_key.h"
#include "core/mesh/adaptive.h"
#include "core/mesh/contact_cuts.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <map>
#include <tuple>

namespace rad {

namespace {

Polygon makePolygon(std::vector<point3> vertices) {
    Polygon p;
    p.vertices = std::move(vertices);
    p.init();
    return p;
}

// The area of node n turned toward side k (+x, -x, +y, -y, +z, -z): HierarchicalNode::facing.
double facingArea(const HierarchicalNode& n, size_t k) {
    if (n.cluster()) return n.facing[k];
    const double c = n.poly.normal[int(k / 2)];
    return (k % 2 == 0 ? std::max(0.0, c) : std::max(0.0, -c)) * n.poly.area;
}

void setSphere(HierarchicalNode& n) {
    Bounds b;
    for (auto& v : n.poly.vertices) b.add(v);
    n.centre = b.centre();
    n.radius = 0.5 * b.diagonal();
}

} // namespace

HierarchicalSolver::HierarchicalSolver(const Scene& scene, const HierarchicalOptions& options)
    : scene_(scene), options_(options) {
    if (!(options.epsilon > 0)) throw InputError("hierarchical: epsilon must be > 0");
    if (!(options.minArea > 0)) throw InputError("hierarchical: the minimum area must be > 0");
    if (options.visibilityRays < 1) throw InputError("hierarchical: at least one ray per link");
    if (options.contactCuts && !(options.cutCell > 0))
        throw InputError("hierarchical: the cells cut along contacts must be > 0");
    const ScenePolygons flat = scenePolygons(scene);
    caster_ = std::make_unique<RayCaster>(flat.polygons);
    areaScale_ = scene.metresPerUnit * scene.metresPerUnit;
    threshold_ = options.epsilon * std::max(maxBand(scene.emittedPower()), 1e-300);
    minArea_ = options.minArea * scene.totalArea();
    for (auto& m : scene.materials) maxRho_ = std::max(maxRho_, maxBand(m.rho));
    rayLength_ = 4 * std::max(scene.bounds().diagonal(), 1e-30);
    for (const Polygon& p : flat.polygons) normalOf_.push_back(p.normal);

    findPlanes(flat);
    makeRoots(flat);
    if (options.clustering) buildClusters();
    // B = E everywhere before the first links are made (the oracle reads B)
    double change = 0, total = 0;
    for (int r : roots_) pushPull(r, Rgb(0.0), change, total);
    pullClusters();
    linksOf_.resize(nodes_.size());
    refine();
    stats_.initialLinks = links_.size();
}

HierarchicalSolver::~HierarchicalSolver() = default;

// Flat pieces: polygons of one surface in one plane share vertices in the leaf mesh.
void HierarchicalSolver::findPlanes(const ScenePolygons& flat) {
    const double tol = 1e-9 * std::max(scene_.bounds().diagonal(), 1e-30);
    std::vector<std::tuple<int, vec3, double>> planes; // surface, normal, offset
    for (size_t i = 0; i < flat.polygons.size(); ++i) {
        const Polygon& p = flat.polygons[i];
        const double d = glm::dot(p.normal, p.centroid);
        int found = -1;
        for (size_t k = 0; k < planes.size() && found < 0; ++k) {
            const auto& [s, n, o] = planes[k];
            if (s == flat.surface[i] && glm::dot(n, p.normal) > 1 - 1e-9 && std::fabs(o - d) < tol)
                found = int(k);
        }
        if (found < 0) {
            found = int(planes.size());
            planes.emplace_back(flat.surface[i], p.normal, d);
        }
        planeOf_.push_back(found);
        localPolygon_.push_back(flat.localPolygon[i]);
    }
}

// The roots of the trees (rootOutlines), their open fractions, and the pieces along a contact
// line split down to a quarter of a cell before any link is made, so that the display resolves
// the contact shadow there (the oracle sees the links, not the shading between the leaves'
// vertices).
void HierarchicalSolver::makeRoots(const ScenePolygons& flat) {
    const std::vector<std::vector<RootOutline>> outlines = rootOutlines(flat);
    std::vector<int> cutPieces;
    for (size_t i = 0; i < flat.polygons.size(); ++i)
        for (const RootOutline& o : outlines[i]) {
            HierarchicalNode n;
            n.poly = makePolygon(o.vertices);
            n.surface = flat.surface[i];
            n.polygon = int(i);
            setSphere(n);
            if (o.cutPiece) cutPieces.push_back(int(nodes_.size()));
            roots_.push_back(int(nodes_.size()));
            nodes_.push_back(std::move(n));
        }
    parallelFor(roots_.size(), [&](size_t i) {
        HierarchicalNode& n = nodes_[size_t(roots_[i])];
        n.exposed = exposedFraction(n.poly, n.polygon);
    });
    const double finest = 0.25 * options_.cutCell * scene_.bounds().diagonal();
    std::function<void(int)> splitDown = [&](int node) {
        double longest = 0;
        const auto& v = nodes_[size_t(node)].poly.vertices;
        for (size_t k = 0; k < v.size(); ++k)
            longest = std::max(longest, glm::length(v[(k + 1) % v.size()] - v[k]));
        if (longest <= finest || !split(node)) return;
        for (int c = 0; c < nodes_[size_t(node)].childCount; ++c)
            splitDown(nodes_[size_t(node)].child[size_t(c)]);
    };
    for (int r : cutPieces) splitDown(r);
    settleExposure();
}

// The outlines of each polygon's roots: triangles and quads as they are, larger polygons as
// their fan of triangles. With options.contactCuts, a polygon that another stands on (the floor
// under a block) is meshed into cells of options.cutCell x the scene's diagonal, cut along the
// contact lines, and its buried pieces dropped (core/mesh/contact_cuts.h): its trees then have
// edges on the block's outline, so no leaf mixes the buried floor with the lit floor beside it.
std::vector<std::vector<HierarchicalSolver::RootOutline>>
HierarchicalSolver::rootOutlines(const ScenePolygons& flat) const {
    std::vector<std::vector<RootOutline>> out(flat.polygons.size());
    std::vector<bool> cut(flat.polygons.size(), false);
    if (options_.contactCuts) {
        const std::vector<int> touched = polygonsInContact(scene_);
        if (!touched.empty()) {
            for (int p : touched) cut[size_t(p)] = true;
            MeshOptions mo;
            mo.patchSize = mo.elementSize = options_.cutCell * scene_.bounds().diagonal();
            Mesh mesh = meshScene(scene_, mo);
            const size_t before = mesh.vertices.size(); // the cuts add the vertices after these
            cutAlongContacts(scene_, mesh);
            std::map<std::pair<int, int>, int> index; // (surface, polygon in it) -> flat index
            for (size_t i = 0; i < flat.polygons.size(); ++i)
                index[{flat.surface[i], flat.localPolygon[i]}] = int(i);
            for (size_t e = 0; e < mesh.elements.size(); ++e) {
                const Element& el = mesh.elements[e];
                const auto it = index.find({el.surface, el.polygon});
                if (it == index.end() || !cut[size_t(it->second)]) continue;
                bool piece = false;
                for (int k = 0; k < el.cornerCount; ++k)
                    piece = piece || size_t(el.corners[size_t(k)]) >= before;
                out[size_t(it->second)].push_back({mesh.elementPolygon(int(e)).vertices, piece});
            }
        }
    }
    for (size_t i = 0; i < flat.polygons.size(); ++i) {
        if (cut[i]) continue;
        const std::vector<point3>& v = flat.polygons[i].vertices;
        if (v.size() <= 4)
            out[i].push_back({v, false});
        else
            for (const auto& t : convexTriangles(v)) out[i].push_back({{t[0], t[1], t[2]}, false});
    }
    return out;
}

// A bounding-volume hierarchy over the roots: split at the median of the centroids along the
// longest axis of their bounds, down to single polygons. Children are made before parents.
void HierarchicalSolver::buildClusters() {
    std::vector<int> items = roots_;
    std::function<int(size_t, size_t)> build = [&](size_t begin, size_t end) -> int {
        if (end - begin == 1) return items[begin];
        Bounds b;
        for (size_t i = begin; i < end; ++i) b.add(nodes_[size_t(items[i])].poly.centroid);
        const vec3 extent = b.hi - b.lo;
        const int axis = extent.x >= extent.y && extent.x >= extent.z ? 0
                         : extent.y >= extent.z                       ? 1
                                                                      : 2;
        const size_t mid = (begin + end) / 2;
        std::nth_element(items.begin() + long(begin), items.begin() + long(mid),
                         items.begin() + long(end), [&](int a, int c) {
                             return nodes_[size_t(a)].poly.centroid[axis] <
                                    nodes_[size_t(c)].poly.centroid[axis];
                         });
        const int left = build(begin, mid), right = build(mid, end);
        HierarchicalNode n;
        n.childCount = 2;
        n.child[0] = left;
        n.child[1] = right;
        const auto& l = nodes_[size_t(left)];
        const auto& r = nodes_[size_t(right)];
        n.poly.area = l.poly.area + r.poly.area;
        n.poly.centroid = (l.poly.area * l.poly.centroid + r.poly.area * r.poly.centroid) /
                          std::max(n.poly.area, 1e-300);
        n.exposed =
            (l.poly.area * l.exposed + r.poly.area * r.exposed) / std::max(n.poly.area, 1e-300);
        for (size_t k = 0; k < 6; ++k) n.facing[k] = facingArea(l, k) + facingArea(r, k);
        // The sphere around both children's spheres
        const double d = glm::length(r.centre - l.centre);
        if (d + r.radius <= l.radius) {
            n.centre = l.centre, n.radius = l.radius;
        } else if (d + l.radius <= r.radius) {
            n.centre = r.centre, n.radius = r.radius;
        } else {
            n.radius = 0.5 * (d + l.radius + r.radius);
            n.centre = l.centre + (r.centre - l.centre) * ((n.radius - l.radius) / d);
        }
        const int index = int(nodes_.size());
        nodes_.push_back(n);
        nodes_[size_t(left)].parent = nodes_[size_t(right)].parent = index;
        return index;
    };
    if (!items.empty()) rootCluster_ = build(0, items.size());
}

bool HierarchicalSolver::split(int node) {
    HierarchicalNode& n = nodes_[size_t(node)];
    if (n.cluster()) return n.childCount > 0;
    if (n.childCount > 0) return true;
    if (n.poly.area <= minArea_) return false;
    const std::vector<point3> v = n.poly.vertices;
    std::vector<std::vector<point3>> parts;
    if (v.size() == 4) {
        const point3 m01 = 0.5 * (v[0] + v[1]), m12 = 0.5 * (v[1] + v[2]),
                     m23 = 0.5 * (v[2] + v[3]), m30 = 0.5 * (v[3] + v[0]);
        const point3 c = 0.25 * (m01 + m12 + m23 + m30);
        parts = {
            {v[0], m01, c, m30}, {m01, v[1], m12, c}, {c, m12, v[2], m23}, {m30, c, m23, v[3]}};
    } else {
        // A triangle: halve its longest edge
        size_t k = 0;
        for (size_t e = 1; e < 3; ++e)
            if (glm::length(v[(e + 1) % 3] - v[e]) > glm::length(v[(k + 1) % 3] - v[k])) k = e;
        const point3 m = 0.5 * (v[k] + v[(k + 1) % 3]);
        parts = {{v[k], m, v[(k + 2) % 3]}, {m, v[(k + 1) % 3], v[(k + 2) % 3]}};
    }
    const int surface = n.surface, polygon = n.polygon, level = n.level;
    const Radiosity B = n.B;
    for (size_t c = 0; c < parts.size(); ++c) {
        HierarchicalNode child;
        child.poly = makePolygon(parts[c]);
        child.surface = surface;
        child.polygon = polygon;
        child.parent = node;
        child.level = level + 1;
        child.B = B;
        child.exposed = -1; // measured by settleExposure() before the child is linked
        setSphere(child);
        nodes_[size_t(node)].child[c] = int(nodes_.size());
        nodes_.push_back(std::move(child));
    }
    nodes_[size_t(node)].childCount = int(parts.size());
    linksOf_.resize(nodes_.size());
    splitNodes_.push_back(node);
    return true;
}

void HierarchicalSolver::refineCandidates(std::vector<Candidate> candidates) {
    while (!candidates.empty()) {
        settleExposure();
        std::vector<HierarchicalLink> made(candidates.size());
        parallelFor(candidates.size(), [&](size_t i) { estimate(candidates[i], made[i]); });
        std::vector<Candidate> next;
        for (size_t i = 0; i < made.size(); ++i) {
            const HierarchicalLink& l = made[i];
            const int r = l.receiver, s = l.source;
            const bool clusterEnd = nodes_[size_t(r)].cluster() || nodes_[size_t(s)].cluster();
            // Exchanges nothing (a zero factor with a spread is a receiver across the source's
            // plane: it may exchange at a finer level)
            if (!(l.F > 0) && !(l.spread > 0) && !(clusterEnd && r == s)) continue;
            // A node wholly inside a solid neither sends nor receives
            if (!(nodes_[size_t(r)].exposed > 0) || !(nodes_[size_t(s)].exposed > 0)) continue;
            const int which = decide(r, s, l);
            if (which < 0 || !split(which)) {
                // kept while B may yet make it worth splitting
                if ((!(l.F > 0) && !(l.spread > 0)) || r == s) continue;
                linksOf_[size_t(r)].push_back(int(links_.size()));
                links_.push_back(l);
                continue;
            }
            const HierarchicalNode& w = nodes_[size_t(which)];
            if (r == s) {
                // A cluster with itself: every pair of its children, each with itself too
                for (int a = 0; a < w.childCount; ++a)
                    for (int b = 0; b < w.childCount; ++b)
                        next.push_back({w.child[size_t(a)], w.child[size_t(b)]});
            } else
                for (int k = 0; k < w.childCount; ++k)
                    next.push_back(which == r ? Candidate{w.child[size_t(k)], s}
                                              : Candidate{r, w.child[size_t(k)]});
        }
        candidates = std::move(next);
    }
    settleExposure();
}

size_t HierarchicalSolver::refine() {
    const Stopwatch clock;
    std::vector<Candidate> candidates;
    size_t splitLinks = 0;
    if (!refinedOnce_) {
        refinedOnce_ = true;
        if (rootCluster_ >= 0)
            candidates.push_back({rootCluster_, rootCluster_});
        else
            for (int a : roots_)
                for (int b : roots_)
                    if (a != b) candidates.push_back({a, b});
    } else {
        // Links the current radiosities make too coarse give way to their children's
        std::vector<HierarchicalLink> kept;
        for (const HierarchicalLink& l : links_) {
            const int which = decide(l.receiver, l.source, l);
            if (which < 0 || !split(which)) {
                kept.push_back(l);
                continue;
            }
            ++splitLinks;
            const HierarchicalNode& w = nodes_[size_t(which)];
            for (int k = 0; k < w.childCount; ++k)
                candidates.push_back(which == l.receiver
                                         ? Candidate{w.child[size_t(k)], l.source}
                                         : Candidate{l.receiver, w.child[size_t(k)]});
        }
        links_ = std::move(kept);
        for (auto& list : linksOf_) list.clear();
        for (size_t i = 0; i < links_.size(); ++i)
            linksOf_[size_t(links_[i].receiver)].push_back(int(i));
    }
    refineCandidates(std::move(candidates));
    // New children start from their parent's radiosity; the counts follow
    stats_.links = links_.size();
    stats_.nodes = nodes_.size();
    stats_.leaves = 0;
    stats_.clusterLinks = 0;
    for (auto& n : nodes_)
        if (!n.cluster() && n.childCount == 0) ++stats_.leaves;
    for (auto& l : links_)
        if (nodes_[size_t(l.receiver)].cluster() || nodes_[size_t(l.source)].cluster())
            ++stats_.clusterLinks;
    stats_.refineSeconds += clock.seconds();
    ++stats_.refinements;
    return splitLinks;
}

Rgb HierarchicalSolver::rhoOf(int node) const {
    const auto& n = nodes_[size_t(node)];
    return n.cluster() ? Rgb(maxRho_) : scene_.materialOf(scene_.surfaces[size_t(n.surface)]).rho;
}

Rgb HierarchicalSolver::emissionOf(int node) const {
    const auto& n = nodes_[size_t(node)];
    return n.cluster() ? Rgb(0.0) : scene_.materialOf(scene_.surfaces[size_t(n.surface)]).emission;
}

// Push what a node gathered down to its leaves (irradiance adds along the path), pull the
// leaves' radiosities up as area means.
Radiosity HierarchicalSolver::pushPull(int node, const Rgb& down, double& change, double& total) {
    HierarchicalNode& n = nodes_[size_t(node)];
    const Rgb here = down + n.gathered;
    if (n.childCount == 0) {
        // A leaf inside a solid gets nothing (what reaches its node is per open m²)
        n.irradiance = n.exposed > 0 ? here : Rgb(0.0);
        const Radiosity B = emissionOf(node) + rhoOf(node) * n.irradiance;
        const double open = n.poly.area * n.exposed;
        change += open * maxBand(glm::abs(B - n.B));
        total += open * maxBand(glm::abs(B));
        n.B = B;
        n.bLow = n.bHigh = maxBand(B);
        if (!(n.exposed > 0)) n.bLow = 1e300, n.bHigh = -1e300; // its B is never seen
        return B;
    }
    // The mean over the open area: a hidden part sends nothing, and its rays are the ones
    // the link's visibility already counts as blocked
    Radiosity sum(0.0), plain(0.0);
    double open = 0, low = 1e300, high = -1e300;
    for (int c = 0; c < n.childCount; ++c) {
        const int k = n.child[size_t(c)];
        const Radiosity Bk = pushPull(k, here, change, total);
        const HierarchicalNode& child = nodes_[size_t(k)];
        sum += child.poly.area * child.exposed * Bk;
        plain += child.poly.area * Bk;
        open += child.poly.area * child.exposed;
        low = std::min(low, child.bLow);
        high = std::max(high, child.bHigh);
    }
    n.B = open > 0 ? sum / open : plain / std::max(n.poly.area, 1e-300);
    n.bLow = low;
    n.bHigh = high;
    return n.B;
}

// Clusters' radiosities from their children (children were made before their parents).
void HierarchicalSolver::pullClusters() {
    for (auto& n : nodes_) {
        if (!n.cluster()) continue;
        Radiosity sum(0.0);
        double open = 0;
        n.bLow = 1e300;
        n.bHigh = -1e300;
        for (int c = 0; c < n.childCount; ++c) {
            const auto& k = nodes_[size_t(n.child[size_t(c)])];
            sum += k.poly.area * k.exposed * k.B;
            open += k.poly.area * k.exposed;
            n.bLow = std::min(n.bLow, k.bLow);
            n.bHigh = std::max(n.bHigh, k.bHigh);
        }
        n.B = open > 0 ? sum / open : Radiosity(0.0);
    }
}

double HierarchicalSolver::iterate() {
    const Stopwatch clock;
    // Gather (Jacobi over the links: every node reads the radiosities of the last sweep)
    parallelFor(nodes_.size(), [&](size_t i) {
        Rgb g(0.0);
        for (int li : linksOf_[i]) {
            const HierarchicalLink& l = links_[size_t(li)];
            g += double(l.F) * double(l.visibility) * nodes_[size_t(l.source)].B;
        }
        // Per open m²: the rays from the node's hidden part were blocked
        nodes_[i].gathered = nodes_[i].exposed > 0 ? g / nodes_[i].exposed : Rgb(0.0);
    });
    // Push-pull, one tree at a time; a root's start is what its clusters gathered
    std::vector<double> change(roots_.size(), 0.0), total(roots_.size(), 0.0);
    parallelFor(
        roots_.size(),
        [&](size_t i) {
            Rgb down(0.0);
            for (int p = nodes_[size_t(roots_[i])].parent; p >= 0; p = nodes_[size_t(p)].parent)
                down += nodes_[size_t(p)].gathered;
            pushPull(roots_[i], down, change[i], total[i]);
        },
        4);
    pullClusters();
    double c = 0, t = 0;
    for (size_t i = 0; i < roots_.size(); ++i) c += change[i], t += total[i];
    stats_.residual = t > 0 ? c / t : 0;
    stats_.history.push_back(stats_.residual);
    ++stats_.iterations;
    stats_.solveSeconds += clock.seconds();
    return stats_.residual;
}

int HierarchicalSolver::solve(const ProgressCallback& progress) {
    int done = 0;
    auto sweeps = [&] {
        while (stats_.iterations < options_.maxIterations) {
            iterate();
            ++done;
            if (progress)
                progress({"hierarchical", size_t(stats_.iterations), size_t(options_.maxIterations),
                          stats_.residual});
            if (converged()) break;
        }
    };
    sweeps();
    for (int pass = 0; pass < options_.refinePasses; ++pass) {
        if (refine() == 0) break;
        sweeps();
    }
    return done;
}

EnergyBalance HierarchicalSolver::energy() const {
    // A fresh gather from the current radiosities: the irradiance H of every leaf, so that
    // absorbed = sum (1 - rho) H A and unshot = sum (E + rho H - B) A (the residual power)
    std::vector<Rgb> gathered(nodes_.size(), Rgb(0.0));
    parallelFor(nodes_.size(), [&](size_t i) {
        for (int li : linksOf_[i]) {
            const HierarchicalLink& l = links_[size_t(li)];
            gathered[i] += double(l.F) * double(l.visibility) * nodes_[size_t(l.source)].B;
        }
        if (nodes_[i].exposed > 0) gathered[i] /= nodes_[i].exposed;
    });
    EnergyBalance e;
    for (size_t i = 0; i < nodes_.size(); ++i) {
        const HierarchicalNode& n = nodes_[i];
        if (n.cluster() || n.childCount > 0) continue;
        Rgb H(0.0);
        for (int p = int(i); p >= 0; p = nodes_[size_t(p)].parent) H += gathered[size_t(p)];
        if (!(n.exposed > 0)) H = Rgb(0.0);
        const double a = n.poly.area * n.exposed * areaScale_; // the open area
        const Rgb E = emissionOf(int(i)), rho = rhoOf(int(i));
        e.emitted += E * a;
        e.absorbed += (Rgb(1.0) - rho) * H * a;
        e.unshot += (E + rho * H - n.B) * a;
    }
    return e;
}

std::vector<int> HierarchicalSolver::leafNodes() const {
    std::vector<int> out;
    for (size_t i = 0; i < nodes_.size(); ++i)
        if (!nodes_[i].cluster() && nodes_[i].childCount == 0) out.push_back(int(i));
    return out;
}

std::vector<Radiosity> HierarchicalSolver::leafRadiosity() const {
    std::vector<Radiosity> out;
    for (int i : leafNodes()) out.push_back(nodes_[size_t(i)].B);
    return out;
}

Mesh HierarchicalSolver::leafMesh() const {
    Mesh mesh;
    mesh.metresPerUnit = scene_.metresPerUnit;
    for (auto& s : scene_.surfaces) {
        mesh.surfaceRho.push_back(scene_.materialOf(s).rho);
        mesh.surfaceEmission.push_back(scene_.materialOf(s).emission);
    }
    const double quantum = weldQuantum(scene_.bounds().diagonal());
    std::map<std::pair<int, WeldKey>, int> vertexOf;
    auto vertex = [&](int plane, const point3& p) {
        auto [it, inserted] =
            vertexOf.try_emplace({plane, weldKey(p, quantum)}, int(mesh.vertices.size()));
        if (inserted) mesh.vertices.push_back(p);
        return it->second;
    };
    std::map<int, int> patchOfRoot;
    for (int i : leafNodes()) {
        const HierarchicalNode& n = nodes_[size_t(i)];
        int root = i;
        while (nodes_[size_t(root)].parent >= 0 &&
               !nodes_[size_t(nodes_[size_t(root)].parent)].cluster())
            root = nodes_[size_t(root)].parent;
        auto [it, fresh] = patchOfRoot.try_emplace(root, int(mesh.patches.size()));
        if (fresh) {
            Patch p;
            p.surface = n.surface;
            p.polygon = nodes_[size_t(root)].poly;
            mesh.patches.push_back(std::move(p));
        }
        Element e;
        e.patch = it->second;
        e.surface = n.surface;
        e.plane = planeOf_[size_t(n.polygon)];
        e.cornerCount = int(n.poly.vertices.size());
        for (int k = 0; k < e.cornerCount; ++k)
            e.corners[size_t(k)] = vertex(e.plane, n.poly.vertices[size_t(k)]);
        e.normal = n.poly.normal;
        e.area = n.poly.area;
        e.centre = n.poly.centroid;
        e.level = n.level;
        e.polygon = localPolygon_[size_t(n.polygon)];
        mesh.patches[size_t(e.patch)].elements.push_back(int(mesh.elements.size()));
        mesh.elements.push_back(e);
    }
    findHangingVertices(mesh);
    return mesh;
}

} // namespace rad
