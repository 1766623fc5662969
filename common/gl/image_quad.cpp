#include "gl/image_quad.h"

#include "gl/shader.h"

namespace rad {

namespace {

// The rectangle comes as a uniform (clip-space left, top, right, bottom); the four corners are
// made from gl_VertexID, so no vertex buffer is needed.
const char* vs = R"(
uniform vec4 rect;
out vec2 uv;
void main() {
    vec2 corner = vec2(gl_VertexID & 1, gl_VertexID >> 1);
    uv = corner; // v = 0 at the top row of the image
    gl_Position = vec4(mix(rect.x, rect.z, corner.x), mix(rect.y, rect.w, corner.y), 0, 1);
})";

const char* fs = R"(
uniform sampler2D picture;
in vec2 uv;
out vec4 fragColour;
void main() { fragColour = texture(picture, uv); })";

} // namespace

ImageQuad::ImageQuad() {
    program_ = compileProgram(vs, fs, "image quad");
    rectLoc_ = glGetUniformLocation(program_, "rect");
    glGenVertexArrays(1, &vao_);
    glGenTextures(1, &texture_);
    glBindTexture(GL_TEXTURE_2D, texture_);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
}

ImageQuad::~ImageQuad() {
    glDeleteTextures(1, &texture_);
    glDeleteVertexArrays(1, &vao_);
    glDeleteProgram(program_);
}

void ImageQuad::set(const Image8& image) {
    glBindTexture(GL_TEXTURE_2D, texture_);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, image.width, image.height, 0, GL_RGBA,
                 GL_UNSIGNED_BYTE, image.rgba.data());
    empty_ = image.width == 0 || image.height == 0;
}

void ImageQuad::draw(double x, double y, double w, double h, int viewWidth, int viewHeight) const {
    if (empty_) return;
    auto cx = [&](double px) { return float(2 * px / viewWidth - 1); };
    auto cy = [&](double py) { return float(1 - 2 * py / viewHeight); };
    glDisable(GL_DEPTH_TEST);
    glUseProgram(program_);
    glUniform4f(rectLoc_, cx(x), cy(y), cx(x + w), cy(y + h));
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, texture_);
    glUniform1i(glGetUniformLocation(program_, "picture"), 0);
    glBindVertexArray(vao_);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    glBindVertexArray(0);
    glEnable(GL_DEPTH_TEST);
}

} // namespace rad
