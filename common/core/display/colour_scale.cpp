#include "core/display/colour_scale.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace rad {

double ColourScale::position(double value) const {
    double t;
    if (log) {
        double a = std::log10(std::max(lo, 1e-300)), b = std::log10(std::max(hi, 1e-300));
        t = value > 0 ? (std::log10(value) - a) / (b - a) : 0;
    } else {
        t = (value - lo) / (hi - lo);
    }
    return std::isfinite(t) ? std::clamp(t, 0.0, 1.0) : 0;
}

double ColourScale::valueAt(double t) const {
    if (log) return std::pow(10.0, std::log10(lo) + t * (std::log10(hi) - std::log10(lo)));
    return lo + t * (hi - lo);
}

Rgb scaleColour(double t) {
    // Control points of the scale, evenly spaced in t.
    static const std::array<Rgb, 6> stops{{{0.05, 0.03, 0.35},
                                           {0.10, 0.35, 0.85},
                                           {0.10, 0.75, 0.80},
                                           {0.35, 0.85, 0.25},
                                           {0.98, 0.85, 0.15},
                                           {0.85, 0.10, 0.08}}};
    t = std::clamp(std::isfinite(t) ? t : 0.0, 0.0, 1.0) * double(stops.size() - 1);
    size_t i = std::min(size_t(t), stops.size() - 2);
    double f = t - double(i);
    return stops[i] * (1 - f) + stops[i + 1] * f;
}

std::vector<Rgb> scaleTable(int n) {
    std::vector<Rgb> table(size_t(std::max(n, 2)));
    for (size_t i = 0; i < table.size(); ++i)
        table[i] = scaleColour(double(i) / double(table.size() - 1));
    return table;
}

ColourScale fitScale(const std::vector<double>& values, bool log) {
    double lo = 1e300, hi = -1e300;
    for (double v : values)
        if (std::isfinite(v) && (!log || v > 0)) lo = std::min(lo, v), hi = std::max(hi, v);
    ColourScale s;
    s.log = log;
    if (lo > hi) return s;
    if (log && hi <= lo * 1.0001) lo = hi / 10;
    if (!log && hi <= lo) hi = lo + 1;
    s.lo = lo, s.hi = hi;
    return s;
}

} // namespace rad
