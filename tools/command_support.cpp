#include "command_support.h"

#include "core/base/error.h"
#include "core/display/tonemap.h"
#include "core/io/output_set.h"
#include "core/io/text_parse.h"
#include "core/io/utf8.h"
#include "core/scene/builtin_scenes.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace rad {

namespace {

// The camera stays within this many scene diagonals of the scene's centre (farther, the scene is
// less than a pixel and the depth range loses it).
constexpr double maxCameraDiagonals = 1000;
// The field of view a pinhole camera draws, degrees: below, the image is one texel of a polygon;
// above, the scene shrinks to a dot (tan of half the angle grows without bound).
constexpr double minFovDegrees = 0.01, maxFovDegrees = 175;

// A point of the camera, within maxCameraDiagonals of the scene's centre.
vec3 cameraPoint(const std::string& text, const std::string& option, const Scene& scene) {
    const vec3 p = parseVector3(text, option);
    const Bounds box = scene.bounds();
    const double reach = maxCameraDiagonals * std::max(box.diagonal(), 1e-30);
    const vec3 d = p - box.centre();
    for (int i = 0; i < 3; ++i)
        if (!(std::fabs(d[i]) <= reach))
            throw InputError(option + ": '" + text + "' is farther than " +
                             shortNumber(maxCameraDiagonals) + " scene diagonals (" +
                             shortNumber(reach) + " scene units) from the scene's centre");
    return p;
}

// A direction scaled by its largest component: its length neither overflows nor underflows.
vec3 unitDirection(const vec3& v) {
    const double m = std::max({std::fabs(v.x), std::fabs(v.y), std::fabs(v.z)});
    return m > 0 ? glm::normalize(v / m) : vec3{0, 0, 0};
}

} // namespace

Scene loadCommandScene(const std::string& argument) {
    Scene scene = loadSceneArgument(argument);
    for (const std::string& w : scene.warnings)
        std::fprintf(stderr, "radiosity: warning: %s\n", messageLine(w).c_str());
    return scene;
}

std::string shortNumber(double x) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", x);
    return buf;
}

double positiveOption(const std::string& text, const std::string& option, const std::string& what) {
    const double x = parseNumber(text, option);
    if (!(x > 0)) throw InputError(option + ": expected " + what + " > 0, got '" + text + "'");
    return x;
}

double fractionOption(const std::string& text, const std::string& option,
                      const std::string& expected) {
    const double x = parseNumber(text, option);
    if (!(x > 0 && x < 1))
        throw InputError(option + ": expected " + expected + ", got '" + text + "'");
    return x;
}

std::optional<double> exposureOption(const std::string& text) {
    if (text.empty()) return std::nullopt;
    return positiveOption(text, "--exposure", "an exposure");
}

bool onOffOption(const std::string& text, const std::string& option) {
    if (text != "on" && text != "off")
        throw InputError(option + ": expected on or off, got '" + text + "'");
    return text == "on";
}

namespace {

double nonNegative(const std::string& text, const std::string& option) {
    const double x = parseNumber(text, option);
    if (x < 0)
        throw InputError(option + ": expected a size >= 0 (scene units), got '" + text + "'");
    return x;
}

} // namespace

// The final gather recomputes the direct light and the first bounce at the vertices, so the
// elements set how finely the light is drawn and the patches only how finely the later bounces
// are solved: small elements, large patches. The two-pass renderer reads B at its hits as the
// Gouraud display does, so the same sizes serve it.
void checkMeshSizes(const std::string& elementSize, const std::string& patchSize, double diagonal,
                    double elementDivisor, MeshOptions& mesh) {
    using namespace firstPass;
    if (!elementSize.empty()) mesh.elementSize = nonNegative(elementSize, "--element-size");
    if (!patchSize.empty()) mesh.patchSize = nonNegative(patchSize, "--patch-size");
    if (elementSize.empty())
        mesh.elementSize =
            patchSize.empty() ? diagonal / elementDivisor : mesh.patchSize / patchPerElement;
    if (patchSize.empty())
        mesh.patchSize =
            elementSize.empty() ? diagonal / patchDivisor : patchPerElement * mesh.elementSize;
    mesh.sizeHint = "raise --element-size (or --patch-size)";
    if (mesh.patchSize > 0 && mesh.elementSize > mesh.patchSize)
        throw InputError("--element-size (" + shortNumber(mesh.elementSize) +
                         ") is larger than --patch-size (" + shortNumber(mesh.patchSize) +
                         "): elements subdivide patches");
}

