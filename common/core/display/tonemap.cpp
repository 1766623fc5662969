#include "core/display/tonemap.h"

#include <algorithm>
#include <cmath>

namespace rad {

double srgbEncode(double x) {
    x = std::clamp(x, 0.0, 1.0);
    return x <= 0.0031308 ? 12.92 * x : 1.055 * std::pow(x, 1 / 2.4) - 0.055;
}

double srgbDecode(double y) {
    y = std::clamp(y, 0.0, 1.0);
    return y <= 0.04045 ? y / 12.92 : std::pow((y + 0.055) / 1.055, 2.4);
}

std::uint8_t toByte(double radiance, const Tonemap& tonemap) {
    double v = radiance * tonemap.exposure;
    if (!std::isfinite(v)) v = v > 0 ? 1 : 0; // +inf is white, NaN and -inf black
    return std::uint8_t(std::lround(255 * srgbEncode(v)));
}

Image8 tonemapImage(const ImageF& radiance, const Tonemap& tonemap) {
    Image8 out(radiance.width, radiance.height);
    for (size_t i = 0, n = size_t(radiance.width) * size_t(radiance.height); i < n; ++i) {
        for (int c = 0; c < 3; ++c)
            out.rgba[4 * i + size_t(c)] = toByte(radiance.rgb[3 * i + size_t(c)], tonemap);
        out.rgba[4 * i + 3] = 255;
    }
    return out;
}

double luminance(const Rgb& c) {
    return 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b;
}

double autoExposure(const std::vector<double>& luminances, double percentile, double white) {
    std::vector<double> v;
    v.reserve(luminances.size());
    for (double l : luminances)
        if (l > 0 && std::isfinite(l)) v.push_back(l);
    if (v.empty()) return 1;
    size_t k = std::min(v.size() - 1,
                        size_t(std::clamp(percentile, 0.0, 1.0) * double(v.size() - 1) + 0.5));
    std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(k), v.end());
    return white / v[k];
}

} // namespace rad
