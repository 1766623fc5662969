// The display's level of detail (core/display/display_lod.h): what it draws must be the same
// surface as the full mesh (same area, no crack, no overlap), carry the same flat-shaded power,
// merge only what is small on the screen, and leave out what is out of view or seen from behind.
#include "core/display/camera_matrices.h"
#include "core/display/display_grids.h"
#include "core/display/display_lod.h"
#include "core/mesh/mesh.h"
#include "core/scene/builtin_scenes.h"
#include "core/scene/large_scenes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <tuple>

using namespace rad;

namespace {

LodView viewOf(const Camera& camera, const Mesh& mesh, double width = 1280, double height = 720) {
    Bounds box;
    for (const point3& v : mesh.vertices) box.add(v);
    return {clipFromWorld(camera, width / height, depthRangeFor(camera, box)), width, height};
}

int gridElements(const Mesh& mesh) {
    int n = 0;
    for (const DisplayGrid& g : displayGrids(mesh)) n += g.nu * g.nv;
    return n;
}

// What select() draws, as triangles with positions (floats, as uploaded) and flat values.
struct Soup {
    std::vector<std::array<glm::vec3, 3>> triangles;
    std::vector<Rgb> values;
};
Soup soupOf(const Mesh& mesh, const DisplayLod& lod, const DisplayLod::Frame& f,
            const std::vector<Rgb>& elementValues) {
    Soup s;
    for (const DisplayLod::Span& span : f.fine)
        for (int k = span.begin; k < span.end; ++k) {
            const Element& e = mesh.elements[size_t(lod.order()[size_t(k)])];
            auto at = [&](int c) { return glm::vec3(mesh.vertices[size_t(e.corners[size_t(c)])]); };
            for (int c = 1; c + 1 < e.cornerCount; ++c) {
                s.triangles.push_back({at(0), at(c), at(c + 1)});
                s.values.push_back(elementValues[size_t(lod.order()[size_t(k)])]);
            }
        }
    auto vertex = [&](std::uint32_t v) {
        const float* p = &f.coarseVertices[size_t(v) * 6];
        return glm::vec3(p[0], p[1], p[2]);
    };
    for (size_t t = 0; t + 2 < f.coarseTriangles.size(); t += 3) {
        s.triangles.push_back({vertex(f.coarseTriangles[t]), vertex(f.coarseTriangles[t + 1]),
                               vertex(f.coarseTriangles[t + 2])});
        const float* p = &f.coarseVertices[size_t(f.coarseTriangles[t]) * 6];
        s.values.push_back(Rgb(p[3], p[4], p[5]));
    }
    return s;
}

double area(const std::array<glm::vec3, 3>& t) {
    return 0.5 * glm::length(glm::cross(glm::dvec3(t[1] - t[0]), glm::dvec3(t[2] - t[0])));
}

using Key = std::tuple<float, float, float>;
Key key(const glm::vec3& p) {
    return {p.x, p.y, p.z};
}

} // namespace

TEST(DisplayLod, OrderHoldsEveryElementOnceAndSkipsAlteredGrids) {
    Mesh mesh = meshScene(cathedral(2), {0, 0.5});
    const std::vector<DisplayGrid> grids = displayGrids(mesh);
    ASSERT_GT(grids.size(), 10u);
    // Alter one grid's cell as an adaptive pass would (a refined element): that grid is no
    // longer merged, its elements are still drawn.
    mesh.elements[size_t(grids[3].cells[0])].level = 1;
    DisplayLod lod(mesh);
    EXPECT_EQ(lod.gridCount(), int(grids.size()) - 1);
    std::vector<int> seen(mesh.elements.size(), 0);
    for (int e : lod.order()) ++seen[size_t(e)];
    EXPECT_TRUE(std::all_of(seen.begin(), seen.end(), [](int n) { return n == 1; }));
}

TEST(DisplayLod, NothingMergesWhereEveryElementIsLarge) {
    // The Cornell box from its own camera, 100 mm elements: each is tens of pixels wide.
    const Scene scene = cornellBox();
    const Mesh mesh = meshScene(scene, {0, 100});
    DisplayLod lod(mesh);
    LodOptions options;
    options.pixels = 2;
    DisplayLod::Frame f;
    lod.select(viewOf(scene.viewCamera(), mesh), options, f);
    EXPECT_EQ(f.mergedElements, 0);
    EXPECT_TRUE(f.coarseTriangles.empty());
    EXPECT_EQ(f.fineElements + f.culledElements, int(mesh.elements.size()));
}

