// The contact cuts (core/mesh/contact_cuts.h) on the Cornell box, whose blocks stand on the
// floor: checked against the blocks' published outlines, not against the cuts' own geometry.
#include "core/mesh/contact_cuts.h"
#include "core/scene/builtin_scenes.h"

#include <gtest/gtest.h>

#include <set>

using namespace rad;

namespace {

Scene cornell() {
    return findBuiltinScene("cornell")->make();
}

// The blocks' footprints in the floor's plane (x, z), from their top faces: each block's side
// faces are vertical, so its outline on the floor is its top face's outline.
std::vector<std::vector<std::pair<double, double>>> footprints(const Scene& s) {
    std::vector<std::vector<std::pair<double, double>>> out;
    for (const Surface& surface : s.surfaces)
        if (surface.name == "short_block" || surface.name == "tall_block") {
            std::vector<std::pair<double, double>> f;
            for (const point3& v : surface.polygons[0].vertices) f.push_back({v.x, v.z});
            out.push_back(f);
        }
    return out;
}

// Signed distance of (x, z) inside a convex outline (positive inside, whichever its winding).
double inside(const std::vector<std::pair<double, double>>& f, double x, double z) {
    double least = 1e300, area = 0;
    for (size_t i = 0; i < f.size(); ++i) {
        const auto [x1, z1] = f[i];
        const auto [x2, z2] = f[(i + 1) % f.size()];
        area += x1 * z2 - x2 * z1;
    }
    const double sign = area > 0 ? 1 : -1;
    for (size_t i = 0; i < f.size(); ++i) {
        const auto [x1, z1] = f[i];
        const auto [x2, z2] = f[(i + 1) % f.size()];
        const double len = std::hypot(x2 - x1, z2 - z1);
        least = std::min(least, sign * ((x2 - x1) * (z - z1) - (z2 - z1) * (x - x1)) / len);
    }
    return least;
}

double shoelace(const std::vector<std::pair<double, double>>& f) {
    double a = 0;
    for (size_t i = 0; i < f.size(); ++i)
        a += f[i].first * f[(i + 1) % f.size()].second - f[(i + 1) % f.size()].first * f[i].second;
    return std::abs(a) / 2;
}

int surfaceIndex(const Scene& s, const std::string& name) {
    for (size_t i = 0; i < s.surfaces.size(); ++i)
        if (s.surfaces[i].name == name) return int(i);
    return -1;
}

} // namespace

TEST(ContactCuts, CornellFloorLosesExactlyTheBlocksFootprints) {
    const Scene s = cornell();
    Mesh mesh = meshScene(s, {96, 24});
    const ContactCutStats stats = cutAlongContacts(s, mesh);
    // Four side faces of each block stand on the floor; nothing else touches another surface's
    // front (the walls meet at their edges, which lie in no other polygon's interior)
    EXPECT_EQ(stats.segments, 8u);
    EXPECT_GT(stats.cutElements, 0u);
    EXPECT_GT(stats.buriedElements, 0u);
    const int floor = surfaceIndex(s, "floor");
    double area = 0;
    for (const Element& e : mesh.elements)
        if (e.surface == floor) area += e.area;
    const auto prints = footprints(s);
    ASSERT_EQ(prints.size(), 2u);
    // The published floor (docs/ANALYTIC.md §4.2) less both outlines; cuts are refused only
    // for pieces under a millionth of an element, so the sum is exact to far below 1 mm²
    EXPECT_NEAR(area, 308231.04 - shoelace(prints[0]) - shoelace(prints[1]), 1.0);
}

TEST(ContactCuts, NoFloorElementReachesUnderABlock) {
    const Scene s = cornell();
    Mesh mesh = meshScene(s, {96, 24});
    cutAlongContacts(s, mesh);
    const int floor = surfaceIndex(s, "floor");
    const double tol = 1e-6 * s.bounds().diagonal();
    size_t onOutline = 0;
    for (const Element& e : mesh.elements) {
        if (e.surface != floor) continue;
        ASSERT_TRUE(e.cornerCount == 3 || e.cornerCount == 4);
        EXPECT_GT(e.area, 0);
        for (const auto& f : footprints(s)) {
            // No corner strictly inside an outline, nor the centre: no element straddles it
            EXPECT_LE(inside(f, e.centre.x, e.centre.z), tol);
            for (int k = 0; k < e.cornerCount; ++k) {
                const point3& v = mesh.vertices[size_t(e.corners[size_t(k)])];
                const double d = inside(f, v.x, v.z);
                EXPECT_LE(d, tol) << "corner inside a block at " << v.x << ", " << v.z;
                onOutline += std::abs(d) <= tol;
            }
        }
    }
    // The outlines are drawn by element corners (each side cut across many elements)
    EXPECT_GE(onOutline, 16u);
}

TEST(ContactCuts, EveryVertexInsideAnEdgeIsAHangingVertexOfThatEdge) {
    const Scene s = cornell();
    Mesh mesh = meshScene(s, {96, 24});
    cutAlongContacts(s, mesh);
    std::set<std::pair<int, int>> recorded; // (vertex, host)
    for (const HangingVertex& h : mesh.hanging) recorded.insert({h.vertex, h.host});
    const double tol = 1e-6 * s.bounds().diagonal();
    const int floor = surfaceIndex(s, "floor");
    std::vector<int> floorElements;
    std::set<int> floorVertices;
    for (size_t i = 0; i < mesh.elements.size(); ++i)
        if (mesh.elements[i].surface == floor) {
            floorElements.push_back(int(i));
            for (int k = 0; k < mesh.elements[i].cornerCount; ++k)
                floorVertices.insert(mesh.elements[i].corners[size_t(k)]);
        }
    size_t found = 0;
    for (int i : floorElements) {
        const Element& e = mesh.elements[size_t(i)];
        for (int k = 0; k < e.cornerCount; ++k) {
            const int a = e.corners[size_t(k)], b = e.corners[size_t((k + 1) % e.cornerCount)];
            const point3 pa = mesh.vertices[size_t(a)], pb = mesh.vertices[size_t(b)];
            for (int v : floorVertices) {
                if (v == a || v == b) continue;
                const point3 x = mesh.vertices[size_t(v)];
                const double t = glm::dot(x - pa, pb - pa) / glm::dot(pb - pa, pb - pa);
                if (t <= 1e-6 || t >= 1 - 1e-6 || glm::length(pa + t * (pb - pa) - x) > tol)
                    continue;
                ++found;
                EXPECT_TRUE(recorded.count({v, i}))
                    << "a crack: vertex " << v << " on element " << i << " is not recorded";
            }
        }
    }
    EXPECT_EQ(found, mesh.hanging.size());
}

TEST(ContactCuts, ASceneWithoutContactsIsLeftAlone) {
    // The closed cube: its faces meet only at their edges
    const Scene s = findBuiltinScene("cube")->make();
    Mesh mesh = meshScene(s, {0.5, 0.25});
    const Mesh before = mesh;
    const ContactCutStats stats = cutAlongContacts(s, mesh);
    EXPECT_EQ(stats.segments, 0u);
    ASSERT_EQ(mesh.elements.size(), before.elements.size());
    for (size_t i = 0; i < mesh.elements.size(); ++i)
        EXPECT_EQ(mesh.elements[i].area, before.elements[i].area);
    EXPECT_TRUE(mesh.hanging.empty());
}
