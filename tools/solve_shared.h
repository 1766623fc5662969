// What the solve command's two paths share (tools/cmd_solve.cpp: the mesh and a matrix or
// progressive solver; tools/cmd_solve_hierarchical.cpp: --method hierarchical): the options as
// typed, the progress line, the checked plan, the outputs and the display of a solution.
#pragma once

#include "camera_args.h"
#include "command_support.h"

#include "core/base/stopwatch.h"
#include "core/display/camera.h"
#include "core/io/output_set.h"
#include "core/io/utf8.h"
#include "core/scene/scene.h"
#include "core/solvers/energy_balance.h"
#include "core/solvers/final_gather.h"
#include "core/solvers/pipeline.h"
#include "core/solvers/solver_progress.h"
#include "gl/hemicube_renderer.h"
#include "gl/scene_renderer.h"
#include "shell/common/headless.h"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace rad::solve {

// The options as typed; checked and converted by check().
struct SolveArgs {
    std::string scene;
    std::string method; // empty until chosen: hierarchical, or progressive (chosenMethod)
    std::string order = "largest";
    std::string hemicube; // empty: 64 with the final gather, 128 without
    std::string quality = "normal";
    std::string finalGather = "2";
    std::string contactCuts = firstPass::contactCuts ? "on" : "off";
    std::string patchSize, elementSize; // empty: chosen from the scene's size
    std::string adaptive;               // empty: no adaptive subdivision
    std::string adaptivePasses = "2";
    std::string minElementSize;
    std::string tolerance, maxIterations;
    std::string matrixMemory = "1024";
    std::string samples = "1";
    std::string image, hdr, stats, exportPly;
    std::string size = "512x512";
    ViewArgs view;
    std::string shading = "gouraud";
    std::string exposure;
    std::string epsilon, minArea, clustering = "off"; // --method hierarchical
    std::string oracle = "power";                     // --method hierarchical
    std::string refineDisplay;                        // --method hierarchical; empty: off
    bool quiet = false;
};

// The progress line on stderr: phase, done/total, residual or unshot fraction, elapsed time.
class ProgressLine {
  public:
    ProgressLine(bool quiet, const Stopwatch& clock) : quiet_(quiet), clock_(clock) {}
    void operator()(const SolverProgress& p) {
        if (quiet_) return;
        const double now = clock_.seconds();
        const bool last = p.total > 0 && p.done >= p.total;
        if (!last && now - lastPrint_ < 0.2 && phase_ == p.phase) return;
        lastPrint_ = now;
        if (phase_ != p.phase && !phase_.empty()) std::fputc('\n', stderr);
        phase_ = p.phase;
        const std::string phase = p.phase;
        const char* what = phase == "progressive" || phase == "regather" ? "unshot" : "residual";
        if (phase == "matrix")
            std::fprintf(stderr, "\r%-12s %zu/%zu rows  %.1f s   ", p.phase, p.done, p.total, now);
        else
            std::fprintf(stderr, "\r%-12s %zu/%zu  %s %.3g  %.1f s   ", p.phase, p.done, p.total,
                         what, p.measure, now);
        std::fflush(stderr);
    }
    void note(const std::string& text) {
        if (quiet_) return;
        end();
        std::fprintf(stderr, "%s\n", text.c_str());
    }
    // A problem: printed even when quiet (quiet silences progress, not problems).
    void warn(const std::string& text) {
        end();
        std::fprintf(stderr, "radiosity: warning: %s\n", messageLine(text).c_str());
    }
    void end() {
        if (!quiet_ && !phase_.empty()) std::fputc('\n', stderr);
        phase_.clear();
    }

  private:
    bool quiet_;
    const Stopwatch& clock_;
    std::string phase_;
    double lastPrint_ = -1;
};

// What the run will do, checked.
struct SolvePlan {
    PipelineOptions solve;
    HemicubeSettings hemicube;
    ImageSize size{512, 512};
    Camera camera;
    Shading shading = Shading::gouraud;
    std::optional<double> exposure;
    std::optional<FinalGatherOptions> gather; // radiosity gathered at the display vertices
};

// Every output checked before the work, as one set: all written, or none
struct Outputs {
    OutputSet set;
    std::optional<size_t> image, hdr, stats, ply;
};

// What the camera sees of each surface: its pixels and their mean radiance (for a path tracer).
struct CameraSurfaces {
    std::vector<long> pixels;
    std::vector<Rgb> meanRadiance;
};

// Checks --size, the camera, --shading and --exposure into p.
void checkView(const SolveArgs& a, const Scene& scene, SolvePlan& p);
// Every output asked for, added to out.set (nothing is written before commit()).
void checkOutputs(const SolveArgs& args, Outputs& out);
// The end of the JSON summary: exposure, units, energy balance, per surface means.
void addSolutionTail(nlohmann::json& j, const Scene& scene, const Mesh& mesh,
                     const std::vector<Radiosity>& B, const EnergyBalance& energy, double exposure,
                     const std::optional<CameraSurfaces>& seen);
// The images and the PLY asked for, staged; what the camera saw of each surface.
std::optional<CameraSurfaces> stageDisplay(Outputs& out, const SolvePlan& plan, const Scene& scene,
                                           const Mesh& mesh, const std::vector<Radiosity>& B,
                                           const std::vector<Radiosity>& vertexB, double exposure);
// The headless context the hemicube draws in (the images need none).
std::unique_ptr<HeadlessContext> drawingContext();
// --method hierarchical, from the options to the files (tools/cmd_solve_hierarchical.cpp).
void runHierarchical(const SolveArgs& args);

} // namespace rad::solve
