#include "core/mesh/mesh.h"

#include "core/base/error.h"
#include "core/geometry/weld_key.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>
#include <tuple>

namespace rad {

Polygon Mesh::elementPolygon(int e) const {
    const Element& el = elements[size_t(e)];
    Polygon p;
    for (int k = 0; k < el.cornerCount; ++k)
        p.vertices.push_back(vertices[size_t(el.corners[size_t(k)])]);
    p.init();
    return p;
}

std::vector<Polygon> elementPolygons(const Mesh& mesh) {
    std::vector<Polygon> out;
    out.reserve(mesh.elements.size());
    for (size_t e = 0; e < mesh.elements.size(); ++e) out.push_back(mesh.elementPolygon(int(e)));
    return out;
}

double Mesh::totalArea() const {
    double a = 0;
    for (auto& e : elements) a += e.area;
    return a;
}

namespace {

// A point rounded to the weld grid (core/geometry/weld_key.h), so that equal vertices compare
// equal.
using Key = WeldKey;
Key keyOf(const point3& p, double quantum) {
    return weldKey(p, quantum);
}

// Cuts along an edge, in double (length / size may be beyond any integer type).
double cutCount(double length, double size) {
    if (size <= 0) return 1;
    return std::max(1.0, std::ceil(length / size - 1e-9));
}

// The same as an int: meshScene has checked the element count, so it fits.
int cutsFor(double length, double size) {
    return int(std::min(cutCount(length, size), 1e9));
}

// Elements of one polygon cut `cuts` times along its edges (quad: grid, triangle: triangular
// grid, n-gon: a fan).
double elementsOf(size_t corners, double cutsU, double cutsV) {
    if (corners == 4) return cutsU * cutsV;
    if (corners == 3) return cutsU * cutsU;
    return double(corners); // convexTriangles: at most one a corner
}

std::string count(double x) {
    if (!std::isfinite(x)) return "more than 1e308";
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3g", x);
    return buf;
}

// Edge cut counts for every polygon of a group, equal on shared edges, equal on a quad's
// opposite edges (a grid), equal on all three edges of a triangle (a triangular grid).
std::vector<std::array<int, 4>> conformingCuts(const std::vector<const Polygon*>& polys,
                                               double size, double quantum) {
    std::vector<std::array<int, 4>> cuts(polys.size());
    using EdgeKey = std::pair<Key, Key>;
    auto edgeKey = [&](const Polygon& p, size_t k) {
        Key a = keyOf(p.vertices[k], quantum),
            b = keyOf(p.vertices[(k + 1) % p.vertices.size()], quantum);
        return a < b ? EdgeKey{a, b} : EdgeKey{b, a};
    };
    std::map<EdgeKey, int> shared;
    for (size_t i = 0; i < polys.size(); ++i)
        for (size_t k = 0; k < polys[i]->vertices.size(); ++k) {
            const auto& v = polys[i]->vertices;
            int c = cutsFor(glm::length(v[(k + 1) % v.size()] - v[k]), size);
            auto& s = shared[edgeKey(*polys[i], k)];
            s = std::max(s, c);
        }
    // Propagate to a fixed point: counts only grow, bounded by the largest, so this ends.
    for (bool changed = true; changed;) {
        changed = false;
        for (size_t i = 0; i < polys.size(); ++i) {
            const Polygon& p = *polys[i];
            size_t n = p.vertices.size();
            if (n > 4) continue; // n-gons are fanned into triangles whole: nothing to tie
            std::array<int*, 4> e{};
            for (size_t k = 0; k < n; ++k) e[k] = &shared[edgeKey(p, k)];
            auto tie = [&](std::initializer_list<size_t> ks) {
                int m = 0;
                for (size_t k : ks) m = std::max(m, *e[k]);
                for (size_t k : ks)
                    if (*e[k] != m) *e[k] = m, changed = true;
            };
            if (n == 4)
                tie({0, 2}), tie({1, 3});
            else
                tie({0, 1, 2});
        }
    }
    for (size_t i = 0; i < polys.size(); ++i)
        for (size_t k = 0; k < std::min<size_t>(4, polys[i]->vertices.size()); ++k)
            cuts[i][k] = shared[edgeKey(*polys[i], k)];
    return cuts;
}

// Two triangles that share an edge and together make a convex quadrilateral (a slightly
// non-planar quad that Scene::addSurface split, as the Cornell box's red wall), as that
// quadrilateral, counter-clockwise like them; nothing otherwise. Meshed whole, it is a grid of
// well-shaped quads, where two triangular grids would meet along the diagonal in slivers.
std::optional<Polygon> joinedQuad(const Polygon& a, const Polygon& b, double quantum) {
    if (a.vertices.size() != 3 || b.vertices.size() != 3) return std::nullopt;
    const auto& u = a.vertices;
    const auto& w = b.vertices;
    for (size_t k = 0; k < 3; ++k) // the edge u[k] -> u[k + 1], which b runs the other way
        for (size_t m = 0; m < 3; ++m)
            if (keyOf(w[m], quantum) == keyOf(u[(k + 1) % 3], quantum) &&
                keyOf(w[(m + 1) % 3], quantum) == keyOf(u[k], quantum)) {
                Polygon quad;
                quad.vertices = {u[k], w[(m + 2) % 3], u[(k + 1) % 3], u[(k + 2) % 3]};
                quad.init();
                if (!quad.isConvex()) return std::nullopt;
                return quad;
            }
    return std::nullopt;
}

struct Builder {
    Mesh& mesh;
    double quantum;
    std::map<std::pair<int, Key>, int> vertexOf; // (plane, position) -> vertex
    int polygon = -1;                            // of the surface, being cut

