// radiosity compare SCENE solved.pfm reference.pfm: how far a solved image is from a reference
// (e.g. `radiosity pathtrace`) of the same scene and view. Measures, over the pixels of each
// surface that are away from its silhouette and boundaries (core/render/path_tracer.h,
// surfacePixelMeans: the centre ray of the pixel and its 8 neighbours meet the same flat piece
// of the same surface, so silhouettes, boundaries and folds are left out):
//  - per surface, the camera-seen mean radiance of each band, and its relative error, counted
//    in the worst when the reference band is above 5% of the brightest non-emitting band;
//  - the image RMSE: root-mean-square of the per-pixel, per-band difference over those pixels of
//    the non-emitting surfaces, relative to the reference's mean over the same pixels;
//  - the local error: over the --block x --block tiles (default 16) lying inside one flat piece
//    of one non-emitting surface, the relative error of each tile's mean luminance (worst and
//    95th percentile printed; every tile in the JSON).
// Prints a table, or JSON with --json; --max-error, --max-rmse and --max-block-error make it a
// check (exit 1).
#include "camera_args.h"
#include "command_support.h"
#include "commands.h"

#include "core/base/error.h"
#include "core/display/tonemap.h"
#include "core/io/image.h"
#include "core/io/output_set.h"
#include "core/io/text_parse.h"
#include "core/render/path_tracer.h"
#include "core/scene/builtin_scenes.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>

