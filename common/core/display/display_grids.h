// The grids the display's level of detail merges (core/display/display_lod.h), found in a mesh:
// a quadrilateral scene polygon that meshScene cut into nu x nv quads (more than one) is a grid,
// cell (i, j), 0 <= i < nu, 0 <= j < nv, one element whose corners are the grid points (i, j),
// (i+1, j), (i+1, j+1), (i, j+1), in that order (core/mesh/mesh.h). Found from the elements alone,
// so the solver's mesh holds nothing for the display: the elements cut from one polygon
// (Element::polygon) are walked along their shared corners. A polygon whose elements are not
// all unrefined quads making up a whole grid (an adaptive pass refined some) is no grid.
#pragma once

#include "core/mesh/mesh.h"

#include <vector>

namespace rad {

struct DisplayGrid {
    int nu = 0, nv = 0;
    std::vector<int> cells;  // the element of cell (i, j), at i * nv + j
    std::vector<int> points; // the vertex at grid point (i, j), at i * (nv + 1) + j
};

// The grids of `mesh`, in the order of their polygons' first elements.
std::vector<DisplayGrid> displayGrids(const Mesh& mesh);

} // namespace rad
