// The final gather (core/solvers/final_gather.h) on scenes where every vertex is open to the
// room: none may be taken as buried (a vertex is buried when most of its rays meet back faces,
// as under a block standing on the floor).
#include "core/mesh/mesh.h"
#include "core/scene/builtin_scenes.h"
#include "core/scene/large_scenes.h"
#include "core/solvers/final_gather.h"

#include <gtest/gtest.h>

using namespace rad;

namespace {

size_t buriedVertices(const Scene& s, const MeshOptions& sizes) {
    const Mesh mesh = meshScene(s, sizes);
    std::vector<Radiosity> B(mesh.elements.size());
    for (size_t e = 0; e < B.size(); ++e) B[e] = mesh.emission(mesh.elements[e]);
    FinalGatherOptions options;
    options.lightSamples = 4, options.indirectRays = 16, options.passes = 1;
    FinalGatherStats stats;
    gatherAtVertices(s, mesh, B, options, &stats);
    EXPECT_GT(stats.vertices, 0u);
    return stats.buried;
}

} // namespace

// The inner vertices of a grid: the pulls of their four elements cancel, and the rounding left
// of their sum once pointed anywhere, behind the plane as often as not; from there every ray
// met the surface's own back. In the closed cube that buried about half of them.
TEST(FinalGather, NoVertexOfTheClosedCubeIsBuried) {
    EXPECT_EQ(buriedVertices(findBuiltinScene("cube")->make(), {0.2, 0.04}), 0u);
}

// The factory's sloped roof meets the north light's glazing at an acute ridge: still open.
TEST(FinalGather, NoVertexOfTheFactoryRoofIsBuried) {
    // Its machines and lamps stand free (none touches the floor's plane): nothing is buried
    EXPECT_EQ(buriedVertices(factory(1), {2.06, 0.41}), 0u);
}
