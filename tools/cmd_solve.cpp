// radiosity solve SCENE: mesh the scene, compute form factors with the item-buffer hemicube,
// solve (progressive refinement, Gauss-Seidel or Jacobi), optionally refine adaptively (all in
// core/solvers/pipeline.h), and write the results: a tone-mapped PNG, an HDR image of radiance
// B/pi, a PLY mesh, a JSON summary.
#include "command_support.h"
#include "commands.h"
#include "solve_shared.h"

#include "core/base/error.h"
#include "core/base/stopwatch.h"
#include "core/display/tonemap.h"
#include "core/display/traced_display.h"
#include "core/geometry/ray_caster.h"
#include "core/io/image.h"
#include "core/io/output_set.h"
#include "core/io/ply.h"
#include "core/io/text_parse.h"
#include "core/mesh/display_mesh.h"
#include "core/mesh/surface_means.h"
#include "core/mesh/vertex_radiosity.h"
#include "core/scene/builtin_scenes.h"
#include "core/solvers/final_gather.h"
#include "core/solvers/hierarchical.h"
#include "core/solvers/pipeline.h"
#include "gl/hemicube_renderer.h"
#include "gl/render_target_limits.h"
#include "gl/scene_renderer.h"
#include "shell/common/headless.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>

namespace rad::solve {

namespace {

constexpr double maxMatrixMiB = 1099511627776.0; // 2^40 MiB: 2^60 bytes fit in 64 bits

// The method and the progressive shooting order.
void checkMethod(const SolveArgs& a, PipelineOptions& p) {
    if (a.method == "progressive")
        p.method = SolveMethod::progressive;
    else if (a.method == "gauss-seidel")
        p.method = SolveMethod::gaussSeidel;
    else if (a.method == "jacobi")
        p.method = SolveMethod::jacobi;
    else
        throw InputError(
            "--method: expected progressive, gauss-seidel, jacobi or hierarchical, got '" +
            a.method + "'");
    if (a.order == "largest")
        p.progressive.order = ShootingOrder::LargestUnshot;
    else if (a.order == "sequential")
        p.progressive.order = ShootingOrder::Sequential;
    else
        throw InputError("--order: expected largest or sequential, got '" + a.order + "'");
}

// The hemicubes per shooter, and when the solve stops.
void checkStopping(const SolveArgs& a, PipelineOptions& p) {
    p.progressive.samples = p.system.samples = int(parseInteger(a.samples, "--samples", 1, 16));
    if (!a.tolerance.empty()) {
        // A fraction of the emitted power, or a relative residual: in (0, 1)
        const double t =
            fractionOption(a.tolerance, "--tolerance",
                           std::string("a fraction in (0, 1) (") +
                               (a.method == "progressive" ? "of the emitted power left unshot"
                                                          : "relative residual") +
                               ")");
        p.progressive.stopFraction = t;
        p.iterative.tolerance = t;
    } else {
        // 1% of the emitted power left unshot: the final gather computes the first bounce
        // itself, the solution only feeds the later ones
        p.progressive.stopFraction = firstPass::unshotFraction;
        p.iterative.tolerance = 1e-4; // relative residual
    }
    if (!a.maxIterations.empty()) {
        const long n = parseInteger(a.maxIterations, "--max-iterations", 1, 100000000);
        p.progressive.maxShots = int(n);
        p.iterative.maxIterations = int(n);
    } else {
        p.progressive.maxShots = firstPass::maxShots;
        p.iterative.maxIterations = 1000;
    }
}

// The mesh, the method, its stopping rule, the matrix's memory and the adaptive subdivision.
PipelineOptions checkSolve(const SolveArgs& a, const Scene& scene) {
    PipelineOptions p;
    checkMethod(a, p);
    const double diagonal = scene.bounds().diagonal();
    checkMeshSizes(a.elementSize, a.patchSize, diagonal,
                   a.quality == "high" ? firstPass::highElementDivisor : firstPass::elementDivisor,
                   p.mesh);
    checkStopping(a, p);
    // At most 2^40 MiB (an exabyte): the bytes stay within 64 bits
    const double mib = positiveOption(a.matrixMemory, "--matrix-memory", "a size in MiB");
    if (mib > maxMatrixMiB)
        throw InputError("--matrix-memory: expected at most 2^40 MiB (an exabyte), got '" +
                         a.matrixMemory + "'");
    p.system.memoryLimit = std::uint64_t(mib * 1024 * 1024);
    p.system.raiseHint = "raise it with --matrix-memory MiB";

    p.contactCuts = onOffOption(a.contactCuts, "--contact-cuts");
    if (!a.adaptive.empty()) {
        AdaptiveOptions ao;
        ao.threshold =
            positiveOption(a.adaptive, "--adaptive", "a threshold (relative difference)");
        ao.minSize = a.minElementSize.empty()
                         ? (p.mesh.elementSize > 0 ? p.mesh.elementSize / 8 : diagonal / 160)
                         : positiveOption(a.minElementSize, "--min-element-size", "a size");
        p.adaptive = ao;
        p.adaptivePasses = int(parseInteger(a.adaptivePasses, "--adaptive-passes", 1, 20));
    }
    return p;
}

} // namespace

// The image: its size, the camera, the shading and the exposure.
void checkView(const SolveArgs& a, const Scene& scene, SolvePlan& p) {
    p.size = parseImageSize(a.size, "--size", maxHeadlessSize());
    // The float image and its copies stay well within memory: a GL target's bound, kept
    if (const long pixels = long(p.size.width) * long(p.size.height); pixels > maxFloatTargetPixels)
        throw InputError("--size: " + a.size + " has " + std::to_string(pixels) +
                         " pixels, above the limit of " + std::to_string(maxFloatTargetPixels) +
                         " (8192x8192) an image may hold");
    p.camera = checkViewCamera(a.view, scene);
    if (a.shading == "gouraud")
        p.shading = Shading::gouraud;
    else if (a.shading == "flat")
        p.shading = Shading::flat;
    else
        throw InputError("--shading: expected flat or gouraud, got '" + a.shading + "'");
    p.exposure = exposureOption(a.exposure);
}

namespace {

SolvePlan check(const SolveArgs& a, const Scene& scene) {
    SolvePlan p;
    p.solve = checkSolve(a, scene);
    if (a.quality != "normal" && a.quality != "high")
        throw InputError("--quality: expected normal or high, got '" + a.quality + "'");
    // The final gather at the display vertices: on by default, more rays at --quality high
    const long passes = parseInteger(a.finalGather, "--final-gather", 0, 16);
    if (passes > 0) {
        FinalGatherOptions g;
        g.passes = int(passes);
        if (a.quality == "high")
            g.lightSamples = 256, g.indirectRays = 1024, g.earlyIndirectRays = 256;
        p.gather = g;
    }
    // The hemicube: R = 64 when the gather recomputes the direct light and the first bounce
    // (the rows then only carry the later bounces, where the hemicube's aliasing averages out),
    // 128 when the elements' own solution is displayed
    p.hemicube.resolution = hemicubeOption(!a.hemicube.empty() ? a.hemicube
                                           : passes > 0        ? firstPass::gatheredHemicube
                                                               : firstPass::hemicube);
    checkView(a, scene, p);
    return p;
}

} // namespace

void checkOutputs(const SolveArgs& args, Outputs& out) {
    auto add = [&](const char* option, const std::string& path, std::optional<size_t>& slot) {
        if (!path.empty()) slot = out.set.add(option, path);
    };
    add("--image", args.image, out.image);
    add("--hdr", args.hdr, out.hdr);
    add("--stats", args.stats, out.stats);
    add("--export", args.exportPly, out.ply);
}

namespace {

nlohmann::json rgbJson(const Rgb& c) {
    return {c.r, c.g, c.b};
}

// Area-weighted mean radiosity of each named surface.
nlohmann::json surfaceSummary(const Scene& scene, const Mesh& mesh,
                              const std::vector<Radiosity>& B) {
    const std::vector<double> area = surfaceAreas(mesh);
    const std::vector<Rgb> mean = surfaceMeans(mesh, B);
    nlohmann::json out = nlohmann::json::array();
    for (size_t s = 0; s < scene.surfaces.size(); ++s)
        out.push_back({{"name", scene.surfaces[s].name},
                       {"area", area[s]},
                       {"area_m2", area[s] * mesh.squareMetresPerUnit()},
                       {"mean_radiosity", rgbJson(mean[s])},
                       {"mean_radiance", rgbJson(mean[s] / pi)}});
    return out;
}

// How the solver ended: steps, its measure, convergence, the history, the tolerance.
nlohmann::json solutionSummary(const Solver& solver, const SolvePlan& plan, const SolveArgs& args) {
    const bool progressive = plan.solve.method == SolveMethod::progressive;
    nlohmann::json out;
    out["iterations"] = solver.iterations();
    out[progressive ? "unshot_fraction" : "residual"] = solver.measure();
    out["converged"] = solver.converged();
    if (progressive) out["order"] = args.order;
    nlohmann::json history = nlohmann::json::array();
    for (const StepRecord& h : solver.stepHistory())
        history.push_back(progressive
                              ? nlohmann::json{{"shot", h.step},
                                               {"patch", h.patch},
                                               {"unshot_fraction", h.measure}}
                              : nlohmann::json{{"iteration", h.step}, {"residual", h.measure}});
    out["history"] = history;
    out["tolerance"] =
        progressive ? plan.solve.progressive.stopFraction : plan.solve.iterative.tolerance;
    return out;
}

// What the camera saw of each surface: the radiance image's pixels summed per surface, from the
// element each pixel shows.
CameraSurfaces cameraSurfaces(const TracedDisplay& picture, const Mesh& displayMesh,
                              size_t surfaces) {
    CameraSurfaces seen{std::vector<long>(surfaces, 0), std::vector<Rgb>(surfaces, Rgb(0.0))};
    const std::vector<float>& rgb = picture.radiance.rgb;
    for (size_t p = 0; p < picture.element.size(); ++p) {
        if (picture.element[p] < 0) continue;
        const size_t id = size_t(displayMesh.elements[size_t(picture.element[p])].surface);
        if (id >= surfaces) continue;
        seen.meanRadiance[id] += Rgb(rgb[3 * p], rgb[3 * p + 1], rgb[3 * p + 2]);
        ++seen.pixels[id];
    }
    for (size_t k = 0; k < surfaces; ++k)
        if (seen.pixels[k] > 0) seen.meanRadiance[k] /= double(seen.pixels[k]);
    return seen;
}

// The HDR radiance and the tone-mapped PNG, drawn on the CPU (core/display/traced_display.h: no
// GL context); returns what the camera saw of each surface.
CameraSurfaces writeImages(Outputs& out, const SolvePlan& plan, const Scene& scene,
                           const DisplayMesh& display, const Mesh& mesh,
                           const std::vector<Radiosity>& B, const std::vector<Radiosity>& vertexB,
                           double exposure) {
    TracedDisplayStyle style;
    style.gouraud = plan.shading == Shading::gouraud;
    const TracedDisplay picture =
        traceDisplay(display.mesh, style.gouraud ? std::vector<Rgb>{} : display.elementValues(B),
                     style.gouraud ? display.vertexValues(vertexB, mesh) : std::vector<Rgb>{},
                     plan.camera, plan.size.width, plan.size.height, style);
    if (out.hdr) out.set.stage(*out.hdr, pfmBytes(picture.radiance));
    if (out.image) out.set.stage(*out.image, pngBytes(tonemapImage(picture.radiance, {exposure})));
    return cameraSurfaces(picture, display.mesh, scene.surfaces.size());
}

} // namespace

// The end of both JSON summaries: the exposure, the units, the energy balance and each
// surface's means (and what the camera saw of it, when an image was drawn).
void addSolutionTail(nlohmann::json& j, const Scene& scene, const Mesh& mesh,
                     const std::vector<Radiosity>& B, const EnergyBalance& energy, double exposure,
                     const std::optional<CameraSurfaces>& seen) {
    j["exposure"] = exposure;
    j["metres_per_unit"] = scene.metresPerUnit;
    j["energy_watts"] = {{"emitted", rgbJson(energy.emitted)},
                         {"absorbed", rgbJson(energy.absorbed)},
                         {"unshot", rgbJson(energy.unshot)},
                         {"escaped", rgbJson(energy.escaped())}};
    j["units"] = {{"radiosity", "W/m^2"}, {"radiance", "W/(m^2 sr)"}, {"area", "scene units^2"}};
    j["surfaces"] = surfaceSummary(scene, mesh, B);
    if (seen)
        for (size_t k = 0; k < scene.surfaces.size(); ++k) {
            j["surfaces"][k]["camera_pixels"] = seen->pixels[k];
            j["surfaces"][k]["camera_mean_radiance"] = rgbJson(seen->meanRadiance[k]);
        }
}

namespace {

// The JSON summary: the run's settings, the solution, the energy balance, per surface means.
void writeStats(Outputs& out, const SolveArgs& args, const SolvePlan& plan, const Scene& scene,
                const SolvePipeline& pipeline, const nlohmann::json& seconds, double exposure,
                const std::optional<CameraSurfaces>& seen) {
    const Mesh& mesh = pipeline.mesh();
    nlohmann::json j;
    j["scene"] = scene.name;
    j["method"] = methodName(plan.solve.method);
    j["form_factors"] = pipeline.rows().name();
    j["hemicube"] = plan.hemicube.resolution;
    j["samples"] = plan.solve.system.samples;
    j["patch_size"] = plan.solve.mesh.patchSize;
    j["element_size"] = plan.solve.mesh.elementSize;
    j["elements"] = mesh.elements.size();
    j["patches"] = mesh.patches.size();
    if (plan.solve.contactCuts) {
        const ContactCutStats& c = pipeline.stats().contacts;
        j["contact_cuts"] = {{"segments", c.segments},
                             {"cut_elements", c.cutElements},
                             {"buried_dropped", c.buriedElements},
                             {"elements_before", c.elementsBefore}};
    }
    if (const auto& adaptive = plan.solve.adaptive)
        j["adaptive"] = {{"threshold", adaptive->threshold},
                         {"min_element_size", adaptive->minSize},
                         {"elements_before", pipeline.stats().uniformElements},
                         {"t_vertices", mesh.hanging.size()}};
    const nlohmann::json solution = solutionSummary(pipeline.solver(), plan, args);
    for (auto& [k, v] : solution.items()) j[k] = v;
    j["seconds"] = seconds;
    addSolutionTail(j, scene, mesh, pipeline.solver().radiosity(), pipeline.solver().energy(),
                    exposure, seen);
    out.set.stage(*out.stats, j.dump(2) + "\n");
}

// What to know before the solve: its size, and a slow solve, a capped subdivision or a scene
// that emits nothing, said up front.
void announce(ProgressLine& progress, const SolvePlan& plan, const Scene& scene,
              const SolvePipeline& pipeline) {
    const Mesh& mesh = pipeline.mesh();
    progress.note("radiosity solve: " + scene.name + ", " + std::to_string(mesh.patches.size()) +
                  " patches, " + std::to_string(mesh.elements.size()) + " elements, " +
                  methodName(plan.solve.method) + ", hemicube " +
                  std::to_string(plan.hemicube.resolution));
    // Up front: a slow solve, a capped subdivision
    if (plan.solve.method == SolveMethod::progressive) {
        const double shots = estimatedShots(mesh, plan.solve.progressive.stopFraction);
        if (shots > plan.solve.progressive.maxShots)
            progress.warn("the scene reflects so much light that reaching --tolerance " +
                          shortNumber(plan.solve.progressive.stopFraction) + " needs about " +
                          shortNumber(shots) +
                          " shots in a closed room, more than --max-iterations " +
                          std::to_string(plan.solve.progressive.maxShots) +
                          ": the run will be slow and may stop before converging");
    }
    const PipelineStats& early = pipeline.stats();
    if (plan.solve.adaptive && early.adaptiveWorstCase > double(early.adaptiveCap))
        progress.note("adaptive subdivision stops at " + std::to_string(early.adaptiveCap) +
                      " elements" +
                      (plan.solve.method == SolveMethod::progressive
                           ? ""
                           : " (the largest matrix within --matrix-memory)"));
    if (luminance(scene.emittedPower()) <= 0)
        progress.warn("the scene emits no light: every radiosity is 0");
}

} // namespace

// The display of a solution: the images and the PLY asked for, staged; returns what the camera
// saw of each surface when an image was drawn.
std::optional<CameraSurfaces> stageDisplay(Outputs& out, const SolvePlan& plan, const Scene& scene,
                                           const Mesh& mesh, const std::vector<Radiosity>& B,
                                           const std::vector<Radiosity>& vertexB, double exposure) {
    // T-vertices (adaptive) are drawn through: no pixel cracks
    const DisplayMesh display = conformingDisplayMesh(mesh);
    std::optional<CameraSurfaces> seen;
    if (out.image || out.hdr)
        seen = writeImages(out, plan, scene, display, mesh, B, vertexB, exposure);
    if (out.ply)
        out.set.stage(*out.ply,
                      plyText(display.mesh, display.vertexValues(vertexB, mesh), exposure));
    return seen;
}

namespace {

// The display of the solution and every file asked for, staged, then written together.
void writeOutputs(Outputs& out, const SolveArgs& args, const SolvePlan& plan, const Scene& scene,
                  const SolvePipeline& pipeline, nlohmann::json seconds, const Stopwatch& clock) {
    const Mesh& mesh = pipeline.mesh();
    const double t0 = clock.seconds();
    const std::vector<Radiosity>& B = pipeline.solver().radiosity();
    FinalGatherStats gathered;
    const std::vector<Radiosity> vertexB =
        // The gather reads its bounce from the solution with the ambient term (the unshot
        // light a progressive solve has not yet shot, spread evenly)
        plan.gather ? gatherAtVertices(scene, mesh, pipeline.solver().displayRadiosity(),
                                       *plan.gather, &gathered)
                    : vertexRadiosity(mesh, B);
    if (plan.gather) seconds["final_gather"] = gathered.seconds;
    const double exposure = plan.exposure ? *plan.exposure : automaticExposure(mesh, B);
    const std::optional<CameraSurfaces> seen =
        stageDisplay(out, plan, scene, mesh, B, vertexB, exposure);
    seconds["output"] = clock.seconds() - t0;
    seconds["total"] = clock.seconds();
    if (out.stats) writeStats(out, args, plan, scene, pipeline, seconds, exposure, seen);
    out.set.commit();
}

} // namespace

// The context the hemicube draws in, made before the rows (the images are drawn on the CPU).
std::unique_ptr<HeadlessContext> drawingContext() {
    return makeHeadlessContext(64, 64);
}

namespace {

// The options only the mesh-based methods read (the mesh, the hemicube, the progressive
// solve's stop): given without --method, they choose the progressive solve, as before the
// hierarchy became the default.
constexpr const char* meshMethodOptions[] = {
    "--element-size", "--patch-size",    "--hemicube",        "--samples",
    "--order",        "--adaptive",      "--adaptive-passes", "--min-element-size",
    "--quality",      "--matrix-memory", "--tolerance",       "--max-iterations"};

// --method as given, or the default: hierarchical (no hemicube, no GL: the fastest to a given
// error on the Cornell box, docs/BENCHMARKS.md), progressive when a mesh option is given.
std::string chosenMethod(const CLI::App& cmd, const std::string& given) {
    if (cmd.count("--method") > 0) return given;
    for (const char* option : meshMethodOptions)
        if (cmd.count(option) > 0) return "progressive";
    return "hierarchical";
}

void runSolve(const SolveArgs& args) {
    if (args.method == "hierarchical") return runHierarchical(args);
    Stopwatch clock;
    ProgressLine progress(args.quiet, clock);

    Scene scene = loadCommandScene(args.scene);
    scene.validate();
    const SolvePlan plan = check(args, scene);
    Outputs out;
    checkOutputs(args, out);

    const auto context = drawingContext();
    const std::unique_ptr<SolvePipeline> pipeline =
        hemicubePipeline(scene, plan.solve, plan.hemicube, args.scene);
    const Mesh& mesh = pipeline->mesh();
    announce(progress, plan, scene, *pipeline);

    // Solve, subdivide, solve again
    pipeline->run([&](const SolverProgress& p) { progress(p); },
                  [&](const PassRecord& r) {
                      progress.note("adaptive pass " + std::to_string(r.pass) + ": split " +
                                    std::to_string(r.split) + " elements, now " +
                                    std::to_string(r.elements));
                  });
    progress.end();
    const Solver& solver = pipeline->solver();
    const PipelineStats& stats = pipeline->stats();
    nlohmann::json seconds = {{"mesh", stats.meshSeconds},
                              {"matrix", stats.matrixSeconds},
                              {"solve", stats.solveSeconds}};
    if (plan.solve.adaptive) seconds["adaptive"] = stats.adaptiveSeconds;

    writeOutputs(out, args, plan, scene, *pipeline, seconds, clock);

    if (!solver.converged())
        progress.warn("not converged: stopped after --max-iterations " +
                      std::to_string(solver.iterations()) + " before reaching --tolerance (the " +
                      "outputs hold the solution so far)");
    if (!args.quiet) {
        std::string line = "done in " + std::to_string(clock.seconds()).substr(0, 5) +
                           " s: " + std::to_string(mesh.elements.size()) + " elements, " +
                           std::to_string(solver.iterations()) +
                           (plan.solve.method == SolveMethod::progressive ? " shots" : " sweeps");
        std::fprintf(stderr, "%s\n", line.c_str());
    }
}

} // namespace

} // namespace rad::solve

