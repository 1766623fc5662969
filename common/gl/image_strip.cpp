#include "gl/image_strip.h"

#include <algorithm>
#include <stdexcept>

namespace rad {

ImageStrip::ImageStrip(int slots) : set_(size_t(std::max(slots, 0)), false) {
    for (size_t k = 0; k < set_.size(); ++k) quads_.push_back(std::make_unique<ImageQuad>());
}

void ImageStrip::clear() {
    std::fill(set_.begin(), set_.end(), false);
}

void ImageStrip::set(int slot, const Image8& image) {
    if (slot < 0 || size_t(slot) >= set_.size())
        throw std::out_of_range("image strip: no slot " + std::to_string(slot));
    quads_[size_t(slot)]->set(image);
    set_[size_t(slot)] = true;
}

void ImageStrip::draw(Painter& paint, TextRenderer& text, const std::string& caption, double x,
                      double y, double w, double h, double textSize, int viewWidth,
                      int viewHeight) const {
    const size_t n = set_.size();
    if (n == 0) return;
    const double top = y + 1.4 * textSize, gap = 0.4 * textSize, border = 0.08 * textSize;
    const double side = std::min((w - gap * double(n - 1)) / double(n), y + h - top);
    const Rgba ink(0.9f, 0.9f, 0.9f);
    text.add(caption, x, y + textSize, textSize, ink);
    paint.begin2D(viewWidth, viewHeight);
    for (size_t k = 0; k < n; ++k) {
        const double at = x + double(k) * (side + gap);
        paint.rect(at, top, side, side, Rgba(0, 0, 0));
        paint.frame(at, top, side, side, Rgba(0.8f, 0.8f, 0.8f), border);
        text.add(std::to_string(k + 1), at + 0.3 * textSize, top + 1.2 * textSize, textSize, ink);
    }
    paint.flush({false, false});
    for (size_t k = 0; k < n; ++k)
        if (set_[k])
            quads_[k]->draw(x + double(k) * (side + gap) + border, top + border, side - 2 * border,
                            side - 2 * border, viewWidth, viewHeight);
}

} // namespace rad
