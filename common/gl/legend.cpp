#include "gl/legend.h"

#include "core/display/axis_ticks.h"

#include <cmath>

namespace rad {

void drawLegend(Painter& p, TextRenderer& t, const ColourScale& scale, const std::string& title,
                const LegendStyle& s, const std::function<std::string(double)>& format) {
    if (!(s.width > 0 && s.height > 0)) return; // a panel left out
    const int bands = 64;
    // The bar, bottom (lo) to top (hi).
    for (int k = 0; k < bands; ++k) {
        double y0 = s.y + s.height * (1 - double(k + 1) / bands),
               y1 = s.y + s.height * (1 - double(k) / bands);
        p.rect(s.x, y0, s.width, y1 - y0 + 0.5, Rgba(scaleColour((k + 0.5) / bands)));
    }
    p.frame(s.x - 1, s.y - 1, s.width + 2, s.height + 2, Rgba(0.9f, 0.9f, 0.9f), 1);
    // Tick values: whole decades on a log scale, evenly spaced values on a linear one.
    const std::vector<double> values = scaleTicks(scale, s.ticks);
    const Rgba ink{0.92f, 0.92f, 0.92f};
    for (double v : values) {
        double y = s.y + s.height * (1 - scale.position(v));
        p.rect(s.x + s.width, y - 1, 8, 2, ink);
        t.add(format(v), s.x + s.width + 12, y + t.ascent(s.textSize) * 0.4, s.textSize, ink);
    }
    t.add(title, s.x, s.y - t.lineHeight(s.textSize) * 0.6, s.textSize, ink, Weight::bold);
}

} // namespace rad
