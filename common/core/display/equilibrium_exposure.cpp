#include "core/display/equilibrium_exposure.h"

#include "core/display/tonemap.h"

namespace rad {

double equilibriumExposure(const Mesh& mesh, double grey) {
    Rgb emitted{0, 0, 0}, reflected{0, 0, 0};
    double area = 0;
    for (const Element& e : mesh.elements) {
        emitted += mesh.emission(e) * e.area;
        reflected += mesh.rho(e) * e.area;
        area += e.area;
    }
    if (!(area > 0)) return 1;
    Rgb meanB = emitted / area / (Rgb(1.0) - reflected / area);
    double radiance = luminance(meanB) / pi; // what the camera sees of a mean surface
    return radiance > 0 ? grey / radiance : 1;
}

} // namespace rad
