// Uniform meshing: areas are kept, patches own their elements, shared edges meet vertex to
// vertex, and no vertex is shared across surfaces.
#include "core/mesh/mesh.h"
#include "core/scene/builtin_scenes.h"

#include <gtest/gtest.h>

#include <algorithm>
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
            if (n == 1)
                boundary +=
                    glm::length(m.vertices[size_t(edge.first)] - m.vertices[size_t(edge.second)]);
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
        for (int k = 0; k < e.cornerCount; ++k)
            users[e.corners[size_t(k)]].insert({e.surface, e.plane});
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

TEST(Mesh, TrianglesAreCutIntoPatchesEvenWhenTheCutsDoNotDivide) {
    // A right triangle with legs 3: element size 1 gives 3, 3 and 5 cuts (the hypotenuse is
    // 4.24), tied to 5 on every edge, so 5² = 25 elements with legs 0.6. Patch size 2 asks for
    // blocks of 2 element cuts: a coarse grid of ceil(5 / 2) = 3 cuts, 3² = 9 coarse triangles,
    // those along the hypotenuse cut short by it. Upright blocks of 2 cuts hold 4 elements (3 of
    // them), of 1 cut 1 element (3); inverted ones 4 elements (1) or, cut short into a trapezium,
    // 3 elements (2).
    Scene s;
    s.addMaterial({});
    s.addSurface("triangle", 0, {{{0, 0, 0}, {3, 0, 0}, {0, 3, 0}}});
    Mesh m = meshScene(s, {2, 1});
    ASSERT_EQ(m.elements.size(), 25u);
    ASSERT_EQ(m.patches.size(), 9u);
    std::multiset<size_t> sizes;
    double total = 0;
    for (auto& p : m.patches) {
        sizes.insert(p.elements.size());
        total += p.polygon.area;
        double sum = 0;
        for (int e : p.elements) sum += m.elements[size_t(e)].area;
        EXPECT_NEAR(sum, p.polygon.area, 1e-12);
        // Every patch edge is at most the patch size (the whole triangle's would be 4.24).
        const auto& v = p.polygon.vertices;
        for (size_t k = 0; k < v.size(); ++k)
            EXPECT_LE(glm::length(v[(k + 1) % v.size()] - v[k]), 2.0);
        // Its elements lie inside it: every corner on the inner side of every edge.
        for (int e : p.elements)
            for (int c = 0; c < m.elements[size_t(e)].cornerCount; ++c) {
                point3 x = m.vertices[size_t(m.elements[size_t(e)].corners[size_t(c)])];
                for (size_t k = 0; k < v.size(); ++k)
                    EXPECT_GE(glm::dot(glm::cross(v[(k + 1) % v.size()] - v[k], x - v[k]),
                                       p.polygon.normal),
                              -1e-12);
            }
    }
    EXPECT_NEAR(total, 4.5, 1e-12);
    EXPECT_EQ(sizes, (std::multiset<size_t>{1, 1, 1, 3, 3, 4, 4, 4, 4}));
}

TEST(Mesh, TheRedWallsTwoTrianglesAreMeshedAsOneGridOfQuads) {
    // The Cornell red wall is a quad 1.6 mm out of plane, split into two triangles when read;
    // two triangular grids would meet along the diagonal in slivers. Meshed as the one convex
    // quad they make: every element has four corners, none is a sliver (its sides differ by less
    // than the wall's own 559 / 549 ratio allows with whole cuts: at most 1.5 : 1 here), and the
    // areas still add up to the two triangles' (the bilinear grid is within 1.6 mm of their
    // planes, so to 1e-4 relative).
    Scene s = cornellBox();
    int wall = -1;
    for (size_t i = 0; i < s.surfaces.size(); ++i)
        if (s.surfaces[i].name == "left_wall") wall = int(i);
    ASSERT_GE(wall, 0);
    ASSERT_EQ(s.surfaces[size_t(wall)].polygons.size(), 2u); // still two triangles in the scene
    double wallArea = 0;
    for (const Polygon& p : s.surfaces[size_t(wall)].polygons) wallArea += p.area;
    for (double size : {110.0, 55.0, 28.0}) {
        Mesh m = meshScene(s, {2 * size, size});
        double area = 0;
        int count = 0;
        for (const Element& e : m.elements) {
            if (e.surface != wall) continue;
            ++count, area += e.area;
            ASSERT_EQ(e.cornerCount, 4) << size;
            double shortest = 1e300, longest = 0;
            for (int k = 0; k < 4; ++k) {
                double l = glm::length(m.vertices[size_t(e.corners[size_t((k + 1) % 4)])] -
                                       m.vertices[size_t(e.corners[size_t(k)])]);
                shortest = std::min(shortest, l), longest = std::max(longest, l);
            }
            EXPECT_LT(longest / shortest, 1.5) << size;
        }
        EXPECT_GT(count, 0);
        EXPECT_NEAR(area, wallArea, 1e-4 * wallArea) << size;
    }
}
