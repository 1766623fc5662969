// Parsing the values of command-line options: numbers, counts, vectors "x,y,z", sizes "WxH".
// Each throws InputError whose message names the option and quotes what was given.
#pragma once

#include "core/geometry/math.h"

#include <string>

namespace rad {

// A finite number, the whole text (no trailing characters); an underflow (1e-320) gives its
// subnormal or zero value, an overflow (1e400) is refused.
double parseNumber(const std::string& text, const std::string& option);

// A whole number in [lo, hi].
long parseInteger(const std::string& text, const std::string& option, long lo, long hi);

// Three finite numbers separated by commas: "x,y,z".
vec3 parseVector3(const std::string& text, const std::string& option);

struct ImageSize {
    int width = 0, height = 0;
};

// "WxH" with 1 <= W, H <= maxSide.
ImageSize parseImageSize(const std::string& text, const std::string& option, int maxSide);

} // namespace rad
