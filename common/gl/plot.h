// A small 2D plot for the overlay: series of (x, y) points as polylines with dots, axes with a
// few labelled ticks (core/display/axis_ticks.h), optional log axes, a key naming the series
// (under the title, above the curves).
// Coordinates of the frame are pixels (2D layer).
#pragma once

#include "core/display/axis_ticks.h"
#include "gl/painter.h"
#include "gl/text.h"

#include <functional>
#include <string>
#include <vector>

namespace rad {

struct PlotSeries {
    std::vector<vec2> points; // (x, y), drawn in order
    Rgba colour{1, 0.8f, 0.3f};
    std::string name; // in the key, top right inside the frame; empty: no key entry
};

struct Plot {
    std::string title, xLabel, yLabel;
    bool logX = false, logY = false; // log axes need positive values (others are skipped)
    bool integerX = false; // the x axis counts things (sweeps, shots): whole-number ticks only
    std::vector<PlotSeries> series;
    std::vector<vec2> marks; // highlighted points (the current state), drawn as big dots
};

struct PlotFrame {
    double x = 0, y = 0, width = 400, height = 260; // the whole plot, pixels
    double textSize = 22;
};

// Queues the plot: a dark panel, axes, ticks, series, marks. `format` writes tick values.
void drawPlot(Painter& painter, TextRenderer& text, const Plot& plot, const PlotFrame& frame,
              const std::function<std::string(double)>& format);

} // namespace rad
