#include "gl/painter.h"

#include "gl/shader.h"

#include <algorithm>
#include <cmath>

namespace rad {

namespace {

const char* vs = R"(
layout(location = 0) in vec4 clipPosition;
layout(location = 1) in vec4 vertexColour;
out vec4 colour;
void main() {
    colour = vertexColour;
    gl_Position = clipPosition;
})";

const char* fs = R"(
in vec4 colour;
out vec4 fragColour;
void main() { fragColour = colour; })";

constexpr double nearW = 1e-6; // clip lines and triangles to w >= this (in front of the eye)

} // namespace

Painter::Painter() {
    program_ = compileProgram(vs, fs, "painter");
    glGenVertexArrays(1, &vao_);
    glBindVertexArray(vao_);
    glGenBuffers(1, &vbo_);
    glBindBuffer(GL_ARRAY_BUFFER, vbo_);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 4, GL_FLOAT, GL_FALSE, sizeof(Vertex), nullptr);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, sizeof(Vertex),
                          reinterpret_cast<void*>(4 * sizeof(float)));
    glBindVertexArray(0);
}

Painter::~Painter() {
    glDeleteBuffers(1, &vbo_);
    glDeleteVertexArrays(1, &vao_);
    glDeleteProgram(program_);
}

void Painter::begin3D(const glm::dmat4& clipFromWorld, int width, int height) {
    clipFromWorld_ = clipFromWorld;
    width_ = std::max(width, 1), height_ = std::max(height, 1);
    twoD_ = false;
}

void Painter::begin2D(int width, int height) {
    width_ = std::max(width, 1), height_ = std::max(height, 1);
    // Pixels (x right, y down, origin top left) to clip coordinates.
    clipFromWorld_ = glm::dmat4(1.0);
    clipFromWorld_[0][0] = 2.0 / width_;
    clipFromWorld_[1][1] = -2.0 / height_;
    clipFromWorld_[3][0] = -1;
    clipFromWorld_[3][1] = 1;
    twoD_ = true;
}

glm::dvec4 Painter::clip(const point3& p) const {
    return clipFromWorld_ * glm::dvec4(p, 1.0);
}

void Painter::emit(const glm::dvec4& c, const Rgba& colour) {
    // The drawn extent, in pixels within the viewport: vertices within the depth range only (the
    // near plane cuts the others off; a line from the eye would reach every edge)
    if (!twoD_ && c.w > 0 && c.z >= -c.w && c.z <= c.w) {
        const double px = std::clamp((c.x / c.w + 1) / 2 * width_, 0.0, double(width_)),
                     py = std::clamp((1 - c.y / c.w) / 2 * height_, 0.0, double(height_));
        drawn_ = {std::min(drawn_.x, px), std::min(drawn_.y, py), std::max(drawn_.z, px),
                  std::max(drawn_.w, py)};
    }
    vertices_.push_back(
        {float(c.x), float(c.y), float(c.z), float(c.w), colour.r, colour.g, colour.b, colour.a});
}

void Painter::clipTriangle(const glm::dvec4& a, const glm::dvec4& b, const glm::dvec4& c,
                           const Rgba& colour) {
    // Clip against w = nearW so that nothing behind the eye folds over the image.
    glm::dvec4 in[3] = {a, b, c}, out[4];
    int n = 0;
    for (int i = 0; i < 3; ++i) {
        const glm::dvec4 &p = in[i], &q = in[(i + 1) % 3];
        bool pIn = p.w >= nearW, qIn = q.w >= nearW;
        if (pIn) out[n++] = p;
        if (pIn != qIn) out[n++] = p + (q - p) * ((nearW - p.w) / (q.w - p.w));
    }
    for (int k = 1; k + 1 < n; ++k)
        emit(out[0], colour), emit(out[k], colour), emit(out[k + 1], colour);
}

void Painter::triangle(const point3& a, const point3& b, const point3& c, const Rgba& colour) {
    clipTriangle(clip(a), clip(b), clip(c), colour);
}

void Painter::quad(const point3& a, const point3& b, const point3& c, const point3& d,
                   const Rgba& colour) {
    triangle(a, b, c, colour);
    triangle(a, c, d, colour);
}

void Painter::polygon(const std::vector<point3>& convex, const Rgba& colour) {
    for (size_t k = 1; k + 1 < convex.size(); ++k)
        triangle(convex[0], convex[k], convex[k + 1], colour);
}

