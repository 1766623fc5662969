// What a solution says of each named surface: its area and its area-weighted mean radiosity
//   B_s = sum over its elements of B_i A_i / sum of A_i
// the quantity a path tracer, a photometer or a published table gives for a whole surface.
// Elements differ in size (adaptive subdivision makes them so), hence the weights.
#pragma once

#include "core/mesh/mesh.h"

#include <vector>

namespace rad {

// Per surface of the mesh (Mesh::surfaceRho's order): the sum of its elements' areas, scene
// units².
std::vector<double> surfaceAreas(const Mesh& mesh);

// Per surface: the area-weighted mean of B (one value per element), W/m²; 0 for a surface with
// no element.
std::vector<Rgb> surfaceMeans(const Mesh& mesh, const std::vector<Radiosity>& B);

} // namespace rad
