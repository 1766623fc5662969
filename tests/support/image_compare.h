// A rendered picture against its reference, by two criteria (the DemoReference tests).
//  - Per pixel: a pixel differs when one channel is off by more than `pixelLevels`; at most
//    `differingFraction` of the pixels may differ. Edges moved by a pixel pass; a wrong number, a
//    missing shape or a moved camera fail.
//  - Photometric: the mean absolute difference of each channel over the picture is at most
//    `meanLevels`, and its mean luminance (sRGB decoded, Rec. 709 weights) is within
//    `luminanceRatio` of the reference's. A picture 20 % darker moves every pixel by less than
//    the per-pixel threshold, so only this criterion sees it.
#pragma once

#include "core/display/tonemap.h"
#include "core/io/image.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <string>

namespace radtest {

struct ImageTolerance {
    int pixelLevels = 48;              // a channel off by more than this: the pixel differs
    double differingFraction = 0.0025; // of the pixels that may differ (0.25 %)
    double meanLevels = 1.0;           // mean |difference| per channel, in 8-bit levels
    double luminanceRatio = 0.02;      // |mean luminance / reference's - 1|
};

struct ImageComparison {
    size_t differing = 0;               // pixels past pixelLevels
    double fraction = 0;                // differing / pixels
    std::array<double, 3> meanLevels{}; // mean |actual - expected| per channel (R, G, B)
    double luminanceRatio = 1;          // mean luminance of actual / of expected
    bool pixelsPass = true, photometricPass = true;
    rad::Image8 diff; // the differing pixels in red on a dimmed copy of the reference

    bool pass() const { return pixelsPass && photometricPass; }
    std::string summary(const ImageTolerance& t = {}) const {
        std::ostringstream os;
        os << differing << " pixels differ (" << 100 * fraction << " %, allowed "
           << 100 * t.differingFraction << " %); mean |difference| R G B " << meanLevels[0] << " "
           << meanLevels[1] << " " << meanLevels[2] << " levels (allowed " << t.meanLevels
           << "); mean luminance ratio " << luminanceRatio << " (allowed 1 +- " << t.luminanceRatio
           << ")";
        return os.str();
    }
};

// Both images the same size.
inline ImageComparison compareImages(const rad::Image8& actual, const rad::Image8& expected,
                                     const ImageTolerance& t = {}) {
    ImageComparison r;
    r.diff = rad::Image8(actual.width, actual.height);
    std::array<double, 256> linear{};
    for (int v = 0; v < 256; ++v) linear[size_t(v)] = rad::srgbDecode(v / 255.0);
    std::array<double, 3> sum{};
    double lumA = 0, lumE = 0;
    for (int y = 0; y < actual.height; ++y)
        for (int x = 0; x < actual.width; ++x) {
            const auto *a = actual.at(x, y), *e = expected.at(x, y);
            int worst = 0;
            for (int c = 0; c < 3; ++c) {
                const int d = std::abs(int(a[c]) - int(e[c]));
                worst = std::max(worst, d);
                sum[size_t(c)] += d;
            }
            lumA += rad::luminance({linear[a[0]], linear[a[1]], linear[a[2]]});
            lumE += rad::luminance({linear[e[0]], linear[e[1]], linear[e[2]]});
            const bool off = worst > t.pixelLevels;
            r.differing += off;
            auto* d = r.diff.at(x, y);
            d[0] = off ? 255 : std::uint8_t(e[0] / 3);
            d[1] = off ? 0 : std::uint8_t(e[1] / 3);
            d[2] = off ? 0 : std::uint8_t(e[2] / 3);
            d[3] = 255;
        }
    const double pixels = double(actual.width) * double(actual.height);
    r.fraction = double(r.differing) / pixels;
    for (int c = 0; c < 3; ++c) r.meanLevels[size_t(c)] = sum[size_t(c)] / pixels;
    r.luminanceRatio = lumE > 0 ? lumA / lumE : (lumA > 0 ? HUGE_VAL : 1.0);
    r.pixelsPass = r.fraction <= t.differingFraction;
    r.photometricPass = std::abs(r.luminanceRatio - 1) <= t.luminanceRatio;
    for (double m : r.meanLevels) r.photometricPass = r.photometricPass && m <= t.meanLevels;
    return r;
}

} // namespace radtest