TEST(DisplayLod, FromFarAwayEachGridIsOneBlock) {
    // The cathedral seen from 100 km: every grid is far under a pixel, one block each.
    const Mesh mesh = meshScene(cathedral(2), {0, 0.5});
    DisplayLod lod(mesh);
    Camera camera;
    camera.target = {0, 5, 0};
    camera.eye = {30000, 60000, 70000};
    LodOptions options;
    options.pixels = 2;
    DisplayLod::Frame f;
    lod.select(viewOf(camera, mesh), options, f);
    EXPECT_EQ(f.culledElements, 0);
    EXPECT_EQ(f.coarseBlocks, lod.gridCount());
    EXPECT_EQ(f.mergedElements, gridElements(mesh));
    EXPECT_EQ(f.fineElements, int(mesh.elements.size()) - gridElements(mesh));
}

// The Cornell box with fine elements seen whole from a distance: some blocks merge, some stay;
// the union must be the mesh's surface exactly.
class DisplayLodSurface : public ::testing::Test {
  protected:
    void SetUp() override {
        mesh = meshScene(cornellBox(), {0, 12});
        values.resize(mesh.elements.size());
        for (size_t e = 0; e < values.size(); ++e) // a varied field, not a constant
            values[e] = Rgb(1 + 0.5 * std::sin(mesh.elements[e].centre.x / 37.0),
                            2 + std::cos(mesh.elements[e].centre.y / 23.0), 0.5);
        Camera camera;
        camera.eye = {278, 273, -2300}; // in front of the open side, the whole box in view
        camera.target = {278, 273, 280};
        options.pixels = 4;
        view = viewOf(camera, mesh);
    }
    // The level of detail of this mesh with these values, and what it draws from `view`.
    DisplayLod::Frame select() {
        lod = std::make_unique<DisplayLod>(mesh);
        lod->setElementValues(values);
        DisplayLod::Frame f;
        lod->select(view, options, f);
        return f;
    }
    Mesh mesh;
    std::vector<Rgb> values;
    LodOptions options;
    LodView view;
    std::unique_ptr<DisplayLod> lod;
};

TEST_F(DisplayLodSurface, MixesLevelsAndKeepsTheAreaAndTheFlatPower) {
    const DisplayLod::Frame f = select();
    ASSERT_EQ(f.culledElements, 0);
    // Both kinds, or the test proves nothing.
    ASSERT_GT(f.mergedElements, int(mesh.elements.size()) / 10);
    ASSERT_GT(f.fineElements, int(mesh.elements.size()) / 10);
    const Soup s = soupOf(mesh, *lod, f, values);
    double a = 0;
    Rgb power{0, 0, 0}, exact{0, 0, 0};
    for (size_t t = 0; t < s.triangles.size(); ++t) {
        a += area(s.triangles[t]);
        power += area(s.triangles[t]) * s.values[t];
    }
    for (size_t e = 0; e < mesh.elements.size(); ++e) exact += mesh.elements[e].area * values[e];
    // Float positions (as uploaded) on a 550 mm box: about 1e-7 relative per coordinate.
    EXPECT_NEAR(a / mesh.totalArea(), 1.0, 1e-5);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(power[c] / exact[c], 1.0, 1e-5) << "band " << c;
}

