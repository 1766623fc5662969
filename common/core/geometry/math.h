// Vector types and constants of the suite. Aliases carry meaning: a point is not a colour.
#pragma once

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>

namespace rad {

using vec3 = glm::dvec3;   // a direction or displacement, in scene units
using point3 = glm::dvec3; // a position, in scene units
using vec2 = glm::dvec2;
using Rgb = glm::dvec3;       // one value per colour band (red, green, blue)
using Radiosity = glm::dvec3; // W/m² per band

inline constexpr double pi = 3.14159265358979323846;

// The largest of a colour's bands (a reflectance's, a power's): what a per-band quantity is
// compared by where one number must decide.
inline double maxBand(const Rgb& c) {
    return std::max({c.r, c.g, c.b});
}

// Returns true when every component is a finite number.
inline bool isFinite(const vec3& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

} // namespace rad
