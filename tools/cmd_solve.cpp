// radiosity solve SCENE: mesh the scene, compute form factors with the item-buffer hemicube,
// solve (progressive refinement, Gauss-Seidel or Jacobi), optionally refine adaptively, and write
// the results: a tone-mapped PNG, an HDR image of radiance B/pi, a PLY mesh, a JSON summary.
#include "commands.h"

#include "core/mesh/adaptive.h"
#include "core/scene/builtin_scenes.h"
#include "core/mesh/display_mesh.h"
#include "core/base/error.h"
#include "core/solvers/gauss_seidel.h"
#include "core/io/image.h"
#include "core/solvers/jacobi.h"
#include "core/io/ply.h"
#include "core/solvers/progressive.h"
#include "core/solvers/radiosity_system.h"
#include "core/io/text_parse.h"
#include "core/display/tonemap.h"
#include "core/mesh/vertex_radiosity.h"
#include "gl/hemicube_renderer.h"
#include "gl/scene_renderer.h"
#include "shell/common/headless.h"

#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <unistd.h>

namespace rad {

namespace {

// The options as typed; checked and converted by check().
struct SolveArgs {
    std::string scene;
    std::string method = "progressive";
    std::string order = "largest";
    std::string hemicube = "128";
    std::string patchSize, elementSize; // empty: chosen from the scene's size
    std::string adaptive;               // empty: no adaptive subdivision
    std::string adaptivePasses = "2";
    std::string minElementSize;
    std::string tolerance, maxIterations;
    std::string matrixMemory = "1024";
    std::string samples = "1";
    std::string image, hdr, stats, exportPly;
    std::string size = "512x512";
    std::string eye, target, up, fov;
    std::string shading = "gouraud";
    std::string exposure;
    bool quiet = false;
};

// Seconds since a start.
class Clock {
  public:
    double seconds() const {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    }

  private:
    std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

// The progress line on stderr: phase, done/total, residual or unshot fraction, elapsed time.
class ProgressLine {
  public:
    ProgressLine(bool quiet, const Clock& clock) : quiet_(quiet), clock_(clock) {}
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
    void end() {
        if (!quiet_ && !phase_.empty()) std::fputc('\n', stderr);
        phase_.clear();
    }

