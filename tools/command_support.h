// What `radiosity solve` and `radiosity render` share: the checks of their numeric options (one
// message naming the option and what it expects), the camera of the view they draw, the first
// pass (a hemicube solve in the headless context) and the automatic exposure of a solution.
#pragma once

#include "core/display/camera.h"
#include "core/mesh/mesh.h"
#include "core/render/specular_paths.h"
#include "core/scene/scene.h"
#include "core/solvers/pipeline.h"
#include "gl/hemicube_renderer.h"

#include <CLI/CLI.hpp>

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace rad {

// The scene a command names (loadSceneArgument), its warnings (faces without a material made
// grey, degenerate or duplicate faces dropped, no emitter) printed on stderr as "radiosity:
// warning: ...", under --quiet too: quiet silences progress, not problems.
Scene loadCommandScene(const std::string& argument);

// x as printf's %g writes it (the numbers quoted in messages).
std::string shortNumber(double x);

// A number > 0; else InputError "OPTION: expected WHAT > 0, got 'TEXT'".
double positiveOption(const std::string& text, const std::string& option, const std::string& what);
// A number in the open interval (0, 1); else InputError "OPTION: expected EXPECTED, got 'TEXT'"
// (EXPECTED says what the fraction is of, e.g. "a fraction in (0, 1) of the emitted power").
double fractionOption(const std::string& text, const std::string& option,
                      const std::string& expected);
// --exposure: none when empty, else a number > 0.
std::optional<double> exposureOption(const std::string& text);
// "on" or "off" as a bool; else InputError "OPTION: expected on or off, got 'TEXT'".
bool onOffOption(const std::string& text, const std::string& option);

// The first pass's defaults, one place for `solve` and `render` (docs/BENCHMARKS.md, "Accuracy at
// the defaults"): elements of diagonal/40 (/60 at solve --quality high), patches of diagonal/8,
// five times the element size when only that is given (a fifth of the patch size when only that
// is), cut where surfaces touch; progressive shooting until 1% of the emitted power is left unshot,
// 100000 shots at most; hemicubes of 128 (64 when solve's final gather recomputes the first
// bounce).
namespace firstPass {
constexpr double elementDivisor = 40;
constexpr double highElementDivisor = 60;
constexpr double patchDivisor = 8;
constexpr double patchPerElement = 5;
constexpr double unshotFraction = 0.01;
constexpr int maxShots = 100000;
constexpr bool contactCuts = true; // element edges where surfaces touch
constexpr const char* hemicube = "128";
constexpr const char* gatheredHemicube = "64";
} // namespace firstPass

// --element-size and --patch-size as typed (empty: the defaults above, elements of
// diagonal/elementDivisor), each >= 0 (0: one element per patch, one patch per polygon), the
// element no larger than the patch; else InputError naming the option.
void checkMeshSizes(const std::string& elementSize, const std::string& patchSize, double diagonal,
                    double elementDivisor, MeshOptions& mesh);
// --hemicube: an even resolution in [2, HemicubeSettings::maxResolution].
int hemicubeOption(const std::string& text);

// Output options given an empty name (`--image ''`): refused by OutputSet's own check (an
// InputError "OPTION : an empty file name"), before any work. An option not given is no output;
// one given empty is a mistake, never "no output".
void refuseEmptyOutputs(const CLI::App& cmd, std::initializer_list<const char*> options);

// The camera options as typed (empty: the scene's own).
struct ViewArgs {
    std::string eye, target, up, fov;
};
void addViewOptions(CLI::App& cmd, ViewArgs& a);

// The scene's camera with the options applied and checked: the eye and the target within 1000
// scene diagonals of the scene's centre and a millionth of the scene apart at least, the field of
// view in [0.01, 175] degrees, up a unit vector at least 0.001 degrees from the view direction.
Camera checkViewCamera(const ViewArgs& a, const Scene& scene);

// The first pass: the pipeline of `options` with item-buffer hemicube rows, meshed (a headless
// GL context must be current while it runs); InputError "SCENE: the mesh has no elements" when
// the mesh is empty (sceneArgument: the scene as named on the command line).
// specularPaths: the hemicube rows extended with the paths through mirrors and glass
// (core/render/specular_paths.h), for render --specular-paths on.
std::unique_ptr<SolvePipeline>
hemicubePipeline(const Scene& scene, const PipelineOptions& options,
                 const HemicubeSettings& hemicube, const std::string& sceneArgument,
                 const std::optional<SpecularPathOptions>& specularPaths = std::nullopt);

// An exposure that shows the lit surfaces well: the 95th percentile of the non-emitting
// elements' radiance (B/pi) maps to 0.9 of the display range.
double automaticExposure(const Mesh& mesh, const std::vector<Radiosity>& B);

} // namespace rad
