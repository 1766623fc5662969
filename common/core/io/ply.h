// PLY export of a solved mesh: one vertex per mesh vertex with its position, an 8-bit colour
// (exposure x radiance B/pi, sRGB-encoded) and its linear radiosity B (W/m², float properties
// radiosity_r/g/b), and one face per element. ASCII, written atomically.
#pragma once

#include "core/geometry/math.h"
#include "core/mesh/mesh.h"

#include <string>
#include <vector>

namespace rad {

// vertexRadiosity has one value per Mesh::vertices entry (see vertex_radiosity.h).
std::string plyText(const Mesh& mesh, const std::vector<Radiosity>& vertexRadiosity,
                    double exposure = 1.0);
void writePly(const std::string& path, const Mesh& mesh,
              const std::vector<Radiosity>& vertexRadiosity, double exposure = 1.0);

} // namespace rad
