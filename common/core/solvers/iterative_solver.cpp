#include "core/solvers/iterative_solver.h"

#include <utility>

namespace rad {

IterativeSolver::IterativeSolver(const RadiositySystem& system, IterativeOptions options,
                                 std::string name)
    : system_(system), options_(options), name_(std::move(name)) {
    restart(system.emission());
}

void IterativeSolver::restart(std::vector<Radiosity> start) {
    B_ = std::move(start);
    residual_ = system_.relativeResidual(B_);
}

double IterativeSolver::sweep() {
    update(B_);
    residual_ = system_.relativeResidual(B_);
    history_.add({int(history_.steps()) + 1, residual_});
    return residual_;
}

int IterativeSolver::solve(const ProgressCallback& progress) {
    int done = 0;
    while (!converged() && iterations() < options_.maxIterations) {
        sweep();
        ++done;
        if (progress)
            progress(
                {name_.c_str(), size_t(iterations()), size_t(options_.maxIterations), residual_});
    }
    return done;
}

std::vector<vec2> residualCurve(const IterativeSolver* solver, double start) {
    if (!solver) return {};
    std::vector<vec2> points{{0, start}};
    for (const IterationRecord& r : solver->history()) points.push_back({r.iteration, r.residual});
    return points;
}

} // namespace rad
