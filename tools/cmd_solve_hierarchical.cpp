// `radiosity solve --method hierarchical` (core/solvers/hierarchical.h): no mesh up front and no
// hemicube; the leaves of the trees are the elements written out, through the same display,
// final gather and files as the other methods.
#include "command_support.h"
#include "solve_shared.h"

#include "core/base/error.h"
#include "core/geometry/ray_caster.h"
#include "core/io/text_parse.h"
#include "core/mesh/adaptive.h"
#include "core/mesh/vertex_radiosity.h"
#include "core/scene/builtin_scenes.h"
#include "core/solvers/hierarchical.h"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <optional>

namespace rad::solve {

namespace {

// --method hierarchical: its own options, checked.
HierarchicalOptions checkHierarchical(const SolveArgs& args) {
    HierarchicalOptions ho;
    if (args.oracle == "form-factor")
        ho.oracle = HierarchicalOracle::formFactor;
    else if (args.oracle != "power")
        throw InputError("--oracle: expected power or form-factor, got '" + args.oracle + "'");
    // Power: finer than the library's 2e-4; with the contact cuts and the final gather, every
    // surface of the Cornell box within 1% of the path tracer in about 0.3 s (docs/BENCHMARKS.md)
    ho.epsilon = ho.oracle == HierarchicalOracle::formFactor ? 0.05 : 1e-4;
    if (!args.epsilon.empty())
        ho.epsilon = fractionOption(args.epsilon, "--epsilon",
                                    ho.oracle == HierarchicalOracle::formFactor
                                        ? "a form factor in (0, 1)"
                                        : "a fraction of the emitted power in (0, 1)");
    if (!args.minArea.empty())
        ho.minArea =
            fractionOption(args.minArea, "--min-area", "a fraction of the scene's area in (0, 1)");
    ho.clustering = onOffOption(args.clustering, "--clustering");
    if (!args.tolerance.empty())
        ho.tolerance = fractionOption(args.tolerance, "--tolerance",
                                      "a fraction in (0, 1) (relative change of a sweep)");
    if (!args.maxIterations.empty())
        ho.maxIterations = int(parseInteger(args.maxIterations, "--max-iterations", 1, 100000000));
    ho.contactCuts = onOffOption(args.contactCuts, "--contact-cuts");
    return ho;
}

// The JSON summary of a hierarchical solve: its settings, its links and sweeps, the solution.
nlohmann::json hierarchicalStats(const HierarchicalSolver& solver, const HierarchicalOptions& ho,
                                 const Scene& scene, const Mesh& mesh,
                                 const std::vector<Radiosity>& B, const nlohmann::json& seconds,
                                 double exposure, const std::optional<CameraSurfaces>& seen) {
    const HierarchicalStats& st = solver.stats();
    nlohmann::json j;
    j["scene"] = scene.name;
    j["method"] = "hierarchical";
    j["epsilon"] = ho.epsilon;
    j["oracle"] = ho.oracle == HierarchicalOracle::formFactor ? "form-factor" : "power";
    j["min_area"] = ho.minArea;
    j["clustering"] = ho.clustering;
    j["contact_cuts"] = ho.contactCuts;
    j["elements"] = mesh.elements.size();
    j["leaves"] = st.leaves;
    j["nodes"] = st.nodes;
    j["links"] = st.links;
    j["initial_links"] = st.initialLinks;
    j["cluster_links"] = st.clusterLinks;
    j["t_vertices"] = mesh.hanging.size();
    j["iterations"] = st.iterations;
    j["refinements"] = st.refinements;
    j["residual"] = st.residual;
    j["converged"] = solver.converged();
    j["tolerance"] = ho.tolerance;
    j["history"] = st.history;
    j["ray_kernel"] = RayCaster::kernelName();
    j["seconds"] = seconds;
    addSolutionTail(j, scene, mesh, B, solver.energy(), exposure, seen);
    return j;
}

} // namespace

void runHierarchical(const SolveArgs& args) {
    Stopwatch clock;
    ProgressLine progress(args.quiet, clock);
    Scene scene = loadCommandScene(args.scene);
    scene.validate();
    const HierarchicalOptions ho = checkHierarchical(args);
    std::optional<FinalGatherOptions> gather;
    if (const long passes = parseInteger(args.finalGather, "--final-gather", 0, 16); passes > 0) {
        gather = FinalGatherOptions{};
        gather->passes = int(passes);
    }
    // Step 10's criterion on the gathered picture; leaves no smaller than diagonal/320 split
    std::optional<AdaptiveOptions> refine;
    if (!args.refineDisplay.empty()) {
        if (!gather)
            throw InputError("--refine-display: needs the final gather (--final-gather 1 or more)");
        refine = AdaptiveOptions{};
        refine->threshold = fractionOption(args.refineDisplay, "--refine-display",
                                           "a fraction in (0, 1) (relative difference)");
        refine->minSize = scene.bounds().diagonal() / 320;
    }
    SolvePlan plan;
    checkView(args, scene, plan);
    Outputs out;
    checkOutputs(args, out);
    // The hierarchy draws nothing with GL (Lambert's formula and rays), nor do the images
    // (core/display/traced_display.h): no context, no GL provider loaded

    progress.note("radiosity solve: " + scene.name + ", " + std::to_string(scene.polygonCount()) +
                  " polygons, hierarchical, epsilon " + shortNumber(ho.epsilon) + ", clustering " +
                  args.clustering);
    if (luminance(scene.emittedPower()) <= 0)
        progress.warn("the scene emits no light: every radiosity is 0");
    HierarchicalSolver solver(scene, ho);
    solver.solve([&](const SolverProgress& p) { progress(p); });
    progress.end();
    const HierarchicalStats& st = solver.stats();
    Mesh mesh = solver.leafMesh();
    std::vector<Radiosity> B = solver.leafRadiosity();
    const double exposure = plan.exposure ? *plan.exposure : automaticExposure(mesh, B);
    const double t0 = clock.seconds();
    // The final gather at the leaves' vertices, as after the other methods (default 2 passes)
    FinalGatherStats gathered;
    std::vector<Radiosity> vertexB =
        gather ? gatherAtVertices(scene, mesh, B, *gather, &gathered) : vertexRadiosity(mesh, B);
    // --refine-display: the leaves whose gathered corners disagree split once, the new corners
    // gathered (core/solvers/final_gather.h, refineGathered)
    size_t refined = 0;
    if (refine) refined = refineGathered(scene, mesh, B, vertexB, *gather, *refine);
    const std::optional<CameraSurfaces> seen =
        stageDisplay(out, plan, scene, mesh, B, vertexB, exposure);
    if (out.stats) {
        nlohmann::json seconds = {{"links", st.refineSeconds},
                                  {"solve", st.refineSeconds + st.solveSeconds},
                                  {"sweeps", st.solveSeconds},
                                  {"output", clock.seconds() - t0},
                                  {"total", clock.seconds()}};
        if (gather) seconds["final_gather"] = gathered.seconds;
        nlohmann::json j = hierarchicalStats(solver, ho, scene, mesh, B, seconds, exposure, seen);
        if (refine) j["refine_display"] = {{"threshold", refine->threshold}, {"split", refined}};
        out.set.stage(*out.stats, j.dump(2) + "\n");
    }
    out.set.commit();
    if (!solver.converged())
        progress.warn("not converged: stopped after --max-iterations " +
                      std::to_string(st.iterations) + " before reaching --tolerance");
    if (!args.quiet)
        std::fprintf(stderr,
                     "done in %.3f s: %zu links, %zu leaves, %d iterations (links %.3f s, sweeps "
                     "%.3f s)\n",
                     clock.seconds(), st.links, st.leaves, st.iterations, st.refineSeconds,
                     st.solveSeconds);
}

} // namespace rad::solve
