// Vector types and constants of the suite. Aliases carry meaning: a point is not a colour.
#pragma once

#include <glm/glm.hpp>

#include <cmath>

namespace rad {

using vec3 = glm::dvec3;   // a direction or displacement, in scene units
using point3 = glm::dvec3; // a position, in scene units
using vec2 = glm::dvec2;
using Rgb = glm::dvec3;       // one value per colour band (red, green, blue)
using Radiosity = glm::dvec3; // W/m² per band

inline constexpr double pi = 3.14159265358979323846;

// Returns true when every component is a finite number.
inline bool isFinite(const vec3& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

} // namespace rad
