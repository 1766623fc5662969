// radiosity render SCENE: the two-pass method of step 13. First pass: mesh the scene and solve
// its diffuse light by progressive radiosity with hemicubes (core/solvers/pipeline.h). Second
// pass: ray trace the view over the solved mesh (core/render/two_pass.h): B/pi interpolated at
// diffuse hits, mirrors and glass followed to --depth, --spp stratified samples per pixel.
// Writes a tone-mapped PNG, the HDR radiance (PFM), and on request the radiosity-only view.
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
    std::string elementSize, patchSize, tolerance = "0.01", hemicube = "128";
    std::string size = "640x480", spp = "4", depth = "8", seed = "1";
    std::string eye, target, up, fov, exposure;
    std::string image, hdr, radiosityImage;
    bool quiet = false;
};

// The largest image side: 16384 (a 1 GiB float image at most).
constexpr int maxSide = 16384;
constexpr double maxCameraDiagonals = 1000;

std::string number(double x) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", x);
    return buf;
}

double sizeOption(const std::string& text, const std::string& option) {
    const double x = parseNumber(text, option);
    if (!(x > 0))
        throw InputError(option + ": expected a size > 0 (scene units), got '" + text + "'");
    return x;
}

vec3 cameraPoint(const std::string& text, const std::string& option, const Scene& scene) {
    const vec3 p = parseVector3(text, option);
    const Bounds box = scene.bounds();
    const double reach = maxCameraDiagonals * std::max(box.diagonal(), 1e-30);
    for (int i = 0; i < 3; ++i)
        if (!(std::fabs(p[i] - box.centre()[i]) <= reach))
            throw InputError(option + ": '" + text + "' is farther than 1000 scene diagonals (" +
                             number(reach) + " scene units) from the scene's centre");
    return p;
}

Camera checkCamera(const RenderArgs& a, const Scene& scene) {
    Camera c = scene.viewCamera();
    if (!a.eye.empty()) c.eye = cameraPoint(a.eye, "--eye", scene);
    if (!a.target.empty()) c.target = cameraPoint(a.target, "--target", scene);
    if (!a.up.empty()) c.up = parseVector3(a.up, "--up");
    if (!a.fov.empty()) {
        const double fov = parseNumber(a.fov, "--fov");
        if (!(fov >= 0.01 && fov <= 175))
            throw InputError("--fov: expected degrees in [0.01, 175], got '" + a.fov + "'");
        c.fovYDegrees = fov;
    }
    const vec3 view = c.target - c.eye;
    if (!(glm::length(view) > 1e-6 * scene.bounds().diagonal()))
        throw InputError("--eye and --target: the camera needs them apart");
    if (!(glm::length(c.up) > 0)) throw InputError("--up: must not be zero");
    c.up = glm::normalize(c.up);
    if (!(glm::length(glm::cross(glm::normalize(view), c.up)) > std::sin(0.001 * pi / 180)))
        throw InputError("--up: must not be along the view direction (from --eye to --target)");
    return c;
}

// The progress bar on stderr: [#####.....] 42%  1.3 s
void progressBar(const char* what, double fraction, double seconds) {
    const int width = 30, filled = int(std::lround(fraction * width));
    std::fprintf(stderr, "\r%-9s [%s%s] %3d%%  %.1f s ", what,
                 std::string(size_t(filled), '#').c_str(),
                 std::string(size_t(width - filled), '.').c_str(), int(std::lround(100 * fraction)),
                 seconds);
    std::fflush(stderr);
}

