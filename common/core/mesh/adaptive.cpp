#include "core/mesh/adaptive.h"

#include "core/geometry/weld_key.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <tuple>

namespace rad {

namespace {

// Positions rounded to a fine grid, per flat piece, so that a midpoint made from either side of
// an edge finds the same vertex.
using Key = std::pair<int, WeldKey>;

struct VertexIndex {
    Mesh& mesh;
    double quantum;
    std::map<Key, int> byPosition;

    Key key(int plane, const point3& p) const { return {plane, weldKey(p, quantum)}; }
    int find(int plane, const point3& p) const {
        auto it = byPosition.find(key(plane, p));
        return it == byPosition.end() ? -1 : it->second;
    }
    int findOrAdd(int plane, const point3& p) {
        auto [it, inserted] = byPosition.try_emplace(key(plane, p), int(mesh.vertices.size()));
        if (inserted) mesh.vertices.push_back(p);
        return it->second;
    }
};

double meshQuantum(const Mesh& mesh) {
    Bounds b;
    for (auto& v : mesh.vertices) b.add(v);
    return weldQuantum(b.diagonal());
}

VertexIndex indexVertices(Mesh& mesh) {
    VertexIndex index{mesh, meshQuantum(mesh), {}};
    for (auto& e : mesh.elements)
        for (int k = 0; k < e.cornerCount; ++k) {
            int v = e.corners[size_t(k)];
            index.byPosition.try_emplace(index.key(e.plane, mesh.vertices[size_t(v)]), v);
        }
    return index;
}

double longestEdge(const Mesh& mesh, const Element& e) {
    double longest = 0;
    for (int k = 0; k < e.cornerCount; ++k)
        longest = std::max(
            longest, glm::length(mesh.vertices[size_t(e.corners[size_t((k + 1) % e.cornerCount)])] -
                                 mesh.vertices[size_t(e.corners[size_t(k)])]));
    return longest;
}

void setOutline(const Mesh& mesh, Element& e) {
    Polygon p;
    for (int k = 0; k < e.cornerCount; ++k)
        p.vertices.push_back(mesh.vertices[size_t(e.corners[size_t(k)])]);
    p.init();
    e.normal = p.normal;
    e.area = p.area;
    e.centre = p.centroid;
}

// The vertices inside edge (a, b) of one flat piece: its midpoint if it exists, and recursively
// those of both halves (every split cuts an edge in its middle).
void hangingOnEdge(const VertexIndex& index, int plane, int host, int a, int b, int from, int to,
                   double t0, double t1, std::map<int, HangingVertex>& out, int depth) {
    if (depth > 40) return;
    const point3 pa = index.mesh.vertices[size_t(a)], pb = index.mesh.vertices[size_t(b)];
    const int m = index.find(plane, 0.5 * (pa + pb));
    if (m < 0) return;
    const double tm = 0.5 * (t0 + t1);
    out.try_emplace(m, HangingVertex{m, host, from, to, tm});
    hangingOnEdge(index, plane, host, a, m, from, to, t0, tm, out, depth + 1);
    hangingOnEdge(index, plane, host, m, b, from, to, tm, t1, out, depth + 1);
}

void findHanging(Mesh& mesh, const VertexIndex& index) {
    std::map<int, HangingVertex> found;
    for (size_t i = 0; i < mesh.elements.size(); ++i) {
        const Element& e = mesh.elements[i];
        for (int k = 0; k < e.cornerCount; ++k) {
            int a = e.corners[size_t(k)], b = e.corners[size_t((k + 1) % e.cornerCount)];
            hangingOnEdge(index, e.plane, int(i), a, b, a, b, 0.0, 1.0, found, 0);
        }
    }
    mesh.hanging.clear();
    for (auto& [v, h] : found) mesh.hanging.push_back(h);
}

} // namespace

void findHangingVertices(Mesh& mesh) {
    findHanging(mesh, indexVertices(mesh));
}

namespace {

// Neighbours: elements of one flat piece that share a corner, or a T-vertex and its host; each
// pair once, (smaller index, larger).
std::set<std::pair<int, int>> neighbourPairs(const Mesh& mesh) {
    const size_t n = mesh.elements.size();
    std::vector<std::vector<int>> usersOf(mesh.vertices.size());
    for (size_t i = 0; i < n; ++i)
        for (int k = 0; k < mesh.elements[i].cornerCount; ++k)
            usersOf[size_t(mesh.elements[i].corners[size_t(k)])].push_back(int(i));
    std::set<std::pair<int, int>> pairs;
    for (auto& users : usersOf)
        for (int a : users)
            for (int b : users)
                if (a < b && mesh.elements[size_t(a)].plane == mesh.elements[size_t(b)].plane)
                    pairs.insert({a, b});
    for (auto& h : mesh.hanging)
        for (int a : usersOf[size_t(h.vertex)])
            pairs.insert({std::min(a, h.host), std::max(a, h.host)});
    return pairs;
}

// Splits element i into four (quad: about its centre; triangle: its edges' midpoints); the first
// child takes its place, the others are appended to the mesh and its patch, recorded in r.
void splitInFour(Mesh& mesh, VertexIndex& index, size_t i, Refinement& r) {
    const Element parent = mesh.elements[i];
    auto P = [&](int k) { return mesh.vertices[size_t(parent.corners[size_t(k)])]; };
    const int c = parent.cornerCount;
    std::array<int, 4> mid{};
    for (int k = 0; k < c; ++k)
        mid[size_t(k)] = index.findOrAdd(parent.plane, 0.5 * (P(k) + P((k + 1) % c)));
    std::vector<std::vector<int>> children;
    auto corner = [&](int k) { return parent.corners[size_t(k)]; };
    if (c == 4) {
        const int centre = index.findOrAdd(parent.plane, 0.25 * (P(0) + P(1) + P(2) + P(3)));
        children = {{corner(0), mid[0], centre, mid[3]},
                    {mid[0], corner(1), mid[1], centre},
                    {centre, mid[1], corner(2), mid[2]},
                    {mid[3], centre, mid[2], corner(3)}};
    } else {
        children = {{corner(0), mid[0], mid[2]},
                    {mid[0], corner(1), mid[1]},
                    {mid[2], mid[1], corner(2)},
                    {mid[0], mid[1], mid[2]}};
    }
    auto& patchElements = mesh.patches[size_t(parent.patch)].elements;
    for (size_t k = 0; k < children.size(); ++k) {
        Element child = parent;
        child.level = parent.level + 1;
        child.cornerCount = int(children[k].size());
        for (size_t q = 0; q < children[k].size(); ++q) child.corners[q] = children[k][q];
        setOutline(mesh, child);
        int childIndex = int(i);
        if (k == 0)
            mesh.elements[i] = child;
        else {
            childIndex = int(mesh.elements.size());
            mesh.elements.push_back(child);
            patchElements.push_back(childIndex);
            r.parentOf.push_back(int(i));
        }
        r.changed.push_back(childIndex);
    }
    ++r.split;
}

} // namespace

Refinement subdivide(Mesh& mesh, const std::vector<Radiosity>& radiosity,
                     const AdaptiveOptions& options) {
    const size_t n = mesh.elements.size();
    Refinement r;
    r.parentOf.resize(n);
    for (size_t i = 0; i < n; ++i) r.parentOf[i] = int(i);

    // Mark both elements of every pair that differ by more than the threshold
    auto level = [&](int i) {
        const Rgb& b = radiosity[size_t(i)];
        return b.r + b.g + b.b;
    };
    std::vector<char> marked(n, 0);
    for (auto [a, b] : neighbourPairs(mesh)) {
        const double la = level(a), lb = level(b);
        const double local = std::max(la, lb);
        if (local > 0 && std::abs(la - lb) > options.threshold * local)
            marked[size_t(a)] = marked[size_t(b)] = 1;
    }

    // Split the marked elements that are still large enough, into four
    VertexIndex index = indexVertices(mesh);
    for (size_t i = 0; i < n; ++i) {
        if (!marked[i]) continue;
        if (mesh.elements.size() + 3 > options.maxElements) break;
        if (longestEdge(mesh, mesh.elements[i]) < 2 * options.minSize) continue;
        splitInFour(mesh, index, i, r);
    }
    findHanging(mesh, index);
    return r;
}

std::vector<Radiosity> inheritRadiosity(const std::vector<Radiosity>& values,
                                        const Refinement& refinement) {
    std::vector<Radiosity> out(refinement.parentOf.size());
    for (size_t j = 0; j < out.size(); ++j) out[j] = values[size_t(refinement.parentOf[j])];
    return out;
}

} // namespace rad
