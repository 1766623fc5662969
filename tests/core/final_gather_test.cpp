// The final gather (core/solvers/final_gather.h) on scenes where every vertex is open to the
// room: none may be taken as buried (a vertex is buried when most of its rays meet back faces,
// as under a block standing on the floor).
#include "core/mesh/adaptive.h"
#include "core/mesh/mesh.h"
#include "core/mesh/surface_means.h"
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

namespace {

// The Cornell box meshed without contact cuts (meshScene alone): the floor's elements run on
// under the two blocks, which have no bottom faces, so the floor's vertices there sit inside a
// closed solid. Gathered from the emission alone, with few rays.
struct BuriedFloor {
    Scene scene = cornellBox();
    Mesh mesh = meshScene(scene, {140, 35});
    FinalGatherStats stats;
    std::vector<Radiosity> out;
    std::vector<int> floorVertices;
    BuriedFloor() {
        // Every element reflects 1 W/m² besides what it emits: any ray that meets a front face
        // brings light, so a vertex is black only where its rays meet back faces (and its light
        // samples are shadowed)
        std::vector<Radiosity> B(mesh.elements.size());
        for (size_t e = 0; e < B.size(); ++e) B[e] = mesh.emission(mesh.elements[e]) + Rgb(1);
        FinalGatherOptions options;
        options.lightSamples = 4, options.indirectRays = 16, options.passes = 1;
        out = gatherAtVertices(scene, mesh, B, options, &stats);
        int floor = -1;
        for (size_t s = 0; s < scene.surfaces.size(); ++s)
            if (scene.surfaces[s].name == "floor") floor = int(s);
        std::vector<char> seen(mesh.vertices.size(), 0);
        for (const Element& e : mesh.elements)
            if (e.surface == floor)
                for (int k = 0; k < e.cornerCount; ++k)
                    if (!seen[size_t(e.corners[size_t(k)])]++)
                        floorVertices.push_back(e.corners[size_t(k)]);
    }
    // Under the short block's footprint (its floor corners (130, 65), (82, 225), (240, 272),
    // (290, 114)), well inside it.
    static bool underShortBlock(const point3& p) {
        const glm::dvec2 c[4] = {{130, 65}, {82, 225}, {240, 272}, {290, 114}};
        for (int k = 0; k < 4; ++k) {
            const glm::dvec2 a = c[k], b = c[(k + 1) % 4], q(p.x, p.z);
            const glm::dvec2 edge = b - a, to = q - a;
            // inside: on the same side of every edge as the centre, 20 mm in at least
            if (edge.x * to.y - edge.y * to.x > -20 * glm::length(edge)) return false;
        }
        return true;
    }
};

} // namespace

// The floor's vertices under the blocks meet back faces with most of their rays: the gather
// marks them buried (counted in its statistics): the floor's vertices under the two footprints
// of about 160 x 160 mm² each, on a 35 mm grid, a few tens, and far fewer than the floor's.
TEST(FinalGatherBuried, FloorVerticesUnderTheBlocksAreMarked) {
    const BuriedFloor f;
    EXPECT_GE(f.stats.buried, 16u);
    EXPECT_LT(f.stats.buried, f.floorVertices.size() / 2);
}

// A buried vertex's own gather is black (no light reaches it, every bounce meets a back face):
// repaired, it takes its open neighbours' light, so no floor vertex is dark and the ones under the
// short block are not far below the floor's mean.
TEST(FinalGatherBuried, FloorUnderTheBlocksTakesTheLightAroundIt) {
    const BuriedFloor f;
    double sum = 0;
    for (int v : f.floorVertices) sum += maxBand(f.out[size_t(v)]);
    const double mean = sum / double(f.floorVertices.size());
    int under = 0;
    for (int v : f.floorVertices) {
        const double b = maxBand(f.out[size_t(v)]);
        EXPECT_GT(b, 0.05 * mean) << "floor vertex " << v << " is dark";
        if (BuriedFloor::underShortBlock(f.mesh.vertices[size_t(v)])) {
            ++under;
            EXPECT_GT(b, 0.2 * mean) << "vertex " << v << " under the short block";
        }
    }
    EXPECT_GE(under, 4);
}

