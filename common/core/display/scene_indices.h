// What the display draws of a mesh (course step 8), built once on the CPU and uploaded as it is:
// the vertex positions and the triangles of the two layouts, and the edges of the wireframe.
//
// Gouraud draws the mesh's shared vertices, each with its own value, and every element as a fan
// of triangles over its corners. Flat draws a copy of each element's corners, all holding the
// element's value, so the GPU needs no lookup per fragment (llvmpipe pays for every one). The
// wireframe draws every edge of the mesh once. Pure geometry, no GL: gl/scene_renderer uploads it.
#pragma once

#include "core/display/camera.h"
#include "core/mesh/mesh.h"

#include <cstdint>
#include <vector>

namespace rad {

struct SceneIndices {
    Bounds bounds; // of the mesh's vertices
    // Gouraud: the shared vertices (Mesh::vertices), 3 floats each, and the elements' fans.
    std::vector<float> positions;
    std::vector<std::uint32_t> triangles; // 3 indices a triangle, into positions
    // Flat: each element's own copy of its corners, 3 floats each, and the same fans over them.
    std::vector<float> cornerPositions;
    std::vector<int> cornerElement;           // the element of each corner copy
    std::vector<std::uint32_t> firstCorner;   // each element's first corner copy
    std::vector<std::uint32_t> flatTriangles; // 3 indices a triangle, into cornerPositions
    // The wireframe: every edge of the mesh once (sorted), as pairs of indices into positions.
    std::vector<std::uint32_t> edges;

    int triangleCount() const { return int(triangles.size() / 3); }
    int edgeCount() const { return int(edges.size() / 2); }
};

// Builds both layouts and the wireframe of `mesh`.
SceneIndices sceneIndices(const Mesh& mesh);

// Values laid out for upload, 3 floats each: one per vertex as they are (Gouraud), or the element
// values copied onto every corner copy of their element (flat; cornerElement from SceneIndices).
std::vector<float> packValues(const std::vector<Rgb>& values);
std::vector<float> flatCornerValues(const std::vector<int>& cornerElement,
                                    const std::vector<Rgb>& elementValues);

} // namespace rad
