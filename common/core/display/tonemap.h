// From radiance to a displayable pixel. The renderer's float target holds linear radiance B/pi
// (what a camera sees, and what an HDR image stores); an 8-bit image applies an exposure, clamps
// to [0,1] and encodes sRGB. The same formula runs in the scene renderer's shader (window) and
// here (read-backs), so the two agree to the quantisation step.
#pragma once

#include "core/geometry/math.h"
#include "core/io/image.h"

#include <cstdint>
#include <vector>

namespace rad {

struct Tonemap {
    double exposure = 1; // display value = exposure * radiance (B/pi), before clamping and sRGB
};

// The sRGB transfer function of IEC 61966-2-1, for a linear value in [0,1].
double srgbEncode(double linear);
double srgbDecode(double encoded);

// exposure * radiance, clamped to [0,1], sRGB-encoded and rounded to 0..255.
std::uint8_t toByte(double radiance, const Tonemap& tonemap);

// An 8-bit image (alpha 255) from linear radiance.
Image8 tonemapImage(const ImageF& radiance, const Tonemap& tonemap);

// Luminance of a linear RGB value (Rec. 709 weights).
double luminance(const Rgb& c);

// An exposure that maps the given percentile (in [0,1]) of the radiances' luminance to `white`
// (a display value below 1, so that brighter values keep a little headroom before they clip).
// Zero and non-finite luminances are ignored; returns 1 when nothing is left.
double autoExposure(const std::vector<double>& luminances, double percentile = 0.95,
                    double white = 0.9);

} // namespace rad
