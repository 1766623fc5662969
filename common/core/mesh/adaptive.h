// Adaptive subdivision (course step 10): after a solution, split the elements where neighbouring
// elements differ in radiosity by more than a threshold relative to their local level, down to a
// minimum size, then continue the solution on the refined mesh (Solver::refine: progressive
// regathering, or a new system started from inheritRadiosity(); the loop is SolvePipeline's in
// core/solvers/pipeline.h).
// Splits are into four (quads by their edge midpoints and centre, triangles by their edge
// midpoints), so a neighbour left whole gets a T-vertex on its edge: subdivide() lists those in
// Mesh::hanging, and vertexRadiosity() interpolates them along the edge, so the display has no
// cracks.
#pragma once

#include "core/geometry/math.h"
#include "core/mesh/mesh.h"

#include <vector>

namespace rad {

struct AdaptiveOptions {
    double threshold = 0.25; // split neighbours whose radiosity differs by more than this fraction
                             // of the larger of the two (summed over the bands)
    double minSize = 0;      // never split an element whose longest edge is below 2 x minSize
                             // (scene units; 0: no limit but maxElements)
    size_t maxElements = 200000; // stop splitting when the mesh has this many elements
};

// What a subdivision pass did, so that a solver can carry its arrays over.
struct Refinement {
    std::vector<int> parentOf; // for every element of the refined mesh, the element it came from
                               // (itself when it was not split; a split element's first child
                               // keeps its index, the others are appended)
    std::vector<int> changed;  // elements whose outline changed (all children, new and kept index)
    size_t split = 0;          // how many elements were split
};

// One pass: marks every pair of neighbouring elements (same flat piece, sharing a vertex or a
// T-vertex) whose radiosities differ by more than the threshold, splits the marked elements
// that are large enough, and updates Mesh::hanging.
Refinement subdivide(Mesh& mesh, const std::vector<Radiosity>& radiosity,
                     const AdaptiveOptions& options);

// Values per element of the refined mesh: each new element takes its parent's.
std::vector<Radiosity> inheritRadiosity(const std::vector<Radiosity>& values,
                                        const Refinement& refinement);

// Rebuilds Mesh::hanging from the mesh's geometry: every vertex that lies inside an edge of an
// element of the same flat piece without being its corner.
void findHangingVertices(Mesh& mesh);

} // namespace rad