// The repair itself on a chain 0 - 1 - 2 - 3 (1, 2, 3 buried) and an isolated pair 4 - 5 (both
// buried): the chain fills inward in three sweeps with vertex 0's value; the pair, with no open
// neighbour, keeps its own values and stays marked.
TEST(FinalGatherBuried, RepairFillsInwardAndLeavesClosedGroups) {
    const std::vector<std::vector<int>> neighbours = {{1}, {0, 2}, {1, 3}, {2}, {5}, {4}};
    std::vector<char> buried = {0, 1, 1, 1, 1, 1};
    std::vector<Radiosity> out = {Radiosity(4), Radiosity(0), Radiosity(0),
                                  Radiosity(0), Radiosity(7), Radiosity(9)};
    EXPECT_EQ(repairBuriedVertices(neighbours, buried, out), 5u);
    for (int v = 0; v < 4; ++v) EXPECT_EQ(out[size_t(v)], Radiosity(4)) << v;
    EXPECT_EQ(out[4], Radiosity(7));
    EXPECT_EQ(out[5], Radiosity(9));
    EXPECT_EQ(buried, (std::vector<char>{0, 0, 0, 0, 1, 1}));
}

// The gather of chosen vertices only: in the furnace (every element E = 1, rho = 0.5, B = 2) each
// regathered vertex is 2 within the gather's noise, and the vertices not chosen keep their value.
TEST(FinalGather, RegatherChangesOnlyTheChosenVertices) {
    const Scene s = furnaceCube();
    const Mesh mesh = meshScene(s, {0.5, 0.125});
    const std::vector<Radiosity> B(mesh.elements.size(), Radiosity(2.0));
    std::vector<Radiosity> values(mesh.vertices.size(), Radiosity(-1.0));
    std::vector<char> todo(mesh.vertices.size(), 0);
    for (size_t v = 0; v < todo.size(); v += 2) todo[v] = 1;
    FinalGatherOptions options;
    options.lightSamples = 16;
    regatherVertices(s, mesh, B, todo, options, values);
    double sum = 0;
    int n = 0;
    for (size_t v = 0; v < values.size(); ++v) {
        if (!todo[v]) {
            EXPECT_EQ(values[v].g, -1.0) << v;
            continue;
        }
        sum += values[v].g, ++n;
        EXPECT_NEAR(values[v].g, 2.0, 0.1) << v; // 256 rays: a few % of noise at most
    }
    EXPECT_NEAR(sum / n, 2.0, 0.02);
}

// The display refined after the gather: on the Cornell box (the blocks' shadows) some elements
// split; the vertices that were there keep their gathered values exactly (only the new ones are
// gathered); each surface keeps its area-weighted mean of B (the children take their parent's);
// and every new vertex gets a value within the range the box holds.
TEST(FinalGather, RefineGatheredSplitsAtShadowsAndGathersOnlyTheNewVertices) {
    const Scene s = cornellBox();
    Mesh mesh = meshScene(s, {140, 70});
    std::vector<Radiosity> B(mesh.elements.size(), Radiosity(0.0));
    for (size_t e = 0; e < B.size(); ++e) B[e] = mesh.emission(mesh.elements[e]);
    FinalGatherOptions options;
    options.lightSamples = 16, options.indirectRays = 64, options.passes = 1;
    std::vector<Radiosity> values = gatherAtVertices(s, mesh, B, options);
    const std::vector<Radiosity> before = values;
    const std::vector<Rgb> meansBefore = surfaceMeans(mesh, B);
    const size_t elementsBefore = mesh.elements.size(), verticesBefore = mesh.vertices.size();
    AdaptiveOptions adaptive;
    adaptive.threshold = 0.3;
    adaptive.minSize = 10;
    const size_t split = refineGathered(s, mesh, B, values, options, adaptive);
    EXPECT_GT(split, 0u);
    EXPECT_EQ(mesh.elements.size(), elementsBefore + 3 * split);
    ASSERT_GT(mesh.vertices.size(), verticesBefore);
    ASSERT_EQ(values.size(), mesh.vertices.size());
    ASSERT_EQ(B.size(), mesh.elements.size());
    for (size_t v = 0; v < verticesBefore; ++v) EXPECT_EQ(values[v].g, before[v].g) << v;
    double brightest = 0;
    for (const Radiosity& b : before) brightest = std::max(brightest, b.g);
    for (size_t v = verticesBefore; v < values.size(); ++v) {
        EXPECT_GE(values[v].g, 0.0) << v;
        EXPECT_LE(values[v].g, brightest * 1.5) << v;
    }
    const std::vector<Rgb> meansAfter = surfaceMeans(mesh, B);
    for (size_t k = 0; k < meansBefore.size(); ++k)
        EXPECT_NEAR(meansAfter[k].g, meansBefore[k].g, 1e-9 * (1 + meansBefore[k].g)) << k;
}
