// Gouraud's vertex values (course step 8) are the area-weighted means of the elements around each
// vertex: a small element next to a large one weighs less than it.
#include "core/mesh/vertex_radiosity.h"

#include <gtest/gtest.h>

using namespace rad;

TEST(VertexRadiosity, IsTheAreaWeightedMeanOfTheElementsAround) {
    // Two quads side by side in the plane z = 0, sharing the edge x = 1: the left one 1 x 1
    // (area 1, B = 10), the right one 3 x 1 (area 3, B = 2).
    //   3 ---- 4 -------------- 5
    //   |  B=10 |       B=2      |
    //   0 ---- 1 -------------- 2
    Mesh mesh;
    mesh.vertices = {{0, 0, 0}, {1, 0, 0}, {4, 0, 0}, {0, 1, 0}, {1, 1, 0}, {4, 1, 0}};
    Element left, right;
    left.corners = {0, 1, 4, 3};
    right.corners = {1, 2, 5, 4};
    left.cornerCount = right.cornerCount = 4;
    left.area = 1;
    right.area = 3;
    left.surface = right.surface = left.plane = right.plane = 0;
    mesh.elements = {left, right};
    const std::vector<Radiosity> B = {Radiosity(10), Radiosity(2)};

    const std::vector<Radiosity> V = vertexRadiosity(mesh, B);
    ASSERT_EQ(V.size(), 6u);
    // On the shared edge: (10 x 1 + 2 x 3) / (1 + 3) = 16 / 4 = 4 (the plain mean would be 6).
    EXPECT_DOUBLE_EQ(V[1].x, 4.0);
    EXPECT_DOUBLE_EQ(V[4].y, 4.0);
    // A vertex of one element only takes that element's value.
    EXPECT_DOUBLE_EQ(V[0].z, 10.0);
    EXPECT_DOUBLE_EQ(V[5].x, 2.0);
}

namespace {

// Elements that give vertices 0 and 1 their values (a triangle each, area 1, on vertices of
// their own beside), and a third one using vertices 2 and 3, whose own value (100) the
// T-vertex rule must replace.
Mesh hangingMesh(int level) {
    Mesh mesh;
    mesh.vertices.assign(10, point3(0));
    auto element = [&](std::array<int, 4> corners, int elementLevel) {
        Element e;
        e.corners = corners;
        e.cornerCount = 3;
        e.area = 1;
        e.surface = e.plane = 0;
        e.level = elementLevel;
        mesh.elements.push_back(e);
    };
    element({0, 4, 5, -1}, 0);
    element({1, 6, 7, -1}, 0);
    element({2, 3, 8, -1}, level);
    return mesh;
}

} // namespace

// A T-vertex a quarter of the way from `from` (value 0) to `to` (value 4) reads 1:
// (1 - t) V(from) + t V(to), not the other way round.
TEST(VertexRadiosity, ATVertexAQuarterAlongReadsAQuarterOfTheWay) {
    Mesh mesh = hangingMesh(0);
    mesh.hanging.push_back({2, 0, 0, 1, 0.25});
    const std::vector<Radiosity> V =
        vertexRadiosity(mesh, {Radiosity(0), Radiosity(4), Radiosity(100)});
    EXPECT_DOUBLE_EQ(V[2].x, 1.0);
}

// A T-vertex on an edge that ends at another T-vertex (two levels of refinement): vertex 2 is
// the midpoint of 0 (value 0) - 1 (value 8), so 4; vertex 3 a quarter of the way from 2 to 1,
// so 0.75 x 4 + 0.25 x 8 = 5, listed first so that only the second pass settles it.
TEST(VertexRadiosity, ChainedTVerticesSettleLevelByLevel) {
    Mesh mesh = hangingMesh(1);
    mesh.hanging.push_back({3, 0, 2, 1, 0.25});
    mesh.hanging.push_back({2, 0, 0, 1, 0.5});
    const std::vector<Radiosity> V =
        vertexRadiosity(mesh, {Radiosity(0), Radiosity(8), Radiosity(100)});
    EXPECT_DOUBLE_EQ(V[2].x, 4.0);
    EXPECT_DOUBLE_EQ(V[3].x, 5.0);
}
