#include "gl/text.h"

#include "gl/context_check.h"
#include "gl/shader.h"

#include "core/io/utf8.h"

#include <stb_truetype.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <map>

namespace rad {

namespace {

constexpr float bakeSize = 64; // pixel height the atlas is baked at; drawn sizes scale from it
constexpr int atlasWidth = 2048, atlasHeight = 2048;
constexpr int atlasPadding = 4; // atlas pixels left empty between glyphs (mipmaps)
// Atlas pixels a glyph's quad is grown by on each side, inside that padding: 3 in all, 0.94 screen
// pixels at 20 px, so a glyph 3 atlas pixels high gets a quad 1.9 pixels high, which always covers
// a pixel centre.
constexpr float grow = 1.5f;

// The code points the overlay may use.
std::vector<int> wantedCodePoints() {
    std::vector<int> cps;
    auto range = [&](int a, int b) {
        for (int c = a; c <= b; ++c) cps.push_back(c);
    };
    range(0x20, 0x7E); // ASCII
    range(0xA0, 0x17F); // Latin-1 and Latin Extended-A: é è ê à ç ù ô î ï œ « » ° ± · × ÷ ²
    range(0x391, 0x3C9);   // Greek
    range(0x1D62, 0x1D62); // subscript i
    range(0x2C7C, 0x2C7C); // subscript j
    range(0x2010, 0x2044); // dashes, quotes, bullets, ellipsis, primes
    range(0x2070, 0x209C); // superscripts and subscripts
    range(0x2190, 0x21FF); // arrows
    range(0x2200, 0x22FF); // mathematical operators
    range(0x25A0, 0x25CF); // squares, triangles, circles
    range(0xFFFD, 0xFFFD); // the replacement character
    return cps;
}

} // namespace

std::u32string decodeUtf8(const std::string& s) {
    std::u32string out;
    for (size_t i = 0; i < s.size();) {
        const Utf8Char c = utf8CharAt(s, i);
        out.push_back(c.valid ? c.code : char32_t(0xFFFD));
        i += c.bytes;
    }
    return out;
}

struct TextRenderer::Face {
    std::vector<unsigned char> ttf;
    stbtt_fontinfo info{};
    std::map<char32_t, stbtt_packedchar> glyphs;
    float ascent = 0, descent = 0, lineGap = 0; // at bakeSize
    GLuint texture = 0;
};

namespace {

std::unique_ptr<TextRenderer::Face> loadFace(const char* path);

} // namespace

TextRenderer::TextRenderer() {
    faces_[0] = loadFace(RAD_FONT_FILE);
    faces_[1] = loadFace(RAD_FONT_FILE_BOLD);
    program_ = compileProgram(R"(
layout(location = 0) in vec2 pixel;
layout(location = 1) in vec2 uv;
layout(location = 2) in vec4 colourIn;
uniform vec2 viewport;
out vec2 texCoord;
out vec4 colour;
void main() {
    texCoord = uv;
    colour = colourIn;
    gl_Position = vec4(pixel.x / viewport.x * 2.0 - 1.0, 1.0 - pixel.y / viewport.y * 2.0, 0.0, 1.0);
})",
                              R"(
in vec2 texCoord;
in vec4 colour;
uniform sampler2D atlas;
out vec4 fragColour;
void main() { fragColour = vec4(colour.rgb, colour.a * texture(atlas, texCoord).r); })",
                              "text");
    glGenVertexArrays(1, &vao_);
    glBindVertexArray(vao_);
    glGenBuffers(1, &vbo_);
    glBindBuffer(GL_ARRAY_BUFFER, vbo_);
    const GLsizei stride = 8 * sizeof(float);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, stride, nullptr);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, stride,
                          reinterpret_cast<void*>(2 * sizeof(float)));
    glEnableVertexAttribArray(2);
    glVertexAttribPointer(2, 4, GL_FLOAT, GL_FALSE, stride,
                          reinterpret_cast<void*>(4 * sizeof(float)));
    glBindVertexArray(0);
    checkGlError("text renderer setup");
}

