#include "core/formfactors/hemicube_draw_list.h"

#include "core/base/error.h"

#include <map>
#include <string>

namespace rad {

void checkItemIdCapacity(size_t count) {
    if (count > size_t(0xFFFFFFFEu))
        throw InputError("too many receivers for 32-bit hemicube item ids: " +
                         std::to_string(count) + " (at most 4294967294)");
}

HemicubeReceivers receiversOf(const std::vector<Polygon>& polygons) {
    HemicubeReceivers r;
    std::map<std::array<double, 3>, std::uint32_t> index;
    for (const Polygon& p : polygons) {
        r.firstCorner.push_back(std::uint32_t(r.corners.size()));
        for (const point3& v : p.vertices) {
            auto [it, added] =
                index.try_emplace({v.x, v.y, v.z}, std::uint32_t(r.positions.size()));
            if (added) r.positions.push_back(v);
            r.corners.push_back(it->second);
        }
    }
    r.firstCorner.push_back(std::uint32_t(r.corners.size()));
    return r;
}

HemicubeReceivers receiversOf(const Mesh& mesh) {
    HemicubeReceivers r;
    r.positions = mesh.vertices;
    for (const Element& e : mesh.elements) {
        r.firstCorner.push_back(std::uint32_t(r.corners.size()));
        for (int c = 0; c < e.cornerCount; ++c)
            r.corners.push_back(std::uint32_t(e.corners[size_t(c)]));
    }
    r.firstCorner.push_back(std::uint32_t(r.corners.size()));
    return r;
}

std::vector<char> drawnReceivers(size_t count, const std::vector<int>& only,
                                 const std::vector<int>& skip) {
    std::vector<char> drawn(count, only.empty() ? 1 : 0);
    for (int k : only)
        if (k >= 0 && size_t(k) < count) drawn[size_t(k)] = 1;
    for (int k : skip)
        if (k >= 0 && size_t(k) < count) drawn[size_t(k)] = 0;
    return drawn;
}

void HemicubeDrawList::build(const HemicubeReceivers& receivers, const std::vector<char>& drawn,
                             const Hemicube& cube, const TangentFrame& frame, bool cullFaces) {
    for (auto& list : faceIndices_) list.clear();
    for (auto& list : faceIds_) list.clear();
    // Where each vertex lies against the five pyramids and the horizon.
    if (cullFaces) {
        outcodes_.resize(receivers.positions.size());
        for (size_t v = 0; v < receivers.positions.size(); ++v)
            outcodes_[v] = hemicubeOutcode(frame.toLocal(receivers.positions[v]), cube);
    }
    for (size_t k = 0; k < receivers.count(); ++k) {
        if (!drawn[k]) continue;
        const std::uint32_t first = receivers.firstCorner[k], end = receivers.firstCorner[k + 1];
        // The faces it may appear on: those whose pyramid no plane separates from all its corners.
        unsigned faces = 31u;
        if (cullFaces) {
            std::uint32_t all = ~0u;
            for (std::uint32_t c = first; c < end; ++c) all &= outcodes_[receivers.corners[c]];
            faces = facesFromOutcode(all);
        }
        // A fan of triangles per convex receiver, each carrying the receiver's id k + 1.
        for (size_t f = 0; f < size_t(hemicubeFaceCount); ++f) {
            if (!(faces & (1u << f))) continue;
            for (std::uint32_t c = first + 1; c + 1 < end; ++c) {
                faceIndices_[f].insert(
                    faceIndices_[f].end(),
                    {receivers.corners[first], receivers.corners[c], receivers.corners[c + 1]});
                faceIds_[f].push_back(std::uint32_t(k + 1));
            }
        }
    }
    // The five lists one after the other, as one buffer is drawn.
    offsets_[0] = 0;
    for (size_t f = 0; f < size_t(hemicubeFaceCount); ++f)
        offsets_[f + 1] = offsets_[f] + faceIndices_[f].size();
    indices_.clear();
    ids_.clear();
    indices_.reserve(offsets_[hemicubeFaceCount]);
    ids_.reserve(offsets_[hemicubeFaceCount] / 3);
    for (size_t f = 0; f < size_t(hemicubeFaceCount); ++f) {
        indices_.insert(indices_.end(), faceIndices_[f].begin(), faceIndices_[f].end());
        ids_.insert(ids_.end(), faceIds_[f].begin(), faceIds_[f].end());
    }
}

} // namespace rad
