// The solve pipeline (core/solvers/pipeline.h) with adaptive subdivision, for the full-matrix
// solvers as for progressive refinement, without GL: the rows come from Lambert's exact
// point-to-polygon formula (test_rows.h) through the factory a caller supplies. The scene is
// docs/ANALYTIC.md §5's closed unit cube (floor E = 1, rho = 0.5 everywhere), convex, so unoccluded
// rows are exact up to the sampling of the shooter, and its true per-face area means are known
// (§5, third row: floor 1.1044, ceiling 0.1708, walls 0.1807–0.1813, each ±0.0002).
#include "test_rows.h"

#include "core/base/error.h"
#include "core/mesh/surface_means.h"
#include "core/scene/builtin_scenes.h"
#include "core/solvers/pipeline.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace rad;
using namespace radtest;

namespace {

// Faces in the built-in order: floor (emitter), ceiling (opposite), four walls.
constexpr size_t floorFace = 0, ceilingFace = 1;
constexpr double trueFloor = 1.1044, trueCeiling = 0.1708, trueWall = 0.1810;

// One element per patch of 0.5 (24 elements) to start; each pass splits neighbours differing by
// more than 8%, two passes (24 -> 72 -> 264 elements). Rows from 3 x 3 points of each shooter:
// with one point the rows of unequal neighbours are far from reciprocal (see below).
PipelineOptions cubeOptions(SolveMethod method) {
    PipelineOptions o;
    o.mesh = {0.5, 0.5};
    o.method = method;
    o.system.samples = o.progressive.samples = 3;
    o.iterative.tolerance = 1e-7;
    o.progressive.stopFraction = 1e-5;
    AdaptiveOptions a;
    a.threshold = 0.08;
    a.minSize = 0.05;
    o.adaptive = a;
    o.adaptivePasses = 2;
    return o;
}

// The pipeline run whole, with what it reported.
struct CubeRun {
    std::unique_ptr<SolvePipeline> pipeline;
    std::vector<size_t> rowsMadeFor;   // elements of the mesh at each call of the factory
    std::vector<PassRecord> passes;    // as reported after each pass that split
    std::vector<int> iterationsAtPass; // the solver's steps when that pass was reported
    std::vector<std::string> phases;   // progress reports' phases, in order, without repeats
};

CubeRun runCube(SolveMethod method, bool adaptive = true) {
    CubeRun r;
    PipelineOptions o = cubeOptions(method);
    if (!adaptive) o.adaptive.reset();
    r.pipeline = std::make_unique<SolvePipeline>(emittingFloorCube(), o, [&r](const Mesh& m) {
        r.rowsMadeFor.push_back(m.elements.size());
        return std::make_unique<ExactRow>(m);
    });
    r.pipeline->run(
        [&r](const SolverProgress& p) {
            if (r.phases.empty() || r.phases.back() != p.phase) r.phases.push_back(p.phase);
        },
        [&r](const PassRecord& p) {
            r.passes.push_back(p);
            r.iterationsAtPass.push_back(r.pipeline->solver().iterations());
        });
    return r;
}

double largest(const std::vector<Radiosity>& B) {
    double m = 0;
    for (const Radiosity& b : B) m = std::max({m, b.r, b.g, b.b});
    return m;
}

class PipelineMatrix : public ::testing::TestWithParam<SolveMethod> {};

} // namespace

