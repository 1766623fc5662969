// radiosity formfactors SCENE: the matrix of form factors F[i][j] between the polygons of a
// scene (one patch per polygon, no meshing), by the hemicube (with occlusion), the exact point
// formula (no occlusion) or Monte Carlo (area to area, with occlusion).
#include "command_support.h"
#include "commands.h"

#include "core/base/error.h"
#include "core/formfactors/formfactor_analytic.h"
#include "core/formfactors/montecarlo.h"
#include "core/io/text_parse.h"
#include "core/scene/builtin_scenes.h"
#include "core/solvers/radiosity_system.h"
#include "gl/hemicube_renderer.h"
#include "shell/common/headless.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <memory>
#include <string>

namespace rad {

namespace {

struct FormFactorsOptions {
    std::string scene;
    std::string method = "hemicube";
    std::string resolution = "128";    // --hemicube R
    std::string samples = "1";         // --samples K
    std::string rays = "1000000";      // --rays N
    std::string seed = "1";            // --seed S
    std::string matrixMemory = "1024"; // --matrix-memory MiB
    bool json = false;
};

struct NamedPatch {
    std::string name;
    Polygon polygon;
};

// One patch per polygon; "surface#k" when the surface has several.
std::vector<NamedPatch> patchesOf(const Scene& scene) {
    std::vector<NamedPatch> out;
    for (const Surface& s : scene.surfaces)
        for (size_t k = 0; k < s.polygons.size(); ++k)
            out.push_back(
                {s.polygons.size() > 1 ? s.name + "#" + std::to_string(k) : s.name, s.polygons[k]});
    return out;
}

// The numbers of the options, checked.
struct FormFactorsPlan {
    long R = 0, K = 0, N = 0, S = 0; // --hemicube, --samples, --rays, --seed
};

FormFactorsPlan checkOptions(const FormFactorsOptions& o) {
    // Validate every option before any work, each with a message that names it.
    if (o.method != "hemicube" && o.method != "analytic" && o.method != "montecarlo")
        throw InputError("--method: '" + o.method +
                         "' is not one of hemicube, analytic, montecarlo");
    FormFactorsPlan p;
    const long maxR = std::min<long>(HemicubeSettings::maxResolution, maxHeadlessSize() / 2);
    p.R = parseInteger(o.resolution, "--hemicube", 2, maxR);
    if (p.R % 2 != 0)
        throw InputError("--hemicube: " + o.resolution +
                         " is odd; the side faces are R x R/2, so R must be even");
    p.K = parseInteger(o.samples, "--samples", 1, 1000);
    p.N = parseInteger(o.rays, "--rays", 1, 1000000000000L);
    p.S = parseInteger(o.seed, "--seed", 0, 0x7FFFFFFFFFFFFFFFL);
    return p;
}

// The matrix (and its JSON) is refused before any of it is computed, as for the solvers:
// F in double, Monte Carlo's errors beside it, a JSON value and its text per entry.
void checkMatrixMemory(const FormFactorsOptions& o, size_t n) {
    SystemOptions memory;
    const double mib = parseNumber(o.matrixMemory, "--matrix-memory");
    if (!(mib > 0 && mib <= 1099511627776.0))
        throw InputError("--matrix-memory: expected a size in MiB in (0, 2^40], got '" +
                         o.matrixMemory + "'");
    memory.memoryLimit = std::uint64_t(mib * 1024 * 1024);
    memory.raiseHint = "raise it with --matrix-memory MiB, or use a scene with fewer polygons";
    const std::uint64_t perEntry =
        sizeof(double) + (o.method == "montecarlo" ? sizeof(double) : 0) + (o.json ? 16 + 24 : 0);
    checkMatrixBytes(std::uint64_t(n) * std::uint64_t(n) * perEntry,
                     "the form-factor matrix of " + std::to_string(n) + " patches" +
                         (o.json ? " with its JSON" : ""),
                     memory);
}

// One row per sending patch (and Monte Carlo's standard errors beside them).
void computeRows(const FormFactorsOptions& o, const FormFactorsPlan& p,
                 const std::vector<Polygon>& polygons, std::vector<std::vector<double>>& F,
                 std::vector<std::vector<double>>& errors) {
    const size_t n = polygons.size();
    F.assign(n, {});
    const int K = int(p.K);
    if (o.method == "hemicube") {
        const auto context = makeHeadlessContext(16, 16);
        HemicubeSettings settings;
        settings.resolution = int(p.R);
        HemicubeRenderer renderer(polygons, settings);
        HemicubeRow row(renderer);
        for (size_t i = 0; i < n; ++i) row.computeRow({polygons[i], K, {int(i)}, {}}, F[i]);
    } else if (o.method == "analytic") {
        AnalyticRow row(polygons);
        for (size_t i = 0; i < n; ++i) row.computeRow({polygons[i], K, {int(i)}, {}}, F[i]);
    } else {
        MonteCarloOptions mc;
        mc.rays = p.N;
        mc.seed = uint64_t(p.S);
        MonteCarloRow row(polygons, mc);
        errors.resize(n);
        for (size_t i = 0; i < n; ++i) {
            row.computeRow({polygons[i], K, {int(i)}, {}}, F[i]);
            errors[i] = row.standardErrors();
        }
    }
}

void printJson(const FormFactorsOptions& o, const FormFactorsPlan& p,
               const std::vector<NamedPatch>& patches, const std::vector<std::vector<double>>& F) {
    nlohmann::ordered_json j;
    j["method"] = o.method;
    j["resolution"] =
        o.method == "hemicube" ? nlohmann::ordered_json(p.R) : nlohmann::ordered_json(nullptr);
    j["patches"] = nlohmann::ordered_json::array();
    for (auto& patch : patches)
        j["patches"].push_back({{"name", patch.name}, {"area", patch.polygon.area}});
    j["F"] = F;
    std::printf("%s\n", j.dump().c_str());
}

// A readable table: one row per sending patch, its sum last.
void printTable(const FormFactorsOptions& o, const FormFactorsPlan& p, const Scene& scene,
                const std::vector<NamedPatch>& patches, const std::vector<std::vector<double>>& F,
                const std::vector<std::vector<double>>& errors) {
    const size_t n = patches.size();
    std::printf("form factors of %s by %s", scene.name.c_str(), o.method.c_str());
    if (o.method == "hemicube")
        std::printf(" (R = %ld, %ld x %ld samples per patch)", p.R, p.K, p.K);
    if (o.method == "analytic")
        std::printf(" (no occlusion, %ld x %ld samples per patch)", p.K, p.K);
    if (o.method == "montecarlo")
        std::printf(" (%ld rays per patch, seed %ld; standard errors below)", p.N, p.S);
    std::printf("\nF[i][j]: fraction of the energy leaving patch i that reaches patch j\n");
    std::printf("%4s %-18s %12s", "i", "patch", "area");
    for (size_t j = 0; j < n; ++j) std::printf(" %9zu", j);
    std::printf(" %9s\n", "sum");
    for (size_t i = 0; i < n; ++i) {
        double sum = 0;
        std::printf("%4zu %-18s %12.6g", i, patches[i].name.c_str(), patches[i].polygon.area);
        for (size_t j = 0; j < n; ++j) std::printf(" %9.6f", F[i][j]), sum += F[i][j];
        std::printf(" %9.6f\n", sum);
        if (!errors.empty()) {
            std::printf("%4s %-18s %12s", "", "  +- (1 s.e.)", "");
            for (size_t j = 0; j < n; ++j) std::printf(" %9.6f", errors[i][j]);
            std::printf("\n");
        }
    }
}

void run(const FormFactorsOptions& o) {
    const FormFactorsPlan plan = checkOptions(o);
    Scene scene = loadCommandScene(o.scene);
    const std::vector<NamedPatch> patches = patchesOf(scene);
    std::vector<Polygon> polygons;
    for (auto& p : patches) polygons.push_back(p.polygon);
    checkMatrixMemory(o, patches.size());
    std::vector<std::vector<double>> F, errors;
    computeRows(o, plan, polygons, F, errors);
    if (o.json)
        printJson(o, plan, patches, F);
    else
        printTable(o, plan, scene, patches, F, errors);
}

} // namespace

void addFormFactorsCommand(CLI::App& app) {
    auto* cmd = app.add_subcommand(
        "formfactors",
        "Form factors F[i][j] between the polygons of a scene (one patch per polygon)");
    auto o = std::make_shared<FormFactorsOptions>();
    cmd->add_option("SCENE", o->scene, "an .obj file, or the name of a built-in scene")->required();
    cmd->add_option("--method", o->method,
                    "hemicube (with occlusion), analytic (exact point values, no "
                    "occlusion) or montecarlo (area to area, with occlusion)")
        ->default_str("hemicube");
    cmd->add_option("--hemicube", o->resolution,
                    "hemicube resolution R: even, cells along the top face")
        ->default_str("128");
    cmd->add_option("--samples", o->samples,
                    "K: K x K sample points per sending patch (1: its centre)")
        ->default_str("1");
    cmd->add_option("--rays", o->rays, "Monte Carlo: rays per sending patch")
        ->default_str("1000000");
    cmd->add_option("--seed", o->seed, "Monte Carlo: seed of the random numbers")->default_str("1");
    cmd->add_option("--matrix-memory", o->matrixMemory,
                    "largest matrix F (with its JSON), MiB (default 1024)")
        ->default_str("1024");
    cmd->add_flag("--json", o->json,
                  "print {\"method\", \"resolution\", \"patches\", \"F\"} as JSON");
    cmd->callback([o] { run(*o); });
}

} // namespace rad
