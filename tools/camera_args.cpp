#include "camera_args.h"

#include "command_support.h"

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
    // The same check as solve and render: one rule for every command's camera
    return checkViewCamera({a.eye, a.target, a.up, a.fov}, scene);
}

} // namespace rad