namespace rad {

using namespace solve;

void addSolveCommand(CLI::App& app) {
    auto* cmd = app.add_subcommand(
        "solve", "Solve a scene's radiosity and write an image, HDR radiance, PLY, stats");
    auto a = std::make_shared<SolveArgs>();
    cmd->add_option("SCENE", a->scene, "an .obj file, or the name of a built-in scene")->required();
    cmd->add_option("--method", a->method,
                    "hierarchical (default), progressive, gauss-seidel or jacobi; without it, a "
                    "mesh option (--element-size, --patch-size, --hemicube, --samples, --order, "
                    "--adaptive..., --quality, --matrix-memory, --tolerance, --max-iterations) "
                    "chooses progressive");
    cmd->add_option("--epsilon", a->epsilon,
                    "hierarchical: refine links carrying more than this fraction of the emitted "
                    "power (default 1e-4)");
    cmd->add_option(
        "--oracle", a->oracle,
        "hierarchical: power (default: refine on the power a link carries) or "
        "form-factor (on its form factor; --epsilon is then a form factor, default 0.05)");
    cmd->add_option(
        "--min-area", a->minArea,
        "hierarchical: smallest element, a fraction of the scene's area (default 2e-5)");
    cmd->add_option("--refine-display", a->refineDisplay,
                    "hierarchical: after the final gather, split once the leaves whose gathered "
                    "corners differ from their neighbours' by more than this fraction, and "
                    "gather the new corners (e.g. 0.15; default off)");
    cmd->add_option("--clustering", a->clustering,
                    "hierarchical: on or off (default): clusters of polygons above their trees");
    cmd->add_option("--order", a->order,
                    "progressive shooting order: largest (unshot power, default) or sequential");
    cmd->add_option("--hemicube", a->hemicube,
                    "hemicube resolution R, even (default 64 with the final gather, 128 without)");
    cmd->add_option("--quality", a->quality,
                    "normal (default) or high: elements of diagonal/60 (not /40), 4x the final "
                    "gather's rays");
    cmd->add_option("--final-gather", a->finalGather,
                    "passes of the final gather at the display vertices, by rays (exact direct "
                    "light and shadows; default 2); 0: average the elements around them");
    cmd->add_option("--contact-cuts", a->contactCuts,
                    "on (default) or off: element edges on the lines where surfaces touch (a "
                    "block's outline on the floor), buried pieces dropped");
    cmd->add_option("--samples", a->samples,
                    "k: hemicubes at k x k points of each shooter (default 1)");
    cmd->add_option(
        "--patch-size", a->patchSize,
        "largest patch edge, scene units (default diagonal/8, or 5 x --element-size; 0: "
        "one per polygon)");
    cmd->add_option("--element-size", a->elementSize,
                    "largest element edge, scene units (default diagonal/40; 0: one per patch)");
    cmd->add_option("--adaptive", a->adaptive,
                    "adaptive subdivision: split neighbours differing by more than this fraction");
    cmd->add_option("--adaptive-passes", a->adaptivePasses,
                    "adaptive subdivision passes (default 2)");
    cmd->add_option("--min-element-size", a->minElementSize,
                    "adaptive: smallest element edge (default element size/8)");
    cmd->add_option("--tolerance", a->tolerance,
                    "progressive: unshot fraction to stop at (default 0.01); "
                    "gauss-seidel/jacobi: relative residual (default 1e-4)");
    cmd->add_option("--max-iterations", a->maxIterations, "most shots (progressive) or sweeps");
    cmd->add_option("--matrix-memory", a->matrixMemory,
                    "largest form-factor matrix, MiB (default 1024)");
    cmd->add_option("--image", a->image, "write the tone-mapped image (PNG)");
    cmd->add_option("--hdr", a->hdr, "write linear radiance B/pi per pixel (PFM)");
    cmd->add_option("--size", a->size, "image size WxH (default 512x512)");
    addViewOptions(*cmd, a->view);
    cmd->add_option("--shading", a->shading, "flat or gouraud (default)");
    cmd->add_option("--exposure", a->exposure,
                    "display value = exposure x radiance (default: automatic)");
    cmd->add_option("--stats", a->stats, "write a JSON summary");
    cmd->add_option("--export", a->exportPly,
                    "write the mesh with vertex colours and radiosity (PLY)");
    cmd->add_flag("--quiet", a->quiet, "no progress line");
    cmd->callback([a, cmd] {
        refuseEmptyOutputs(*cmd, {"--image", "--hdr", "--stats", "--export"});
        a->method = chosenMethod(*cmd, a->method);
        runSolve(*a);
    });
}

} // namespace rad
