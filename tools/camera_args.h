// The camera and image-size options shared by `radiosity pathtrace` and `radiosity compare`
// (the same names and meanings as `radiosity solve`: --size WxH, --eye, --target, --up, --fov),
// so that a reference image and a solved one are taken from the same view.
#pragma once

#include "core/display/camera.h"
#include "core/io/text_parse.h"
#include "core/scene/scene.h"

#include <CLI/CLI.hpp>

#include <string>

namespace rad {

struct CameraArgs {
    std::string size = "512x512";
    std::string eye, target, up, fov;
};

void addCameraOptions(CLI::App& cmd, CameraArgs& a);

// The scene's camera with the options applied and checked as solve and render check theirs
// (checkViewCamera, command_support.h); throws InputError naming a bad option.
Camera checkCamera(const CameraArgs& a, const Scene& scene);
ImageSize checkImageSize(const CameraArgs& a);

} // namespace rad
