// radiosity pathtrace SCENE --hdr ref.pfm: the reference image of a scene, rendered by the path
// tracer (core/render/path_tracer.h: no mesh, no form factor), in the units of `solve --hdr`
// (radiance B/pi per pixel), from the same camera options, for `radiosity compare`.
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

#include <cstdio>
#include <memory>
#include <optional>

namespace rad {

namespace {

struct PathTraceArgs {
    std::string scene;
    CameraArgs camera;
    std::string spp = "256", seed = "1";
    std::string hdr, image, exposure;
    bool quiet = false;
};

void runPathTrace(const PathTraceArgs& a) {
    Scene scene = loadCommandScene(a.scene);
    scene.validate();
    const Camera camera = checkCamera(a.camera, scene);
    const ImageSize size = checkImageSize(a.camera);
    PathTraceOptions o;
    o.width = size.width, o.height = size.height;
    o.samplesPerPixel = int(parseInteger(a.spp, "--spp", 1, 1 << 20));
    o.seed = std::uint64_t(parseInteger(a.seed, "--seed", 0, 1L << 62));
    if (a.hdr.empty() && a.image.empty())
        throw InputError("nothing to write: give --hdr FILE.pfm and/or --image FILE.png");
    const std::optional<double> exposure = exposureOption(a.exposure);
    OutputSet out;
    std::optional<size_t> hdr, image;
    if (!a.hdr.empty()) hdr = out.add("--hdr", a.hdr);
    if (!a.image.empty()) image = out.add("--image", a.image);

    const PathTracer tracer(scene);
    const PathTraceImage r = tracer.render(camera, o, [&](double f) {
        if (!a.quiet) std::fprintf(stderr, "\rpathtrace %3.0f%%", 100 * f);
    });
    if (hdr) out.stage(*hdr, pfmBytes(r.radiance));
    if (image) {
        // Display value = exposure x radiance; by default the 95th percentile of the pixels
        // maps to 0.9 of the range (as solve does with its elements)
        std::vector<double> lum;
        for (size_t p = 0; p < r.radiance.rgb.size() / 3; ++p)
            lum.push_back(luminance(
                Rgb(r.radiance.rgb[3 * p], r.radiance.rgb[3 * p + 1], r.radiance.rgb[3 * p + 2])));
        Tonemap t;
        t.exposure = exposure ? *exposure : autoExposure(lum, 0.95, 0.9);
        out.stage(*image, pngBytes(tonemapImage(r.radiance, t)));
    }
    out.commit();
    if (!a.quiet)
        std::fprintf(stderr, "\rdone in %.1f s: %dx%d, %d paths per pixel, %.3g rays\n", r.seconds,
                     o.width, o.height, o.samplesPerPixel, r.raysCast);
}

} // namespace

void addPathTraceCommand(CLI::App& app) {
    auto* cmd = app.add_subcommand(
        "pathtrace", "Render a reference image with the path tracer (no mesh, no form factors)");
    auto a = std::make_shared<PathTraceArgs>();
    cmd->add_option("SCENE", a->scene, "an .obj file, or the name of a built-in scene")->required();
    addCameraOptions(*cmd, a->camera);
    cmd->add_option("--spp", a->spp, "paths per pixel, stratified (default 256)");
    cmd->add_option("--seed", a->seed, "seed of the random numbers (default 1)");
    cmd->add_option("--hdr", a->hdr, "write linear radiance per pixel (PFM), as solve --hdr");
    cmd->add_option("--image", a->image, "write a tone-mapped image (PNG)");
    cmd->add_option("--exposure", a->exposure,
                    "PNG: display value = exposure x radiance (default: automatic)");
    cmd->add_flag("--quiet", a->quiet, "no progress line");
    cmd->callback([a, cmd] {
        refuseEmptyOutputs(*cmd, {"--hdr", "--image"});
        runPathTrace(*a);
    });
}

} // namespace rad