    int vertex(int plane, const point3& p) {
        auto [it, inserted] =
            vertexOf.try_emplace({plane, keyOf(p, quantum)}, int(mesh.vertices.size()));
        if (inserted) mesh.vertices.push_back(p);
        return it->second;
    }

    void element(int patch, int surface, int plane, std::initializer_list<point3> corners) {
        Element e;
        e.patch = patch;
        e.surface = surface;
        e.plane = plane;
        e.polygon = polygon;
        for (auto& c : corners) e.corners[size_t(e.cornerCount++)] = vertex(plane, c);
        Polygon outline;
        for (auto& c : corners) outline.vertices.push_back(c);
        outline.init();
        e.normal = outline.normal;
        e.area = outline.area;
        e.centre = outline.centroid;
        mesh.elements.push_back(e);
        mesh.patches[size_t(patch)].elements.push_back(int(mesh.elements.size()) - 1);
    }

    void patch(int surface, std::vector<point3> outline) {
        Patch p;
        p.surface = surface;
        p.polygon.vertices = std::move(outline);
        p.polygon.init();
        mesh.patches.push_back(p);
    }
};

} // namespace

double estimateElements(const Scene& scene, const MeshOptions& options) {
    const double size = options.elementSize > 0 ? options.elementSize : options.patchSize;
    double total = 0;
    for (const Surface& surf : scene.surfaces)
        for (const Polygon& p : surf.polygons) {
            const auto& v = p.vertices;
            auto edge = [&](size_t k) {
                return cutCount(glm::length(v[(k + 1) % v.size()] - v[k]), size);
            };
            if (v.size() == 4)
                total += elementsOf(4, std::max(edge(0), edge(2)), std::max(edge(1), edge(3)));
            else if (v.size() == 3)
                total += elementsOf(3, std::max({edge(0), edge(1), edge(2)}), 0);
            else
                total += elementsOf(v.size(), 0, 0);
        }
    return total;
}

void checkElementCount(double elements, const MeshOptions& options, const std::string& what) {
    if (!(elements <= options.maxElements))
        throw InputError(what + " would have " + (std::isfinite(elements) ? "about " : "") +
                         count(elements) + " elements, above the limit of " +
                         count(options.maxElements) + " (about " +
                         count(options.maxElements * bytesPerElement / (1 << 30)) + " GiB at " +
                         count(bytesPerElement) + " bytes each): " + options.sizeHint);
}

namespace {

// The polygons of a surface grouped into smooth pieces: polygons that share a vertex and whose
// normals differ by less than 5 degrees (a crease is sharper; the Cornell red wall's two
// triangles, 0.3 degrees apart, are one piece), in the order of their first polygon.
std::vector<std::vector<const Polygon*>> smoothPieces(const Surface& surf, double quantum) {
    const size_t n = surf.polygons.size();
    std::vector<size_t> root(n);
    for (size_t i = 0; i < n; ++i) root[i] = i;
    auto find = [&](size_t i) {
        while (root[i] != i) i = root[i] = root[root[i]];
        return i;
    };
    std::map<Key, std::vector<size_t>> byVertex;
    for (size_t i = 0; i < n; ++i)
        for (auto& v : surf.polygons[i].vertices) byVertex[keyOf(v, quantum)].push_back(i);
    const double creaseCos = std::cos(5.0 * pi / 180.0);
    for (auto& [key, polys] : byVertex)
        for (size_t a : polys)
            for (size_t c : polys)
                if (glm::dot(surf.polygons[a].normal, surf.polygons[c].normal) > creaseCos)
                    root[find(a)] = find(c);
    std::map<size_t, std::vector<const Polygon*>> pieces;
    for (size_t i = 0; i < n; ++i) pieces[find(i)].push_back(&surf.polygons[i]);
    std::vector<std::vector<const Polygon*>> planes;
    for (auto& [r, group] : pieces) planes.push_back(group);
    return planes;
}

// A quad v cut into nu x nv elements (bilinear), in patches of perPatch x perPatch elements (the
// last block may be smaller).
void cutQuad(Builder& b, int surface, int plane, const std::vector<point3>& v, int nu, int nv,
             int perPatch) {
    auto at = [&](int i, int j) {
        double s = double(i) / nu, t = double(j) / nv;
        return (1 - s) * (1 - t) * v[0] + s * (1 - t) * v[1] + s * t * v[2] + (1 - s) * t * v[3];
    };
    for (int bi = 0; bi < nu; bi += perPatch)
        for (int bj = 0; bj < nv; bj += perPatch) {
            int bi1 = std::min(nu, bi + perPatch), bj1 = std::min(nv, bj + perPatch);
            b.patch(surface, {at(bi, bj), at(bi1, bj), at(bi1, bj1), at(bi, bj1)});
            int patch = int(b.mesh.patches.size()) - 1;
            for (int i = bi; i < bi1; ++i)
                for (int j = bj; j < bj1; ++j) {
                    b.element(patch, surface, plane,
                              {at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)});
                }
        }
}

// A triangle v cut into edgeCuts² elements of a triangular grid, in patches that are the
// triangles of a coarse grid, perPatch element cuts each. When the cuts do not divide evenly, the
// coarse triangles along the edge v1-v2 are cut short by it (the last block is smaller, as on a
// quad).
void cutTriangle(Builder& b, int surface, int plane, const std::vector<point3>& v, int edgeCuts,
                 int perPatch) {
    auto at = [&](int i, int j) {
        return v[0] + (double(i) / edgeCuts) * (v[1] - v[0]) +
               (double(j) / edgeCuts) * (v[2] - v[0]);
    };
    const int m = perPatch;
    const int coarse = (edgeCuts + m - 1) / m;
    for (int I = 0; I < coarse; ++I)
        for (int J = 0; I + J < coarse; ++J)
            for (int inverted = 0; inverted < 2; ++inverted) {
                // How far the block reaches before the edge v1-v2 (i + j = edgeCuts).
                int r = edgeCuts - (I + J + inverted) * m;
                if (r <= 0) continue;
                r = std::min(r, m);
                int i0 = I * m, j0 = J * m;
                // Local grid coordinates (a, c) of the block, a + c <= m, mapped to the global
                // grid keeping the orientation; an inverted block's a runs towards the edge
                // v1-v2 and stops at a = r.
                auto Q = [&](int a, int c) {
                    return inverted ? at(i0 + m - c, j0 + a + c) : at(i0 + a, j0 + c);
                };
                if (!inverted)
                    b.patch(surface, {Q(0, 0), Q(r, 0), Q(0, r)});
                else if (r == m)
                    b.patch(surface, {Q(0, 0), Q(m, 0), Q(0, m)});
                else // the inverted block cut short: a trapezium
                    b.patch(surface, {Q(0, 0), Q(r, 0), Q(r, m - r), Q(0, m)});
                int patch = int(b.mesh.patches.size()) - 1;
                const int reach = inverted ? m : r; // a + c < reach, a < r
                for (int a = 0; a < r; ++a)
                    for (int c = 0; a + c < reach; ++c) {
                        b.element(patch, surface, plane, {Q(a, c), Q(a + 1, c), Q(a, c + 1)});
                        if (a + c + 1 < reach)
                            b.element(patch, surface, plane,
                                      {Q(a + 1, c), Q(a + 1, c + 1), Q(a, c + 1)});
                    }
            }
}

} // namespace

