#include "core/display/camera_matrices.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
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

} // namespace rad