int hemicubeOption(const std::string& text) {
    const long r = parseInteger(text, "--hemicube", 2, HemicubeSettings::maxResolution);
    if (r % 2 != 0)
        throw InputError(
            "--hemicube: expected an even resolution (the side faces are R x R/2 cells), got '" +
            text + "'");
    return int(r);
}

void refuseEmptyOutputs(const CLI::App& cmd, std::initializer_list<const char*> options) {
    for (const char* name : options) {
        const CLI::Option* o = cmd.get_option(name);
        if (o->count() == 0) continue;
        for (const std::string& path : o->results())
            if (path.empty()) OutputSet().add(name, path); // throws: an empty file name
    }
}

void addViewOptions(CLI::App& cmd, ViewArgs& a) {
    cmd.add_option("--eye", a.eye, "camera position x,y,z (default: the scene's camera)");
    cmd.add_option("--target", a.target, "point looked at x,y,z");
    cmd.add_option("--up", a.up, "up direction x,y,z");
    cmd.add_option("--fov", a.fov, "vertical field of view, degrees");
}

Camera checkViewCamera(const ViewArgs& a, const Scene& scene) {
    Camera c = scene.viewCamera();
    if (!a.eye.empty()) c.eye = cameraPoint(a.eye, "--eye", scene);
    if (!a.target.empty()) c.target = cameraPoint(a.target, "--target", scene);
    if (!a.up.empty()) c.up = unitDirection(parseVector3(a.up, "--up"));
    if (!a.fov.empty()) {
        const double fov = parseNumber(a.fov, "--fov");
        if (!(fov >= minFovDegrees && fov <= maxFovDegrees))
            throw InputError("--fov: expected degrees in [" + shortNumber(minFovDegrees) + ", " +
                             shortNumber(maxFovDegrees) + "], got '" + a.fov + "'");
        c.fovYDegrees = fov;
    }
    // The eye and the target a millionth of the scene apart at least; up at least 0.001
    // degrees from the view direction
    const vec3 view = c.target - c.eye;
    if (!(glm::length(view) > 1e-6 * scene.bounds().diagonal()))
        throw InputError("--eye and --target: the camera needs them apart");
    if (!(glm::length(c.up) > 0)) throw InputError("--up: must not be zero");
    if (!(glm::length(glm::cross(unitDirection(view), c.up)) > std::sin(0.001 * pi / 180)))
        throw InputError("--up: must not be along the view direction (from --eye to --target)");
    return c;
}

std::unique_ptr<SolvePipeline>
hemicubePipeline(const Scene& scene, const PipelineOptions& options,
                 const HemicubeSettings& hemicube, const std::string& sceneArgument,
                 const std::optional<SpecularPathOptions>& specularPaths) {
    auto pipeline = std::make_unique<SolvePipeline>(
        scene, options,
        [&scene, hemicube, specularPaths](const Mesh& m) -> std::unique_ptr<FormFactorRow> {
            auto direct = std::make_unique<HemicubeRow>(m, hemicube);
            if (!specularPaths) return direct;
            return std::make_unique<SpecularPathRow>(scene, m, std::move(direct), *specularPaths);
        });
    if (pipeline->mesh().elements.empty())
        throw InputError(sceneArgument + ": the mesh has no elements");
    return pipeline;
}

double automaticExposure(const Mesh& mesh, const std::vector<Radiosity>& B) {
    std::vector<double> lum;
    for (size_t i = 0; i < mesh.elements.size(); ++i) {
        const Element& e = mesh.elements[i];
        if (luminance(mesh.emission(e)) > 0) continue;
        lum.push_back(luminance(B[i] / pi));
    }
    return autoExposure(lum, 0.95, 0.9);
}

} // namespace rad
