// The closed unit cube with one emitting face (docs/ANALYTIC.md §5): floor E = 1, rho = 0.5
// everywhere.
#include "test_rows.h"

#include "core/mesh/surface_means.h"
#include "core/scene/builtin_scenes.h"
#include "core/solvers/gauss_seidel.h"
#include "core/solvers/jacobi.h"
#include "core/solvers/progressive.h"
#include "core/solvers/radiosity_system.h"

#include <gtest/gtest.h>

using namespace rad;
using namespace radtest;

namespace {
// Faces in the built-in order: floor (emitter), ceiling (opposite), four walls.
constexpr int floorFace = 0, ceilingFace = 1;

void expectFaces(const std::vector<Rgb>& means, double emitter, double opposite, double side,
                 double relTol) {
    EXPECT_NEAR(means[floorFace].r, emitter, relTol * emitter);
    EXPECT_NEAR(means[ceilingFace].r, opposite, relTol * opposite);
    for (int f = 2; f < 6; ++f)
        EXPECT_NEAR(means[size_t(f)].r, side, relTol * side) << "wall " << f;
}
} // namespace

TEST(SolverCube, FinelySampledRowsApproachTheExactFaceToFaceValues) {
    // One element per face, each row averaged over 16 x 16 points of the face: the factors tend
    // to the exact face-to-face ones (C-11, C-14), and the solution to the table's row 1.
    // (At 16 x 16 the midpoint rule leaves 3e-4 on F_opp; the claim is 1%.)
    Mesh mesh = meshScene(emittingFloorCube(), {0, 0});
    ExactRow rows(mesh);
    SystemOptions so;
    so.samples = 16;
    RadiositySystem system(mesh, rows, so);
    EXPECT_NEAR(system.formFactor(0, 1), opposedUnitSquares(), 0.01 * opposedUnitSquares());
    GaussSeidel gs(system, {1e-10, 200});
    gs.solve();
    ASSERT_TRUE(gs.converged());
    expectFaces(surfaceMeans(mesh, gs.radiosity()), 1.09090910, 0.18174583, 0.18183627, 0.01);
}

TEST(SolverCube, FineMeshKeepsTheUniformRhoEnergyIdentity) {
    // A fine mesh lets radiosity vary across each face, which the one-value-per-face rows 1 and 2
    // of the table do not (walls are brighter near the emitter, the ceiling sees their dim upper
    // parts), so its face means tend to row 3 instead (tests/gl/cornell_reference_test.cpp checks
    // that). What holds for any mesh (docs/ANALYTIC.md §3.1, uniform rho, closed):
    // sum A_i B_i = sum A_i E_i / (1 - rho) = 2. Centre-point rows are not exactly
    // reciprocal, which this identity needs: 0.5% allowed.
    Mesh mesh = meshScene(emittingFloorCube(), {0, 0.125});
    ExactRow rows(mesh);
    SystemOptions so;
    so.samples = 2;
    RadiositySystem system(mesh, rows, so);
    GaussSeidel gs(system, {1e-9, 200});
    gs.solve();
    ASSERT_TRUE(gs.converged());
    double sum = 0;
    for (size_t i = 0; i < mesh.elements.size(); ++i)
        sum += mesh.elements[i].area * gs.radiosity()[i].r;
    EXPECT_NEAR(sum, 2.0, 0.005 * 2.0);
}