void Painter::line(const point3& a, const point3& b, const Rgba& colour, double widthPx) {
    glm::dvec4 p = clip(a), q = clip(b);
    if (p.w < nearW && q.w < nearW) return;
    if (p.w < nearW) p = p + (q - p) * ((nearW - p.w) / (q.w - p.w));
    if (q.w < nearW) q = q + (p - q) * ((nearW - q.w) / (p.w - q.w));
    // A quad around the segment, widthPx wide on screen: offset each end by its w times the
    // normal in normalised device coordinates.
    vec2 pn{p.x / p.w, p.y / p.w}, qn{q.x / q.w, q.y / q.w};
    vec2 d = (qn - pn) * vec2(width_, height_);
    double len = glm::length(d);
    if (len < 1e-9) return;
    vec2 normal = vec2(-d.y, d.x) / len * (widthPx / 2) * vec2(2.0 / width_, 2.0 / height_);
    auto offset = [](const glm::dvec4& c, const vec2& o) {
        return glm::dvec4(c.x + o.x * c.w, c.y + o.y * c.w, c.z, c.w);
    };
    glm::dvec4 p0 = offset(p, normal), p1 = offset(p, -normal), q0 = offset(q, normal),
               q1 = offset(q, -normal);
    emit(p0, colour), emit(p1, colour), emit(q1, colour);
    emit(p0, colour), emit(q1, colour), emit(q0, colour);
}

void Painter::outline(const std::vector<point3>& loop, const Rgba& colour, double widthPx) {
    for (size_t k = 0; k < loop.size(); ++k)
        line(loop[k], loop[(k + 1) % loop.size()], colour, widthPx);
}

void Painter::point(const point3& p, const Rgba& colour, double sizePx) {
    glm::dvec4 c = clip(p);
    if (c.w < nearW) return;
    const int sides = 16;
    vec2 r = vec2(sizePx / width_, sizePx / height_) * c.w; // radius sizePx/2 in NDC, times w
    for (int k = 0; k < sides; ++k) {
        double a0 = 2 * pi * k / sides, a1 = 2 * pi * (k + 1) / sides;
        emit(c, colour);
        emit({c.x + r.x * std::cos(a0), c.y + r.y * std::sin(a0), c.z, c.w}, colour);
        emit({c.x + r.x * std::cos(a1), c.y + r.y * std::sin(a1), c.z, c.w}, colour);
    }
}

void Painter::arrow(const point3& from, const point3& to, const Rgba& colour, double widthPx) {
    line(from, to, colour, widthPx);
    vec2 a, b;
    if (!toPixels(from, a) || !toPixels(to, b)) return;
    // The head: a triangle in screen space, at the tip's depth.
    vec2 d = b - a;
    double len = glm::length(d);
    if (len < 1e-6) return;
    d /= len;
    double head = std::min(len * 0.5, 4 * widthPx + 6);
    vec2 n{-d.y, d.x};
    glm::dvec4 tip = clip(to);
    auto at = [&](const vec2& px) {
        return glm::dvec4((px.x / width_ * 2 - 1) * tip.w, (1 - px.y / height_ * 2) * tip.w, tip.z,
                          tip.w);
    };
    vec2 base = b - d * head;
    emit(at(b), colour), emit(at(base + n * head * 0.45), colour),
        emit(at(base - n * head * 0.45), colour);
}

void Painter::rect(double x, double y, double w, double h, const Rgba& colour) {
    quad({x, y, 0}, {x + w, y, 0}, {x + w, y + h, 0}, {x, y + h, 0}, colour);
}

void Painter::frame(double x, double y, double w, double h, const Rgba& colour, double widthPx) {
    double t = widthPx;
    rect(x, y, w, t, colour);
    rect(x, y + h - t, w, t, colour);
    rect(x, y + t, t, h - 2 * t, colour);
    rect(x + w - t, y + t, t, h - 2 * t, colour);
}

bool Painter::toPixels(const point3& p, vec2& pixel) const {
    glm::dvec4 c = clip(p);
    if (c.w < nearW) return false;
    pixel = {(c.x / c.w + 1) / 2 * width_, (1 - c.y / c.w) / 2 * height_};
    return true;
}

void Painter::flush(const FlushOptions& options) {
    if (vertices_.empty()) return;
    if (options.depthTest && !twoD_) {
        glEnable(GL_DEPTH_TEST);
        glDepthFunc(GL_LEQUAL);
    } else {
        glDisable(GL_DEPTH_TEST);
    }
    glDepthMask(options.depthWrite ? GL_TRUE : GL_FALSE);
    glEnable(GL_BLEND);
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO,
                        GL_ONE); // keep the target opaque
    glDisable(GL_CULL_FACE);
    glUseProgram(program_);
    glBindVertexArray(vao_);
    glBindBuffer(GL_ARRAY_BUFFER, vbo_);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(vertices_.size() * sizeof(Vertex)), vertices_.data(),
                 GL_STREAM_DRAW);
    glDrawArrays(GL_TRIANGLES, 0, GLsizei(vertices_.size()));
    glBindVertexArray(0);
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
    vertices_.clear();
}

} // namespace rad
