// A matrix as a picture (course step 7: the form-factor matrix F filling in, row by row): one
// pixel per entry, row i downwards and column j across, each positive entry in the false colour
// of its value (core/display/colour_scale.h), black where the entry is zero or its row is not
// there yet.
#pragma once

#include "core/display/colour_scale.h"
#include "core/io/image.h"

#include <vector>

namespace rad {

// The n x n picture of the rows given so far (rows.size() <= n, each of n entries; a shorter row
// is black past its end). Opaque, top row first.
Image8 matrixImage(const std::vector<std::vector<double>>& rows, int n, const ColourScale& scale);

} // namespace rad
