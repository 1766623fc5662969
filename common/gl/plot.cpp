#include "gl/plot.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace rad {

namespace {

// The key: a short line in each named series' colour and its name, in rows under the title and
// above the drawing area (never over a curve), as many entries a row as the width allows.
// Returns the height it takes (0: no named series).
double drawKey(Painter& p, TextRenderer& t, const Plot& plot, double x, double y, double width,
               double ts, bool draw) {
    const double ks = ts * 0.85, row = t.lineHeight(ks), swatch = 1.6 * ks, gap = 0.4 * ks;
    double cx = x, cy = y;
    int entries = 0;
    for (const auto& s : plot.series) {
        if (s.name.empty() || s.points.empty()) continue;
        const double w = swatch + gap + t.width(s.name, ks) + 2 * gap;
        if (entries > 0 && cx + w > x + width) cx = x, cy += row;
        if (draw) {
            const double mid = cy + 0.5 * row;
            p.line({cx, mid, 0}, {cx + swatch, mid, 0}, s.colour, 3);
            t.add(s.name, cx + swatch + gap, mid + t.ascent(ks) * 0.4, ks, Rgba(0.9f, 0.9f, 0.9f));
        }
        cx += w, ++entries;
    }
    return entries == 0 ? 0 : cy + row - y;
}

// The data's range, in axis units (log10 where the axis is logarithmic): x0, x1, y0, y1.
std::array<double, 4> dataRange(const Plot& plot) {
    auto ax = [&](double v, bool log) { return log ? std::log10(v) : v; };
    double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
    auto include = [&](const vec2& q) {
        if ((plot.logX && !(q.x > 0)) || (plot.logY && !(q.y > 0))) return;
        x0 = std::min(x0, ax(q.x, plot.logX)), x1 = std::max(x1, ax(q.x, plot.logX));
        y0 = std::min(y0, ax(q.y, plot.logY)), y1 = std::max(y1, ax(q.y, plot.logY));
    };
    for (const auto& s : plot.series)
        for (const vec2& q : s.points) include(q);
    for (const vec2& q : plot.marks) include(q);
    if (x0 > x1) x0 = 0, x1 = 1;
    if (y0 > y1) y0 = 0, y1 = 1;
    if (x1 - x0 < 1e-12) {
        if (plot.integerX && !plot.logX)
            x1 = x0 + 1; // one count shown: the axis runs to the next whole number
        else
            x0 -= 0.5, x1 += 0.5;
    }
    if (y1 - y0 < 1e-12) y0 -= 0.5, y1 += 0.5;
    if (!plot.logY && y0 > 0 && y0 < 0.5 * y1) y0 = 0; // start linear y at zero when it is close
    return {x0, x1, y0, y1};
}

} // namespace

void drawPlot(Painter& p, TextRenderer& t, const Plot& plot, const PlotFrame& f,
              const std::function<std::string(double)>& format) {
    if (!(f.width > 0 && f.height > 0)) return; // a panel left out
    const Rgba ink{0.9f, 0.9f, 0.9f}, faint{0.5f, 0.5f, 0.55f, 0.6f};
    p.rect(f.x, f.y, f.width, f.height, Rgba(0, 0, 0, 0.65f));
    double ts = f.textSize, pad = ts * 0.6;
    const auto ax = [](double v, bool log) { return log ? std::log10(v) : v; };
    // (plain names, not a structured binding: lambdas below capture them, which clang 14, the
    // web and fuzz builds' compiler, refuses for bindings)
    const std::array<double, 4> range = dataRange(plot);
    const double x0 = range[0], x1 = range[1], y0 = range[2], y1 = range[3];
    // The drawing area inside the panel: room for the title above, labels left and below.
    double left = f.x + pad + t.width("0,0000", ts), right = f.x + f.width - pad;
    const double keyTop = f.y + pad + t.lineHeight(ts) * 1.05,
                 keyH = drawKey(p, t, plot, left, keyTop, right - left, ts, false);
    double top = keyTop + keyH + t.lineHeight(ts) * 0.15,
           bottom = f.y + f.height - pad - t.lineHeight(ts) * 1.6;
    auto px = [&](const vec2& q) {
        return point3(left + (ax(q.x, plot.logX) - x0) / (x1 - x0) * (right - left),
                      bottom - (ax(q.y, plot.logY) - y0) / (y1 - y0) * (bottom - top), 0);
    };
    t.add(plot.title, f.x + pad, f.y + pad + t.ascent(ts), ts, ink, Weight::bold);
    p.line({left, bottom, 0}, {right, bottom, 0}, ink, 1.5);
    p.line({left, bottom, 0}, {left, top, 0}, ink, 1.5);
    const double xEnd = plot.logX ? std::pow(10.0, x0) : x0,
                 yEnd = plot.logY ? std::pow(10.0, y0) : y0;
    const std::vector<double> xt =
        plot.integerX ? integerTicks(x0, x1, plot.logX) : axisTicks(x0, x1, plot.logX);
    for (double xv : xt) {
        const point3 xp = px({xv, yEnd});
        const std::string xs = plot.integerX ? std::to_string(std::llround(xv)) : format(xv);
        t.add(xs, xp.x - t.width(xs, ts * 0.85) / 2, bottom + t.lineHeight(ts * 0.85), ts * 0.85,
              ink);
    }
    const std::vector<double> yt = axisTicks(y0, y1, plot.logY);
    double lastLabel = 1e300; // a tick's label too close to the one below it is left out
    for (size_t k = 0; k < yt.size(); ++k) {
        const point3 yp = px({xEnd, yt[k]});
        if (k > 0 && lastLabel - yp.y < 0.9 * t.lineHeight(ts * 0.85)) continue;
        lastLabel = yp.y;
        const std::string ys = format(yt[k]);
        t.add(ys, left - t.width(ys, ts * 0.85) - 6, yp.y + t.ascent(ts * 0.85) * 0.4, ts * 0.85,
              ink);
        if (k > 0) p.line({left, yp.y, 0}, {right, yp.y, 0}, faint, 1);
    }
    t.add(plot.xLabel, right - t.width(plot.xLabel, ts * 0.85), f.y + f.height - pad * 0.6,
          ts * 0.85, ink);
    t.add(plot.yLabel, left + 6, top - t.lineHeight(ts) * 0.25, ts * 0.85, ink);
    // The series and the marks.
    for (const auto& s : plot.series) {
        const vec2* prev = nullptr;
        for (const vec2& q : s.points) {
            if ((plot.logX && !(q.x > 0)) || (plot.logY && !(q.y > 0))) {
                prev = nullptr;
                continue;
            }
            if (prev) p.line(px(*prev), px(q), s.colour, 2);
            p.point(px(q), s.colour, 6);
            prev = &q;
        }
    }
    for (const vec2& q : plot.marks)
        if ((!plot.logX || q.x > 0) && (!plot.logY || q.y > 0)) p.point(px(q), Rgba(1, 1, 1), 12);
    drawKey(p, t, plot, left, keyTop, right - left, ts, true);
}

} // namespace rad
