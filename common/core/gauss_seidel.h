// Gauss-Seidel on the full system (course step 7): sweep the elements in order, each taking
//   B_i = E_i + rho_i sum_j F_ij B_j
// with the newest values of the others (those already updated in this sweep), per colour band.
// It needs fewer sweeps than Jacobi for the same residual.
#pragma once

#include "core/radiosity_system.h"

namespace rad {

class GaussSeidel {
  public:
    // Starts from B = E.
    explicit GaussSeidel(const RadiositySystem& system, IterativeOptions options = {});

    void restart(std::vector<Radiosity> start); // a new starting B (e.g. after refinement)
    double sweep();                             // one sweep; returns the residual after it
    bool converged() const { return residual_ < options_.tolerance; }
    // Sweeps until converged or maxIterations; returns the number of sweeps done by this call.
    int solve(const ProgressCallback& progress = {});

    const std::vector<Radiosity>& radiosity() const { return B_; }
    double residual() const { return residual_; }
    int iterations() const { return int(history_.size()); }
    const std::vector<IterationRecord>& history() const { return history_; }
    const IterativeOptions& options() const { return options_; }

  private:
    const RadiositySystem& system_;
    IterativeOptions options_;
    std::vector<Radiosity> B_;
    double residual_;
    std::vector<IterationRecord> history_;
};

} // namespace rad
