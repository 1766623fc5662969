// radiosity render SCENE: the two-pass method of step 13. First pass: mesh the scene and solve
// its diffuse light by progressive radiosity with hemicubes (core/solvers/pipeline.h). Second
// pass: ray trace the view over the solved mesh (core/render/two_pass.h): B/pi interpolated at
// diffuse hits, mirrors and glass followed to --depth, --spp stratified samples per pixel.
// Writes a tone-mapped PNG, the HDR radiance (PFM), and on request the radiosity-only view.
// --specular-paths on: the first pass's rows are extended form factors (the light that reaches a
// surface through mirrors and glass is shot too: caustics, core/render/specular_paths.h).
#include "command_support.h"
#include "commands.h"

#include "core/base/error.h"
#include "core/base/stopwatch.h"
#include "core/display/tonemap.h"
#include "core/io/image.h"
#include "core/io/output_set.h"
#include "core/io/text_parse.h"
#include "core/render/two_pass.h"
#include "core/scene/builtin_scenes.h"
#include "core/solvers/pipeline.h"
#include "gl/hemicube_renderer.h"
#include "shell/common/headless.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>

namespace rad {

namespace {

struct RenderArgs {
    std::string scene;
    std::string elementSize, patchSize, tolerance, hemicube = firstPass::hemicube;
    std::string size = "640x480", spp = "4", depth = "8", seed = "1";
    std::string specularPaths = "off", specularRays = "16384";
    ViewArgs view;
    std::string exposure;
    std::string image, hdr, radiosityImage;
    bool quiet = false;
};

// The largest image side: 16384 (a 1 GiB float image at most).
constexpr int maxSide = 16384;

// The progress bar on stderr: [#####.....] 42%  1.3 s
void progressBar(const char* what, double fraction, double seconds) {
    const int width = 30, filled = int(std::lround(fraction * width));
    std::fprintf(stderr, "\r%-9s [%s%s] %3d%%  %.1f s ", what,
                 std::string(size_t(filled), '#').c_str(),
                 std::string(size_t(width - filled), '.').c_str(), int(std::lround(100 * fraction)),
                 seconds);
    std::fflush(stderr);
}

// What the run will do, checked.
struct RenderPlan {
    PipelineOptions solve;
    HemicubeSettings hemicube;
    TwoPassOptions trace;
    Camera camera;
    std::optional<double> exposure;
    std::optional<SpecularPathOptions> specularPaths; // extended form factors, or none
};

// The first pass, with solve's defaults (command_support.h, firstPass): the mesh sizes, the
// stopping rule, the hemicube.
void checkFirstPass(const RenderArgs& a, const Scene& scene, RenderPlan& p) {
    PipelineOptions& po = p.solve;
    checkMeshSizes(a.elementSize, a.patchSize, scene.bounds().diagonal(), firstPass::elementDivisor,
                   po.mesh);
    po.progressive.stopFraction =
        a.tolerance.empty()
            ? firstPass::unshotFraction
            : fractionOption(a.tolerance, "--tolerance",
                             "a fraction in (0, 1) of the emitted power left unshot");
    po.progressive.maxShots = firstPass::maxShots;
    po.contactCuts = firstPass::contactCuts;
    p.hemicube.resolution = hemicubeOption(a.hemicube);
    if (onOffOption(a.specularPaths, "--specular-paths")) {
        SpecularPathOptions sp;
        sp.rays = int(parseInteger(a.specularRays, "--specular-rays", 1, 16777216));
        p.specularPaths = sp;
    }
}

// Every option checked, in the order of the command's help, before any work.
RenderPlan checkRender(const RenderArgs& a, const Scene& scene) {
    RenderPlan p;
    checkFirstPass(a, scene, p);
    const ImageSize size = parseImageSize(a.size, "--size", maxSide);
    TwoPassOptions& to = p.trace;
    to.width = size.width, to.height = size.height;
    to.samplesPerPixel = int(parseInteger(a.spp, "--spp", 1, 1024));
    to.maxDepth = int(parseInteger(a.depth, "--depth", 0, 64));
    to.seed = std::uint64_t(parseInteger(a.seed, "--seed", 0, 2147483647));
    to.surfaceIds = false; // nothing here reads them
    p.camera = checkViewCamera(a.view, scene);
    p.camera.up = glm::normalize(p.camera.up);
    p.exposure = exposureOption(a.exposure);
    if (a.image.empty() && a.hdr.empty() && a.radiosityImage.empty())
        throw InputError("nothing to write: give --image, --hdr or --radiosity-image");
    return p;
}

// Every output path checked before the work, as one set: all written, or none.
struct RenderOutputs {
    OutputSet set;
    std::optional<size_t> image, hdr, radiosity;
};

void checkOutputs(const RenderArgs& a, RenderOutputs& out) {
    if (!a.image.empty()) out.image = out.set.add("--image", a.image);
    if (!a.hdr.empty()) out.hdr = out.set.add("--hdr", a.hdr);
    if (!a.radiosityImage.empty())
        out.radiosity = out.set.add("--radiosity-image", a.radiosityImage);
}

// The first pass: the diffuse light. The headless context the hemicube draws in must be current,
// and must outlive the pipeline returned (it owns the hemicube's GL objects).
std::unique_ptr<SolvePipeline> solveDiffuse(const RenderArgs& a, const RenderPlan& plan,
                                            const Scene& scene, const Stopwatch& clock) {
    auto pipeline = hemicubePipeline(scene, plan.solve, plan.hemicube, a.scene, plan.specularPaths);
    const TwoPassOptions& to = plan.trace;
    if (!a.quiet)
        std::fprintf(stderr, "radiosity render: %s, %zu elements, %dx%d, %d spp, depth %d\n",
                     scene.name.c_str(), pipeline->mesh().elements.size(), to.width, to.height,
                     to.samplesPerPixel, to.maxDepth);
    const double solveStart = clock.seconds();
    const double tol = plan.solve.progressive.stopFraction;
    // The unshot fraction falls from 1 to --tolerance: the bar is its logarithm's progress.
    pipeline->run([&](const SolverProgress& p) {
        if (a.quiet || !(p.measure > 0)) return;
        const double f = std::clamp(std::log(p.measure) / std::log(tol), 0.0, 1.0);
        progressBar("radiosity", f, clock.seconds() - solveStart);
    });
    if (!a.quiet)
        progressBar("radiosity", 1, clock.seconds() - solveStart), std::fputc('\n', stderr);
    return pipeline;
}

void runRender(const RenderArgs& a) {
    Stopwatch clock;
    Scene scene = loadCommandScene(a.scene);
    scene.validate();
    const RenderPlan plan = checkRender(a, scene);
    RenderOutputs out;
    checkOutputs(a, out);

    // Declared before the pipeline, so destroyed after it: the hemicube's GL objects are deleted
    // while their context is still current (issue 28).
    const std::unique_ptr<HeadlessContext> context = makeHeadlessContext(64, 64);
    const double contextEnd = clock.seconds();
    const std::unique_ptr<SolvePipeline> pipeline = solveDiffuse(a, plan, scene, clock);
    const Mesh& mesh = pipeline->mesh();
    const std::vector<Radiosity>& B = pipeline->solver().radiosity();

    // Second pass: the view.
    const double solveEnd = clock.seconds();
    const TwoPassRenderer renderer(scene, mesh, B);
    const double traceStart = clock.seconds();
    const TwoPassImage traced = renderer.render(plan.camera, plan.trace, [&](double f) {
        if (!a.quiet) progressBar("ray trace", f, clock.seconds() - traceStart);
    });
    if (!a.quiet) std::fputc('\n', stderr);

    const Tonemap tm{plan.exposure ? *plan.exposure : automaticExposure(mesh, B)};
    if (out.image) out.set.stage(*out.image, pngBytes(tonemapImage(traced.radiance, tm)));
    if (out.hdr) out.set.stage(*out.hdr, pfmBytes(traced.radiance));
    if (out.radiosity) {
        const ImageF view =
            renderer.radiosityView(plan.camera, plan.trace.width, plan.trace.height);
        out.set.stage(*out.radiosity, pngBytes(tonemapImage(view, tm)));
    }
    out.set.commit();
    // Where the time went: the start (scene, checks, GL context), the first pass (mesh and
    // shots), the second, and the images written.
    if (!a.quiet)
        std::fprintf(stderr,
                     "done in %.2f s: start %.2f s, radiosity pass %.2f s (mesh %.2f s, %d shots), "
                     "ray trace %.2f s (%.3g rays, %.3g rays/s), output %.2f s\n",
                     clock.seconds(), contextEnd, solveEnd - contextEnd,
                     pipeline->stats().meshSeconds, pipeline->solver().iterations(), traced.seconds,
                     traced.raysCast, traced.raysCast / std::max(traced.seconds, 1e-9),
                     clock.seconds() - traceStart - traced.seconds);
}

} // namespace

void addRenderCommand(CLI::App& app) {
    auto* cmd = app.add_subcommand(
        "render", "Two-pass rendering: solve the diffuse light, then ray trace mirrors and glass");
    auto a = std::make_shared<RenderArgs>();
    cmd->add_option("SCENE", a->scene, "an .obj file, or the name of a built-in scene")->required();
    cmd->add_option("--element-size", a->elementSize,
                    "largest element edge, scene units (default diagonal/40, as solve; 0: one "
                    "per patch)");
    cmd->add_option("--patch-size", a->patchSize,
                    "largest patch edge (default diagonal/8, or 5 x --element-size; 0: one per "
                    "polygon)");
    cmd->add_option("--tolerance", a->tolerance,
                    "unshot fraction to stop the radiosity pass at (default 0.01)");
    cmd->add_option("--hemicube", a->hemicube, "hemicube resolution R, even (default 128)");
    cmd->add_option("--specular-paths", a->specularPaths,
                    "on or off (default): the radiosity pass also counts the light that reaches "
                    "a surface through mirrors and glass (extended form factors: caustics)");
    cmd->add_option("--specular-rays", a->specularRays,
                    "with --specular-paths on: rays per shooting patch (default 16384)");
    cmd->add_option("--size", a->size, "image size WxH (default 640x480)");
    cmd->add_option("--spp", a->spp, "stratified samples per pixel, 1-1024 (default 4)");
    cmd->add_option("--depth", a->depth, "mirror and glass bounces, 0-64 (default 8)");
    cmd->add_option("--seed", a->seed, "seed of the sample jitter (default 1)");
    addViewOptions(*cmd, a->view);
    cmd->add_option("--exposure", a->exposure,
                    "display value = exposure x radiance (default: automatic)");
    cmd->add_option("--image", a->image, "write the two-pass image (PNG)");
    cmd->add_option("--hdr", a->hdr, "write its linear radiance per pixel (PFM)");
    cmd->add_option("--radiosity-image", a->radiosityImage, "write the radiosity-only view (PNG)");
    cmd->add_flag("--quiet", a->quiet, "no progress bar");
    cmd->callback([a, cmd] {
        refuseEmptyOutputs(*cmd, {"--image", "--hdr"});
        runRender(*a);
    });
}

} // namespace rad
