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
    if (n == 0 || !(w > 0 && h > 0)) return; // nothing to show, or a panel left out
    // The caption wrapped to the strip's width, at the size the text layer draws
    const double ts = std::max(textSize, text.minimumSize());
    const std::vector<std::string> lines = wrapText(text, caption, ts, Weight::regular, w);
    const double lh = text.lineHeight(ts);
    const double top = y + double(lines.size()) * lh + 0.2 * ts, gap = 0.4 * ts, border = 0.08 * ts;
    const double side = std::min((w - gap * double(n - 1)) / double(n), y + h - top);
    const Rgba ink(0.9f, 0.9f, 0.9f);
    for (size_t k = 0; k < lines.size(); ++k)
        text.add(lines[k], x, y + text.ascent(ts) + double(k) * lh, ts, ink);
    paint.begin2D(viewWidth, viewHeight);
    for (size_t k = 0; k < n; ++k) {
        const double at = x + double(k) * (side + gap);
        paint.rect(at, top, side, side, Rgba(0, 0, 0));
        paint.frame(at, top, side, side, Rgba(0.8f, 0.8f, 0.8f), border);
        text.add(std::to_string(k + 1), at + 0.3 * ts, top + 0.2 * ts + text.ascent(ts), ts, ink);
    }
    paint.flush({false, false});
    for (size_t k = 0; k < n; ++k)
        if (set_[k])
            quads_[k]->draw(x + double(k) * (side + gap) + border, top + border, side - 2 * border,
                            side - 2 * border, viewWidth, viewHeight);
}

} // namespace rad
