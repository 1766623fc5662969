#include "core/jacobi.h"

namespace rad {

Jacobi::Jacobi(const RadiositySystem& system, IterativeOptions options)
    : system_(system), options_(options) {
    restart(system.emission());
}

void Jacobi::restart(std::vector<Radiosity> start) {
    B_ = std::move(start);
    residual_ = system_.relativeResidual(B_);
}

double Jacobi::sweep() {
    // Every element gathers from the previous values only
    std::vector<Radiosity> next(B_.size());
    for (size_t i = 0; i < system_.size(); ++i)
        next[i] = system_.emission(i) + system_.rho(i) * system_.gather(i, B_);
    B_ = std::move(next);
    residual_ = system_.relativeResidual(B_);
    history_.push_back({int(history_.size()) + 1, residual_});
    return residual_;
}

int Jacobi::solve(const ProgressCallback& progress) {
    int done = 0;
    while (!converged() && iterations() < options_.maxIterations) {
        sweep();
        ++done;
        if (progress)
            progress({"jacobi", size_t(iterations()), size_t(options_.maxIterations), residual_});
    }
    return done;
}

} // namespace rad