void runRender(const RenderArgs& a) {
    Stopwatch clock;
    Scene scene = loadSceneArgument(a.scene);
    scene.validate();

    // Every option checked, and every output path, before any work.
    PipelineOptions po;
    const double diagonal = scene.bounds().diagonal();
    po.mesh.elementSize =
        a.elementSize.empty() ? diagonal / 20 : sizeOption(a.elementSize, "--element-size");
    po.mesh.patchSize =
        a.patchSize.empty() ? 2 * po.mesh.elementSize : sizeOption(a.patchSize, "--patch-size");
    po.mesh.sizeHint = "raise --element-size (or --patch-size)";
    if (po.mesh.elementSize > po.mesh.patchSize)
        throw InputError("--element-size (" + number(po.mesh.elementSize) +
                         ") is larger than --patch-size (" + number(po.mesh.patchSize) +
                         "): elements subdivide patches");
    const double tol = parseNumber(a.tolerance, "--tolerance");
    if (!(tol > 0 && tol < 1))
        throw InputError("--tolerance: expected a fraction in (0, 1) of the emitted power left "
                         "unshot, got '" +
                         a.tolerance + "'");
    po.progressive.stopFraction = tol;
    po.progressive.maxShots = 100000;
    HemicubeSettings hs;
    const long r = parseInteger(a.hemicube, "--hemicube", 2, HemicubeSettings::maxResolution);
    if (r % 2 != 0)
        throw InputError("--hemicube: expected an even resolution, got '" + a.hemicube + "'");
    hs.resolution = int(r);
    const ImageSize size = parseImageSize(a.size, "--size", maxSide);
    TwoPassOptions to;
    to.width = size.width, to.height = size.height;
    to.samplesPerPixel = int(parseInteger(a.spp, "--spp", 1, 1024));
    to.maxDepth = int(parseInteger(a.depth, "--depth", 0, 64));
    to.seed = std::uint64_t(parseInteger(a.seed, "--seed", 0, 2147483647));
    const Camera camera = checkCamera(a, scene);
    std::optional<double> exposure;
    if (!a.exposure.empty()) {
        exposure = parseNumber(a.exposure, "--exposure");
        if (!(*exposure > 0))
            throw InputError("--exposure: expected an exposure > 0, got '" + a.exposure + "'");
    }
    if (a.image.empty() && a.hdr.empty() && a.radiosityImage.empty())
        throw InputError("nothing to write: give --image, --hdr or --radiosity-image");
    OutputSet out;
    std::optional<size_t> image, hdr, radiosity;
    if (!a.image.empty()) image = out.add("--image", a.image);
    if (!a.hdr.empty()) hdr = out.add("--hdr", a.hdr);
    if (!a.radiosityImage.empty()) radiosity = out.add("--radiosity-image", a.radiosityImage);

    // First pass: the diffuse light.
    std::unique_ptr<SolvePipeline> pipeline;
    {
        const auto context = makeHeadlessContext(64, 64);
        pipeline = std::make_unique<SolvePipeline>(
            scene, po, [&](const Mesh& m) { return std::make_unique<HemicubeRow>(m, hs); });
        if (pipeline->mesh().elements.empty())
            throw InputError(a.scene + ": the mesh has no elements");
        if (!a.quiet)
            std::fprintf(stderr, "radiosity render: %s, %zu elements, %dx%d, %d spp, depth %d\n",
                         scene.name.c_str(), pipeline->mesh().elements.size(), to.width, to.height,
                         to.samplesPerPixel, to.maxDepth);
        const double solveStart = clock.seconds();
        // The unshot fraction falls from 1 to --tolerance: the bar is its logarithm's progress.
        pipeline->run([&](const SolverProgress& p) {
            if (a.quiet || !(p.measure > 0)) return;
            const double f = std::clamp(std::log(p.measure) / std::log(tol), 0.0, 1.0);
            progressBar("radiosity", f, clock.seconds() - solveStart);
        });
        if (!a.quiet)
            progressBar("radiosity", 1, clock.seconds() - solveStart), std::fputc('\n', stderr);
    }
    const Mesh& mesh = pipeline->mesh();
    const std::vector<Radiosity>& B = pipeline->solver().radiosity();

    // Second pass: the view.
    const TwoPassRenderer renderer(scene, mesh, B);
    const double traceStart = clock.seconds();
    const TwoPassImage traced = renderer.render(camera, to, [&](double f) {
        if (!a.quiet) progressBar("ray trace", f, clock.seconds() - traceStart);
    });
    if (!a.quiet) std::fputc('\n', stderr);

    if (!exposure) {
        std::vector<double> lum;
        for (size_t i = 0; i < mesh.elements.size(); ++i)
            if (luminance(mesh.emission(mesh.elements[i])) <= 0)
                lum.push_back(luminance(B[i] / pi));
        exposure = autoExposure(lum, 0.95, 0.9);
    }
    const Tonemap tm{*exposure};
    if (image) out.stage(*image, pngBytes(tonemapImage(traced.radiance, tm)));
    if (hdr) out.stage(*hdr, pfmBytes(traced.radiance));
    if (radiosity)
        out.stage(*radiosity,
                  pngBytes(tonemapImage(renderer.radiosityView(camera, to.width, to.height), tm)));
    out.commit();
    if (!a.quiet)
        std::fprintf(stderr, "done in %.2f s: ray trace %.2f s, %.3g rays (%.3g rays/s)\n",
                     clock.seconds(), traced.seconds, traced.raysCast,
                     traced.raysCast / std::max(traced.seconds, 1e-9));
}

} // namespace

void addRenderCommand(CLI::App& app) {
    auto* cmd = app.add_subcommand(
        "render", "Two-pass rendering: solve the diffuse light, then ray trace mirrors and glass");
    auto a = std::make_shared<RenderArgs>();
    cmd->add_option("SCENE", a->scene, "an .obj file, or the name of a built-in scene")->required();
    cmd->add_option("--element-size", a->elementSize,
                    "largest element edge, scene units (default diagonal/20)");
    cmd->add_option("--patch-size", a->patchSize, "largest patch edge (default 2 x element size)");
    cmd->add_option("--tolerance", a->tolerance,
                    "unshot fraction to stop the radiosity pass at (default 0.01)");
    cmd->add_option("--hemicube", a->hemicube, "hemicube resolution R, even (default 128)");
    cmd->add_option("--size", a->size, "image size WxH (default 640x480)");
    cmd->add_option("--spp", a->spp, "stratified samples per pixel, 1-1024 (default 4)");
    cmd->add_option("--depth", a->depth, "mirror and glass bounces, 0-64 (default 8)");
    cmd->add_option("--seed", a->seed, "seed of the sample jitter (default 1)");
    cmd->add_option("--eye", a->eye, "camera position x,y,z (default: the scene's camera)");
    cmd->add_option("--target", a->target, "point looked at x,y,z");
    cmd->add_option("--up", a->up, "up direction x,y,z");
    cmd->add_option("--fov", a->fov, "vertical field of view, degrees");
    cmd->add_option("--exposure", a->exposure,
                    "display value = exposure x radiance (default: automatic)");
    cmd->add_option("--image", a->image, "write the two-pass image (PNG)");
    cmd->add_option("--hdr", a->hdr, "write its linear radiance per pixel (PFM)");
    cmd->add_option("--radiosity-image", a->radiosityImage, "write the radiosity-only view (PNG)");
    cmd->add_flag("--quiet", a->quiet, "no progress bar");
    cmd->callback([a] { runRender(*a); });
}

} // namespace rad
