// The solve pipeline (course steps 7 to 10 in order): mesh the scene into patches and elements,
// solve (progressive refinement, or the full matrix swept by Gauss-Seidel or Jacobi), then, when
// asked, subdivide where neighbouring elements differ and continue the solution on the refined
// mesh, a few passes:
//     mesh -> solve -> [subdivide -> continue -> solve] x passes
// The form factors come from rows the caller makes for each mesh (core/formfactors/
// formfactor_row.h: the hemicube needs a GL context, which the core never creates). The command
// line runs it whole (run); a demo runs it a stage at a time (start, step, solveFor, adaptivePass).
#pragma once

#include "core/mesh/adaptive.h"
#include "core/mesh/contact_cuts.h"
#include "core/mesh/mesh.h"
#include "core/scene/scene.h"
#include "core/solvers/progressive.h"
#include "core/solvers/radiosity_system.h"
#include "core/solvers/solver.h"

#include <functional>
#include <memory>
#include <optional>
#include <vector>

namespace rad {

enum class SolveMethod { progressive, gaussSeidel, jacobi };
const char* methodName(SolveMethod method); // "progressive", "gauss-seidel", "jacobi"

struct PipelineOptions {
    MeshOptions mesh;                              // patch and element sizes
    SolveMethod method = SolveMethod::progressive; // who solves
    ProgressiveOptions progressive;                // progressive: order, stop, shots, samples
    IterativeOptions iterative;                    // gauss-seidel, jacobi: tolerance, sweeps
    SystemOptions system;                          // gauss-seidel, jacobi: samples, memory
    std::optional<AdaptiveOptions> adaptive;       // run(): subdivide after solving (or not)
    int adaptivePasses = 2;                        // run(): at most this many subdivisions
    bool contactCuts = false; // cut the mesh where surfaces touch (core/mesh/contact_cuts.h)
};

// The form-factor rows for a mesh: one receiver per element (e.g. the hemicube of
// gl/hemicube_renderer.h, or an exact formula in the tests).
using RowsFactory = std::function<std::unique_ptr<FormFactorRow>(const Mesh&)>;

// One subdivision pass: its number (from 1, every pass tried), how many elements it split, the
// elements after it.
struct PassRecord {
    int pass = 0;
    size_t split = 0;
    size_t elements = 0;
};
// Called after a pass split elements, before the solution continues on the refined mesh.
using PassCallback = std::function<void(const PassRecord&)>;

// Seconds per phase of the wall clock, and what subdivision did.
struct PipelineStats {
    double meshSeconds = 0;         // meshing the scene (contact cuts included)
    double matrixSeconds = 0;       // assembling the full matrices (gauss-seidel, jacobi)
    double solveSeconds = 0;        // shots or sweeps
    double adaptiveSeconds = 0;     // subdividing, and the progressive regathering after it
    size_t uniformElements = 0;     // elements of the mesh before any subdivision
    ContactCutStats contacts;       // what the contact cuts did (when asked)
    double adaptiveWorstCase = 0;   // elements if every pass split every element (up front)
    size_t adaptiveCap = 0;         // the most elements subdivision may reach (its maxElements)
    std::vector<PassRecord> passes; // the passes that split elements
};

class SolvePipeline {
  public:
    // Meshes the scene. For the full-matrix methods throws InputError when the matrix would not
    // fit in options.system.memoryLimit, before any form factor is computed. With adaptive
    // subdivision the final size is bounded up front: every pass at most quadruples the mesh,
    // and subdivision stops at options.adaptive->maxElements, lowered to the mesh's element
    // limit and, for the full-matrix methods, to the largest matrix within the memory limit (so
    // no pass is refused after a solve).
    SolvePipeline(const Scene& scene, const PipelineOptions& options, RowsFactory rows);
    SolvePipeline(const SolvePipeline&) = delete; // the solver and the rows hold the mesh
    SolvePipeline& operator=(const SolvePipeline&) = delete;

    // The whole pipeline: start, solve, then up to options.adaptivePasses passes of
    // adaptivePass(*options.adaptive), stopping at the first that splits nothing.
    void run(const ProgressCallback& progress = {}, const PassCallback& passDone = {});

    // A stage at a time. Makes the rows and the solver (assembling the matrix of gauss-seidel or
    // jacobi); nothing is solved yet. Called once, before the stages below.
    Solver& start(const ProgressCallback& progress = {});
    // Steps until converged or at the step limit; returns the steps done.
    int solve(const ProgressCallback& progress = {});
    // `count` steps, fewer when nothing is left to shoot; returns the steps done.
    int step(int count = 1);
    // Steps until converged, nothing is left, or `seconds` of the wall clock have passed (a
    // window solving live between two frames); returns the steps done.
    int solveFor(double seconds);
    // One pass of adaptive subdivision: splits where neighbours differ, then (when it split
    // any) reports it to passDone, makes rows for the refined mesh, continues the solution on
    // it and solves.
    PassRecord adaptivePass(const AdaptiveOptions& adaptive, const ProgressCallback& progress = {},
                            const PassCallback& passDone = {});

    // adaptivePass a slice at a time, for a window that keeps drawing: beginAdaptivePass splits
    // and makes the rows of the refined mesh (when it split nothing, the pass is over);
    // continueAdaptivePass gathers the new elements, then solves, for at most `seconds`, and
    // returns true once the pass is finished; stopAdaptivePass ends it at once (the elements not
    // yet gathered keep their parent's radiosity; the solve still runs at the next continue).
    // Neighbours are compared on their radiosity, or on `values` when given (one per element:
    // the course's other criterion, e.g. each element's form factor to the light).
    PassRecord beginAdaptivePass(const AdaptiveOptions& adaptive,
                                 const std::vector<Radiosity>* values = nullptr);
    bool continueAdaptivePass(double seconds);
    void stopAdaptivePass();
    bool adaptivePassRunning() const { return passRunning_; }
    // The pass begun: its rows (one per new element) gathered so far and in all.
    size_t adaptivePassRowsDone() const { return passRows_ - solver_->refineRowsLeft(); }
    size_t adaptivePassRows() const { return passRows_; }

    const Mesh& mesh() const { return mesh_; }
    bool started() const { return solver_ != nullptr; }
    Solver& solver() { return *solver_; } // after start()
    const Solver& solver() const { return *solver_; }
    const FormFactorRow& rows() const { return *rows_; } // the rows of the current mesh
    const PipelineOptions& options() const { return options_; }
    const PipelineStats& stats() const { return stats_; }

  private:
    PipelineOptions options_;
    RowsFactory makeRows_;
    Mesh mesh_;
    std::unique_ptr<FormFactorRow> rows_;
    std::unique_ptr<Solver> solver_;
    PipelineStats stats_;
    int passesTried_ = 0; // adaptive passes so far, whether they split or not
    bool passRunning_ = false;
    size_t passRows_ = 0;
};

} // namespace rad
