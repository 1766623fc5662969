// The colour legend of a false-colour display: the scale's bar with its values (decades on a
// log scale), so a colour on the picture reads as a number. Same table as the scene renderer.
#pragma once

#include "core/display/colour_scale.h"
#include "gl/painter.h"
#include "gl/text.h"

#include <functional>
#include <string>

namespace rad {

struct LegendStyle {
    double x = 0, y = 0;             // top-left corner of the bar, pixels
    double width = 24, height = 300; // the bar, pixels
    double textSize = 24;            // label size, pixels
    int ticks = 5;                   // labels on a linear scale (a log scale labels its decades)
};

// Queues the bar (painter, 2D layer begun by the caller) and its labels (text), with `title`
// above it. `format` writes a tick value (e.g. App::number).
void drawLegend(Painter& painter, TextRenderer& text, const ColourScale& scale,
                const std::string& title, const LegendStyle& style,
                const std::function<std::string(double)>& format);

} // namespace rad
