#include "core/mesh/vertex_radiosity.h"

namespace rad {

std::vector<Radiosity> vertexRadiosity(const Mesh& mesh,
                                       const std::vector<Radiosity>& elementRadiosity) {
    // Average the elements around each vertex, weighted by their areas
    std::vector<Radiosity> sum(mesh.vertices.size(), Radiosity(0.0));
    std::vector<double> weight(mesh.vertices.size(), 0.0);
    for (size_t i = 0; i < mesh.elements.size(); ++i) {
        const Element& e = mesh.elements[i];
        for (int k = 0; k < e.cornerCount; ++k) {
            const size_t v = size_t(e.corners[size_t(k)]);
            sum[v] += elementRadiosity[i] * e.area;
            weight[v] += e.area;
        }
    }
    for (size_t v = 0; v < sum.size(); ++v)
        if (weight[v] > 0) sum[v] /= weight[v];
    // T-vertices: interpolate along the edge they lie on (repeated, since an edge's ends may
    // hang on a longer edge themselves; each pass settles one more level)
    int maxLevel = 0;
    for (auto& e : mesh.elements) maxLevel = std::max(maxLevel, e.level);
    for (int pass = 0; pass <= maxLevel && !mesh.hanging.empty(); ++pass)
        for (const HangingVertex& h : mesh.hanging)
            sum[size_t(h.vertex)] = (1 - h.t) * sum[size_t(h.from)] + h.t * sum[size_t(h.to)];
    return sum;
}

} // namespace rad
