#include "core/solvers/pipeline.h"

#include "core/base/stopwatch.h"
#include "core/solvers/matrix_solver.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace rad {

const char* methodName(SolveMethod method) {
    return method == SolveMethod::progressive   ? "progressive"
           : method == SolveMethod::gaussSeidel ? "gauss-seidel"
                                                : "jacobi";
}

SolvePipeline::SolvePipeline(const Scene& scene, const PipelineOptions& options, RowsFactory rows)
    : options_(options), makeRows_(std::move(rows)) {
    // Mesh: patches shoot, elements receive
    const Stopwatch clock;
    mesh_ = meshScene(scene, options_.mesh);
    if (options_.contactCuts) stats_.contacts = cutAlongContacts(scene, mesh_);
    stats_.meshSeconds = clock.seconds();
    stats_.uniformElements = mesh_.elements.size();
    // A full matrix is refused before any of it is computed
    if (options_.method != SolveMethod::progressive)
        checkMatrixMemory(mesh_.elements.size(), options_.system);
    // Adaptive subdivision: its worst case up front, and its cap
    if (options_.adaptive) {
        double worst = double(mesh_.elements.size());
        for (int pass = 0; pass < options_.adaptivePasses; ++pass) worst *= 4;
        size_t cap = std::min<size_t>(options_.adaptive->maxElements,
                                      size_t(std::min(options_.mesh.maxElements, 1e18)));
        if (options_.method != SolveMethod::progressive) {
            // The largest n with n² floats within the limit
            size_t fit = size_t(std::sqrt(double(options_.system.memoryLimit) / sizeof(float)));
            while (fit > 0 && matrixBytes(fit) > options_.system.memoryLimit) --fit;
            while (matrixBytes(fit + 1) <= options_.system.memoryLimit) ++fit;
            cap = std::min(cap, fit);
        }
        options_.adaptive->maxElements = cap;
        stats_.adaptiveWorstCase = worst;
        stats_.adaptiveCap = cap;
    }
}

Solver& SolvePipeline::start(const ProgressCallback& progress) {
    const Stopwatch clock;
    rows_ = makeRows_(mesh_);
    if (options_.method == SolveMethod::progressive) {
        solver_ = std::make_unique<ProgressiveSolver>(mesh_, *rows_, options_.progressive);
        return *solver_;
    }
    // The full matrix, row by row
    const Sweep sweep =
        options_.method == SolveMethod::gaussSeidel ? Sweep::gaussSeidel : Sweep::jacobi;
    solver_ = std::make_unique<MatrixSolver>(mesh_, *rows_, sweep, options_.system,
                                             options_.iterative, progress);
    stats_.matrixSeconds += clock.seconds();
    return *solver_;
}

int SolvePipeline::solve(const ProgressCallback& progress) {
    const Stopwatch clock;
    const int done = solver_->solve(progress);
    stats_.solveSeconds += clock.seconds();
    return done;
}

int SolvePipeline::step(int count) {
    const Stopwatch clock;
    int done = 0;
    while (done < count && solver_->step()) ++done;
    stats_.solveSeconds += clock.seconds();
    return done;
}

int SolvePipeline::solveFor(double seconds) {
    const Stopwatch clock;
    int done = 0;
    while (!solver_->converged() && clock.seconds() < seconds && solver_->step()) ++done;
    stats_.solveSeconds += clock.seconds();
    return done;
}

PassRecord SolvePipeline::adaptivePass(const AdaptiveOptions& adaptive,
                                       const ProgressCallback& progress,
                                       const PassCallback& passDone) {
    // Split the neighbours whose radiosities differ by more than the threshold
    Stopwatch clock;
    const Refinement refinement = subdivide(mesh_, solver_->radiosity(), adaptive);
    stats_.adaptiveSeconds += clock.seconds();
    const PassRecord record{++passesTried_, refinement.split, mesh_.elements.size()};
    if (refinement.split == 0) return record;
    stats_.passes.push_back(record);
    if (passDone) passDone(record);
    // Continue the solution on the refined mesh: the progressive solver regathers the new
    // elements, a full-matrix one assembles the new system and starts from the inherited B
    clock = Stopwatch();
    std::unique_ptr<FormFactorRow> rows = makeRows_(mesh_);
    solver_->refine(refinement, *rows, progress);
    rows_ = std::move(rows);
    (options_.method == SolveMethod::progressive ? stats_.adaptiveSeconds : stats_.matrixSeconds) +=
        clock.seconds();
    solve(progress);
    return record;
}

PassRecord SolvePipeline::beginAdaptivePass(const AdaptiveOptions& adaptive,
                                            const std::vector<Radiosity>* values) {
    Stopwatch clock;
    const Refinement refinement =
        subdivide(mesh_, values ? *values : solver_->radiosity(), adaptive);
    const PassRecord record{++passesTried_, refinement.split, mesh_.elements.size()};
    if (refinement.split > 0) {
        stats_.passes.push_back(record);
        std::unique_ptr<FormFactorRow> rows = makeRows_(mesh_);
        solver_->beginRefine(refinement, *rows);
        rows_ = std::move(rows);
        passRunning_ = true;
        passRows_ = refinement.changed.size();
    }
    stats_.adaptiveSeconds += clock.seconds();
    return record;
}

bool SolvePipeline::continueAdaptivePass(double seconds) {
    // Every call does some work (a few rows, or one shot), however short `seconds`
    if (!passRunning_) return true;
    const Stopwatch clock;
    if (solver_->refineRowsLeft() > 0) {
        while (solver_->refineStep(4) > 0 && clock.seconds() < seconds) {
        }
        stats_.adaptiveSeconds += clock.seconds();
        if (solver_->refineRowsLeft() > 0) return false;
    }
    const Stopwatch solving;
    bool more = true, first = true;
    while (more && !solver_->converged() && (first || clock.seconds() < seconds))
        more = solver_->step(), first = false;
    stats_.solveSeconds += solving.seconds();
    if (more && !solver_->converged()) return false;
    passRunning_ = false;
    return true;
}

void SolvePipeline::stopAdaptivePass() {
    solver_->stopRefine();
}

void SolvePipeline::run(const ProgressCallback& progress, const PassCallback& passDone) {
    start(progress);
    solve(progress);
    for (int pass = 0; options_.adaptive && pass < options_.adaptivePasses; ++pass)
        if (adaptivePass(*options_.adaptive, progress, passDone).split == 0) break;
}

} // namespace rad
