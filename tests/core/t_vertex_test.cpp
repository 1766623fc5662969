// A face with a vertex on one of its own straight edges (a T-vertex, where a neighbour's corner
// meets the edge; common in real meshes). The fan from vertex 0 then holds a flat triangle, of
// no area and no normal: the mesh handed it on as an element, and the final gather traced rays
// from it with a NaN direction (issue 26, class 1). No element, light piece or hierarchical
// piece may be flat, and the answer is that of the same face without the extra vertex.
#include "core/geometry/polygon.h"
#include "core/mesh/mesh.h"
#include "core/scene/obj_loader.h"
#include "core/solvers/final_gather.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace rad;

namespace {

// A unit square in z = 0 facing +z, with `extra` points on its edge from (0,0) to (1,0)
std::vector<point3> squareWithEdgePoints(int extra) {
    std::vector<point3> v{{0, 0, 0}};
    for (int i = 1; i <= extra; ++i) v.push_back({double(i) / (extra + 1), 0, 0});
    for (point3 p : {point3{1, 0, 0}, point3{1, 1, 0}, point3{0, 1, 0}}) v.push_back(p);
    return v;
}

double triangleArea(const std::array<point3, 3>& t) {
    return 0.5 * glm::length(glm::cross(t[1] - t[0], t[2] - t[0]));
}

// A closed box of side 1 (normals inward), its floor with T-vertices on two edges, a lamp
// of 0.2 x 0.2 under the ceiling. withExtra false: the same floor as a plain quad.
std::string boxObj(bool withExtra) {
    std::string s = "mtllib m.mtl\n"
                    "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
                    "v 0.5 0 0\nv 1 0.25 0\nv 1 0.75 0\n"
                    "v 0.4 0.4 0.99\nv 0.6 0.4 0.99\nv 0.6 0.6 0.99\nv 0.4 0.6 0.99\n"
                    "usemtl white\no floor\n";
    s += withExtra ? "f 1 9 2 10 11 3 4\n" : "f 1 2 3 4\n";
    s += "o walls\nf 5 8 7 6\nf 1 5 6 2\nf 2 6 7 3\nf 3 7 8 4\nf 4 8 5 1\n"
         "usemtl lamp\no lamp\nf 12 15 14 13\n";
    return s;
}

const char* boxMtl = "newmtl white\nKd 0.5 0.5 0.5\nnewmtl lamp\nKd 0 0 0\nKe 10 10 10\n";

} // namespace

TEST(TVertex, ConvexTrianglesAreNeverFlatAndCoverThePolygon) {
    for (int extra : {0, 1, 3}) {
        const auto v = squareWithEdgePoints(extra);
        const auto tris = convexTriangles(v);
        double area = 0;
        for (const auto& t : tris) {
            EXPECT_GT(triangleArea(t), 1e-6) << extra << " points on the edge";
            // The polygon's orientation (+z) kept
            EXPECT_GT(glm::cross(t[1] - t[0], t[2] - t[0]).z, 0);
            area += triangleArea(t);
        }
        EXPECT_NEAR(area, 1.0, 1e-12);
        EXPECT_LE(tris.size(), v.size());
    }
    // A polygon whose vertex-0 fan has no flat triangle keeps that fan (its n - 2 triangles)
    EXPECT_EQ(convexTriangles(squareWithEdgePoints(0)).size(), 2u);
}

TEST(TVertex, NoElementOfAFaceWithEdgePointsIsFlat) {
    const Scene s = loadObjText(boxObj(true), "box.obj", boxMtl, true);
    const Mesh m = meshScene(s, {0, 0}); // one patch per polygon: the floor is fanned whole
    for (const Element& e : m.elements) {
        EXPECT_GT(e.area, 1e-9);
        EXPECT_NEAR(glm::length(e.normal), 1.0, 1e-9);
    }
    EXPECT_NEAR(m.totalArea(), s.totalArea(), 1e-9 * s.totalArea());
}

// The T-vertex (0.5, 0, 0) itself against the same point as a grid vertex of the plain floor
// (cut in 2 x 2): the light there is the same, within the gather's noise.
TEST(TVertex, TheFinalGatherIsFiniteAndTheEdgePointSeesWhatThePlainFaceSees) {
    FinalGatherOptions options;
    options.lightSamples = 64, options.indirectRays = 256, options.passes = 1;
    const point3 edgePoint{0.5, 0, 0};
    double at[2] = {0, 0};
    for (int extra = 0; extra < 2; ++extra) {
        const Scene s = loadObjText(boxObj(extra == 1), "box.obj", boxMtl, true);
        const Mesh m = meshScene(s, extra == 1 ? MeshOptions{0, 0} : MeshOptions{0.5, 0.5});
        std::vector<Radiosity> B(m.elements.size());
        for (size_t e = 0; e < B.size(); ++e) B[e] = m.emission(m.elements[e]);
        const std::vector<Radiosity> gathered = gatherAtVertices(s, m, B, options, nullptr);
        int found = 0;
        for (const Element& e : m.elements)
            for (int k = 0; k < e.cornerCount; ++k) {
                const size_t v = size_t(e.corners[size_t(k)]);
                const Radiosity& b = gathered[v];
                ASSERT_TRUE(std::isfinite(b.r) && std::isfinite(b.g) && std::isfinite(b.b)) << v;
                if (s.surfaces[size_t(e.surface)].name == "floor" &&
                    glm::length(m.vertices[v] - edgePoint) < 1e-9)
                    at[extra] = b.r, ++found;
            }
        ASSERT_GT(found, 0) << "the floor has a vertex at (0.5, 0, 0)";
    }
    EXPECT_GT(at[0], 0);
    EXPECT_NEAR(at[1], at[0], 0.1 * at[0]);
}
