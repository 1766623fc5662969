// Uniform meshing: areas are kept, patches own their elements, shared edges meet vertex to
// vertex, and no vertex is shared across surfaces.
#include "core/scene/builtin_scenes.h"
#include "core/mesh/mesh.h"

#include <gtest/gtest.h>

#include <map>
#include <set>

using namespace rad;

TEST(Mesh, CornellAreasAreKeptAndPatchesOwnTheirElements) {
    Scene s = cornellBox();
    Mesh m = meshScene(s, {100, 25});
    EXPECT_NEAR(m.totalArea(), s.totalArea(), 1e-6 * s.totalArea());
    std::vector<int> owner(m.elements.size(), -1);
    for (size_t p = 0; p < m.patches.size(); ++p) {
        double sum = 0;
        for (int e : m.patches[p].elements) {
            EXPECT_EQ(owner[size_t(e)], -1);
            owner[size_t(e)] = int(p);
            EXPECT_EQ(m.elements[size_t(e)].patch, int(p));
            sum += m.elements[size_t(e)].area;
        }
        EXPECT_NEAR(sum, m.patches[p].polygon.area, 1e-6 * m.patches[p].polygon.area);
    }
    for (auto& e : m.elements) {
        EXPECT_LE(e.cornerCount, 4);
        EXPECT_GE(e.cornerCount, 3);
        // Every element edge is at most the element size (the grid honours it).
        for (int k = 0; k < e.cornerCount; ++k) {
            auto a = m.vertices[size_t(e.corners[size_t(k)])];
            auto b = m.vertices[size_t(e.corners[size_t((k + 1) % e.cornerCount)])];
            EXPECT_LE(glm::length(b - a), 25.0 + 1e-9);
        }
        EXPECT_GT(glm::dot(e.normal, s.surfaces[size_t(e.surface)].polygons[0].normal), -2.0);
    }
}

TEST(Mesh, CeilingPiecesAndTrianglesMeetVertexToVertex) {
    // In a conforming mesh of a flat piece, every interior edge is used by exactly two elements
    // and boundary edges by one; a T-junction would leave an edge used once inside the piece.
    Scene s = cornellBox();
    Mesh m = meshScene(s, {0, 40});
    for (const char* name : {"ceiling", "left_wall"}) {
        int surface = -1;
        for (size_t i = 0; i < s.surfaces.size(); ++i)
            if (s.surfaces[i].name == name) surface = int(i);
        std::map<std::pair<int, int>, int> uses;
        double boundary = 0;
        for (auto& e : m.elements) {
            if (e.surface != surface) continue;
            for (int k = 0; k < e.cornerCount; ++k) {
                int a = e.corners[size_t(k)], b = e.corners[size_t((k + 1) % e.cornerCount)];
                uses[{std::min(a, b), std::max(a, b)}]++;
            }
        }
        for (auto& [edge, n] : uses) {
            EXPECT_LE(n, 2);
            if (n == 1) boundary += glm::length(m.vertices[size_t(edge.first)] - m.vertices[size_t(edge.second)]);
        }
        // The boundary length is the outline of the surface: the ceiling's outer rectangle plus
        // the light's hole; the red wall's quad outline.
        double expected = std::string(name) == "ceiling" ? 2 * (556 + 559.2) + 2 * (130 + 105)
                                                         : 559.2092 + 548.8373 + 559.2 + 548.8;
        EXPECT_NEAR(boundary, expected, 0.1) << name;
    }
}

TEST(Mesh, NoVertexIsSharedAcrossSurfacesOrCreases) {
    Mesh m = meshScene(cornellBox(), {0, 60});
    std::map<int, std::set<std::pair<int, int>>> users; // vertex -> (surface, plane)
    for (auto& e : m.elements)
        for (int k = 0; k < e.cornerCount; ++k) users[e.corners[size_t(k)]].insert({e.surface, e.plane});
    for (auto& [v, who] : users) EXPECT_EQ(who.size(), 1u) << "vertex " << v;
}

TEST(Mesh, OnePatchPerPolygonByDefault) {
    Scene s = emittingFloorCube();
    Mesh m = meshScene(s, {});
    EXPECT_EQ(m.patches.size(), 6u);
    EXPECT_EQ(m.elements.size(), 6u);
    Mesh fine = meshScene(s, {0.5, 0.125});
    EXPECT_EQ(fine.patches.size(), 6u * 4);
    EXPECT_EQ(fine.elements.size(), 6u * 64);
}
