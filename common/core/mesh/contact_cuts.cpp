#include "core/mesh/contact_cuts.h"

#include "core/display/camera.h"
#include "core/geometry/ray_caster.h"
#include "core/geometry/weld_key.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

namespace rad {

namespace {

using Outline = std::vector<point3>;

struct Segment {
    point3 a, b;
};

double outlineArea(const Outline& o, const vec3& n) {
    vec3 sum(0);
    for (size_t i = 0; i < o.size(); ++i) sum += glm::cross(o[i], o[(i + 1) % o.size()]);
    return 0.5 * std::abs(glm::dot(sum, n));
}

point3 outlineCentroid(const Outline& o, const vec3& n) {
    // Area-weighted centroid of the fan's triangles
    point3 c(0);
    double total = 0;
    for (size_t i = 1; i + 1 < o.size(); ++i) {
        const double a = 0.5 * std::abs(glm::dot(glm::cross(o[i] - o[0], o[i + 1] - o[0]), n));
        c += a * (o[0] + o[i] + o[i + 1]) / 3.0;
        total += a;
    }
    return total > 0 ? c / total : o[0];
}

// Clips segment s to the convex outline o (in its plane, normal n; counter-clockwise seen from
// the front): false when nothing of it lies strictly inside.
bool clipSegment(const Outline& o, const vec3& n, Segment& s, double tol) {
    double t0 = 0, t1 = 1;
    const vec3 d = s.b - s.a;
    for (size_t i = 0; i < o.size(); ++i) {
        const point3& p = o[i];
        const vec3 edge = o[(i + 1) % o.size()] - p;
        const double len = glm::length(edge);
        if (!(len > 0)) continue;
        const vec3 inward = glm::cross(n, edge) / len; // left of the edge: inside
        const double f0 = glm::dot(inward, s.a - p), fd = glm::dot(inward, d);
        // Inside means f0 + t fd > tol (strictly: a segment along an edge does not cross)
        if (std::abs(fd) < 1e-15) {
            if (f0 <= tol) return false;
            continue;
        }
        const double t = (tol - f0) / fd;
        if (fd > 0)
            t0 = std::max(t0, t);
        else
            t1 = std::min(t1, t);
        if (t0 >= t1) return false;
    }
    const Segment clipped{s.a + t0 * d, s.a + t1 * d};
    if (glm::length(clipped.b - clipped.a) <= tol) return false;
    s = clipped;
    return true;
}

// Splits the convex outline o by the line through s (in the plane of normal n); false when the
// line leaves one side with less than `minArea` (no sliver is made).
bool splitOutline(const Outline& o, const vec3& n, const Segment& s, double minArea, Outline& left,
                  Outline& right) {
    const vec3 side = glm::cross(n, s.b - s.a);
    const double len = glm::length(side);
    if (!(len > 0)) return false;
    const vec3 m = side / len;
    left.clear(), right.clear();
    for (size_t i = 0; i < o.size(); ++i) {
        const point3 &p = o[i], &q = o[(i + 1) % o.size()];
        const double fp = glm::dot(m, p - s.a), fq = glm::dot(m, q - s.a);
        if (fp >= 0) left.push_back(p);
        if (fp <= 0) right.push_back(p);
        if ((fp > 0 && fq < 0) || (fp < 0 && fq > 0)) {
            const point3 x = p + (fp / (fp - fq)) * (q - p);
            left.push_back(x), right.push_back(x);
        }
    }
    return left.size() >= 3 && right.size() >= 3 && outlineArea(left, n) >= minArea &&
           outlineArea(right, n) >= minArea;
}

// Drops repeated and collinear corners (a cut through a corner, or along an edge).
Outline cleanOutline(const Outline& o, const vec3& n, double tol) {
    Outline out;
    for (const point3& p : o)
        if (out.empty() || glm::length(p - out.back()) > tol) out.push_back(p);
    while (out.size() > 1 && glm::length(out.front() - out.back()) <= tol) out.pop_back();
    bool removed = true;
    while (removed && out.size() > 3) {
        removed = false;
        for (size_t i = 0; i < out.size(); ++i) {
            const point3 &a = out[(i + out.size() - 1) % out.size()], &b = out[i],
                         &c = out[(i + 1) % out.size()];
            const double twiceArea = std::abs(glm::dot(glm::cross(b - a, c - b), n));
            if (twiceArea <= tol * glm::length(c - a)) {
                out.erase(out.begin() + long(i));
                removed = true;
                break;
            }
        }
    }
    return out;
}

// A point inside a closed solid sees back faces in most directions; a point open to the room
// sees front faces. Five rays: the normal and four at 60 degrees from it.
bool buried(const RayCaster& caster, const std::vector<Polygon>& polys, const point3& x,
            const vec3& n) {
    const vec3 t1 = std::abs(n.x) > 0.5 ? glm::normalize(glm::cross(n, vec3(0, 1, 0)))
                                        : glm::normalize(glm::cross(n, vec3(1, 0, 0)));
    const vec3 t2 = glm::cross(n, t1);
    const double c = 0.5, s = std::sqrt(0.75);
    const vec3 dirs[5] = {n, c * n + s * t1, c * n - s * t1, c * n + s * t2, c * n - s * t2};
    int back = 0;
    for (const vec3& d : dirs) {
        const auto hit = caster.intersect(x, d, 0, 1e30);
        if (hit && glm::dot(polys[size_t(hit->polygon)].normal, d) > 0) ++back;
    }
    return back >= 3;
}

// A vertex by surface, flat piece and weld grid position.
using Key = std::tuple<int, int, WeldKey>;

// Contact segments per polygon (by index into polys): an edge of another polygon lying in its
// plane, that other polygon standing on its front side, clipped to it. Edges sorted by the x of
// their lower end, so each polygon looks only at the edges within its bounds.
std::map<int, std::vector<Segment>> findContacts(const std::vector<Polygon>& polys, double tol) {
    struct Edge {
        point3 a, b;
        int polygon;
    };
    std::vector<Edge> edges;
    for (size_t q = 0; q < polys.size(); ++q) {
        const auto& v = polys[q].vertices;
        for (size_t i = 0; i < v.size(); ++i)
            edges.push_back({v[i], v[(i + 1) % v.size()], int(q)});
    }
    auto lowX = [](const Edge& e) { return std::min(e.a.x, e.b.x); };
    std::sort(edges.begin(), edges.end(),
              [&](const Edge& l, const Edge& r) { return lowX(l) < lowX(r); });
    std::map<int, std::vector<Segment>> contacts;
    for (size_t p = 0; p < polys.size(); ++p) {
        const Polygon& P = polys[p];
        Bounds box;
        for (const point3& x : P.vertices) box.add(x);
        const double d = glm::dot(P.normal, P.vertices[0]);
        for (const Edge& e : edges) {
            if (lowX(e) > box.hi.x + tol) break;
            if (std::max(e.a.x, e.b.x) < box.lo.x - tol || e.polygon == int(p)) continue;
            if (std::abs(glm::dot(P.normal, e.a) - d) > tol ||
                std::abs(glm::dot(P.normal, e.b) - d) > tol)
                continue;
            const Polygon& Q = polys[size_t(e.polygon)];
            if (std::abs(glm::dot(P.normal, Q.normal)) > 1 - 1e-6) continue; // coplanar
            double above = 0, below = 0;
            for (const point3& x : Q.vertices) {
                const double h = glm::dot(P.normal, x) - d;
                above = std::max(above, h), below = std::min(below, h);
            }
            if (above <= tol || below < -tol) continue; // not standing on P's front
            Segment s{e.a, e.b};
            if (clipSegment(P.vertices, P.normal, s, tol)) contacts[int(p)].push_back(s);
        }
    }
    return contacts;
}

// Element e's outline cut along every segment that crosses it (convex pieces); `cut` says
// whether any did.
std::vector<Outline> cutElement(const Mesh& mesh, const Element& e,
                                const std::vector<Segment>& segments, double tol, bool& cut) {
    std::vector<Outline> pieces(1);
    for (int k = 0; k < e.cornerCount; ++k)
        pieces[0].push_back(mesh.vertices[size_t(e.corners[size_t(k)])]);
    const double minArea = 1e-6 * e.area; // no sliver, and the area kept exact
    cut = false;
    for (const Segment& s : segments) {
        std::vector<Outline> next;
        for (const Outline& piece : pieces) {
            Segment inside = s;
            Outline l, r;
            if (clipSegment(piece, e.normal, inside, tol) &&
                splitOutline(piece, e.normal, s, minArea, l, r)) {
                next.push_back(cleanOutline(l, e.normal, tol));
                next.push_back(cleanOutline(r, e.normal, tol));
                cut = true;
            } else {
                next.push_back(piece);
            }
        }
        pieces.swap(next);
    }
    return pieces;
}

// Vertices by position per flat piece, so that the cuts of neighbouring elements share them.
struct VertexIndex {
    Mesh& mesh;
    double quantum;
    std::map<Key, int> byPosition;
    Key key(const Element& e, const point3& x) const {
        return Key{e.surface, e.plane, weldKey(x, quantum)};
    }
    VertexIndex(Mesh& m, double q) : mesh(m), quantum(q) {
        for (const Element& e : mesh.elements)
            for (int k = 0; k < e.cornerCount; ++k) {
                const int v = e.corners[size_t(k)];
                byPosition.try_emplace(key(e, mesh.vertices[size_t(v)]), v);
            }
    }
    int at(const Element& e, const point3& x) {
        auto [it, added] = byPosition.try_emplace(key(e, x), int(mesh.vertices.size()));
        if (added) mesh.vertices.push_back(x);
        return it->second;
    }
};

// A convex piece of element e as elements: itself (3 or 4 corners) or a fan of quads and a
// triangle, appended to out.
void addPiece(const Element& e, const Outline& piece, VertexIndex& index, std::vector<Element>& out,
              std::vector<int>& made) {
    const size_t n = piece.size();
    for (size_t i = 1; i + 1 < n;) {
        const size_t corners = i + 2 < n ? 4 : 3;
        Element piecewise = e;
        Outline part{piece[0]};
        for (size_t k = 0; k + 1 < corners; ++k) part.push_back(piece[i + k]);
        piecewise.cornerCount = int(corners);
        piecewise.corners = {-1, -1, -1, -1};
        for (size_t k = 0; k < corners; ++k) piecewise.corners[k] = index.at(e, part[k]);
        piecewise.area = outlineArea(part, e.normal);
        piecewise.centre = outlineCentroid(part, e.normal);
        made.push_back(int(out.size()));
        out.push_back(piecewise);
        i += corners - 2;
    }
}

// Patches: their elements again, the empty ones removed.
void rebuildPatches(Mesh& mesh) {
    std::vector<int> newPatch(mesh.patches.size(), -1);
    std::vector<Patch> patches;
    for (Patch& p : mesh.patches) p.elements.clear();
    for (size_t i = 0; i < mesh.elements.size(); ++i)
        mesh.patches[size_t(mesh.elements[i].patch)].elements.push_back(int(i));
    for (size_t p = 0; p < mesh.patches.size(); ++p)
        if (!mesh.patches[p].elements.empty()) {
            newPatch[p] = int(patches.size());
            patches.push_back(std::move(mesh.patches[p]));
        }
    mesh.patches.swap(patches);
    for (Element& e : mesh.elements) e.patch = newPatch[size_t(e.patch)];
}

// T-vertices: a vertex the cuts made (index >= firstNew) that lies inside the edge of another
// element of the same polygon. `list`: the elements of one cut polygon.
void recordHanging(Mesh& mesh, const std::vector<int>& list, size_t firstNew, double tol,
                   std::map<int, HangingVertex>& hanging) {
    std::vector<int> made;
    for (int i : list)
        for (int k = 0; k < mesh.elements[size_t(i)].cornerCount; ++k) {
            const int v = mesh.elements[size_t(i)].corners[size_t(k)];
            if (size_t(v) >= firstNew) made.push_back(v);
        }
    std::sort(made.begin(), made.end());
    made.erase(std::unique(made.begin(), made.end()), made.end());
    for (int i : list) {
        const Element& e = mesh.elements[size_t(i)];
        for (int k = 0; k < e.cornerCount; ++k) {
            const int a = e.corners[size_t(k)], b = e.corners[size_t((k + 1) % e.cornerCount)];
            const point3 pa = mesh.vertices[size_t(a)], pb = mesh.vertices[size_t(b)];
            const double len2 = glm::dot(pb - pa, pb - pa);
            if (!(len2 > 0)) continue;
            for (int v : made) {
                if (v == a || v == b) continue;
                const point3 x = mesh.vertices[size_t(v)];
                const double t = glm::dot(x - pa, pb - pa) / len2;
                if (t <= 1e-6 || t >= 1 - 1e-6) continue;
                if (glm::length(pa + t * (pb - pa) - x) > tol) continue;
                hanging.try_emplace(v, HangingVertex{v, i, a, b, t});
            }
        }
    }
}

} // namespace

std::vector<int> polygonsInContact(const Scene& scene) {
    const ScenePolygons sp = scenePolygons(scene);
    std::vector<int> out;
    for (const auto& [p, list] : findContacts(sp.polygons, 1e-6 * scene.bounds().diagonal()))
        if (!list.empty()) out.push_back(p);
    return out;
}

ContactCutStats cutAlongContacts(const Scene& scene, Mesh& mesh) {
    ContactCutStats stats;
    stats.elementsBefore = stats.elementsAfter = mesh.elements.size();
    const ScenePolygons sp = scenePolygons(scene);
    const std::vector<Polygon>& polys = sp.polygons;
    const double diagonal = scene.bounds().diagonal();
    const double tol = 1e-6 * diagonal;
    const std::map<int, std::vector<Segment>> contacts = findContacts(polys, tol);
    for (const auto& [p, list] : contacts) stats.segments += list.size();
    if (contacts.empty()) return stats;

    // The scene polygon each element was cut from
    std::map<std::pair<int, int>, int> polyIndex;
    for (size_t i = 0; i < polys.size(); ++i)
        polyIndex[{sp.surface[i], sp.localPolygon[i]}] = int(i);
    const RayCaster caster(polys);
    const double lift = 1e-5 * diagonal;
    // A coarser grid than the mesher's (1e-7 of the diagonal): a cut point is computed along an
    // element's edge, not copied, and must still find the corner it lands on
    VertexIndex index(mesh, weldQuantum(diagonal, 1e-7));
    const size_t firstNew = mesh.vertices.size();

    std::vector<Element> out;
    out.reserve(mesh.elements.size());
    std::map<std::pair<int, int>, std::vector<int>> cutPolygons; // elements out, per polygon
    for (const Element& e : mesh.elements) {
        const auto found = polyIndex.find({e.surface, e.polygon});
        const auto c = found == polyIndex.end() ? contacts.end() : contacts.find(found->second);
        if (c == contacts.end()) {
            out.push_back(e);
            continue;
        }
        bool cut = false;
        const std::vector<Outline> pieces = cutElement(mesh, e, c->second, tol, cut);
        stats.cutElements += cut;
        std::vector<int>& made = cutPolygons[{e.surface, e.polygon}];
        for (const Outline& piece : pieces) {
            const point3 centre = outlineCentroid(piece, e.normal);
            if (buried(caster, polys, centre + lift * e.normal, e.normal)) {
                ++stats.buriedElements;
            } else if (!cut) {
                made.push_back(int(out.size()));
                out.push_back(e);
            } else {
                addPiece(e, piece, index, out, made);
            }
        }
    }
    mesh.elements.swap(out);
    rebuildPatches(mesh);
    std::map<int, HangingVertex> hanging;
    for (const auto& [poly, list] : cutPolygons) recordHanging(mesh, list, firstNew, tol, hanging);
    for (auto& [v, h] : hanging) mesh.hanging.push_back(h);
    stats.elementsAfter = mesh.elements.size();
    return stats;
}

} // namespace rad
