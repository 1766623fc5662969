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
