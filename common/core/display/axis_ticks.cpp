#include "core/display/axis_ticks.h"

#include <cmath>

namespace rad {

std::vector<double> axisTicks(double lo, double hi, bool log) {
    if (!log) return {lo, 0.5 * (lo + hi), hi};
    std::vector<double> v{std::pow(10.0, lo)};
    // Inner labels clear of the ends: an end's label is pulled inside the frame (it ends at the
    // frame's edge), so an inner label centred less than a fifth of the axis from it touches it
    // on a plot of eight label widths (demo 4 at 1024x768: 100 against 256).
    const double margin = 0.2 * (hi - lo);
    for (double k = std::ceil(lo); k < hi; k += 1)
        if (k > lo + margin && k < hi - margin) v.push_back(std::pow(10.0, k));
    if (v.size() == 1) { // no power of ten inside: the middle, rounded to 1, 2 or 5 x 10^k
        const double mid = std::pow(10.0, 0.5 * (lo + hi)), e = std::floor(std::log10(mid));
        const double m = mid / std::pow(10.0, e);
        v.push_back((m < 1.5 ? 1 : m < 3.5 ? 2 : m < 7.5 ? 5 : 10) * std::pow(10.0, e));
    }
    v.push_back(std::pow(10.0, hi));
    return v;
}

std::vector<double> integerTicks(double lo, double hi, bool log) {
    std::vector<double> v;
    auto add = [&](double x) {
        if (v.empty() || x > v.back()) v.push_back(x);
    };
    if (log) {
        for (double x : axisTicks(lo, hi, true)) add(std::round(x));
        return v;
    }
    const double a = std::ceil(lo - 1e-9), b = std::floor(hi + 1e-9);
    if (b < a) return {std::round(0.5 * (lo + hi))}; // no whole number inside: the nearest one
    add(a);
    add(std::round(0.5 * (a + b)));
    add(b);
    return v;
}

std::vector<double> scaleTicks(const ColourScale& scale, int linearTicks) {
    std::vector<double> values;
    if (scale.log) {
        for (int e = int(std::ceil(std::log10(scale.lo) - 1e-9));
             e <= int(std::floor(std::log10(scale.hi) + 1e-9)); ++e)
            values.push_back(std::pow(10.0, e));
        if (values.size() < 2) values = {scale.lo, scale.hi};
    } else {
        for (int k = 0; k < linearTicks; ++k)
            values.push_back(scale.valueAt(double(k) / (linearTicks - 1)));
    }
    return values;
}

} // namespace rad
