#include "core/display/camera_matrices.h"

#include "core/base/error.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

namespace rad {

glm::dmat4 viewFromWorld(const Camera& c) {
    return glm::lookAt(c.eye, c.target, c.up);
}

glm::dmat4 clipFromView(const Camera& c, double aspect, const DepthRange& d) {
    return glm::perspective(glm::radians(c.fovYDegrees), aspect, d.near, d.far);
}

glm::dmat4 clipFromWorld(const Camera& c, double aspect, const DepthRange& d) {
    return clipFromView(c, aspect, d) * viewFromWorld(c);
}

DepthRange depthRangeFor(const Camera& c, const Bounds& box) {
    vec3 f = c.forward();
    double lo = 1e300, hi = -1e300;
    for (int i = 0; i < 8; ++i) {
        point3 p{i & 1 ? box.hi.x : box.lo.x, i & 2 ? box.hi.y : box.lo.y,
                 i & 4 ? box.hi.z : box.lo.z};
        double z = glm::dot(p - c.eye, f);
        lo = std::min(lo, z), hi = std::max(hi, z);
    }
    DepthRange d;
    if (!(hi > 0)) return d; // the box is behind the camera, or empty
    d.far = hi * 1.01 + 1e-9;
    d.near = std::max(lo * 0.99, d.far * 1e-4);
    return d;
}

void orbit(Camera& c, double yaw, double pitch) {
    vec3 up = glm::normalize(c.up);
    vec3 offset = c.eye - c.target;
    double r = glm::length(offset);
    if (!(r > 0)) return;
    vec3 d = offset / r;
    // Rotate about up (yaw), then about the camera's right vector (pitch), clamped off the poles.
    double cy = std::cos(yaw), sy = std::sin(yaw);
    d = d * cy + glm::cross(up, d) * sy + up * glm::dot(up, d) * (1 - cy);
    double elevation = std::asin(std::clamp(glm::dot(d, up), -1.0, 1.0));
    double target = std::clamp(elevation + pitch, -1.5, 1.5);
    vec3 flat = d - up * glm::dot(d, up);
    if (glm::length(flat) < 1e-12) flat = glm::normalize(glm::cross(up, vec3(1, 0, 0)));
    flat = glm::normalize(flat);
    d = flat * std::cos(target) + up * std::sin(target);
    c.eye = c.target + d * r;
}

void zoom(Camera& c, double factor) {
    factor = std::clamp(factor, 0.05, 20.0);
    c.eye = c.target + (c.eye - c.target) * factor;
}

namespace {

bool parseTriple(const std::string& s, vec3& v) {
    std::istringstream in(s);
    char c1 = 0, c2 = 0;
    if (!(in >> v.x >> c1 >> v.y >> c2 >> v.z) || c1 != ',' || c2 != ',') return false;
    in >> std::ws;
    return in.eof() && isFinite(v);
}

} // namespace

Camera parseCamera(const std::string& text, const std::string& option) {
    std::vector<std::string> parts;
    std::stringstream ss(text);
    for (std::string p; std::getline(ss, p, ':');) parts.push_back(p);
    Camera c;
    auto fail = [&](const std::string& why) {
        throw InputError(option + " '" + text + "': " + why +
                         " (expected ex,ey,ez:tx,ty,tz[:fov])");
    };
    if (parts.size() < 2 || parts.size() > 3) fail("needs an eye and a target");
    if (!parseTriple(parts[0], c.eye)) fail("the eye is not three numbers");
    if (!parseTriple(parts[1], c.target)) fail("the target is not three numbers");
    if (glm::length(c.target - c.eye) <= 0) fail("the eye and the target coincide");
    if (parts.size() == 3) {
        std::istringstream in(parts[2]);
        if (!(in >> c.fovYDegrees) || !(in >> std::ws).eof() ||
            !(c.fovYDegrees > 0 && c.fovYDegrees < 180))
            fail("the field of view must be in (0, 180) degrees");
    }
    if (glm::length(glm::cross(c.forward(), c.up)) < 1e-9)
        c.up = vec3(0, 0, 1); // looking straight up or down
    return c;
}

} // namespace rad