TEST_P(PipelineMatrix, EveryPassRefinesAndGetsRowsForItsMesh) {
    const CubeRun r = runCube(GetParam());
    const PipelineStats& stats = r.pipeline->stats();
    EXPECT_EQ(stats.uniformElements, 24u);
    // Two passes, each splitting elements: the mesh grows, the T-vertices appear
    ASSERT_EQ(r.passes.size(), 2u);
    size_t before = stats.uniformElements;
    for (size_t k = 0; k < r.passes.size(); ++k) {
        EXPECT_EQ(r.passes[k].pass, int(k) + 1);
        EXPECT_GT(r.passes[k].split, 0u);
        // A split makes 4 of 1: 3 more elements per element split
        EXPECT_EQ(r.passes[k].elements, before + 3 * r.passes[k].split);
        before = r.passes[k].elements;
    }
    EXPECT_EQ(r.pipeline->mesh().elements.size(), r.passes.back().elements);
    // Only where neighbours differ: fewer elements than a uniform mesh as fine (x 4 per pass)
    EXPECT_LT(r.passes[1].elements, 16 * stats.uniformElements);
    ASSERT_EQ(stats.passes.size(), 2u);
    EXPECT_EQ(stats.passes[1].elements, r.passes[1].elements);
    // New rows for every mesh, each with one receiver per element of that mesh
    EXPECT_EQ(r.rowsMadeFor, (std::vector<size_t>{24, r.passes[0].elements, r.passes[1].elements}));
    EXPECT_EQ(r.pipeline->rows().receiverCount(), r.pipeline->mesh().elements.size());
    // The matrix is assembled again after each pass, then swept
    const std::string sweep = methodName(GetParam());
    EXPECT_EQ(r.phases,
              (std::vector<std::string>{"matrix", sweep, "matrix", sweep, "matrix", sweep}));
}

TEST_P(PipelineMatrix, TheSolutionContinuesOnTheRefinedMesh) {
    const CubeRun r = runCube(GetParam());
    const Solver& solver = r.pipeline->solver();
    ASSERT_TRUE(solver.converged());
    // One history over every pass, its sweeps numbered on
    const std::vector<StepRecord> h = solver.stepHistory();
    ASSERT_EQ(int(h.size()), solver.iterations());
    for (size_t k = 0; k < h.size(); ++k) EXPECT_EQ(h[k].step, int(k) + 1);
    // Each refined mesh starts from the solution so far (each new element with its parent's
    // radiosity), not from B = E: its first sweep leaves a residual far below the first sweep
    // of all (measured 20 to 30 times below), and it needs fewer sweeps than the first solve.
    ASSERT_EQ(r.iterationsAtPass.size(), 2u);
    const int first = r.iterationsAtPass[0];
    const std::vector<int> ends{r.iterationsAtPass[0], r.iterationsAtPass[1], solver.iterations()};
    for (size_t k = 0; k < 2; ++k) {
        const int start = ends[k];
        ASSERT_LT(start, ends[k + 1]);
        EXPECT_LT(h[size_t(start)].measure, 0.2 * h[0].measure) << "pass " << k + 1;
        EXPECT_LT(ends[k + 1] - start, first) << "pass " << k + 1;
    }
}

TEST_P(PipelineMatrix, ConservesEnergyAndApproachesTheTrueFaceMeans) {
    const CubeRun r = runCube(GetParam());
    const Solver& solver = r.pipeline->solver();
    // Closed box: absorbed = emitted (1 W per band). The residual (1e-7) accounts for nothing;
    // what is left is the rows' want of reciprocity between unequal elements: 3e-4 measured
    // with 3 x 3 points per shooter (1.4e-3 with the centre alone, which this bound refuses).
    const EnergyBalance e = solver.energy();
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(e.absorbed[c], e.emitted[c], 1e-3 * e.emitted[c]);
    // Refinement lets the radiosity vary across each face: the face means move towards the true
    // ones from the coarse solution (measured: floor -0.50% -> -0.15%, ceiling +1.9% -> +0.8%,
    // walls within the true range), and stay within about twice those errors.
    const CubeRun coarse = runCube(GetParam(), false);
    const std::vector<Rgb> refined = surfaceMeans(r.pipeline->mesh(), solver.radiosity());
    const std::vector<Rgb> start =
        surfaceMeans(coarse.pipeline->mesh(), coarse.pipeline->solver().radiosity());
    EXPECT_LT(std::abs(refined[floorFace].r - trueFloor), std::abs(start[floorFace].r - trueFloor));
    EXPECT_LT(std::abs(refined[ceilingFace].r - trueCeiling),
              std::abs(start[ceilingFace].r - trueCeiling));
    EXPECT_NEAR(refined[floorFace].r, trueFloor, 0.005 * trueFloor);
    EXPECT_NEAR(refined[ceilingFace].r, trueCeiling, 0.015 * trueCeiling);
    for (size_t f = 2; f < 6; ++f)
        EXPECT_NEAR(refined[f].r, trueWall, 0.005 * trueWall) << "wall " << f;
}

