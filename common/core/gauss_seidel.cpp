#include "core/gauss_seidel.h"

namespace rad {

GaussSeidel::GaussSeidel(const RadiositySystem& system, IterativeOptions options)
    : system_(system), options_(options) {
    restart(system.emission());
}

void GaussSeidel::restart(std::vector<Radiosity> start) {
    B_ = std::move(start);
    residual_ = system_.relativeResidual(B_);
}

double GaussSeidel::sweep() {
    // Each element gathers from all others, the ones before it already updated this sweep
    for (size_t i = 0; i < system_.size(); ++i)
        B_[i] = system_.emission(i) + system_.rho(i) * system_.gather(i, B_);
    residual_ = system_.relativeResidual(B_);
    history_.push_back({int(history_.size()) + 1, residual_});
    return residual_;
}

int GaussSeidel::solve(const ProgressCallback& progress) {
    int done = 0;
    while (!converged() && iterations() < options_.maxIterations) {
        sweep();
        ++done;
        if (progress)
            progress(
                {"gauss-seidel", size_t(iterations()), size_t(options_.maxIterations), residual_});
    }
    return done;
}

} // namespace rad
