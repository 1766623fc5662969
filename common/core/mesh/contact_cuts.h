// Element edges on the lines where surfaces touch (course step 10's "mesh where the radiosity
// changes", done before any solve). Where a block stands on the floor, the floor's light stops
// at the block's outline: beyond it the floor is buried (it receives and sends nothing), beside
// it lies the contact shadow. A uniform grid ignores that line, so the elements it crosses mix
// a buried part with a lit one: their radiosity is an average that is too dark for the part
// seen, shooting from their centre may start inside the block, and Gouraud shading smears the
// contact shadow over a whole element, or fills it with light from the open floor.
//
// cutAlongContacts finds every edge of a polygon that lies in the plane of another polygon on
// its front side (the segment where the two touch), cuts the elements of that polygon along it,
// and drops the pieces that are buried (a point inside a closed solid: most rays from it meet
// back faces). The elements that remain cover exactly what is open to the room, their corners
// lie on the contact lines, and the vertices the cuts leave inside a neighbour's edge are
// recorded as T-vertices (Mesh::hanging), so the display has no crack.
#pragma once

#include "core/mesh/mesh.h"
#include "core/scene/scene.h"

#include <cstddef>
#include <vector>

namespace rad {

struct ContactCutStats {
    size_t segments = 0;       // contact segments found (each clipped to the polygon it lies on)
    size_t cutElements = 0;    // elements a segment crossed
    size_t buriedElements = 0; // elements and pieces dropped as buried
    size_t elementsBefore = 0, elementsAfter = 0;
};

// Cuts the mesh of `scene` (as meshScene made it, before any solve) along its contact lines and
// drops the buried pieces. Patches keep their outline; a patch left without elements is removed.
ContactCutStats cutAlongContacts(const Scene& scene, Mesh& mesh);

// The polygons (indices in scenePolygons(scene) order) that another polygon stands on: those
// cutAlongContacts would cut.
std::vector<int> polygonsInContact(const Scene& scene);

} // namespace rad
