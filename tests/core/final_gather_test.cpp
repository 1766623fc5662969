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

// The passes before the last cast fewer indirect rays (FinalGatherOptions::earlyIndirectRays).
// In the white furnace (every face emits E = 1 and reflects rho = 0.5: B = E / (1 - rho) = 2
// everywhere, exactly) a gather fed the exact solution returns 2 in expectation whatever its rays,
// if the balance heuristic's weights of the cosine rays that meet an emitter and of the light
// samples still add to 1 when the two passes cast different counts. Weights taken from the early
// pass's own count (4 rays against 256) would lose much of the emitters' light met by cosine rays
// in that pass, and the last pass, which reads it, would come out low (tried: 1.86, 7% low). The
// mean over the vertices carries only the sampling noise of the weighted estimate, averaged over
// about 500 vertices (measured within 1e-4 of 2 at both counts), so 1% tells a bias from noise.
TEST(FinalGather, FewerEarlyRaysKeepTheFurnaceExact) {
    const Scene s = furnaceCube();
    const Mesh mesh = meshScene(s, {0.5, 0.125});
    const std::vector<Radiosity> B(mesh.elements.size(), Radiosity(2.0));
    for (int early : {4, 256}) {
        FinalGatherOptions options;
        options.lightSamples = 16, options.indirectRays = 256, options.passes = 2;
        options.earlyIndirectRays = early;
        const std::vector<Radiosity> out = gatherAtVertices(s, mesh, B, options);
        double sum = 0;
        for (const Radiosity& b : out) sum += b.g;
        const double mean = sum / double(out.size());
        EXPECT_NEAR(mean, 2.0, 0.02) << "earlyIndirectRays " << early;
    }
}
