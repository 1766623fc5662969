// Fuzzes `radiosity solve` end to end, in one process: the command's own option checking, scene
// loading, meshing, hemicube form factors in an OSMesa context (shell/common/headless.h),
// the solve, the adaptive passes and every output. The input is an OBJ text, then optionally
//   ===MTL===    and the text of fuzz.mtl (saved beside the OBJ, for `mtllib fuzz.mtl`)
//   ===ARGS===   and one option a line: --name=value, or --flag
// Any outcome but a finished run, a usage error or a refusal (InputError, GlContextError, out
// of memory) is a bug: a crash, another exception, a sanitizer report, a hang.
//
// A tiny budget keeps each run well under a second: the harness runs at most kMaxPolygons
// polygons meshed into at most kMaxElements elements, a few shots or sweeps, a small hemicube
// and image, one adaptive pass; an input asking for more is not run. Outputs go to a private
// folder whatever path the input names.
#include "commands.h"

#include "core/base/error.h"
#include "core/io/text_parse.h"
#include "core/mesh/mesh.h"
#include "core/scene/builtin_scenes.h"
#include "gl/context_check.h"

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <new>
#include <string>
#include <vector>

namespace {

// The budget of one run
constexpr std::size_t kMaxPolygons = 48;
constexpr std::size_t kMaxElements = 200;
constexpr long kMaxShots = 40;       // --max-iterations: shots, or sweeps of a matrix method
constexpr long kMaxHemicube = 32;    // --hemicube R
constexpr long kMaxPixels = 64 * 64; // --size
constexpr long kMaxSamples = 2;      // --samples
constexpr double kMaxMatrixMiB = 64; // --matrix-memory
constexpr long kMaxPasses = 1;       // --adaptive-passes

// The options the input may give (the outputs' paths are the harness's), and the flags.
const char* const kValueOptions[] = {"--method",
                                     "--order",
                                     "--hemicube",
                                     "--patch-size",
                                     "--element-size",
                                     "--adaptive",
                                     "--adaptive-passes",
                                     "--min-element-size",
                                     "--tolerance",
                                     "--max-iterations",
                                     "--matrix-memory",
                                     "--samples",
                                     "--size",
                                     "--eye",
                                     "--target",
                                     "--up",
                                     "--fov",
                                     "--shading",
                                     "--exposure"};
const char* const kOutputs[] = {"--image", "--hdr", "--stats", "--export"};

const std::filesystem::path& folder() {
    static const std::filesystem::path dir = [] {
        char name[] = "/tmp/fuzz_solve.XXXXXX";
        if (!mkdtemp(name)) std::abort();
        return std::filesystem::path(name);
    }();
    return dir;
}

void save(const std::filesystem::path& path, const std::string& text) {
    std::ofstream(path, std::ios::binary) << text;
}

// The part of `input` between `marker` and the next marker (or the end); erased from `input`.
bool cut(std::string& input, const std::string& marker, std::string& part) {
    const std::size_t at = input.find(marker);
    if (at == std::string::npos) return false;
    std::size_t end = input.find("\n===", at + marker.size());
    end = end == std::string::npos ? input.size() : end + 1;
    part = input.substr(at + marker.size(), end - at - marker.size());
    input.erase(at, end - at);
    return true;
}

// Parsed as the command parses it; nullopt-like false when it does not parse (the command will
// refuse it, cheaply).
bool number(const std::string& text, double& x) {
    try {
        x = rad::parseNumber(text, "fuzz");
        return true;
    } catch (const rad::InputError&) {
        return false;
    }
}
bool integer(const std::string& text, long& n) {
    try {
        n = rad::parseInteger(text, "fuzz", -(1L << 62), 1L << 62);
        return true;
    } catch (const rad::InputError&) {
        return false;
    }
}

// Within the budget: false when the run would be larger than a tiny one.
bool withinBudget(const std::map<std::string, std::string>& o, const std::string& objPath) {
    long n = 0;
    double x = 0;
    auto has = [&](const char* name) { return o.count(name) > 0; };
    auto at = [&](const char* name) { return o.at(name); };
    if (has("--max-iterations") && integer(at("--max-iterations"), n) && n > kMaxShots)
        return false;
    if (has("--hemicube") && integer(at("--hemicube"), n) && n > kMaxHemicube) return false;
    if (has("--samples") && integer(at("--samples"), n) && n > kMaxSamples) return false;
    if (has("--adaptive-passes") && integer(at("--adaptive-passes"), n) && n > kMaxPasses)
        return false;
    if (has("--matrix-memory") && number(at("--matrix-memory"), x) && x > kMaxMatrixMiB)
        return false;
    if (has("--size")) try {
            const rad::ImageSize s = rad::parseImageSize(at("--size"), "fuzz", 1 << 20);
            if (long(s.width) * long(s.height) > kMaxPixels) return false;
        } catch (const rad::InputError&) {
        }
    // The mesh: sizes as the command chooses them, then counted
    rad::Scene scene;
    try {
        scene = rad::loadSceneArgument(objPath);
    } catch (const rad::InputError&) {
        return true; // refused at load: cheap
    }
    std::size_t polygons = 0;
    for (const rad::Surface& s : scene.surfaces) polygons += s.polygons.size();
    if (polygons > kMaxPolygons) return false;
    const double diagonal = scene.bounds().diagonal();
    double element = 0, patch = 0, smallest = 0;
    const bool hasElement = has("--element-size") && number(at("--element-size"), element);
    const bool hasPatch = has("--patch-size") && number(at("--patch-size"), patch);
    if (!hasElement) element = hasPatch ? patch / 2 : diagonal / 20;
    if (!hasPatch) patch = 2 * element;
    if (!(diagonal > 0) || !(diagonal < 1e30)) return true; // refused by the scene's checks
    for (double size : {element, patch})
        if (!(size == 0 || size >= diagonal / 16)) return false; // not too fine to count
    if (has("--min-element-size") && number(at("--min-element-size"), smallest) &&
        !(smallest >= diagonal / 64))
        return false;
    try {
        const rad::Mesh mesh = rad::meshScene(scene, {patch, element});
        return mesh.elements.size() <= kMaxElements;
    } catch (const rad::InputError&) {
        return true;
    }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    std::string input(reinterpret_cast<const char*>(data), size), mtl, args;
    const bool hasMtl = cut(input, "===MTL===\n", mtl);
    cut(input, "===ARGS===\n", args);
    const std::filesystem::path dir = folder();
    const std::string objPath = (dir / "scene.obj").string();
    save(objPath, input);
    std::filesystem::remove(dir / "fuzz.mtl");
    if (hasMtl) save(dir / "fuzz.mtl", mtl);

    // The options: the input's, then the budget's defaults and the outputs in the folder
    std::vector<std::string> argv{"radiosity", "solve", objPath};
    std::map<std::string, std::string> given;
    std::size_t start = 0;
    while (start < args.size()) {
        std::size_t end = args.find('\n', start);
        if (end == std::string::npos) end = args.size();
        const std::string line = args.substr(start, end - start);
        start = end + 1;
        const std::string name = line.substr(0, line.find('='));
        const std::string value =
            line.find('=') == std::string::npos ? "" : line.substr(name.size() + 1);
        for (const char* option : kValueOptions)
            if (name == option) argv.push_back(line), given[name] = value;
        for (const char* output : kOutputs)
            if (name == output)
                argv.push_back(name + "=" + (dir / ("out" + name.substr(1))).string()),
                    given[name] = "";
        if (name == "--quiet" && !given.count(name)) argv.push_back(name), given[name] = "";
    }
    if (!withinBudget(given, objPath)) return -1; // not added to the corpus
    const std::pair<const char*, const char*> budget[] = {{"--max-iterations", "20"},
                                                          {"--hemicube", "16"},
                                                          {"--size", "32x32"},
                                                          {"--adaptive-passes", "1"},
                                                          {"--matrix-memory", "64"}};
    for (auto [name, value] : budget)
        if (!given.count(name)) argv.push_back(std::string(name) + "=" + value);
    if (!given.count("--quiet")) argv.push_back("--quiet");

    std::vector<const char*> pointers;
    for (const std::string& a : argv) pointers.push_back(a.c_str());
    CLI::App app{"radiosity", "radiosity"};
    app.require_subcommand(1);
    rad::addSolveCommand(app);
    try {
        app.parse(int(pointers.size()), pointers.data());
    } catch (const CLI::ParseError&) {
    } catch (const rad::InputError&) {
    } catch (const rad::GlContextError&) {
    } catch (const std::bad_alloc&) {
    }
    for (const char* output : kOutputs)
        std::filesystem::remove(dir / ("out" + std::string(output).substr(1)));
    return 0;
}
