// The tick values of the overlay's plots (gl/plot.h) and of the false-colour legend
// (gl/legend.h): a few round values a student can read, never an odd one such as 22.6.
#pragma once

#include "core/display/colour_scale.h"

#include <vector>

namespace rad {

// The tick values of an axis whose range is [lo, hi] in axis units (log10 of the values on a
// logarithmic axis): both ends, and between them the middle (linear) or the powers of ten
// (logarithmic, each at least a fifth of the range from both ends; the middle rounded to 1, 2 or
// 5 x 10^k when the range holds none). In data units.
std::vector<double> axisTicks(double lo, double hi, bool log);

// The same for an axis that counts things (sweeps, shots, a resolution): whole numbers only, each
// once. Linear: the first and last whole numbers in the range and the whole middle between them;
// logarithmic: axisTicks rounded to whole numbers. In data units.
std::vector<double> integerTicks(double lo, double hi, bool log);

// The legend's values of a colour scale: its whole decades on a log scale (its ends when it holds
// fewer than two), `linearTicks` evenly spaced values from lo to hi on a linear one.
std::vector<double> scaleTicks(const ColourScale& scale, int linearTicks);

} // namespace rad
