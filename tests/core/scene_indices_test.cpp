// What the display uploads (core/display/scene_indices): both layouts draw the same triangles,
// which cover each element exactly, face its front (counter-clockwise, so back-face culling
// keeps the front), and the wireframe holds every edge of the mesh once. No GL context needed.
#include "core/display/scene_indices.h"
#include "core/mesh/mesh.h"
#include "core/scene/builtin_scenes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <utility>

using namespace rad;

namespace {

point3 at(const std::vector<float>& positions, std::uint32_t k) {
    return {positions[3 * k], positions[3 * k + 1], positions[3 * k + 2]};
}

// The unit square z = 0 facing +z, cut into n x n elements.
Mesh unitSquare(int n) {
    Scene s;
    s.addMaterial(Material{"grey", {0.5, 0.5, 0.5}, {0, 0, 0}});
    s.addSurface("square", 0, {{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}});
    return meshScene(s, {0, 1.0 / n});
}

} // namespace

TEST(SceneIndices, AGridOfQuadsIsTwoTrianglesACellAndItsGridLines) {
    const int n = 5;
    const Mesh mesh = unitSquare(n);
    const SceneIndices s = sceneIndices(mesh);
    EXPECT_EQ(s.triangleCount(), 2 * n * n);
    // n + 1 lines of n edges in each direction.
    EXPECT_EQ(s.edgeCount(), 2 * n * (n + 1));
    EXPECT_EQ(s.positions.size(), 3 * mesh.vertices.size());
    EXPECT_EQ(s.cornerPositions.size(), 3 * 4 * mesh.elements.size());
    EXPECT_NEAR(s.bounds.lo.x, 0, 1e-12);
    EXPECT_NEAR(s.bounds.hi.y, 1, 1e-12);
}

// Triangle k of each element's fan, in both layouts: the same three points, on the element, with
// the element's orientation, and the fans' areas add up to the element's.
TEST(SceneIndices, BothLayoutsDrawEachElementWholeAndFrontFacing) {
    const Mesh mesh = meshScene(cornellBox(), {0, 120});
    const SceneIndices s = sceneIndices(mesh);
    ASSERT_EQ(s.triangles.size(), s.flatTriangles.size());
    ASSERT_EQ(s.cornerElement.size(), s.cornerPositions.size() / 3);
    std::vector<double> area(mesh.elements.size(), 0.0);
    for (size_t t = 0; t < s.triangles.size(); t += 3) {
        const int e = s.cornerElement[s.flatTriangles[t]];
        const Element& el = mesh.elements[size_t(e)];
        point3 shared[3], flat[3];
        for (size_t k = 0; k < 3; ++k) {
            shared[k] = at(s.positions, s.triangles[t + k]);
            flat[k] = at(s.cornerPositions, s.flatTriangles[t + k]);
            EXPECT_EQ(s.cornerElement[s.flatTriangles[t + k]], e); // one element's corners
            EXPECT_LT(glm::length(shared[k] - flat[k]), 1e-9);
            const int* c = std::find(el.corners.begin(), el.corners.begin() + el.cornerCount,
                                     int(s.triangles[t + k]));
            EXPECT_NE(c, el.corners.begin() + el.cornerCount) << "a vertex not of its element";
        }
        const vec3 cross = glm::cross(shared[1] - shared[0], shared[2] - shared[0]);
        EXPECT_GT(glm::dot(cross, el.normal), 0) << "a triangle seen from its back";
        area[size_t(e)] += 0.5 * glm::length(cross);
    }
    // Float positions (millimetres up to 560): areas to a relative 1e-5.
    for (size_t e = 0; e < mesh.elements.size(); ++e)
        EXPECT_NEAR(area[e], mesh.elements[e].area, 1e-5 * mesh.elements[e].area) << e;
}

TEST(SceneIndices, TheWireframeHoldsEveryEdgeOnce) {
    const Mesh mesh = meshScene(cornellBox(), {0, 120});
    const SceneIndices s = sceneIndices(mesh);
    std::set<std::pair<std::uint32_t, std::uint32_t>> want, got;
    for (const Element& el : mesh.elements)
        for (int k = 0; k < el.cornerCount; ++k) {
            const auto a = std::uint32_t(el.corners[size_t(k)]),
                       b = std::uint32_t(el.corners[size_t((k + 1) % el.cornerCount)]);
            want.insert({std::min(a, b), std::max(a, b)});
        }
    for (size_t k = 0; k < s.edges.size(); k += 2) {
        EXPECT_LT(s.edges[k], s.edges[k + 1]);
        EXPECT_TRUE(got.insert({s.edges[k], s.edges[k + 1]}).second) << "an edge twice";
    }
    EXPECT_EQ(got, want);
}

TEST(SceneIndices, FlatValuesGiveEveryCornerCopyItsElementsValue) {
    const Mesh mesh = unitSquare(3);
    const SceneIndices s = sceneIndices(mesh);
    std::vector<Rgb> values(mesh.elements.size());
    for (size_t e = 0; e < values.size(); ++e) values[e] = Rgb(double(e), 0.5, -double(e));
    const std::vector<float> packed = flatCornerValues(s.cornerElement, values);
    ASSERT_EQ(packed.size(), s.cornerPositions.size());
    for (size_t c = 0; c < s.cornerElement.size(); ++c) {
        const Rgb& v = values[size_t(s.cornerElement[c])];
        EXPECT_EQ(packed[3 * c], float(v.r));
        EXPECT_EQ(packed[3 * c + 1], float(v.g));
        EXPECT_EQ(packed[3 * c + 2], float(v.b));
    }
    const std::vector<float> shared = packValues({Rgb(1, 2, 3), Rgb(4, 5, 6)});
    EXPECT_EQ(shared, (std::vector<float>{1, 2, 3, 4, 5, 6}));
}
