#include "core/io/ply.h"

#include "core/display/tonemap.h"
#include "core/io/output_set.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace rad {

std::string plyText(const Mesh& mesh, const std::vector<Radiosity>& vertexRadiosity,
                    double exposure) {
    std::ostringstream out;
    out.precision(9);
    out << "ply\nformat ascii 1.0\n"
        << "comment radiosity solution: colour = sRGB(exposure * B / pi), radiosity = B in W/m^2\n"
        << "element vertex " << mesh.vertices.size() << "\n"
        << "property float x\nproperty float y\nproperty float z\n"
        << "property uchar red\nproperty uchar green\nproperty uchar blue\n"
        << "property float radiosity_r\nproperty float radiosity_g\nproperty float radiosity_b\n"
        << "element face " << mesh.elements.size() << "\n"
        << "property list uchar int vertex_indices\nend_header\n";
    for (size_t v = 0; v < mesh.vertices.size(); ++v) {
        const point3& p = mesh.vertices[v];
        const Radiosity& B = vertexRadiosity[v];
        const Tonemap tm{exposure};
        out << p.x << ' ' << p.y << ' ' << p.z << ' ' << int(toByte(B.r / pi, tm)) << ' '
            << int(toByte(B.g / pi, tm)) << ' ' << int(toByte(B.b / pi, tm)) << ' ' << B.r << ' '
            << B.g << ' ' << B.b << '\n';
    }
    for (auto& e : mesh.elements) {
        out << e.cornerCount;
        for (int k = 0; k < e.cornerCount; ++k) out << ' ' << e.corners[size_t(k)];
        out << '\n';
    }
    return out.str();
}

void writePly(const std::string& path, const Mesh& mesh,
              const std::vector<Radiosity>& vertexRadiosity, double exposure) {
    writeFileAtomically(path, plyText(mesh, vertexRadiosity, exposure));
}

} // namespace rad
