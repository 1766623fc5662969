#include "camera_args.h"

#include "core/base/error.h"

#include <cmath>

namespace rad {

void addCameraOptions(CLI::App& cmd, CameraArgs& a) {
    cmd.add_option("--size", a.size, "image size WxH (default 512x512, as solve)");
    cmd.add_option("--eye", a.eye, "camera position x,y,z (default: the scene's camera)");
    cmd.add_option("--target", a.target, "point looked at x,y,z");
    cmd.add_option("--up", a.up, "up direction x,y,z");
    cmd.add_option("--fov", a.fov, "vertical field of view, degrees");
}

ImageSize checkImageSize(const CameraArgs& a) {
    return parseImageSize(a.size, "--size", 16384);
}

Camera checkCamera(const CameraArgs& a, const Scene& scene) {
    Camera c = scene.viewCamera();
    if (!a.eye.empty()) c.eye = parseVector3(a.eye, "--eye");
    if (!a.target.empty()) c.target = parseVector3(a.target, "--target");
    if (!a.up.empty()) c.up = parseVector3(a.up, "--up");
    if (!a.fov.empty()) {
        c.fovYDegrees = parseNumber(a.fov, "--fov");
        if (!(c.fovYDegrees >= 0.01 && c.fovYDegrees <= 175))
            throw InputError("--fov: expected degrees in [0.01, 175], got '" + a.fov + "'");
    }
    const vec3 view = c.target - c.eye;
    if (!(glm::length(view) > 1e-6 * scene.bounds().diagonal()))
        throw InputError("--eye and --target: the camera needs them apart");
    if (!(glm::length(c.up) > 0)) throw InputError("--up: must not be zero");
    if (!(glm::length(glm::cross(glm::normalize(view), glm::normalize(c.up))) > 1e-5))
        throw InputError("--up: must not be along the view direction (from --eye to --target)");
    return c;
}

} // namespace rad
