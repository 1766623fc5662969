#include "shell/common/layout.h"

#include <algorithm>
#include <cmath>

namespace rad {

ScreenRect ScreenRect::intersection(const ScreenRect& o) const {
    const double x0 = std::max(x, o.x), y0 = std::max(y, o.y);
    const double x1 = std::min(right(), o.right()), y1 = std::min(bottom(), o.bottom());
    if (x1 <= x0 || y1 <= y0) return {};
    return {x0, y0, x1 - x0, y1 - y0};
}

const PlacedPanel* Layout::find(const std::string& name) const {
    for (const PlacedPanel& p : panels)
        if (p.name == name) return &p;
    return nullptr;
}

namespace {

ScreenRect grown(const ScreenRect& r, double by) {
    return {r.x - by, r.y - by, r.w + 2 * by, r.h + 2 * by};
}

struct Frame {
    ViewFraming framing;
    double moved = 0; // how far the subject's centre moves, pixels
};

// The framing that keeps the subject clear of every obstacle: the subject where it is when it
// is clear already, else scaled (at most 1) and moved as little as possible into the free
// rectangle that lets it stay largest.
Frame frameSubject(double width, double height, double gap, double safe, const ScreenRect& subject,
                   const std::vector<ScreenRect>& obstacles) {
    Frame best;
    if (subject.empty()) return best;
    best.framing.fromX = best.framing.toX = subject.x;
    best.framing.fromY = best.framing.toY = subject.y;
    std::vector<ScreenRect> blocked;
    for (const ScreenRect& o : obstacles) blocked.push_back(grown(o, gap));
    // The safe area: the screen less `safe` of its width and height on each side
    const double x0 = safe * width, x1 = width - x0, y0 = safe * height, y1 = height - y0;
    const auto clear = [&](const ScreenRect& r) {
        if (r.x < x0 - 1e-9 || r.right() > x1 + 1e-9 || r.y < y0 - 1e-9 || r.bottom() > y1 + 1e-9)
            return false;
        for (const ScreenRect& b : blocked)
            if (r.intersects(b)) return false;
        return true;
    };
    if (clear(subject)) return best;
    // Every maximal free rectangle has its sides on the safe area's edges or on obstacles' sides.
    std::vector<double> xs{x0, x1}, ys{y0, y1};
    for (const ScreenRect& b : blocked) {
        xs.push_back(std::clamp(b.x, x0, x1)), xs.push_back(std::clamp(b.right(), x0, x1));
        ys.push_back(std::clamp(b.y, y0, y1)), ys.push_back(std::clamp(b.bottom(), y0, y1));
    }
    std::sort(xs.begin(), xs.end()), std::sort(ys.begin(), ys.end());
    xs.erase(std::unique(xs.begin(), xs.end()), xs.end());
    ys.erase(std::unique(ys.begin(), ys.end()), ys.end());
    double bestScale = -1;
    const double cx = subject.x + subject.w / 2, cy = subject.y + subject.h / 2;
    for (size_t a = 0; a < xs.size(); ++a)
        for (size_t b = a + 1; b < xs.size(); ++b)
            for (size_t c = 0; c < ys.size(); ++c)
                for (size_t d = c + 1; d < ys.size(); ++d) {
                    const ScreenRect r{xs[a], ys[c], xs[b] - xs[a], ys[d] - ys[c]};
                    const double s = std::min({1.0, r.w / subject.w, r.h / subject.h});
                    if (s < bestScale - 1e-9 || !clear(r)) continue;
                    // The scaled subject's centre, moved the least to lie inside r
                    const double hw = s * subject.w / 2, hh = s * subject.h / 2;
                    const double tx = std::clamp(cx, r.x + hw, r.right() - hw),
                                 ty = std::clamp(cy, r.y + hh, r.bottom() - hh);
                    const double moved = std::hypot(tx - cx, ty - cy);
                    if (s > bestScale + 1e-9 || moved < best.moved) {
                        bestScale = s;
                        best.moved = moved;
                        best.framing.scale = s;
                        best.framing.fromX = cx, best.framing.fromY = cy;
                        best.framing.toX = tx, best.framing.toY = ty;
                    }
                }
    if (bestScale < 0) { // no free rectangle at all: the subject as small as it may go
        best.framing.scale = 0.05;
        best.framing.fromX = best.framing.toX = cx;
        best.framing.fromY = best.framing.toY = cy;
    }
    return best;
}

// Where a w x h panel may go against `corner`, beside the panels already placed.
std::vector<ScreenRect> candidates(double width, double height, double margin, double gap, double w,
                                   double h, Corner corner, const std::vector<ScreenRect>& placed) {
    const bool left = corner == Corner::topLeft || corner == Corner::bottomLeft;
    const bool top = corner == Corner::topLeft || corner == Corner::topRight;
    const double sideX = left ? margin : width - margin - w;
    const double sideY = top ? margin : height - margin - h;
    std::vector<ScreenRect> out{{sideX, sideY, w, h}};
    for (const ScreenRect& q : placed) {
        out.push_back({sideX, top ? q.bottom() + gap : q.y - gap - h, w, h}); // stacked
        out.push_back({left ? q.right() + gap : q.x - gap - w, sideY, w, h}); // side by side
    }
    std::vector<ScreenRect> fit;
    for (const ScreenRect& r : out) {
        if (r.x < margin - 1e-6 || r.y < margin - 1e-6 || r.right() > width - margin + 1e-6 ||
            r.bottom() > height - margin + 1e-6)
            continue;
        bool overlaps = false;
        for (const ScreenRect& q : placed)
            if (grown(r, gap - 1e-6).intersects(q)) overlaps = true;
        if (!overlaps) fit.push_back(r);
    }
    return fit;
}

} // namespace

Layout layOut(double width, double height, double margin, double gap, const ScreenRect& subject,
              const std::vector<PanelRequest>& requests, double safe) {
    Layout out;
    std::vector<ScreenRect> placed;
    for (const PanelRequest& req : requests) {
        // Cost: shrinking the subject costs twice what shrinking the panel does; then the
        // preferred corner, then the subject's move.
        double bestCost = 1e300;
        PlacedPanel best{req.name, {}, 1};
        std::vector<double> scales{1.0};
        for (double s : {0.85, 0.7, req.minScale})
            if (s >= req.minScale && s < scales.back() - 1e-9) scales.push_back(s);
        for (double s : scales) {
            if (bestCost <= 1 - s) break; // a smaller panel cannot do better
            for (size_t c = 0; c < req.corners.size(); ++c)
                for (const ScreenRect& r : candidates(width, height, margin, gap, req.width * s,
                                                      req.height * s, req.corners[c], placed)) {
                    std::vector<ScreenRect> with = placed;
                    with.push_back(r);
                    const Frame f = frameSubject(width, height, gap, safe, subject, with);
                    const double cost = 2 * (1 - f.framing.scale) + (1 - s) + 1e-3 * double(c) +
                                        1e-6 * f.moved / std::max(width, height);
                    if (cost < bestCost - 1e-12) bestCost = cost, best = {req.name, r, s};
                }
        }
        if (bestCost == 1e300) // nowhere on the screen, even shrunk: left out (scale 0)
            best.scale = 0, best.rect = {};
        placed.push_back(best.rect);
        out.panels.push_back(best);
    }
    out.framing = frameSubject(width, height, gap, safe, subject, placed).framing;
    if (!subject.empty()) out.subject = out.framing.apply(subject);
    return out;
}

} // namespace rad
