#include "core/mesh/surface_means.h"

namespace rad {

std::vector<double> surfaceAreas(const Mesh& mesh) {
    std::vector<double> area(mesh.surfaceRho.size(), 0.0);
    for (const Element& e : mesh.elements) area[size_t(e.surface)] += e.area;
    return area;
}

std::vector<Rgb> surfaceMeans(const Mesh& mesh, const std::vector<Radiosity>& B) {
    // Sum B A over each surface's elements, then divide by its area
    std::vector<Rgb> sum(mesh.surfaceRho.size(), Rgb(0.0));
    for (size_t i = 0; i < mesh.elements.size(); ++i)
        sum[size_t(mesh.elements[i].surface)] += B[i] * mesh.elements[i].area;
    const std::vector<double> area = surfaceAreas(mesh);
    for (size_t s = 0; s < sum.size(); ++s) sum[s] = area[s] > 0 ? sum[s] / area[s] : Rgb(0.0);
    return sum;
}

} // namespace rad