Mesh meshScene(const Scene& scene, const MeshOptions& options) {
    // The element count, before anything is allocated
    checkElementCount(estimateElements(scene, options), options, "the mesh");
    double meshed = 0; // elements of the groups cut so far, their cuts tied to their neighbours'
    Mesh mesh;
    mesh.metresPerUnit = scene.metresPerUnit;
    double quantum = weldQuantum(scene.bounds().diagonal());
    Builder b{mesh, quantum, {}};
    int nextPlane = 0; // smooth pieces, numbered across all surfaces
    double elementSize = options.elementSize > 0 ? options.elementSize : options.patchSize;
    // How many element cuts make one patch cut.
    int perPatch = 1;
    if (options.patchSize > 0 && elementSize > 0)
        perPatch = int(std::clamp(std::round(options.patchSize / elementSize), 1.0, 1e9));

    for (size_t si = 0; si < scene.surfaces.size(); ++si) {
        const Surface& surf = scene.surfaces[si];
        mesh.surfaceRho.push_back(scene.materialOf(surf).rho);
        mesh.surfaceEmission.push_back(scene.materialOf(surf).emission);
        for (auto& group : smoothPieces(surf, quantum)) {
            const int plane = nextPlane++; // unique over the whole mesh
            // Each polygon's index in the surface; a joined quad takes its first triangle's.
            std::vector<int> source;
            for (const Polygon* p : group) source.push_back(int(p - surf.polygons.data()));
            std::optional<Polygon> joined;
            if (group.size() == 2) joined = joinedQuad(*group[0], *group[1], quantum);
            if (joined) group = {&*joined}, source.resize(1);
            auto cuts = conformingCuts(group, elementSize, quantum);
            for (size_t gi = 0; gi < group.size(); ++gi)
                meshed += elementsOf(group[gi]->vertices.size(), cuts[gi][0], cuts[gi][1]);
            checkElementCount(meshed, options, "the mesh");
            for (size_t gi = 0; gi < group.size(); ++gi) {
                b.polygon = source[gi];
                const auto& v = group[gi]->vertices;
                if (v.size() == 4) {
                    cutQuad(b, int(si), plane, v, cuts[gi][0], cuts[gi][1], perPatch);
                } else if (v.size() == 3) {
                    cutTriangle(b, int(si), plane, v, cuts[gi][0], perPatch);
                } else {
                    // Other convex polygons (OBJ n-gons): one patch, fanned into triangle elements
                    // none of which is flat (a T-vertex would make one, with no normal).
                    b.patch(int(si), v);
                    int patch = int(mesh.patches.size()) - 1;
                    for (const auto& t : convexTriangles(v))
                        b.element(patch, int(si), plane, {t[0], t[1], t[2]});
                }
            }
        }
    }
    return mesh;
}

} // namespace rad
