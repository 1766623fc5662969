// The index lists the level of detail (core/display/display_lod.h) draws from: every element's
// triangles, in both layouts of core/display/scene_indices.h, and the edges it owns, laid out in
// DisplayLod::order(), so that a frame draws its elements by copying runs of them. Built once;
// a frame only copies. Pure index work, no GL: gl/large_scene_renderer uploads what it copies.
//
// Each edge belongs to one element (the first in the mesh that has it), which draws it: an edge
// is drawn once while both its elements are; when the other is merged into a block, the block's
// outline draws it.
#pragma once

#include "core/display/display_lod.h"
#include "core/display/scene_indices.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace rad {

struct LodIndices {
    // order()[k]'s triangles are at [triangleStart[k], triangleStart[k + 1]) in both lists.
    std::vector<std::uint32_t> flatTriangles;   // into SceneIndices::cornerPositions
    std::vector<std::uint32_t> sharedTriangles; // into SceneIndices::positions
    std::vector<size_t> triangleStart;          // order().size() + 1 entries
    // order()[k]'s owned edges, as pairs, are at [edgeStart[k], edgeStart[k + 1]).
    std::vector<std::uint32_t> edges;
    std::vector<size_t> edgeStart; // order().size() + 1 entries
};

// Lays out the triangles and owned edges of `mesh` in `order` (DisplayLod::order()); `scene`
// gives the flat layout's corner copies.
LodIndices lodIndices(const Mesh& mesh, const SceneIndices& scene, const std::vector<int>& order);

// The runs of `source` that the spans name (start: where each element's entries begin, as in
// LodIndices), copied one after the other into `out` (cleared first).
void gatherSpans(const std::vector<std::uint32_t>& source, const std::vector<size_t>& start,
                 const std::vector<DisplayLod::Span>& spans, std::vector<std::uint32_t>& out);

} // namespace rad
