#include "core/display/lod_indices.h"

#include <algorithm>
#include <iterator>
#include <tuple>
#include <utility>

namespace rad {

namespace {

using Edge = std::pair<std::uint32_t, std::uint32_t>;

// The edges each element owns: every edge of the mesh once, given to the first element that has
// it.
std::vector<std::vector<Edge>> ownedEdges(const Mesh& mesh) {
    std::vector<std::tuple<std::uint32_t, std::uint32_t, int>> owners;
    for (size_t e = 0; e < mesh.elements.size(); ++e) {
        const Element& el = mesh.elements[e];
        for (int k = 0; k < el.cornerCount; ++k) {
            const auto a = std::uint32_t(el.corners[size_t(k)]),
                       b = std::uint32_t(el.corners[size_t((k + 1) % el.cornerCount)]);
            owners.emplace_back(std::min(a, b), std::max(a, b), int(e));
        }
    }
    std::sort(owners.begin(), owners.end());
    std::vector<std::vector<Edge>> owned(mesh.elements.size());
    for (size_t k = 0; k < owners.size(); ++k) {
        const auto [a, b, e] = owners[k];
        if (k == 0 || a != std::get<0>(owners[k - 1]) || b != std::get<1>(owners[k - 1]))
            owned[size_t(e)].push_back({a, b});
    }
    return owned;
}

} // namespace

LodIndices lodIndices(const Mesh& mesh, const SceneIndices& scene, const std::vector<int>& order) {
    LodIndices l;
    // Each element's triangles in the order given, in both layouts.
    l.triangleStart.reserve(order.size() + 1);
    for (int e : order) {
        const Element& el = mesh.elements[size_t(e)];
        l.triangleStart.push_back(l.sharedTriangles.size());
        const std::uint32_t first = scene.firstCorner[size_t(e)];
        for (int k = 1; k + 1 < el.cornerCount; ++k) {
            l.sharedTriangles.insert(l.sharedTriangles.end(),
                                     {std::uint32_t(el.corners[0]),
                                      std::uint32_t(el.corners[size_t(k)]),
                                      std::uint32_t(el.corners[size_t(k + 1)])});
            l.flatTriangles.insert(l.flatTriangles.end(),
                                   {first, first + std::uint32_t(k), first + std::uint32_t(k + 1)});
        }
    }
    l.triangleStart.push_back(l.sharedTriangles.size());
    // And the edges each owns.
    const std::vector<std::vector<Edge>> owned = ownedEdges(mesh);
    l.edgeStart.reserve(order.size() + 1);
    for (int e : order) {
        l.edgeStart.push_back(l.edges.size());
        for (auto [a, b] : owned[size_t(e)]) l.edges.insert(l.edges.end(), {a, b});
    }
    l.edgeStart.push_back(l.edges.size());
    return l;
}

void gatherSpans(const std::vector<std::uint32_t>& source, const std::vector<size_t>& start,
                 const std::vector<DisplayLod::Span>& spans, std::vector<std::uint32_t>& out) {
    out.clear();
    for (const DisplayLod::Span& s : spans)
        out.insert(out.end(), source.begin() + std::ptrdiff_t(start[size_t(s.begin)]),
                   source.begin() + std::ptrdiff_t(start[size_t(s.end)]));
}

} // namespace rad
