// What `radiosity solve` and `radiosity render` share: the checks of their numeric options (one
// message naming the option and what it expects), the camera of the view they draw, the first
// pass (a hemicube solve in the headless context) and the automatic exposure of a solution.
#pragma once

#include "core/display/camera.h"
#include "core/mesh/mesh.h"
#include "core/scene/scene.h"
#include "core/solvers/pipeline.h"
#include "gl/hemicube_renderer.h"

#include <CLI/CLI.hpp>

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace rad {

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
std::unique_ptr<SolvePipeline> hemicubePipeline(const Scene& scene, const PipelineOptions& options,
                                                const HemicubeSettings& hemicube,
                                                const std::string& sceneArgument);

// An exposure that shows the lit surfaces well: the 95th percentile of the non-emitting
// elements' radiance (B/pi) maps to 0.9 of the display range.
double automaticExposure(const Mesh& mesh, const std::vector<Radiosity>& B);

} // namespace rad
