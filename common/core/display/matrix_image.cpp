#include "core/display/matrix_image.h"

namespace rad {

Image8 matrixImage(const std::vector<std::vector<double>>& rows, int n, const ColourScale& scale) {
    Image8 image(n, n);
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
            const bool known = size_t(i) < rows.size() && size_t(j) < rows[size_t(i)].size();
            const double f = known ? rows[size_t(i)][size_t(j)] : 0;
            const Rgb c = f > 0 ? scaleColour(scale.position(f)) : Rgb(0.0);
            std::uint8_t* px = image.at(j, i);
            px[0] = std::uint8_t(c.r * 255), px[1] = std::uint8_t(c.g * 255);
            px[2] = std::uint8_t(c.b * 255), px[3] = 255;
        }
    return image;
}

} // namespace rad
