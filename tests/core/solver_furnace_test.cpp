// White furnace (docs/ANALYTIC.md §3.1): in a closed enclosure every row of F sums to 1, so
// uniform rho and E give B = E / (1 - rho) everywhere, and E_i = 1 - rho_i gives B = 1
// everywhere, for any mesh. Checked for every solver. The rows come from Lambert's exact formula
// (test_rows.h), whose row sums in a closed convex box are 1 to rounding, so what is left is the
// solvers' own error.
#include "test_rows.h"

#include "core/scene/builtin_scenes.h"
#include "core/solvers/gauss_seidel.h"
#include "core/solvers/jacobi.h"
#include "core/solvers/progressive.h"
#include "core/solvers/radiosity_system.h"

#include <gtest/gtest.h>

using namespace rad;
using namespace radtest;

namespace {

enum class Method { GaussSeidel, Jacobi, Progressive };

std::vector<Radiosity> solveWith(Method method, const Mesh& mesh) {
    ExactRow rows(mesh);
    if (method == Method::Progressive) {
        // Unshot fraction f left: B falls short by at most rho f of the total (here 0.5 x 1e-4).
        // A shooter's row from its centre alone is not reciprocal (sum_p F_pj A_p / A_j != 1
        // for a receiver j near the cube's edges: up to 6% low with patches of 0.5), so the
        // shooter is sampled at 8 x 8 points, which brings that error under 0.1% (4 x 4 leaves
        // 0.8%); the furnace then measures the solver, not the point approximation.
        ProgressiveOptions o;
        o.stopFraction = 1e-4;
        o.samples = 8;
        ProgressiveSolver solver(mesh, rows, o);
        solver.solve();
        EXPECT_TRUE(solver.converged());
        return solver.radiosity();
    }
    RadiositySystem system(mesh, rows);
    IterativeOptions o;
    o.tolerance = 1e-7;
    if (method == Method::GaussSeidel) {
        GaussSeidel gs(system, o);
        gs.solve();
        EXPECT_TRUE(gs.converged());
        return gs.radiosity();
    }
    Jacobi jacobi(system, o);
    jacobi.solve();
    EXPECT_TRUE(jacobi.converged());
    return jacobi.radiosity();
}

class Furnace : public ::testing::TestWithParam<Method> {};

} // namespace

TEST_P(Furnace, UniformRhoAndEmissionGiveEOverOneMinusRho) {
    // Patches of 0.5 and elements of 0.25: 96 elements, 24 patches.
    Mesh mesh = meshScene(furnaceCube(), {0.5, 0.25});
    auto B = solveWith(GetParam(), mesh);
    const double expected = 1.0 / (1 - 0.5); // E = 1, rho = 0.5
    for (size_t i = 0; i < B.size(); ++i)
        for (int c = 0; c < 3; ++c)
            EXPECT_NEAR(B[i][c], expected, 0.005 * expected) << "element " << i;
}

TEST_P(Furnace, EmissionOneMinusRhoGivesOneEverywhere) {
    // Non-uniform rho per face (docs/ANALYTIC.md §3.1's normalised furnace), per band too.
    Scene s;
    s.name = "normalised-furnace";
    const double rhos[6] = {0.1, 0.3, 0.5, 0.7, 0.9, 0.95};
    const char* names[6] = {"floor", "ceiling", "x0", "x1", "z0", "z1"};
    const std::vector<point3> loops[6] = {
        {{0, 0, 0}, {0, 0, 1}, {1, 0, 1}, {1, 0, 0}}, {{0, 1, 0}, {1, 1, 0}, {1, 1, 1}, {0, 1, 1}},
        {{0, 0, 0}, {0, 1, 0}, {0, 1, 1}, {0, 0, 1}}, {{1, 0, 0}, {1, 0, 1}, {1, 1, 1}, {1, 1, 0}},
        {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}, {{0, 0, 1}, {0, 1, 1}, {1, 1, 1}, {1, 0, 1}}};
    for (int f = 0; f < 6; ++f) {
        Rgb rho{rhos[f], rhos[(f + 2) % 6], rhos[(f + 4) % 6]};
        int m = s.addMaterial({names[f], rho, Rgb(1.0) - rho});
        s.addSurface(names[f], m, {loops[f]});
    }
    Mesh mesh = meshScene(s, {0.5, 0.25});
    auto B = solveWith(GetParam(), mesh);
    // rho up to 0.95 makes convergence slow (the error falls as 0.95^k): the tolerances above
    // leave well under 0.5%.
    for (size_t i = 0; i < B.size(); ++i)
        for (int c = 0; c < 3; ++c)
            EXPECT_NEAR(B[i][c], 1.0, 0.005) << "element " << i << " band " << c;
}

INSTANTIATE_TEST_SUITE_P(EverySolver, Furnace,
                         ::testing::Values(Method::GaussSeidel, Method::Jacobi,
                                           Method::Progressive),
                         [](const auto& p) { // not `info`: the macro's own parameter
                             return std::string(p.param == Method::GaussSeidel ? "GaussSeidel"
                                                : p.param == Method::Jacobi    ? "Jacobi"
                                                                               : "Progressive");
                         });