TEST(SolverCube, OnePatchPerFaceReproducesTheCentrePointHemicubeValues) {
    // One element per face, its row from the face centre: F_opp = 4 B3(0.5, 0.5, 1) exactly, F_adj
    // = (1 - F_opp) / 4 (Lambert's formula is exact at a point). Converged to 1e-10, so the match
    // is to the table's 8 digits.
    Mesh mesh = meshScene(emittingFloorCube(), {0, 0});
    ASSERT_EQ(mesh.elements.size(), 6u);
    ExactRow rows(mesh);
    RadiositySystem system(mesh, rows);
    EXPECT_NEAR(system.formFactor(0, 1), 0.2394564705, 3e-8); // stored as float
    GaussSeidel gs(system, {1e-10, 200});
    gs.solve();
    ASSERT_TRUE(gs.converged());
    auto B = gs.radiosity();
    EXPECT_NEAR(B[0].r, 1.09127810, 2e-8);
    EXPECT_NEAR(B[1].r, 0.19820425, 2e-8);
    for (size_t f = 2; f < 6; ++f) EXPECT_NEAR(B[f].r, 0.17762941, 2e-8);

    // Progressive refinement, one patch per face, shoots from the same centres: by the cube's
    // symmetry F_pj A_p / A_j = F_jp, so the same values up to what it leaves unshot (1e-9).
    ProgressiveOptions po;
    po.stopFraction = 1e-9;
    ProgressiveSolver prog(mesh, rows, po);
    prog.solve();
    EXPECT_NEAR(prog.radiosity()[0].r, 1.09127810, 1e-6);
    EXPECT_NEAR(prog.radiosity()[1].r, 0.19820425, 1e-6);
    for (size_t f = 2; f < 6; ++f) EXPECT_NEAR(prog.radiosity()[f].r, 0.17762941, 1e-6);
}

TEST(SolverCube, JacobiAndGaussSeidelIteratesMatchTheTable) {
    // Exact face-to-face factors (C-11, C-14), start B = E, faces in the table's order.
    Mesh mesh = meshScene(emittingFloorCube(), {0, 0});
    CubeFaceRow rows(mesh);
    RadiositySystem system(mesh, rows);
    // Float storage of F: 6e-8 relative, so 1e-7 absolute on values near 1.
    const double tol = 1e-7;

    Jacobi jacobi(system);
    jacobi.sweep();
    auto B = jacobi.radiosity();
    EXPECT_NEAR(B[0].r, 1.0, tol);
    EXPECT_NEAR(B[1].r, 0.09991245, tol);
    for (size_t f = 2; f < 6; ++f) EXPECT_NEAR(B[f].r, 0.10002189, tol);
    jacobi.sweep();
    B = jacobi.radiosity();
    EXPECT_NEAR(B[0].r, 1.05000001, tol);
    EXPECT_NEAR(B[1].r, 0.13992996, tol);
    for (size_t f = 2; f < 6; ++f) EXPECT_NEAR(B[f].r, 0.14001751, tol);

    GaussSeidel gs(system);
    gs.sweep();
    B = gs.radiosity();
    const double sweep1[6] = {1, 0.09991245, 0.11001532, 0.12100722, 0.13312263, 0.14642324};
    for (size_t f = 0; f < 6; ++f) EXPECT_NEAR(B[f].r, sweep1[f], tol) << "face " << f;

    // And converged: row 1 of the table.
    GaussSeidel converged(system, {1e-11, 500});
    converged.solve();
    expectFaces(surfaceMeans(mesh, converged.radiosity()), 1.09090910, 0.18174583, 0.18183627,
                1e-6);
}

TEST(SolverCube, FormFactorChecksSeeClosureSelfAndReciprocity) {
    // The closed unit cube, one element per face, rows averaged over 16 x 16 points: every row
    // sums to 1 (closed; the midpoint rule leaves under 1e-3, measured above on F_opp: 3e-4),
    // F_ii = 0 exactly (a face never sees itself: the exact row skips it), and A_i F_ij = A_j F_ji
    // holds to the same sampling error (equal areas, so the gap is |F_ij - F_ji| / F, < 1%).
    Mesh mesh = meshScene(emittingFloorCube(), {0, 0});
    ExactRow rows(mesh);
    SystemOptions so;
    so.samples = 16;
    RadiositySystem system(mesh, rows, so);
    const FormFactorChecks c = checkFormFactors(system);
    EXPECT_NEAR(c.meanRowSum, 1.0, 2e-3);
    EXPECT_EQ(c.largestSelf, 0.0);
    EXPECT_LT(c.medianReciprocity, 0.01);
}