TEST_F(DisplayLodSurface, HasNoCrackAndNoOverlap) {
    const DisplayLod::Frame f = select();
    ASSERT_GT(f.mergedElements, 0);
    const Soup s = soupOf(mesh, *lod, f, values);
    // Every edge is met by the triangles on its two sides, once each way, unless it lies on the
    // mesh's own boundary (a polygon's outline at a crease, or a free edge). A T-junction shows
    // as an edge met once inside a surface.
    std::map<std::pair<Key, Key>, int> directed;
    for (const auto& t : s.triangles) {
        if (area(t) <= 0) continue; // degenerate: covers nothing
        for (int k = 0; k < 3; ++k) ++directed[{key(t[size_t(k)]), key(t[size_t((k + 1) % 3)])}];
    }
    // The full mesh's boundary: element edges with no element on the other side.
    std::map<std::pair<Key, Key>, int> full;
    for (const Element& e : mesh.elements)
        for (int k = 0; k < e.cornerCount; ++k)
            ++full[{
                key(glm::vec3(mesh.vertices[size_t(e.corners[size_t(k)])])),
                key(glm::vec3(mesh.vertices[size_t(e.corners[size_t((k + 1) % e.cornerCount)])]))}];
    std::vector<std::pair<glm::dvec3, glm::dvec3>> boundary;
    for (auto& [edge, n] : full)
        if (!full.count({edge.second, edge.first}))
            boundary.push_back({glm::dvec3(std::get<0>(edge.first), std::get<1>(edge.first),
                                           std::get<2>(edge.first)),
                                glm::dvec3(std::get<0>(edge.second), std::get<1>(edge.second),
                                           std::get<2>(edge.second))});
    auto onBoundary = [&](const glm::dvec3& p) {
        for (auto& [a, b] : boundary) {
            const glm::dvec3 d = b - a;
            const double t = glm::dot(p - a, d) / glm::dot(d, d);
            if (t >= -1e-6 && t <= 1 + 1e-6 && glm::length(a + t * d - p) < 1e-3) return true;
        }
        return false;
    };
    int inner = 0, outer = 0;
    for (auto& [edge, n] : directed) {
        EXPECT_EQ(n, 1) << "an edge drawn twice the same way: an overlap";
        const auto back = directed.find({edge.second, edge.first});
        if (back != directed.end()) {
            ++inner;
            continue;
        }
        const glm::dvec3 a(std::get<0>(edge.first), std::get<1>(edge.first),
                           std::get<2>(edge.first));
        const glm::dvec3 b(std::get<0>(edge.second), std::get<1>(edge.second),
                           std::get<2>(edge.second));
        ++outer;
        EXPECT_TRUE(onBoundary(a) && onBoundary(b) && onBoundary(0.5 * (a + b)))
            << "an edge met on one side only, inside the surface: a crack at (" << a.x << ", "
            << a.y << ", " << a.z << ") - (" << b.x << ", " << b.y << ", " << b.z << ")";
    }
    EXPECT_GT(inner, 1000);
    EXPECT_GT(outer, 0);
}

TEST_F(DisplayLodSurface, MergedBlocksAreSmallOnTheScreen) {
    const DisplayLod::Frame f = select();
    ASSERT_GT(f.coarseBlocks, 0);
    // Every merged triangle lies in a block whose sides span at most `pixels`: none of its edges
    // can be longer than the block's two sides put end to end.
    double longest = 0;
    auto screen = [&](std::uint32_t v) {
        const float* p = &f.coarseVertices[size_t(v) * 6];
        const glm::dvec4 c = view.clipFromWorld * glm::dvec4(p[0], p[1], p[2], 1.0);
        return glm::dvec2(c.x / c.w * view.width / 2, c.y / c.w * view.height / 2);
    };
    for (size_t t = 0; t + 2 < f.coarseTriangles.size(); t += 3)
        for (int k = 0; k < 3; ++k)
            longest =
                std::max(longest, glm::length(screen(f.coarseTriangles[t + size_t(k)]) -
                                              screen(f.coarseTriangles[t + size_t(k + 1) % 3])));
    EXPECT_LE(longest, 2 * options.pixels * (1 + 1e-6));
}

TEST(DisplayLod, LeavesOutWhatIsSeenFromBehindOrOutOfView) {
    // Two squares facing each other (bottom faces +z, top faces -z); from above, the top one is
    // seen from behind.
    const Mesh mesh = meshScene(twoSquares(), {0, 0.05});
    DisplayLod lod(mesh);
    Camera camera;
    camera.eye = {0.5, 0.5, 4};
    camera.target = {0.5, 0.5, 0};
    camera.up = {0, 1, 0};
    LodOptions options;
    options.pixels = 0; // culling only
    options.cullBackFaces = true;
    DisplayLod::Frame f;
    lod.select(viewOf(camera, mesh), options, f);
    const int half = int(mesh.elements.size()) / 2;
    EXPECT_EQ(f.culledElements, half);
    EXPECT_EQ(f.fineElements, half);
    for (const DisplayLod::Span& s : f.fine)
        for (int k = s.begin; k < s.end; ++k)
            EXPECT_EQ(mesh.elements[size_t(lod.order()[size_t(k)])].surface, 0); // the bottom
    // Looking away from both: nothing is drawn.
    camera.target = {0.5, 0.5, 8};
    lod.select(viewOf(camera, mesh), options, f);
    EXPECT_EQ(f.culledElements, int(mesh.elements.size()));
    EXPECT_EQ(f.fineElements, 0);
}
