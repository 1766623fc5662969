#include "core/solvers/matrix_solver.h"

#include "core/solvers/gauss_seidel.h"
#include "core/solvers/jacobi.h"

#include <utility>

namespace rad {

MatrixSolver::MatrixSolver(const Mesh& mesh, FormFactorRow& rows, Sweep sweep,
                           const SystemOptions& system, const IterativeOptions& iterative,
                           const ProgressCallback& progress)
    : mesh_(mesh), sweep_(sweep), systemOptions_(system), iterativeOptions_(iterative) {
    assemble(rows, progress);
}

void MatrixSolver::assemble(FormFactorRow& rows, const ProgressCallback& progress) {
    system_ = std::make_unique<RadiositySystem>(mesh_, rows, systemOptions_, progress);
    if (sweep_ == Sweep::gaussSeidel)
        sweeps_ = std::make_unique<GaussSeidel>(*system_, iterativeOptions_);
    else
        sweeps_ = std::make_unique<Jacobi>(*system_, iterativeOptions_);
}

const char* MatrixSolver::method() const {
    return sweep_ == Sweep::gaussSeidel ? "gauss-seidel" : "jacobi";
}

bool MatrixSolver::step() {
    sweeps_->sweep();
    return true;
}

int MatrixSolver::solve(const ProgressCallback& progress) {
    return sweeps_->solve(progress);
}

std::vector<StepRecord> MatrixSolver::stepHistory() const {
    std::vector<StepRecord> out = history_;
    for (const IterationRecord& h : sweeps_->history())
        out.push_back({earlier_ + h.iteration, -1, h.residual});
    return out;
}

void MatrixSolver::refine(const Refinement& refinement, FormFactorRow& rows,
                          const ProgressCallback& progress) {
    checkMatrixMemory(mesh_.elements.size(), systemOptions_); // before anything is given up
    // Keep the history and the solution so far, inherited by the new elements
    history_ = stepHistory();
    earlier_ = iterations();
    std::vector<Radiosity> start = inheritRadiosity(sweeps_->radiosity(), refinement);
    // One matrix at a time: the old one goes before the new one is assembled
    sweeps_.reset();
    system_.reset();
    assemble(rows, progress);
    sweeps_->restart(std::move(start));
}

} // namespace rad