namespace {

std::unique_ptr<TextRenderer::Face> loadFace(const char* path) {
    auto face = std::make_unique<TextRenderer::Face>();
    std::ifstream in(path, std::ios::binary);
    face->ttf.assign(std::istreambuf_iterator<char>(in), {});
    if (face->ttf.empty() || !stbtt_InitFont(&face->info, face->ttf.data(), 0))
        throw GlContextError(std::string("overlay font: cannot read ") + path +
                             " (install fonts-dejavu-core, or set RAD_FONT_FILE)");
    std::vector<int> cps;
    for (int c : wantedCodePoints())
        if (stbtt_FindGlyphIndex(&face->info, c) != 0) cps.push_back(c);
    std::vector<stbtt_packedchar> packed(cps.size());
    std::vector<unsigned char> pixels(size_t(atlasWidth) * atlasHeight, 0);
    stbtt_pack_context pc;
    stbtt_PackBegin(&pc, pixels.data(), atlasWidth, atlasHeight, 0, atlasPadding, nullptr);
    stbtt_pack_range range{};
    range.font_size = bakeSize;
    range.array_of_unicode_codepoints = cps.data();
    range.num_chars = int(cps.size());
    range.chardata_for_range = packed.data();
    int ok = stbtt_PackFontRanges(&pc, face->ttf.data(), 0, &range, 1);
    stbtt_PackEnd(&pc);
    if (!ok)
        throw GlContextError(std::string("overlay font: the glyphs of ") + path +
                             " do not fit the atlas");
    for (size_t i = 0; i < cps.size(); ++i) face->glyphs[char32_t(cps[i])] = packed[i];
    int ascent, descent, gap;
    stbtt_GetFontVMetrics(&face->info, &ascent, &descent, &gap);
    float scale = stbtt_ScaleForPixelHeight(&face->info, bakeSize);
    face->ascent = ascent * scale, face->descent = descent * scale, face->lineGap = gap * scale;
    glGenTextures(1, &face->texture);
    glBindTexture(GL_TEXTURE_2D, face->texture);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_R8, atlasWidth, atlasHeight, 0, GL_RED, GL_UNSIGNED_BYTE,
                 pixels.data());
    glGenerateMipmap(GL_TEXTURE_2D);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glBindTexture(GL_TEXTURE_2D, 0);
    return face;
}

const stbtt_packedchar* glyph(const TextRenderer::Face& f, char32_t c) {
    auto it = f.glyphs.find(c);
    if (it == f.glyphs.end()) it = f.glyphs.find(0xFFFD);
    return it == f.glyphs.end() ? nullptr : &it->second;
}

} // namespace

TextRenderer::~TextRenderer() {
    for (auto& f : faces_)
        if (f) glDeleteTextures(1, &f->texture);
    glDeleteBuffers(1, &vbo_);
    glDeleteVertexArrays(1, &vao_);
    glDeleteProgram(program_);
}

double TextRenderer::width(const std::string& utf8, double sizePx, Weight weight) const {
    sizePx = std::max(sizePx, minimum_);
    const Face& f = *faces_[weight == Weight::bold ? 1 : 0];
    double w = 0;
    for (char32_t c : decodeUtf8(utf8))
        if (const stbtt_packedchar* g = glyph(f, c)) w += g->xadvance;
    return w * sizePx / bakeSize;
}

double TextRenderer::ascent(double sizePx) const {
    sizePx = std::max(sizePx, minimum_);
    return faces_[0]->ascent * sizePx / bakeSize;
}

double TextRenderer::lineHeight(double sizePx) const {
    sizePx = std::max(sizePx, minimum_);
    const Face& f = *faces_[0];
    return (f.ascent - f.descent + f.lineGap) * sizePx / bakeSize;
}

std::u32string TextRenderer::missingGlyphs(const std::string& utf8, Weight weight) const {
    const Face& f = *faces_[weight == Weight::bold ? 1 : 0];
    std::u32string missing;
    for (char32_t c : decodeUtf8(utf8))
        if (!f.glyphs.count(c) && missing.find(c) == std::u32string::npos) missing.push_back(c);
    return missing;
}