namespace rad {

namespace {

struct CompareArgs {
    std::string scene, solved, reference;
    CameraArgs camera;
    std::string maxError, maxRmse, maxBlockError;
    std::string block = "16"; // the side of the blocks of the local error, pixels
    std::string reference2;   // a second reference, independent noise: the RMSE less its noise
    bool json = false;
};

// --max-error and --max-rmse, checked before any work: none (a negative number) or a fraction
// >= 0 (0 asks for identical images).
struct Thresholds {
    std::optional<double> maxError, maxRmse, maxBlockError;
};

std::optional<double> thresholdOption(const std::string& text, const std::string& option) {
    if (text.empty()) return std::nullopt;
    const double x = parseNumber(text, option);
    if (!(x >= 0))
        throw InputError(option + ": expected a fraction >= 0 (0.05 is 5%), got '" + text + "'");
    return x;
}

// A PFM whose every value is a finite number: a NaN or an infinity has no error to measure, and
// would pass every threshold (a comparison with NaN is false).
ImageF readFinitePfm(const std::string& path) {
    ImageF im = readPfm(path);
    size_t bad = 0;
    for (float x : im.rgb) bad += !std::isfinite(x);
    if (bad > 0)
        throw InputError(path + ": " + std::to_string(bad) +
                         " values are NaN or infinite: compare needs finite radiances");
    return im;
}

// The images read and checked: the same size, the second reference as the first if none.
struct CompareImages {
    ImageF solved, reference, second;
};

CompareImages readImages(const CompareArgs& a) {
    CompareImages im{readFinitePfm(a.solved), readFinitePfm(a.reference), {}};
    im.second = a.reference2.empty() ? im.reference : readFinitePfm(a.reference2);
    const ImageF &solved = im.solved, &reference = im.reference;
    if (im.second.width != reference.width || im.second.height != reference.height)
        throw InputError(a.reference2 + ": not the size of " + a.reference);
    if (solved.width != reference.width || solved.height != reference.height)
        throw InputError(a.solved + " is " + std::to_string(solved.width) + "x" +
                         std::to_string(solved.height) + " but " + a.reference + " is " +
                         std::to_string(reference.width) + "x" + std::to_string(reference.height) +
                         ": compare needs the same size");
    return im;
}

// Per surface, the mean of its interior pixels in both images, and whether it emits.
struct SurfaceMeans {
    std::vector<int> ids;    // per pixel: the surface
    std::vector<int> pieces; // per pixel: the flat piece of it (folds are left out)
    std::vector<Rgb> mine, ref;
    std::vector<int> counts;
    std::vector<char> emits;
    double brightest = 0; // the brightest band of a non-emitting surface in the reference
};

SurfaceMeans surfaceMeansOf(const Scene& scene, const Camera& camera, const CompareImages& im) {
    SurfaceMeans m;
    const int surfaces = int(scene.surfaces.size());
    // Pixels inside one flat piece of one surface: a pixel on a fold (a block's top against its
    // side) mixes two very different radiances in the tracer's pixel-wide samples, and the
    // rasterised image shows one of them
    m.ids = cameraSurfaceIds(scene, camera, im.solved.width, im.solved.height);
    m.pieces = cameraSurfaceIds(scene, camera, im.solved.width, im.solved.height, true);
    surfacePixelMeans(im.solved, m.ids, surfaces, m.mine, m.counts, &m.pieces);
    surfacePixelMeans(im.reference, m.ids, surfaces, m.ref, m.counts, &m.pieces);
    for (int s = 0; s < surfaces; ++s) {
        const Rgb e = scene.materialOf(scene.surfaces[size_t(s)]).emission;
        m.emits.push_back(e.r > 0 || e.g > 0 || e.b > 0);
    }
    for (int s = 0; s < surfaces; ++s)
        if (m.counts[size_t(s)] > 0 && !m.emits[size_t(s)])
            m.brightest =
                std::max({m.brightest, m.ref[size_t(s)].r, m.ref[size_t(s)].g, m.ref[size_t(s)].b});
    return m;
}

// The image RMSE over the interior pixels of the non-emitting surfaces, relative to the
// reference's mean there (less the references' noise when there are two), and that noise.
struct ImageError {
    double rmse = 0, referenceNoise = 0;
};

ImageError imageError(const CompareArgs& a, const CompareImages& im, const SurfaceMeans& m) {
    const int w = im.solved.width, h = im.solved.height;
    double sq = 0, sum = 0, n = 0, cross = 0, noise = 0;
    for (int y = 1; y + 1 < h; ++y)
        for (int x = 1; x + 1 < w; ++x) {
            const int s = m.ids[size_t(y) * size_t(w) + size_t(x)];
            if (s < 0 || m.emits[size_t(s)] || !interiorPixel(m.ids, &m.pieces, w, h, x, y))
                continue;
            const float *p = im.solved.at(x, y), *q = im.reference.at(x, y),
                        *q2 = im.second.at(x, y);
            for (int c = 0; c < 3; ++c) {
                sq += double(p[c] - q[c]) * (p[c] - q[c]), sum += q[c];
                // Two references with independent noise: E[(p - q)(p - q2)] is the squared
                // error against the noiseless image; (q - q2)² / 2 the squared noise of one
                cross += double(p[c] - q[c]) * (p[c] - q2[c]);
                noise += 0.5 * double(q[c] - q2[c]) * (q[c] - q2[c]);
            }
            n += 3;
        }
    if (n == 0) throw InputError(a.scene + ": no surface's interior pixels are in view");
    const double meanRef = std::max(sum / n, 1e-300);
    ImageError e;
    e.rmse = a.reference2.empty() ? std::sqrt(sq / n) / meanRef
                                  : std::sqrt(std::max(0.0, cross / n)) / meanRef;
    e.referenceNoise = std::sqrt(noise / n) / meanRef;
    return e;
}

// Local error: the image tiled in blocks of b x b pixels from its top-left corner; a block every
// pixel of which is interior to one flat piece of one non-emitting surface is measured by the
// relative error of its mean luminance against the reference's (the mean of both references when
// there are two, which halves the variance of their noise).
struct BlockError {
    int x = 0, y = 0; // top-left pixel
    int surface = -1;
    double error = 0; // relative, signed
};

std::vector<BlockError> blockErrors(const CompareImages& im, const SurfaceMeans& m, int b,
                                    bool twoReferences) {
    const int w = im.solved.width, h = im.solved.height;
    auto lum = [](const float* p) { return luminance(Rgb(p[0], p[1], p[2])); };
    std::vector<BlockError> out;
    for (int by = 0; by + b <= h; by += b)
        for (int bx = 0; bx + b <= w; bx += b) {
            const int s = m.ids[size_t(by) * size_t(w) + size_t(bx)];
            if (s < 0 || m.emits[size_t(s)]) continue;
            double mine = 0, ref = 0;
            bool inside = true;
            for (int y = by; y < by + b && inside; ++y)
                for (int x = bx; x < bx + b && inside; ++x) {
                    const size_t p = size_t(y) * size_t(w) + size_t(x);
                    inside = m.ids[p] == s &&
                             m.pieces[p] == m.pieces[size_t(by) * size_t(w) + size_t(bx)] &&
                             interiorPixel(m.ids, &m.pieces, w, h, x, y);
                    mine += lum(im.solved.at(x, y));
                    ref += twoReferences
                               ? 0.5 * (lum(im.reference.at(x, y)) + lum(im.second.at(x, y)))
                               : lum(im.reference.at(x, y));
                }
            if (inside && ref > 0) out.push_back({bx, by, s, mine / ref - 1});
        }
    return out;
}

// The blocks' summary (worst, 95th percentile of |error|) and, in JSON, every block.
void blockSummary(const CompareArgs& a, const Scene& scene, const std::vector<BlockError>& blocks,
                  int b, nlohmann::json& j) {
    std::vector<double> magnitude;
    nlohmann::json list = nlohmann::json::array();
    const BlockError* worst = nullptr;
    for (const BlockError& e : blocks) {
        magnitude.push_back(std::fabs(e.error));
        if (!worst || std::fabs(e.error) > std::fabs(worst->error)) worst = &e;
        list.push_back({{"x", e.x},
                        {"y", e.y},
                        {"surface", scene.surfaces[size_t(e.surface)].name},
                        {"error", e.error}});
    }
    std::sort(magnitude.begin(), magnitude.end());
    const double p95 = magnitude.empty()
                           ? 0
                           : magnitude[std::min(magnitude.size() - 1, magnitude.size() * 95 / 100)];
    j["blocks"] = {{"size", b}, {"count", blocks.size()}, {"p95", p95}, {"list", list}};
    if (worst)
        j["blocks"]["worst"] = {{"x", worst->x},
                                {"y", worst->y},
                                {"surface", scene.surfaces[size_t(worst->surface)].name},
                                {"error", worst->error}};
    if (!a.json && worst)
        std::printf("blocks %dx%d inside one surface: %zu, worst %+.2f%% (%s at %d,%d), 95th "
                    "percentile %.2f%%\n",
                    b, b, blocks.size(), 100 * worst->error,
                    scene.surfaces[size_t(worst->surface)].name.c_str(), worst->x, worst->y,
                    100 * p95);
}

// The per-surface table (printed unless --json) and its JSON; the worst error and its surface.
double surfaceErrors(const CompareArgs& a, const Scene& scene, const SurfaceMeans& m,
                     nlohmann::json& j, std::string& worstName) {
    j["surfaces"] = nlohmann::json::array();
    double worst = 0;
    if (!a.json)
        std::printf("%-14s %7s  %-30s %s\n", "surface", "pixels", "error R G B (reference)", "");
    for (size_t s = 0; s < scene.surfaces.size(); ++s) {
        const std::string& name = scene.surfaces[s].name;
        if (m.counts[s] == 0) continue;
        const double mine[3] = {m.mine[s].r, m.mine[s].g, m.mine[s].b};
        const double r[3] = {m.ref[s].r, m.ref[s].g, m.ref[s].b};
        nlohmann::json err = nlohmann::json::array();
        std::string line;
        double surfaceWorst = 0;
        for (int c = 0; c < 3; ++c) {
            const double e = r[c] > 0 ? mine[c] / r[c] - 1 : 0;
            const bool counted = r[c] > 0.05 * m.brightest;
            err.push_back(counted ? nlohmann::json(e) : nlohmann::json(nullptr));
            char buf[32];
            if (counted)
                std::snprintf(buf, sizeof buf, "%+7.2f%% ", 100 * e);
            else
                std::snprintf(buf, sizeof buf, "%7s  ", "-");
            line += buf;
            if (counted && std::fabs(e) > std::fabs(surfaceWorst)) surfaceWorst = e;
        }
        if (std::fabs(surfaceWorst) > std::fabs(worst)) worst = surfaceWorst, worstName = name;
        j["surfaces"].push_back({{"name", name},
                                 {"pixels", m.counts[s]},
                                 {"mean", {mine[0], mine[1], mine[2]}},
                                 {"reference", {r[0], r[1], r[2]}},
                                 {"error", err},
                                 {"emits", bool(m.emits[s])}});
        if (!a.json)
            std::printf("%-14s %7d  %s (%.4g %.4g %.4g)\n", name.c_str(), m.counts[s], line.c_str(),
                        r[0], r[1], r[2]);
    }
    return worst;
}

void runCompare(const CompareArgs& a) {
    const Thresholds limits{thresholdOption(a.maxError, "--max-error"),
                            thresholdOption(a.maxRmse, "--max-rmse"),
                            thresholdOption(a.maxBlockError, "--max-block-error")};
    const int b = int(parseInteger(a.block, "--block", 2, 4096));
    Scene scene = loadCommandScene(a.scene);
    scene.validate();
    const Camera camera = checkCamera(a.camera, scene);
    const CompareImages im = readImages(a);
    const SurfaceMeans means = surfaceMeansOf(scene, camera, im);
    const ImageError e = imageError(a, im, means);

    nlohmann::json j;
    j["rmse"] = e.rmse;
    if (!a.reference2.empty()) j["reference_noise"] = e.referenceNoise;
    std::string worstName;
    const double worst = surfaceErrors(a, scene, means, j, worstName);
    j["worst"] = {{"surface", worstName}, {"error", worst}};
    if (!a.json)
        std::printf("worst surface: %s %+.2f%%   image RMSE: %.2f%%%s\n", worstName.c_str(),
                    100 * worst, 100 * e.rmse,
                    a.reference2.empty()
                        ? ""
                        : ("  (less the references' noise, " +
                           std::to_string(100 * e.referenceNoise).substr(0, 4) + "% per pixel)")
                              .c_str());
    const std::vector<BlockError> blocks = blockErrors(im, means, b, !a.reference2.empty());
    blockSummary(a, scene, blocks, b, j);
    if (a.json) std::cout << j.dump(2) << "\n";
    double blockWorst = 0;
    for (const BlockError& block : blocks)
        blockWorst = std::max(blockWorst, std::fabs(block.error));
    // Written so that a NaN fails: it is within no limit
    bool failed = false;
    if (limits.maxError && !(std::fabs(worst) <= *limits.maxError)) failed = true;
    if (limits.maxRmse && !(e.rmse <= *limits.maxRmse)) failed = true;
    if (limits.maxBlockError && !(blockWorst <= *limits.maxBlockError)) failed = true;
    if (failed)
        throw InputError("the solved image is farther from the reference than --max-error / "
                         "--max-rmse / --max-block-error allow");
}

} // namespace

void addCompareCommand(CLI::App& app) {
    auto* cmd = app.add_subcommand(
        "compare", "Per-surface error and image RMSE of a solved HDR image against a reference");
    auto a = std::make_shared<CompareArgs>();
    cmd->add_option("SCENE", a->scene, "the scene both images show")->required();
    cmd->add_option("SOLVED", a->solved, "the image to judge (PFM, e.g. solve --hdr)")->required();
    cmd->add_option("REFERENCE", a->reference, "the reference (PFM, e.g. pathtrace --hdr)")
        ->required();
    CameraArgs& c = a->camera;
    cmd->add_option("--eye", c.eye, "camera position x,y,z (as given to solve and pathtrace)");
    cmd->add_option("--target", c.target, "point looked at x,y,z");
    cmd->add_option("--up", c.up, "up direction x,y,z");
    cmd->add_option("--fov", c.fov, "vertical field of view, degrees");
    cmd->add_option("--max-error", a->maxError,
                    "fail (exit 1) when a surface's worst band error exceeds this fraction");
    cmd->add_option("--max-rmse", a->maxRmse, "fail (exit 1) when the image RMSE exceeds this");
    cmd->add_option("--block", a->block,
                    "side of the blocks of the local error, pixels (default 16): blocks inside "
                    "one surface, their mean luminance against the reference's");
    cmd->add_option("--max-block-error", a->maxBlockError,
                    "fail (exit 1) when a block's error exceeds this fraction");
    cmd->add_option("--reference2", a->reference2,
                    "a second reference with independent noise (pathtrace --seed 2): the RMSE "
                    "is then that of the noiseless reference");
    cmd->add_flag("--json", a->json, "print the measures as JSON");
    cmd->callback([a] { runCompare(*a); });
}

} // namespace rad
