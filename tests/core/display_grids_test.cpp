// The display's grids found in a mesh (core/display/display_grids): a quad cut into nu x nv
// elements is one grid whose cells and points are those elements and their corners in grid
// order; a triangle, a single cell, or a quad whose cells an adaptive pass refined is none.
#include "core/display/display_grids.h"
#include "core/mesh/adaptive.h"
#include "core/mesh/mesh.h"
#include "core/scene/scene.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

using namespace rad;

namespace {

// A 3 x 2 rectangle facing +z, a triangle beside it, a small square of one element.
Scene threePolygons() {
    Scene s;
    s.addMaterial(Material{"grey", {0.5, 0.5, 0.5}, {0, 0, 0}});
    s.addSurface("rectangle", 0, {{{0, 0, 0}, {3, 0, 0}, {3, 2, 0}, {0, 2, 0}}});
    s.addSurface("triangle", 0, {{{4, 0, 0}, {6, 0, 0}, {4, 2, 0}}});
    s.addSurface("square", 0, {{{0, 0, 5}, {0.5, 0, 5}, {0.5, 0.5, 5}, {0, 0.5, 5}}});
    return s;
}

} // namespace

TEST(DisplayGrids, AQuadCutIntoCellsIsOneGridInGridOrder) {
    const Mesh mesh = meshScene(threePolygons(), {0, 1});
    const std::vector<DisplayGrid> grids = displayGrids(mesh);
    ASSERT_EQ(grids.size(), 1u); // the triangle and the one-cell square are none
    const DisplayGrid& g = grids[0];
    ASSERT_EQ(g.nu, 3); // along its first edge, x
    ASSERT_EQ(g.nv, 2);
    ASSERT_EQ(g.cells.size(), 6u);
    ASSERT_EQ(g.points.size(), 12u);
    // Grid point (i, j) is at (i, j, 0); cell (i, j) has the points (i, j) .. (i, j + 1) as its
    // corners, in order.
    std::set<int> cells;
    for (int i = 0; i <= g.nu; ++i)
        for (int j = 0; j <= g.nv; ++j) {
            const point3& p = mesh.vertices[size_t(g.points[size_t(i * (g.nv + 1) + j)])];
            EXPECT_LT(glm::length(p - point3(i, j, 0)), 1e-12) << i << " " << j;
        }
    for (int i = 0; i < g.nu; ++i)
        for (int j = 0; j < g.nv; ++j) {
            const int e = g.cells[size_t(i * g.nv + j)];
            cells.insert(e);
            const Element& el = mesh.elements[size_t(e)];
            auto point = [&](int a, int c) { return g.points[size_t(a * (g.nv + 1) + c)]; };
            EXPECT_EQ(el.corners[0], point(i, j));
            EXPECT_EQ(el.corners[1], point(i + 1, j));
            EXPECT_EQ(el.corners[2], point(i + 1, j + 1));
            EXPECT_EQ(el.corners[3], point(i, j + 1));
        }
    EXPECT_EQ(cells.size(), 6u);
}

TEST(DisplayGrids, APolygonWithARefinedCellIsNoGrid) {
    Scene s = threePolygons();
    s.addSurface("second", 0, {{{0, 0, -1}, {0, 2, -1}, {2, 2, -1}, {2, 0, -1}}}); // facing -z
    Mesh mesh = meshScene(s, {0, 1});
    ASSERT_EQ(displayGrids(mesh).size(), 2u);
    // Split the rectangle's elements with x < 1.5 only (their radiosities differ from the rest).
    std::vector<Radiosity> B(mesh.elements.size(), Rgb(1.0));
    for (size_t e = 0; e < B.size(); ++e)
        if (mesh.elements[e].surface == 0 && mesh.elements[e].centre.x < 1.5) B[e] = Rgb(4.0);
    AdaptiveOptions options;
    options.threshold = 0.5;
    ASSERT_GT(subdivide(mesh, B, options).split, 0u);
    const std::vector<DisplayGrid> grids = displayGrids(mesh);
    ASSERT_EQ(grids.size(), 1u); // the other square keeps its grid
    EXPECT_EQ(mesh.elements[size_t(grids[0].cells[0])].surface, 3);
}
