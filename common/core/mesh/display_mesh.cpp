#include "core/mesh/display_mesh.h"

#include <algorithm>
#include <map>

namespace rad {

DisplayMesh conformingDisplayMesh(const Mesh& mesh) {
    DisplayMesh d;
    d.mesh = mesh;
    d.solutionVertices = mesh.vertices.size();
    d.mesh.elements.clear();
    d.mesh.hanging.clear();
    for (auto& p : d.mesh.patches) p.elements.clear();
    // The T-vertices on each element's edges, by (element, edge start), ordered along the edge
    std::map<std::pair<int, int>, std::vector<std::pair<double, int>>> onEdge;
    for (const HangingVertex& h : mesh.hanging) onEdge[{h.host, h.from}].push_back({h.t, h.vertex});
    for (size_t i = 0; i < mesh.elements.size(); ++i) {
        const Element& e = mesh.elements[i];
        // The element's outline with its T-vertices: a convex polygon with collinear points
        std::vector<int> outline;
        for (int k = 0; k < e.cornerCount; ++k) {
            const int a = e.corners[size_t(k)];
            outline.push_back(a);
            auto it = onEdge.find({int(i), a});
            if (it == onEdge.end()) continue;
            auto ts = it->second;
            std::sort(ts.begin(), ts.end());
            for (auto& [t, v] : ts) outline.push_back(v);
        }
        auto add = [&](const Element& piece) {
            d.mesh.patches[size_t(piece.patch)].elements.push_back(int(d.mesh.elements.size()));
            d.mesh.elements.push_back(piece);
            d.elementOf.push_back(int(i));
        };
        if (outline.size() == size_t(e.cornerCount)) {
            add(e);
            continue;
        }
        // A fan from a new vertex at the centre through every outline vertex
        point3 centre{0, 0, 0};
        for (int k = 0; k < e.cornerCount; ++k)
            centre += mesh.vertices[size_t(e.corners[size_t(k)])];
        centre /= double(e.cornerCount);
        const int c = int(d.mesh.vertices.size());
        d.mesh.vertices.push_back(centre);
        d.centreOf.push_back(int(i));
        const size_t n = outline.size();
        for (size_t k = 0; k < n; ++k) {
            const int a = outline[k], b = outline[(k + 1) % n];
            const point3 pa = mesh.vertices[size_t(a)], pb = mesh.vertices[size_t(b)];
            Element piece = e;
            piece.cornerCount = 3;
            piece.corners = {c, a, b, -1};
            piece.area = 0.5 * glm::length(glm::cross(pa - centre, pb - centre));
            piece.centre = (centre + pa + pb) / 3.0;
            add(piece);
        }
    }
    return d;
}

} // namespace rad