INSTANTIATE_TEST_SUITE_P(GaussSeidelAndJacobi, PipelineMatrix,
                         ::testing::Values(SolveMethod::gaussSeidel, SolveMethod::jacobi),
                         [](const auto& param) {
                             return param.param == SolveMethod::gaussSeidel ? "GaussSeidel"
                                                                            : "Jacobi";
                         });

TEST(Pipeline, GaussSeidelAndJacobiRefineAlikeAndAgree) {
    // Both solve the same systems to a relative residual of 1e-7, so they differ by at most
    // 1e-7 / (1 - rho) = 2e-7 of the largest radiosity: they split the same elements, and agree.
    const CubeRun gs = runCube(SolveMethod::gaussSeidel), jacobi = runCube(SolveMethod::jacobi);
    const Mesh& mesh = gs.pipeline->mesh();
    ASSERT_EQ(mesh.elements.size(), jacobi.pipeline->mesh().elements.size());
    const std::vector<Radiosity>& a = gs.pipeline->solver().radiosity();
    const std::vector<Radiosity>& b = jacobi.pipeline->solver().radiosity();
    const double tolerance = 1e-6 * largest(a);
    for (size_t i = 0; i < mesh.elements.size(); ++i) {
        EXPECT_EQ(mesh.elements[i].centre, jacobi.pipeline->mesh().elements[i].centre);
        EXPECT_NEAR(a[i].r, b[i].r, tolerance) << "element " << i;
    }
    // Gauss-Seidel needs fewer sweeps, pass after pass
    EXPECT_LT(gs.pipeline->solver().iterations(), jacobi.pipeline->solver().iterations());
}

TEST(Pipeline, ProgressiveAndFullMatrixAgreeAfterSubdivision) {
    const CubeRun gs = runCube(SolveMethod::gaussSeidel);
    const CubeRun progressive = runCube(SolveMethod::progressive);
    const Solver& solver = progressive.pipeline->solver();
    ASSERT_TRUE(solver.converged());
    ASSERT_EQ(progressive.passes.size(), 2u);
    EXPECT_EQ(progressive.phases,
              (std::vector<std::string>{"progressive", "regather", "progressive", "regather",
                                        "progressive"}));
    // Emitted = absorbed + unshot, the unshot below 1e-5 of the emitted
    const EnergyBalance e = solver.energy();
    EXPECT_NEAR(e.absorbed.r + e.unshot.r, e.emitted.r, 1e-3 * e.emitted.r);
    EXPECT_LT(e.unshot.r, 1e-5 * e.emitted.r);
    // The face means agree within 2%. What separates them is not the solvers: progressive
    // shoots from its 24 patches, never split, so the refined elements gather the patches' mean
    // radiosity, while the matrix has every refined element shoot (measured: 1.1% apart on the
    // ceiling, 0.4% elsewhere).
    const std::vector<Rgb> a = surfaceMeans(gs.pipeline->mesh(), gs.pipeline->solver().radiosity());
    const std::vector<Rgb> b = surfaceMeans(progressive.pipeline->mesh(), solver.radiosity());
    for (size_t f = 0; f < 6; ++f)
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(b[f][c], a[f][c], 0.02 * a[f][c]) << "face " << f;
}

TEST(Pipeline, AStageAtATimeIsTheWholeRun) {
    // What a demo does (start, a few steps, solve, one pass at a time) gives what run() gives.
    const CubeRun whole = runCube(SolveMethod::progressive);
    const PipelineOptions o = cubeOptions(SolveMethod::progressive);
    SolvePipeline p(emittingFloorCube(), o,
                    [](const Mesh& m) { return std::make_unique<ExactRow>(m); });
    EXPECT_FALSE(p.started());
    p.start();
    EXPECT_EQ(p.solver().iterations(), 0);
    EXPECT_EQ(p.step(5), 5);
    EXPECT_EQ(p.solver().iterations(), 5);
    p.solveFor(60); // a minute at most: stops when converged
    EXPECT_TRUE(p.solver().converged());
    EXPECT_EQ(p.solveFor(60), 0);
    for (int pass = 0; pass < o.adaptivePasses; ++pass) p.adaptivePass(*o.adaptive);
    ASSERT_EQ(p.mesh().elements.size(), whole.pipeline->mesh().elements.size());
    EXPECT_EQ(p.solver().iterations(), whole.pipeline->solver().iterations());
    EXPECT_EQ(p.solver().radiosity(), whole.pipeline->solver().radiosity());
}

