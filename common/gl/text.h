// Overlay text drawn as the library's own textured quads (never glutBitmapString), so a window
// and an offscreen image show the same letters. Glyphs come from the DejaVu fonts (RAD_FONT_FILE,
// RAD_FONT_FILE_BOLD) through stb_truetype: Latin-1 and Latin Extended-A (French accents, œ),
// Greek (θ, π, Δ, Σ), sub- and superscripts (ᵢ ⱼ ₖ ²), arrows and the mathematical operators
// (∑ ∫ ≈ ≤ √ ·), baked once into one atlas per weight and scaled to any size.
// Positions are pixels of the viewport, origin top left, y down; y is the baseline.
#pragma once

#include "gl/gl.h"
#include "gl/painter.h"

#include <memory>
#include <string>
#include <vector>

namespace rad {

enum class Weight { regular, bold };

// Decodes UTF-8 as core/io/utf8.h reads it: each ill-formed byte (stray, truncated, overlong,
// a surrogate, above U+10FFFF) becomes one U+FFFD.
std::u32string decodeUtf8(const std::string& text);

class TextRenderer {
  public:
    // Loads and bakes both fonts; throws GlContextError naming the file if one cannot be read.
    TextRenderer();
    ~TextRenderer();
    TextRenderer(const TextRenderer&) = delete;
    TextRenderer& operator=(const TextRenderer&) = delete;

    // Width in pixels of a line of text at a size (the font's pixel height: ascent - descent).
    double width(const std::string& utf8, double sizePx, Weight weight = Weight::regular) const;
    double ascent(double sizePx) const;     // above the baseline
    double lineHeight(double sizePx) const; // baseline to baseline
    // Code points of the text that the font has no glyph for (shown as a box if drawn).
    std::u32string missingGlyphs(const std::string& utf8, Weight weight = Weight::regular) const;

    // Queues one line of text with its baseline starting at (x, y); returns its width.
    double add(const std::string& utf8, double x, double y, double sizePx, const Rgba& colour,
               Weight weight = Weight::regular);
    // Draws the queued text into the bound framebuffer of a width x height viewport.
    void flush(int width, int height);

    // The smallest size drawn: every size asked for below it (in width, ascent, lineHeight and
    // add) is this one, so a caption stays readable at any screen size. 0 (the default): none.
    void setMinimumSize(double sizePx) { minimum_ = sizePx; }
    double minimumSize() const { return minimum_; }
    // The smallest size add() drew since the last resetSmallestDrawn() (0: nothing drawn).
    double smallestDrawn() const { return smallest_; }
    // The code points add() was given since then that the font has no glyph for (drawn as the
    // replacement character, or nothing), each once.
    const std::u32string& missingDrawn() const { return missingDrawn_; }
    void resetSmallestDrawn() { smallest_ = 0, missingDrawn_.clear(); }

    struct Face; // one font, baked (defined in text.cpp)

  private:
    std::unique_ptr<Face> faces_[2];
    GLuint program_ = 0, vao_ = 0, vbo_ = 0;
    std::vector<float> quads_[2]; // per weight: x, y, u, v, r, g, b, a per vertex
    double minimum_ = 0, smallest_ = 0;
    std::u32string missingDrawn_;
};

// Greedy word wrap: the words of `text` in lines no wider than `maxWidth` pixels at `sizePx` (a
// longer word alone on its line); a continued line is indented by two spaces.
std::vector<std::string> wrapText(const TextRenderer& text, const std::string& utf8, double sizePx,
                                  Weight weight, double maxWidth);

} // namespace rad