double TextRenderer::add(const std::string& utf8, double x, double y, double sizePx,
                         const Rgba& colour, Weight weight) {
    sizePx = std::max(sizePx, minimum_);
    if (!utf8.empty()) smallest_ = smallest_ > 0 ? std::min(smallest_, sizePx) : sizePx;
    int w = weight == Weight::bold ? 1 : 0;
    const Face& f = *faces_[w];
    float s = float(sizePx / bakeSize);
    double x0 = x;
    for (char32_t c : decodeUtf8(utf8)) {
        if (!f.glyphs.count(c) && missingDrawn_.find(c) == std::u32string::npos)
            missingDrawn_.push_back(c);
        const stbtt_packedchar* g = glyph(f, c);
        if (!g) continue;
        // The glyph's box grown into the empty padding around it (never past the atlas's edge):
        // a thin glyph (the superscript minus is 3 atlas pixels high, under one screen pixel at
        // 20 px) would otherwise cover no pixel centre and not be drawn at all.
        const float l = std::min<float>(grow, g->x0), t = std::min<float>(grow, g->y0);
        const float r = std::min<float>(grow, float(atlasWidth - g->x1));
        const float b = std::min<float>(grow, float(atlasHeight - g->y1));
        float qx0 = float(x) + (g->xoff - l) * s, qy0 = float(y) + (g->yoff - t) * s;
        float qx1 = float(x) + (g->xoff2 + r) * s, qy1 = float(y) + (g->yoff2 + b) * s;
        float u0 = (g->x0 - l) / float(atlasWidth), v0 = (g->y0 - t) / float(atlasHeight);
        float u1 = (g->x1 + r) / float(atlasWidth), v1 = (g->y1 + b) / float(atlasHeight);
        const float corners[6][4] = {{qx0, qy0, u0, v0}, {qx1, qy0, u1, v0}, {qx1, qy1, u1, v1},
                                     {qx0, qy0, u0, v0}, {qx1, qy1, u1, v1}, {qx0, qy1, u0, v1}};
        for (const auto& v : corners)
            quads_[w].insert(quads_[w].end(),
                             {v[0], v[1], v[2], v[3], colour.r, colour.g, colour.b, colour.a});
        x += g->xadvance * s;
    }
    return x - x0;
}

void TextRenderer::flush(int width, int height) {
    glDisable(GL_DEPTH_TEST);
    glEnable(GL_BLEND);
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO,
                        GL_ONE); // keep the target opaque
    glUseProgram(program_);
    glUniform2f(glGetUniformLocation(program_, "viewport"), float(width), float(height));
    glUniform1i(glGetUniformLocation(program_, "atlas"), 0);
    glActiveTexture(GL_TEXTURE0);
    glBindVertexArray(vao_);
    glBindBuffer(GL_ARRAY_BUFFER, vbo_);
    for (int w = 0; w < 2; ++w) {
        if (quads_[w].empty()) continue;
        glBindTexture(GL_TEXTURE_2D, faces_[w]->texture);
        glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(quads_[w].size() * sizeof(float)),
                     quads_[w].data(), GL_STREAM_DRAW);
        glDrawArrays(GL_TRIANGLES, 0, GLsizei(quads_[w].size() / 8));
        quads_[w].clear();
    }
    glBindVertexArray(0);
    glBindTexture(GL_TEXTURE_2D, 0);
    glDisable(GL_BLEND);
}

std::vector<std::string> wrapText(const TextRenderer& t, const std::string& text, double size,
                                  Weight weight, double maxWidth) {
    if (t.width(text, size, weight) <= maxWidth) return {text};
    std::vector<std::string> lines;
    std::string line;
    size_t at = 0;
    while (at <= text.size()) {
        size_t space = text.find(' ', at);
        if (space == std::string::npos) space = text.size();
        const std::string word = text.substr(at, space - at);
        const std::string longer = line.empty() ? word : line + " " + word;
        if (!line.empty() && t.width(longer, size, weight) > maxWidth) {
            lines.push_back(line);
            line = "  " + word; // a continued line is indented
        } else {
            line = longer;
        }
        at = space + 1;
    }
    if (!line.empty()) lines.push_back(line);
    return lines;
}

} // namespace rad