TEST(Pipeline, AnAdaptivePassInSlicesIsTheWholePass) {
    // A window runs a pass a slice per frame (beginAdaptivePass, continueAdaptivePass): the same
    // arithmetic in the same order as adaptivePass, so the same mesh and the same radiosities,
    // bit for bit.
    const CubeRun whole = runCube(SolveMethod::progressive);
    const PipelineOptions o = cubeOptions(SolveMethod::progressive);
    SolvePipeline p(emittingFloorCube(), o,
                    [](const Mesh& m) { return std::make_unique<ExactRow>(m); });
    p.start();
    p.solve();
    for (int pass = 0; pass < o.adaptivePasses; ++pass) {
        const PassRecord record = p.beginAdaptivePass(*o.adaptive);
        ASSERT_GT(record.split, 0u);
        EXPECT_TRUE(p.adaptivePassRunning());
        EXPECT_EQ(p.adaptivePassRowsDone(), 0u);
        int slices = 0;
        while (!p.continueAdaptivePass(0)) { // no time at all: a few rows, or one shot, a call
            ASSERT_LE(p.adaptivePassRowsDone(), p.adaptivePassRows());
            ASSERT_LT(++slices, 100000);
        }
        EXPECT_GT(slices, 1); // it did come back between slices
        EXPECT_FALSE(p.adaptivePassRunning());
    }
    ASSERT_EQ(p.mesh().elements.size(), whole.pipeline->mesh().elements.size());
    EXPECT_EQ(p.solver().iterations(), whole.pipeline->solver().iterations());
    EXPECT_EQ(p.solver().radiosity(), whole.pipeline->solver().radiosity());
}

TEST(Pipeline, AStoppedPassKeepsTheParentsRadiosity) {
    // Esc during a pass: the new elements not yet gathered keep what they inherited (their
    // parent's B), the solution stays finite and the pass ends.
    const PipelineOptions o = cubeOptions(SolveMethod::progressive);
    SolvePipeline p(emittingFloorCube(), o,
                    [](const Mesh& m) { return std::make_unique<ExactRow>(m); });
    p.start();
    p.solve();
    const std::vector<Radiosity> before = p.solver().radiosity();
    ASSERT_GT(p.beginAdaptivePass(*o.adaptive).split, 0u);
    // The inherited values, before any row: every element has its parent's B.
    const std::vector<Radiosity> inherited = p.solver().radiosity();
    p.stopAdaptivePass();
    EXPECT_EQ(p.solver().refineRowsLeft(), 0u);
    while (!p.continueAdaptivePass(60)) {
    }
    EXPECT_FALSE(p.adaptivePassRunning());
    for (size_t e = 0; e < before.size(); ++e) // kept indices: the parent's value or itself
        EXPECT_EQ(inherited[e], before[e]) << e;
    for (const Radiosity& b : p.solver().radiosity()) EXPECT_TRUE(std::isfinite(b.r) && b.r >= 0);
}

TEST(Pipeline, RefusesAFullMatrixTooLargeBeforeAnyRow) {
    PipelineOptions o = cubeOptions(SolveMethod::gaussSeidel);
    o.mesh = {0, 0.25};          // 96 elements: 96² x 4 = 36 864 bytes
    o.system.memoryLimit = 1000; // bytes
    int rowsMade = 0;
    EXPECT_THROW(SolvePipeline(emittingFloorCube(), o,
                               [&](const Mesh& m) {
                                   ++rowsMade;
                                   return std::make_unique<ExactRow>(m);
                               }),
                 InputError);
    EXPECT_EQ(rowsMade, 0);
    // Progressive refinement stores no matrix: the same limit does not stop it
    o.method = SolveMethod::progressive;
    SolvePipeline p(emittingFloorCube(), o,
                    [](const Mesh& m) { return std::make_unique<ExactRow>(m); });
    EXPECT_EQ(p.mesh().elements.size(), 96u);
}
