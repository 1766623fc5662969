// The mesh as the display draws it, free of T-junction cracks: adaptive subdivision leaves
// T-vertices in the middle of a neighbour's edge (Mesh::hanging). Drawn as they are, the coarse
// element's edge and the fine elements' edges are rasterised apart and single pixels drop out.
// Here every element with T-vertices on its edges becomes a fan of triangles from a new vertex at
// its centre through all of them, so neighbours share every vertex. The centre takes the mean of
// the element's corner values (what bilinear interpolation gives there).
#pragma once

#include "core/mesh/mesh.h"

#include <vector>

namespace rad {

struct DisplayMesh {
    Mesh mesh;                  // the solution mesh's vertices, then one centre per fanned element;
                                // elements without T-vertices are kept as they are
    std::vector<int> elementOf; // for each display element, the element of the solution mesh
    std::vector<int> centreOf;  // for each added centre vertex, the element it is the centre of
    size_t solutionVertices = 0; // vertices of the solution mesh (the added ones follow)

    // Per display vertex: the solution's vertex values, then the centres' means.
    template <class T>
    std::vector<T> vertexValues(const std::vector<T>& values, const Mesh& solution) const {
        std::vector<T> out(values.begin(), values.end());
        for (int e : centreOf) {
            const Element& el = solution.elements[size_t(e)];
            T sum = values[size_t(el.corners[0])];
            for (int k = 1; k < el.cornerCount; ++k) sum += values[size_t(el.corners[size_t(k)])];
            out.push_back(sum / double(el.cornerCount));
        }
        return out;
    }

    // Per display element, the value of its solution element (for flat shading).
    template <class T> std::vector<T> elementValues(const std::vector<T>& values) const {
        std::vector<T> out(elementOf.size());
        for (size_t i = 0; i < out.size(); ++i) out[i] = values[size_t(elementOf[i])];
        return out;
    }
};

DisplayMesh conformingDisplayMesh(const Mesh& mesh);

} // namespace rad
