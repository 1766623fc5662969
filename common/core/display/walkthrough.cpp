#include "core/display/walkthrough.h"

#include <cmath>

namespace rad {

void walk(Camera& c, double distance) {
    vec3 up = glm::normalize(c.up);
    vec3 ahead = c.target - c.eye;
    ahead -= up * glm::dot(ahead, up); // horizontal part of the view direction
    if (glm::length(ahead) < 1e-12) return;
    vec3 step = glm::normalize(ahead) * distance;
    c.eye += step;
    c.target += step;
}

void turn(Camera& c, double radians) {
    vec3 up = glm::normalize(c.up);
    vec3 d = c.target - c.eye;
    // Rodrigues' rotation of the view direction about the up vector
    double cs = std::cos(radians), sn = std::sin(radians);
    d = d * cs + glm::cross(up, d) * sn + up * glm::dot(up, d) * (1 - cs);
    c.target = c.eye + d;
}

void rise(Camera& c, double distance) {
    vec3 step = glm::normalize(c.up) * distance;
    c.eye += step;
    c.target += step;
}

} // namespace rad
