// What one item-buffer hemicube draws (course steps 5 and 6), worked out on the CPU before any
// GL call: the receivers are convex polygons over shared vertices; for a hemicube placed at a
// point, each receiver drawn becomes a fan of triangles carrying its id k + 1, listed for every
// face whose pyramid it may enter. A receiver wholly below the horizon (the tangent plane)
// goes to no face, one wholly outside a face's pyramid not to that face (the AND of its vertices'
// outcodes, core/formfactors/hemicube.h); what is left the GPU clips. DESIGN's measure: a
// hemicube is bound by triangles, so what pays is drawing each only into the faces that can see
// it. Pure geometry, no GL: gl/hemicube_renderer draws the lists and reads the ids back.
#pragma once

#include "core/formfactors/hemicube.h"
#include "core/geometry/polygon.h"
#include "core/mesh/mesh.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace rad {

// The receivers of an item buffer. Receiver k (id k + 1) has the corners
// corners[firstCorner[k] .. firstCorner[k + 1]), indices into positions, in order.
struct HemicubeReceivers {
    std::vector<point3> positions;          // shared vertices, world coordinates
    std::vector<std::uint32_t> corners;     // every receiver's corners, one after the other
    std::vector<std::uint32_t> firstCorner; // count() + 1 entries

    size_t count() const { return firstCorner.empty() ? 0 : firstCorner.size() - 1; }
};

// Throws InputError unless `count` receivers fit in 32-bit item ids (k + 1 <= 2^32 - 1; 0 is
// reserved for "nothing").
void checkItemIdCapacity(size_t count);

// Convex polygons as receivers: equal positions (exactly) become one vertex.
HemicubeReceivers receiversOf(const std::vector<Polygon>& polygons);
// A mesh's elements as receivers, over the mesh's own shared vertices.
HemicubeReceivers receiversOf(const Mesh& mesh);

// Which receivers one hemicube draws (1) among `count`: all, or only those in `only` when it is
// not empty; never those in `skip`. Indices out of range are ignored.
std::vector<char> drawnReceivers(size_t count, const std::vector<int>& only,
                                 const std::vector<int>& skip);

// One hemicube's triangles, face after face.
class HemicubeDrawList {
  public:
    // The lists for the hemicube `cube` at `frame`, of the receivers marked in `drawn` (one per
    // receiver). cullFaces false: every drawn receiver goes to all five faces.
    void build(const HemicubeReceivers& receivers, const std::vector<char>& drawn,
               const Hemicube& cube, const TangentFrame& frame, bool cullFaces);

    // Every face's triangles, 3 vertex indices (into HemicubeReceivers::positions) each.
    const std::vector<std::uint32_t>& indices() const { return indices_; }
    // The receiver's id k + 1 of each triangle, in the same order.
    const std::vector<std::uint32_t>& ids() const { return ids_; }
    // Face f's triangles are indices()[faceBegin(f) .. faceBegin(f + 1)), 0 <= f <= 5.
    size_t faceBegin(int f) const { return offsets_[size_t(f)]; }
    size_t triangleCount() const { return ids_.size(); }

  private:
    std::vector<std::uint32_t> outcodes_; // per vertex, for this hemicube
    std::array<std::vector<std::uint32_t>, hemicubeFaceCount> faceIndices_, faceIds_;
    std::vector<std::uint32_t> indices_, ids_;
    std::array<size_t, hemicubeFaceCount + 1> offsets_{};
};

} // namespace rad
