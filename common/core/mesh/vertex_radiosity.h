// Radiosity at the vertices, for Gouraud shading (course step 8): each vertex takes the
// area-weighted mean of the elements around it. The mesh shares a vertex only within one flat
// piece of one surface, so the average never mixes surfaces or crosses a crease. A T-vertex left
// by adaptive subdivision (Mesh::hanging) takes the value interpolated along the edge it lies on,
// so the shading of both sides meets without a crack.
#pragma once

#include "core/geometry/math.h"
#include "core/mesh/mesh.h"

#include <vector>

namespace rad {

std::vector<Radiosity> vertexRadiosity(const Mesh& mesh,
                                       const std::vector<Radiosity>& elementRadiosity);

} // namespace rad
