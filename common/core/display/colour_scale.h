// The false-colour scale: a value in [lo, hi] (linear or logarithmic) to a colour, dark blue
// through cyan, green and yellow to red. The scene renderer samples this same table in its
// shader and the legend draws it, so a colour on the scene reads right on the legend.
#pragma once

#include "core/geometry/math.h"

#include <vector>

namespace rad {

struct ColourScale {
    double lo = 1e-3; // value at the bottom of the scale (> 0 when logarithmic)
    double hi = 1;    // value at the top
    bool log = true;  // logarithmic (radiosity, form factors span decades) or linear

    // Position of a value on the scale, clamped to [0,1].
    double position(double value) const;
    // The value at a position in [0,1] (for the legend's tick labels).
    double valueAt(double t) const;
};

// The scale's colour at t in [0,1] (display values, already sRGB-encoded).
Rgb scaleColour(double t);

// The scale sampled at n points from t = 0 to t = 1 (the shader's lookup table).
std::vector<Rgb> scaleTable(int n = 256);

// A scale spanning the positive, finite values given (lo = smallest, hi = largest); a single
// value or none gives a one-decade scale around it.
ColourScale fitScale(const std::vector<double>& values, bool log = true);

} // namespace rad