  private:
    bool quiet_;
    const Clock& clock_;
    std::string phase_;
    double lastPrint_ = -1;
};

std::string number(double x) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", x);
    return buf;
}

double nonNegative(const std::string& text, const std::string& option) {
    double x = parseNumber(text, option);
    if (x < 0)
        throw InputError(option + ": expected a size >= 0 (scene units), got '" + text + "'");
    return x;
}

double positive(const std::string& text, const std::string& option, const std::string& what) {
    double x = parseNumber(text, option);
    if (x <= 0) throw InputError(option + ": expected " + what + " > 0, got '" + text + "'");
    return x;
}

// What the run will do, checked.
struct SolvePlan {
    enum class Method { progressive, gaussSeidel, jacobi } method = Method::progressive;
    MeshOptions mesh;
    HemicubeSettings hemicube;
    ProgressiveOptions progressive;
    IterativeOptions iterative;
    SystemOptions system;
    std::optional<AdaptiveOptions> adaptive;
    int adaptivePasses = 2;
    ImageSize size{512, 512};
    Camera camera;
    Shading shading = Shading::gouraud;
    std::optional<double> exposure;
};

const char* methodName(SolvePlan::Method m) {
    return m == SolvePlan::Method::progressive   ? "progressive"
           : m == SolvePlan::Method::gaussSeidel ? "gauss-seidel"
                                                 : "jacobi";
}

SolvePlan check(const SolveArgs& a, const Scene& scene) {
    SolvePlan p;
    if (a.method == "progressive")
        p.method = SolvePlan::Method::progressive;
    else if (a.method == "gauss-seidel")
        p.method = SolvePlan::Method::gaussSeidel;
    else if (a.method == "jacobi")
        p.method = SolvePlan::Method::jacobi;
    else
        throw InputError("--method: expected progressive, gauss-seidel or jacobi, got '" +
                         a.method + "'");
    if (a.order == "largest")
        p.progressive.order = ShootingOrder::LargestUnshot;
    else if (a.order == "sequential")
        p.progressive.order = ShootingOrder::Sequential;
    else
        throw InputError("--order: expected largest or sequential, got '" + a.order + "'");

    const long r = parseInteger(a.hemicube, "--hemicube", 2, HemicubeSettings::maxResolution);
    if (r % 2 != 0)
        throw InputError(
            "--hemicube: expected an even resolution (the side faces are R x R/2 cells), got '" +
            a.hemicube + "'");
    p.hemicube.resolution = int(r);

    // Mesh sizes: by default elements of 1/20 of the scene's diagonal, patches twice that
    const double diagonal = scene.bounds().diagonal();
    if (!a.elementSize.empty()) p.mesh.elementSize = nonNegative(a.elementSize, "--element-size");
    if (!a.patchSize.empty()) p.mesh.patchSize = nonNegative(a.patchSize, "--patch-size");
    if (a.elementSize.empty())
        p.mesh.elementSize = a.patchSize.empty() ? diagonal / 20 : p.mesh.patchSize / 2;
    if (a.patchSize.empty()) p.mesh.patchSize = 2 * p.mesh.elementSize;
    if (p.mesh.patchSize > 0 && p.mesh.elementSize > p.mesh.patchSize)
        throw InputError("--element-size (" + number(p.mesh.elementSize) +
                         ") is larger than --patch-size (" + number(p.mesh.patchSize) +
                         "): elements subdivide patches");

    p.progressive.samples = p.system.samples = int(parseInteger(a.samples, "--samples", 1, 16));
    if (!a.tolerance.empty()) {
        const double t = positive(a.tolerance, "--tolerance", "a tolerance");
        p.progressive.stopFraction = t;
        p.iterative.tolerance = t;
    } else {
        p.progressive.stopFraction = 0.01; // 1% of the emitted power left unshot
        p.iterative.tolerance = 1e-4;      // relative residual
    }
    if (!a.maxIterations.empty()) {
        const long n = parseInteger(a.maxIterations, "--max-iterations", 1, 100000000);
        p.progressive.maxShots = int(n);
        p.iterative.maxIterations = int(n);
    } else {
        p.progressive.maxShots = 100000;
        p.iterative.maxIterations = 1000;
    }
    const double mib = positive(a.matrixMemory, "--matrix-memory", "a size in MiB");
    p.system.memoryLimit = std::uint64_t(mib * 1024 * 1024);
    p.system.raiseHint = "raise it with --matrix-memory MiB";

    if (!a.adaptive.empty()) {
        AdaptiveOptions ao;
        ao.threshold = positive(a.adaptive, "--adaptive", "a threshold (relative difference)");
        ao.minSize = a.minElementSize.empty()
                         ? (p.mesh.elementSize > 0 ? p.mesh.elementSize / 8 : diagonal / 160)
                         : positive(a.minElementSize, "--min-element-size", "a size");
        p.adaptive = ao;
        p.adaptivePasses = int(parseInteger(a.adaptivePasses, "--adaptive-passes", 1, 20));
    }

    p.size = parseImageSize(a.size, "--size", maxHeadlessSize());
    p.camera = scene.viewCamera();
    if (!a.eye.empty()) p.camera.eye = parseVector3(a.eye, "--eye");
    if (!a.target.empty()) p.camera.target = parseVector3(a.target, "--target");
    if (!a.up.empty()) p.camera.up = parseVector3(a.up, "--up");
    if (!a.fov.empty()) {
        const double fov = parseNumber(a.fov, "--fov");
        if (fov <= 0 || fov >= 180)
            throw InputError("--fov: expected degrees in (0, 180), got '" + a.fov + "'");
        p.camera.fovYDegrees = fov;
    }
    const vec3 view = p.camera.target - p.camera.eye;
    if (glm::length(view) <= 0) throw InputError("--eye and --target: the camera needs them apart");
    if (glm::length(p.camera.up) <= 0 ||
        glm::length(glm::cross(view, p.camera.up)) <= 1e-12 * glm::length(view))
        throw InputError("--up: must not be zero nor along the view direction");
    if (a.shading == "gouraud")
        p.shading = Shading::gouraud;
    else if (a.shading == "flat")
        p.shading = Shading::flat;
    else
        throw InputError("--shading: expected flat or gouraud, got '" + a.shading + "'");
    if (!a.exposure.empty()) p.exposure = positive(a.exposure, "--exposure", "an exposure");
    return p;
}

// Area-weighted mean radiosity of each named surface.
nlohmann::json surfaceSummary(const Scene& scene, const Mesh& mesh,
                              const std::vector<Radiosity>& B) {
    std::vector<Rgb> sum(scene.surfaces.size(), Rgb(0.0));
    std::vector<double> area(scene.surfaces.size(), 0.0);
    for (size_t i = 0; i < mesh.elements.size(); ++i) {
        const size_t s = size_t(mesh.elements[i].surface);
        sum[s] += B[i] * mesh.elements[i].area;
        area[s] += mesh.elements[i].area;
    }
    nlohmann::json out = nlohmann::json::array();
    for (size_t s = 0; s < scene.surfaces.size(); ++s) {
        const Rgb mean = area[s] > 0 ? sum[s] / area[s] : Rgb(0.0);
        out.push_back({{"name", scene.surfaces[s].name},
                       {"area", area[s]},
                       {"area_m2", area[s] * mesh.squareMetresPerUnit()},
                       {"mean_radiosity", {mean.r, mean.g, mean.b}},
                       {"mean_radiance", {mean.r / pi, mean.g / pi, mean.b / pi}}});
    }
    return out;
}

nlohmann::json rgbJson(const Rgb& c) {
    return {c.r, c.g, c.b};
}

// An exposure that shows the lit surfaces well: the 95th percentile of the non-emitting
// elements' radiance (B/pi), by area, maps to 0.9 of the display range.
double automaticExposure(const Mesh& mesh, const std::vector<Radiosity>& B) {
    std::vector<double> lum;
    for (size_t i = 0; i < mesh.elements.size(); ++i) {
        const Element& e = mesh.elements[i];
        if (luminance(mesh.emission(e)) > 0) continue;
        lum.push_back(luminance(B[i] / pi));
    }
    return autoExposure(lum, 0.95, 0.9);
}

void runSolve(const SolveArgs& args) {
    Clock clock;
    ProgressLine progress(args.quiet, clock);
    nlohmann::json seconds;

    Scene scene = loadSceneArgument(args.scene);
    scene.validate();
    const SolvePlan plan = check(args, scene);
    // Outputs are checked before the work, not after it
    for (const std::string* path : {&args.image, &args.hdr, &args.stats, &args.exportPly})
        if (!path->empty()) {
            std::string dir =
                path->find('/') == std::string::npos ? "." : path->substr(0, path->rfind('/') + 1);
            if (dir.empty()) dir = "/";
            if (access(dir.c_str(), W_OK) != 0)
                throw InputError(*path + ": cannot write in folder '" + dir + "'");
        }

    // Mesh
    double t0 = clock.seconds();
    Mesh mesh = meshScene(scene, plan.mesh);
    seconds["mesh"] = clock.seconds() - t0;
    if (mesh.elements.empty()) throw InputError(args.scene + ": the mesh has no elements");
    if (plan.method != SolvePlan::Method::progressive)
        checkMatrixMemory(mesh.elements.size(), plan.system);
    progress.note("radiosity solve: " + scene.name + ", " + std::to_string(mesh.patches.size()) +
                  " patches, " + std::to_string(mesh.elements.size()) + " elements, " +
                  methodName(plan.method) + ", hemicube " +
                  std::to_string(plan.hemicube.resolution));

    if (luminance(scene.emittedPower()) <= 0)
        progress.note("warning: the scene emits no light: every radiosity is 0");
    const auto context = makeHeadlessContext(64, 64);
    auto rows = std::make_unique<HemicubeRow>(mesh, plan.hemicube);
    auto cb = [&](const SolverProgress& p) { progress(p); };

    nlohmann::json result;
    std::vector<Radiosity> B;
    EnergyBalance energy;
    double tMatrix = 0, tSolve = 0, tAdaptive = 0;
    size_t refinedFrom = mesh.elements.size();
    if (plan.method == SolvePlan::Method::progressive) {
        ProgressiveSolver solver(mesh, *rows, plan.progressive);
        t0 = clock.seconds();
        solver.solve(cb);
        tSolve += clock.seconds() - t0;
        for (int pass = 0; plan.adaptive && pass < plan.adaptivePasses; ++pass) {
            t0 = clock.seconds();
            Refinement r = subdivide(mesh, solver.radiosity(), *plan.adaptive);
            if (r.split == 0) break;
            progress.note("adaptive pass " + std::to_string(pass + 1) + ": split " +
                          std::to_string(r.split) + " elements, now " +
                          std::to_string(mesh.elements.size()));
            rows = std::make_unique<HemicubeRow>(mesh, plan.hemicube);
            solver.refine(r, *rows, cb);
            tAdaptive += clock.seconds() - t0;
            t0 = clock.seconds();
            solver.solve(cb);
            tSolve += clock.seconds() - t0;
        }
        B = solver.radiosity();
        energy = solver.energy();
        result["iterations"] = solver.shots();
        result["unshot_fraction"] = solver.unshotFraction();
        result["converged"] = solver.converged();
        result["order"] = args.order;
        nlohmann::json history = nlohmann::json::array();
        for (auto& h : solver.history())
            history.push_back(
                {{"shot", h.shot}, {"patch", h.patch}, {"unshot_fraction", h.unshotFraction}});
        result["history"] = history;
        result["tolerance"] = plan.progressive.stopFraction;
    } else {
        std::vector<Radiosity> start;
        nlohmann::json history = nlohmann::json::array();
        int sweeps = 0;
        double residual = 0;
        bool converged = false;
        for (int pass = 0;; ++pass) {
            t0 = clock.seconds();
            RadiositySystem system(mesh, *rows, plan.system, cb);
            tMatrix += clock.seconds() - t0;
            t0 = clock.seconds();
            auto run = [&](auto& solver) {
                if (!start.empty()) solver.restart(start);
                solver.solve(cb);
                for (auto& h : solver.history())
                    history.push_back(
                        {{"iteration", sweeps + h.iteration}, {"residual", h.residual}});
                sweeps += solver.iterations();
                residual = solver.residual();
                converged = solver.converged();
                B = solver.radiosity();
            };
            if (plan.method == SolvePlan::Method::gaussSeidel) {
                GaussSeidel gs(system, plan.iterative);
                run(gs);
            } else {
                Jacobi jacobi(system, plan.iterative);
                run(jacobi);
            }
            tSolve += clock.seconds() - t0;
            energy = system.energy(B);
            if (!plan.adaptive || pass >= plan.adaptivePasses) break;
            t0 = clock.seconds();
            Refinement r = subdivide(mesh, B, *plan.adaptive);
            tAdaptive += clock.seconds() - t0;
            if (r.split == 0) break;
            progress.note("adaptive pass " + std::to_string(pass + 1) + ": split " +
                          std::to_string(r.split) + " elements, now " +
                          std::to_string(mesh.elements.size()));
            start = inheritRadiosity(B, r);
            rows = std::make_unique<HemicubeRow>(mesh, plan.hemicube);
        }
        result["iterations"] = sweeps;
        result["residual"] = residual;
        result["converged"] = converged;
        result["history"] = history;
        result["tolerance"] = plan.iterative.tolerance;
    }
    progress.end();
    seconds["matrix"] = tMatrix;
    seconds["solve"] = tSolve;
    if (plan.adaptive) seconds["adaptive"] = tAdaptive;

    // Display and files
    t0 = clock.seconds();
    const std::vector<Radiosity> vertexB = vertexRadiosity(mesh, B);
    const double exposure = plan.exposure ? *plan.exposure : automaticExposure(mesh, B);
    // T-vertices (adaptive) are drawn through: no pixel cracks
    const DisplayMesh display = conformingDisplayMesh(mesh);
    // What the camera sees of each surface: mean radiance over its pixels (for a path tracer)
    std::vector<Rgb> seenSum(scene.surfaces.size(), Rgb(0.0));
    std::vector<long> seenPixels(scene.surfaces.size(), 0);
    if (!args.image.empty() || !args.hdr.empty()) {
        SceneRenderer renderer(display.mesh);
        renderer.setElementValues(display.elementValues(B));
        renderer.setVertexValues(display.vertexValues(vertexB, mesh));
        SceneStyle style;
        style.shading = plan.shading;
        style.tonemap.exposure = exposure;
        const int w = plan.size.width, h = plan.size.height;
        ImageF radiance = renderRadiance(renderer, plan.camera, w, h, style);
        if (!args.hdr.empty()) writePfm(args.hdr, radiance);
        if (!args.image.empty()) writePng(args.image, tonemapImage(radiance, style.tonemap));
        // An id image: each element drawn flat in (its surface + 1), read back as floats
        std::vector<Rgb> ids(display.mesh.elements.size());
        for (size_t i = 0; i < ids.size(); ++i)
            ids[i] = Rgb(double(display.mesh.elements[i].surface + 1));
        renderer.setElementValues(ids);
        SceneStyle idStyle;
        idStyle.shading = Shading::flat;
        idStyle.valueToRadiance = 1;
        ImageF idImage = renderRadiance(renderer, plan.camera, w, h, idStyle);
        for (size_t p = 0; p < size_t(w) * size_t(h); ++p) {
            const long id = std::lround(idImage.rgb[3 * p]) - 1;
            if (id < 0 || id >= long(scene.surfaces.size())) continue;
            seenSum[size_t(id)] +=
                Rgb(radiance.rgb[3 * p], radiance.rgb[3 * p + 1], radiance.rgb[3 * p + 2]);
            ++seenPixels[size_t(id)];
        }
    }
    if (!args.exportPly.empty())
        writePly(args.exportPly, display.mesh, display.vertexValues(vertexB, mesh), exposure);
    seconds["output"] = clock.seconds() - t0;
    seconds["total"] = clock.seconds();

    if (!args.stats.empty()) {
        nlohmann::json j;
        j["scene"] = scene.name;
        j["method"] = methodName(plan.method);
        j["form_factors"] = rows->name();
        j["hemicube"] = plan.hemicube.resolution;
        j["samples"] = plan.system.samples;
        j["patch_size"] = plan.mesh.patchSize;
        j["element_size"] = plan.mesh.elementSize;
        j["elements"] = mesh.elements.size();
        j["patches"] = mesh.patches.size();
        if (plan.adaptive) {
            j["adaptive"] = {{"threshold", plan.adaptive->threshold},
                             {"min_element_size", plan.adaptive->minSize},
                             {"elements_before", refinedFrom},
                             {"t_vertices", mesh.hanging.size()}};
        }
        for (auto& [k, v] : result.items()) j[k] = v;
        j["seconds"] = seconds;
        j["exposure"] = exposure;
        j["metres_per_unit"] = scene.metresPerUnit;
        j["energy_watts"] = {{"emitted", rgbJson(energy.emitted)},
                             {"absorbed", rgbJson(energy.absorbed)},
                             {"unshot", rgbJson(energy.unshot)},
                             {"escaped", rgbJson(energy.escaped())}};
        j["units"] = {
            {"radiosity", "W/m^2"}, {"radiance", "W/(m^2 sr)"}, {"area", "scene units^2"}};
        j["surfaces"] = surfaceSummary(scene, mesh, B);
        if (!args.image.empty() || !args.hdr.empty())
            for (size_t k = 0; k < scene.surfaces.size(); ++k) {
                const Rgb mean = seenPixels[k] > 0 ? seenSum[k] / double(seenPixels[k]) : Rgb(0.0);
                j["surfaces"][k]["camera_pixels"] = seenPixels[k];
                j["surfaces"][k]["camera_mean_radiance"] = rgbJson(mean);
            }
        writeFileAtomically(args.stats, j.dump(2) + "\n");
    }
    if (!result["converged"].get<bool>())
        progress.note("warning: stopped after --max-iterations " +
                      std::to_string(int(result["iterations"])) + " before reaching --tolerance");
    if (!args.quiet) {
        std::string line = "done in " + std::to_string(clock.seconds()).substr(0, 5) +
                           " s: " + std::to_string(mesh.elements.size()) + " elements, " +
                           std::to_string(int(result["iterations"])) +
                           (plan.method == SolvePlan::Method::progressive ? " shots" : " sweeps");
        std::fprintf(stderr, "%s\n", line.c_str());
    }
}

} // namespace

void addSolveCommand(CLI::App& app) {
    auto* cmd = app.add_subcommand(
        "solve", "Solve a scene's radiosity and write an image, HDR radiance, PLY, stats");
    auto a = std::make_shared<SolveArgs>();
    cmd->add_option("SCENE", a->scene, "an .obj file, or the name of a built-in scene")->required();
    cmd->add_option("--method", a->method, "progressive (default), gauss-seidel or jacobi");
    cmd->add_option("--order", a->order,
                    "progressive shooting order: largest (unshot power, default) or sequential");
    cmd->add_option("--hemicube", a->hemicube, "hemicube resolution R, even (default 128)");
    cmd->add_option("--samples", a->samples,
                    "k: hemicubes at k x k points of each shooter (default 1)");
    cmd->add_option(
        "--patch-size", a->patchSize,
        "largest patch edge, scene units (default 2 x element size; 0: one per polygon)");
    cmd->add_option("--element-size", a->elementSize,
                    "largest element edge, scene units (default diagonal/20; 0: one per patch)");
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
    cmd->add_option("--eye", a->eye, "camera position x,y,z (default: the scene's camera)");
    cmd->add_option("--target", a->target, "point looked at x,y,z");
    cmd->add_option("--up", a->up, "up direction x,y,z");
    cmd->add_option("--fov", a->fov, "vertical field of view, degrees");
    cmd->add_option("--shading", a->shading, "flat or gouraud (default)");
    cmd->add_option("--exposure", a->exposure,
                    "display value = exposure x radiance (default: automatic)");
    cmd->add_option("--stats", a->stats, "write a JSON summary");
    cmd->add_option("--export", a->exportPly,
                    "write the mesh with vertex colours and radiosity (PLY)");
    cmd->add_flag("--quiet", a->quiet, "no progress line");
    cmd->callback([a] { runSolve(*a); });
}

} // namespace rad
