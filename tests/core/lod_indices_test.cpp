// The level of detail's index runs (core/display/lod_indices): laid out in DisplayLod::order(),
// each element's triangles are its own, every triangle of the full display is there once, and
// the owned edges are every edge of the wireframe once, so a frame that draws every element
// as it is draws what the full display draws.
#include "core/display/lod_indices.h"
#include "core/mesh/mesh.h"
#include "core/scene/large_scenes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <vector>

using namespace rad;

namespace {

using Triangle = std::array<std::uint32_t, 3>;

std::vector<Triangle> triangles(const std::vector<std::uint32_t>& indices) {
    std::vector<Triangle> t;
    for (size_t k = 0; k + 2 < indices.size(); k += 3)
        t.push_back({indices[k], indices[k + 1], indices[k + 2]});
    std::sort(t.begin(), t.end());
    return t;
}

std::vector<std::array<std::uint32_t, 2>> edgePairs(const std::vector<std::uint32_t>& indices) {
    std::vector<std::array<std::uint32_t, 2>> e;
    for (size_t k = 0; k + 1 < indices.size(); k += 2) e.push_back({indices[k], indices[k + 1]});
    std::sort(e.begin(), e.end());
    return e;
}

struct Fixture {
    Mesh mesh = meshScene(cathedral(1), {0, 1});
    SceneIndices scene = sceneIndices(mesh);
    DisplayLod lod{mesh};
    LodIndices indices = lodIndices(mesh, scene, lod.order());
};

} // namespace

TEST(LodIndices, EachElementsRunHoldsItsOwnTriangles) {
    const Fixture f;
    const std::vector<int>& order = f.lod.order();
    ASSERT_EQ(f.indices.triangleStart.size(), order.size() + 1);
    ASSERT_EQ(f.indices.flatTriangles.size(), f.indices.sharedTriangles.size());
    for (size_t k = 0; k < order.size(); ++k) {
        const Element& el = f.mesh.elements[size_t(order[k])];
        const size_t begin = f.indices.triangleStart[k], end = f.indices.triangleStart[k + 1];
        EXPECT_EQ(end - begin, size_t(3 * (el.cornerCount - 2))) << "a fan per element";
        for (size_t i = begin; i < end; ++i) {
            EXPECT_EQ(f.scene.cornerElement[f.indices.flatTriangles[i]], order[k]);
            EXPECT_NE(std::find(el.corners.begin(), el.corners.begin() + el.cornerCount,
                                int(f.indices.sharedTriangles[i])),
                      el.corners.begin() + el.cornerCount);
        }
    }
}

TEST(LodIndices, EveryElementAsItIsDrawsTheFullDisplay) {
    const Fixture f;
    const int n = int(f.lod.order().size());
    ASSERT_EQ(n, int(f.mesh.elements.size()));
    // The whole order in two spans, as a frame with no merged block would name it.
    const std::vector<DisplayLod::Span> all{{0, n / 3}, {n / 3, n}};
    std::vector<std::uint32_t> out;
    gatherSpans(f.indices.sharedTriangles, f.indices.triangleStart, all, out);
    EXPECT_EQ(triangles(out), triangles(f.scene.triangles));
    gatherSpans(f.indices.flatTriangles, f.indices.triangleStart, all, out);
    EXPECT_EQ(triangles(out), triangles(f.scene.flatTriangles));
    gatherSpans(f.indices.edges, f.indices.edgeStart, all, out);
    EXPECT_EQ(edgePairs(out), edgePairs(f.scene.edges)) << "each edge drawn once";
}

TEST(LodIndices, GatherCopiesTheNamedRunsInOrder) {
    const std::vector<std::uint32_t> source{10, 11, 20, 30, 31, 32};
    const std::vector<size_t> start{0, 2, 3, 6}; // element k: source[start[k] .. start[k + 1])
    std::vector<std::uint32_t> out{99};
    gatherSpans(source, start, {{2, 3}, {0, 1}}, out);
    EXPECT_EQ(out, (std::vector<std::uint32_t>{30, 31, 32, 10, 11}));
    gatherSpans(source, start, {}, out);
    EXPECT_TRUE(out.empty());
}
