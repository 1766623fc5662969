// A small 2D plot for the overlay: series of (x, y) points as polylines with dots, axes with a
// few labelled ticks, optional log axes. Coordinates of the frame are pixels (2D layer).
#pragma once

#include "gl/painter.h"
#include "gl/text.h"

#include <functional>
#include <string>
#include <vector>

namespace rad {

struct PlotSeries {
    std::vector<vec2> points; // (x, y), drawn in order
    Rgba colour{1, 0.8f, 0.3f};
    std::string name; // in the key under the title; empty: no key entry
};

struct Plot {
    std::string title, xLabel, yLabel;
    bool logX = false, logY = false; // log axes need positive values (others are skipped)
    std::vector<PlotSeries> series;
    std::vector<vec2> marks; // highlighted points (the current state), drawn as big dots
};

struct PlotFrame {
    double x = 0, y = 0, width = 400, height = 260; // the whole plot, pixels
    double textSize = 22;
};

// The tick values of an axis whose range is [lo, hi] in axis units (log10 of the values on a
// logarithmic axis): both ends, and between them the middle (linear) or the powers of ten
// (logarithmic; the middle rounded to 1, 2 or 5 x 10^k when the range holds none). In data units.
std::vector<double> axisTicks(double lo, double hi, bool log);

// Queues the plot: a dark panel, axes, ticks, series, marks. `format` writes tick values.
void drawPlot(Painter& painter, TextRenderer& text, const Plot& plot, const PlotFrame& frame,
              const std::function<std::string(double)>& format);

} // namespace rad
