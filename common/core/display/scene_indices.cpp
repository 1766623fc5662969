#include "core/display/scene_indices.h"

#include <algorithm>
#include <utility>

namespace rad {

namespace {

void addPosition(std::vector<float>& out, const point3& p) {
    out.insert(out.end(), {float(p.x), float(p.y), float(p.z)});
}

} // namespace

SceneIndices sceneIndices(const Mesh& mesh) {
    SceneIndices s;
    // Shared layout: the mesh's vertices.
    s.positions.reserve(mesh.vertices.size() * 3);
    for (const point3& p : mesh.vertices) {
        s.bounds.add(p);
        addPosition(s.positions, p);
    }
    std::vector<std::pair<std::uint32_t, std::uint32_t>> edges;
    s.firstCorner.resize(mesh.elements.size());
    for (size_t e = 0; e < mesh.elements.size(); ++e) {
        const Element& el = mesh.elements[e];
        auto corner = [&](int k) { return std::uint32_t(el.corners[size_t(k)]); };
        // Flat layout: a copy of the element's corners, so each can carry the element's value.
        const std::uint32_t first = std::uint32_t(s.cornerElement.size());
        s.firstCorner[e] = first;
        for (int k = 0; k < el.cornerCount; ++k) {
            addPosition(s.cornerPositions, mesh.vertices[size_t(el.corners[size_t(k)])]);
            s.cornerElement.push_back(int(e));
        }
        // Each element as a fan of triangles over its corners, in both layouts.
        for (int k = 1; k + 1 < el.cornerCount; ++k) {
            s.triangles.insert(s.triangles.end(), {corner(0), corner(k), corner(k + 1)});
            s.flatTriangles.insert(s.flatTriangles.end(),
                                   {first, first + std::uint32_t(k), first + std::uint32_t(k + 1)});
        }
        for (int k = 0; k < el.cornerCount; ++k) {
            const std::uint32_t a = corner(k), b = corner((k + 1) % el.cornerCount);
            edges.emplace_back(std::min(a, b), std::max(a, b));
        }
    }
    // The wireframe: an edge shared by two elements is drawn once.
    std::sort(edges.begin(), edges.end());
    edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
    s.edges.reserve(edges.size() * 2);
    for (auto [a, b] : edges) s.edges.insert(s.edges.end(), {a, b});
    return s;
}

std::vector<float> packValues(const std::vector<Rgb>& values) {
    std::vector<float> packed;
    packed.reserve(values.size() * 3);
    for (const Rgb& v : values) packed.insert(packed.end(), {float(v.r), float(v.g), float(v.b)});
    return packed;
}

std::vector<float> flatCornerValues(const std::vector<int>& cornerElement,
                                    const std::vector<Rgb>& elementValues) {
    std::vector<float> packed;
    packed.reserve(cornerElement.size() * 3);
    for (int e : cornerElement) {
        const Rgb& v = elementValues[size_t(e)];
        packed.insert(packed.end(), {float(v.r), float(v.g), float(v.b)});
    }
    return packed;
}

} // namespace rad
