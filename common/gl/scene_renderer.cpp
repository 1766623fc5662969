#include "gl/scene_renderer.h"

#include "core/display/camera_matrices.h"
#include "gl/context_check.h"
#include "gl/default_framebuffer.h"
#include "gl/render_target_limits.h"
#include "gl/shader.h"

#include <algorithm>
#include <cstdint>
#include <iterator>
#include <stdexcept>
#include <string>

namespace rad {

namespace {

// One program per (shading, output) pair, chosen by #defines, so that llvmpipe runs no branch
// and no lookup it does not need. OUTPUT: 0 linear radiance, 1 tone-mapped sRGB, 2 false colour.
// FLAT: the value is the element's, the same on its corners, so its colour is worked out once per
// vertex and passed on as a flat varying (exact, and no per-fragment sRGB power for llvmpipe to
// pay); else the radiance is interpolated and encoded per fragment.
const char* sceneShade = R"(
uniform float valueToRadiance, exposure, scaleLo, scaleHi;
uniform int scaleLog;
uniform sampler2D scaleTable; // 256 x 1
float srgb(float x) {
    x = clamp(x, 0.0, 1.0);
    return x <= 0.0031308 ? 12.92 * x : 1.055 * pow(x, 1.0 / 2.4) - 0.055;
}
vec4 shade(vec3 value) {
#if OUTPUT == 2
    float l = dot(value, vec3(0.2126, 0.7152, 0.0722));
    float t = scaleLog != 0 ? (l > 0.0 ? (log2(l) - log2(scaleLo)) / (log2(scaleHi) - log2(scaleLo)) : 0.0)
                            : (l - scaleLo) / (scaleHi - scaleLo);
    return vec4(textureLod(scaleTable, vec2((clamp(t, 0.0, 1.0) * 255.0 + 0.5) / 256.0, 0.5), 0.0).rgb, 1.0);
#elif OUTPUT == 1
    vec3 d = value * valueToRadiance * exposure;
    return vec4(srgb(d.r), srgb(d.g), srgb(d.b), 1.0);
#else
    return vec4(value * valueToRadiance, 1.0);
#endif
}
)";

const char* sceneVs = R"(
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 vertexValue;
uniform mat4 clipFromWorld;
#if FLAT
flat out vec4 shaded;
#else
out vec3 value;
#endif
void main() {
#if FLAT
    shaded = shade(vertexValue);
#else
    value = vertexValue;
#endif
    gl_Position = clipFromWorld * vec4(position, 1.0);
})";

const char* sceneFs = R"(
#if FLAT
flat in vec4 shaded;
#else
in vec3 value;
#endif
out vec4 colour;
void main() {
#if FLAT
    colour = shaded;
#else
    colour = shade(value);
#endif
})";

const char* lineVs = R"(
layout(location = 0) in vec3 position;
uniform mat4 clipFromWorld;
void main() { gl_Position = clipFromWorld * vec4(position, 1.0); })";

const char* lineFs = R"(
uniform vec3 lineColour;
out vec4 colour;
void main() { colour = vec4(lineColour, 1.0); })";

glm::mat4 toFloat(const glm::dmat4& m) {
    return glm::mat4(m);
}

GLuint makeBuffer(GLenum target, const void* data, size_t bytes, GLenum usage) {
    GLuint b = 0;
    glGenBuffers(1, &b);
    glBindBuffer(target, b);
    glBufferData(target, GLsizeiptr(bytes), data, usage);
    return b;
}

void attribute(GLuint index, GLuint buffer) {
    glBindBuffer(GL_ARRAY_BUFFER, buffer);
    glEnableVertexAttribArray(index);
    glVertexAttribPointer(index, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
}

} // namespace

SceneRenderer::SceneRenderer(const Mesh& mesh) : SceneRenderer(sceneIndices(mesh)) {}

SceneRenderer::SceneRenderer(const SceneIndices& indices)
    : cornerElement_(indices.cornerElement), elementCount_(int(indices.firstCorner.size())),
      vertexCount_(int(indices.positions.size() / 3)), triangleCount_(indices.triangleCount()),
      edgeCount_(indices.edgeCount()), bounds_(indices.bounds) {
    lineProgram_ = compileProgram(lineVs, lineFs, "scene wireframe");
    uploadSharedLayout(indices);
    uploadFlatLayout(indices);
    uploadWireframe(indices);
    glBindVertexArray(0);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    uploadScaleTable();
    checkGlError("scene renderer upload");
}

void SceneRenderer::uploadSharedLayout(const SceneIndices& indices) {
    // Gouraud: the mesh's vertices, their values (zero until set), the elements' fans.
    const std::vector<float> zeros(indices.positions.size(), 0.f);
    glGenVertexArrays(1, &sharedVao_);
    glBindVertexArray(sharedVao_);
    positions_ = makeBuffer(GL_ARRAY_BUFFER, indices.positions.data(),
                            indices.positions.size() * sizeof(float), GL_STATIC_DRAW);
    vertexValues_ =
        makeBuffer(GL_ARRAY_BUFFER, zeros.data(), zeros.size() * sizeof(float), GL_DYNAMIC_DRAW);
    attachVertices(false);
    triangles_ = makeBuffer(GL_ELEMENT_ARRAY_BUFFER, indices.triangles.data(),
                            indices.triangles.size() * sizeof(GLuint), GL_STATIC_DRAW);
}

void SceneRenderer::uploadFlatLayout(const SceneIndices& indices) {
    // Flat: every element's copy of its corners, their values, the same fans over them.
    const std::vector<float> zeros(indices.cornerPositions.size(), 0.f);
    glGenVertexArrays(1, &flatVao_);
    glBindVertexArray(flatVao_);
    cornerPositions_ = makeBuffer(GL_ARRAY_BUFFER, indices.cornerPositions.data(),
                                  indices.cornerPositions.size() * sizeof(float), GL_STATIC_DRAW);
    cornerValues_ =
        makeBuffer(GL_ARRAY_BUFFER, zeros.data(), zeros.size() * sizeof(float), GL_DYNAMIC_DRAW);
    attachVertices(true);
    flatTriangles_ = makeBuffer(GL_ELEMENT_ARRAY_BUFFER, indices.flatTriangles.data(),
                                indices.flatTriangles.size() * sizeof(GLuint), GL_STATIC_DRAW);
}

void SceneRenderer::uploadWireframe(const SceneIndices& indices) {
    // The element outlines, every edge once, over the shared vertices.
    glGenVertexArrays(1, &lineVao_);
    glBindVertexArray(lineVao_);
    attribute(0, positions_);
    edges_ = makeBuffer(GL_ELEMENT_ARRAY_BUFFER, indices.edges.data(),
                        indices.edges.size() * sizeof(GLuint), GL_STATIC_DRAW);
}

void SceneRenderer::uploadScaleTable() {
    // The false-colour table, the same one the legend draws (core/colour_scale): a 256 x 1
    // texture (OpenGL ES has no 1D textures) in half floats, which ES filters linearly without
    // an extension (its 32-bit floats need OES_texture_float_linear); 11 bits of mantissa are
    // far below one 8-bit step of the colours.
    std::vector<float> table;
    for (const Rgb& c : scaleTable(256))
        table.insert(table.end(), {float(c.r), float(c.g), float(c.b), 1.f});
    glGenTextures(1, &scaleTexture_);
    glBindTexture(GL_TEXTURE_2D, scaleTexture_);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA16F, 256, 1, 0, GL_RGBA, GL_FLOAT, table.data());
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glBindTexture(GL_TEXTURE_2D, 0);
}

void SceneRenderer::attachVertices(bool flat) const {
    attribute(0, flat ? cornerPositions_ : positions_);
    attribute(1, flat ? cornerValues_ : vertexValues_);
}

SceneRenderer::~SceneRenderer() {
    GLuint buffers[] = {positions_,    vertexValues_,  triangles_, cornerPositions_,
                        cornerValues_, flatTriangles_, edges_};
    glDeleteBuffers(GLsizei(std::size(buffers)), buffers);
    glDeleteTextures(1, &scaleTexture_);
    GLuint vaos[] = {sharedVao_, flatVao_, lineVao_};
    glDeleteVertexArrays(GLsizei(std::size(vaos)), vaos);
    for (auto& row : programs_)
        for (GLuint p : row)
            if (p) glDeleteProgram(p);
    glDeleteProgram(lineProgram_);
}

GLuint SceneRenderer::program(bool flat, Output output) const {
    GLuint& p = programs_[flat ? 1 : 0][int(output)];
    if (!p) {
        std::string head = "#define FLAT " + std::to_string(flat ? 1 : 0) + "\n#define OUTPUT " +
                           std::to_string(int(output)) + "\n";
        p = compileProgram((head + sceneShade + sceneVs).c_str(),
                           (head + sceneShade + sceneFs).c_str(), "scene renderer");
        glUseProgram(p);
        glUniform1i(glGetUniformLocation(p, "scaleTable"), 0);
    }
    return p;
}

void SceneRenderer::setElementValues(const std::vector<Rgb>& values) {
    if (int(values.size()) != elementCount_)
        throw std::invalid_argument("scene renderer: " + std::to_string(values.size()) +
                                    " element values for " + std::to_string(elementCount_) +
                                    " elements");
    const std::vector<float> packed = flatCornerValues(cornerElement_, values);
    glBindBuffer(GL_ARRAY_BUFFER, cornerValues_);
    glBufferSubData(GL_ARRAY_BUFFER, 0, GLsizeiptr(packed.size() * sizeof(float)), packed.data());
    glBindBuffer(GL_ARRAY_BUFFER, 0);
}

void SceneRenderer::setVertexValues(const std::vector<Rgb>& values) {
    if (int(values.size()) != vertexCount_)
        throw std::invalid_argument("scene renderer: " + std::to_string(values.size()) +
                                    " vertex values for " + std::to_string(vertexCount_) +
                                    " vertices");
    const std::vector<float> packed = packValues(values);
    glBindBuffer(GL_ARRAY_BUFFER, vertexValues_);
    glBufferSubData(GL_ARRAY_BUFFER, 0, GLsizeiptr(packed.size() * sizeof(float)), packed.data());
    glBindBuffer(GL_ARRAY_BUFFER, 0);
}

void SceneRenderer::beginFill(const glm::dmat4& clipFromWorld, const SceneStyle& style,
                              Output output, bool cullBackFaces) const {
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    if (cullBackFaces) { // counter-clockwise seen from the front, as the elements are
        glEnable(GL_CULL_FACE);
        glCullFace(GL_BACK);
        glFrontFace(GL_CCW);
    } else {
        glDisable(GL_CULL_FACE); // both sides: a wall seen from behind still shows its radiosity
    }
    glDisable(GL_BLEND);
    const bool flat = style.shading == Shading::flat;
    GLuint p = program(flat, style.falseColour ? Output::falseColour : output);
    glUseProgram(p);
    glm::mat4 m = toFloat(clipFromWorld);
    glUniformMatrix4fv(glGetUniformLocation(p, "clipFromWorld"), 1, GL_FALSE, &m[0][0]);
    glUniform1f(glGetUniformLocation(p, "valueToRadiance"), float(style.valueToRadiance));
    glUniform1f(glGetUniformLocation(p, "exposure"), float(style.tonemap.exposure));
    glUniform1f(glGetUniformLocation(p, "scaleLo"), float(style.scale.lo));
    glUniform1f(glGetUniformLocation(p, "scaleHi"), float(style.scale.hi));
    glUniform1i(glGetUniformLocation(p, "scaleLog"), style.scale.log ? 1 : 0);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, scaleTexture_);
    if (style.wireframe) {
        glEnable(GL_POLYGON_OFFSET_FILL); // push the fill back so the outlines win the depth test
        glPolygonOffset(1.f, 1.f);
    }
}

void SceneRenderer::endFill() const {
    glDisable(GL_POLYGON_OFFSET_FILL);
    glDisable(GL_CULL_FACE);
}

void SceneRenderer::drawAllTriangles(bool flat) const {
    glBindVertexArray(flat ? flatVao_ : sharedVao_);
    glDrawElements(GL_TRIANGLES, GLsizei(triangleCount_ * 3), GL_UNSIGNED_INT, nullptr);
}

void SceneRenderer::beginLines(const glm::dmat4& clipFromWorld, const SceneStyle& style) const {
    glUseProgram(lineProgram_);
    glm::mat4 m = toFloat(clipFromWorld);
    glUniformMatrix4fv(glGetUniformLocation(lineProgram_, "clipFromWorld"), 1, GL_FALSE, &m[0][0]);
    glUniform3f(glGetUniformLocation(lineProgram_, "lineColour"), float(style.wireColour.r),
                float(style.wireColour.g), float(style.wireColour.b));
    glDepthFunc(GL_LEQUAL);
}

void SceneRenderer::endLines() const {
    glDepthFunc(GL_LESS);
}

void SceneRenderer::drawAllEdges() const {
    glBindVertexArray(lineVao_);
    glDrawElements(GL_LINES, GLsizei(edgeCount_ * 2), GL_UNSIGNED_INT, nullptr);
}

// Course step 8: the Z-buffer pass of every element, then its outlines.
void SceneRenderer::draw(const glm::dmat4& clipFromWorld, const SceneStyle& style) const {
    beginFill(clipFromWorld, style, Output::display, false);
    drawAllTriangles(style.shading == Shading::flat);
    endFill();
    if (style.wireframe) {
        beginLines(clipFromWorld, style);
        drawAllEdges();
        endLines();
    }
    glBindVertexArray(0);
    glUseProgram(0);
}

void SceneRenderer::drawRadiance(const glm::dmat4& clipFromWorld, const SceneStyle& style) const {
    beginFill(clipFromWorld, style, Output::radiance, false);
    drawAllTriangles(style.shading == Shading::flat);
    endFill();
    glBindVertexArray(0);
    glUseProgram(0);
}

FloatTarget::FloatTarget(int width, int height) : width_(width), height_(height) {
    // What the context can allocate, checked before asking it
    if (const std::string why = renderTargetProblem(width, height); !why.empty())
        throw GlContextError("float target: " + why);
    glGenFramebuffers(1, &fbo_);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
    glGenRenderbuffers(1, &colour_);
    glBindRenderbuffer(GL_RENDERBUFFER, colour_);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA32F, width, height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour_);
    glGenRenderbuffers(1, &depth_);
    glBindRenderbuffer(GL_RENDERBUFFER, depth_);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width, height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_);
    GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    bindDefaultFramebuffer();
    if (status != GL_FRAMEBUFFER_COMPLETE)
        throw GlContextError("float target: the RGBA32F framebuffer is incomplete (status " +
                             std::to_string(status) + ")");
}

FloatTarget::~FloatTarget() {
    glDeleteFramebuffers(1, &fbo_);
    GLuint rb[] = {colour_, depth_};
    glDeleteRenderbuffers(2, rb);
}

void FloatTarget::bind() const {
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
    glViewport(0, 0, width_, height_);
    glClearColor(0, 0, 0, 1);
    glClearDepthf(1.f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

ImageF FloatTarget::read() const {
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
    glFinish();
    std::vector<float> rgba(size_t(width_) * size_t(height_) * 4);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    glReadPixels(0, 0, width_, height_, GL_RGBA, GL_FLOAT, rgba.data());
    ImageF img(width_, height_);
    for (int y = 0; y < height_; ++y) // GL's bottom row first -> top row first
        for (int x = 0; x < width_; ++x) {
            const float* src = &rgba[(size_t(height_ - 1 - y) * size_t(width_) + size_t(x)) * 4];
            float* dst = img.at(x, y);
            dst[0] = src[0], dst[1] = src[1], dst[2] = src[2];
        }
    checkGlError("float target read-back");
    return img;
}

ImageF renderIntoFloatTarget(const Camera& camera, const Bounds& bounds, int width, int height,
                             const std::function<void(const glm::dmat4& clipFromWorld)>& draw) {
    FloatTarget target(width, height);
    target.bind();
    draw(clipFromWorld(camera, double(width) / height, depthRangeFor(camera, bounds)));
    ImageF img = target.read();
    bindDefaultFramebuffer();
    return img;
}

ImageF renderRadiance(const SceneRenderer& renderer, const Camera& camera, int width, int height,
                      const SceneStyle& style) {
    return renderIntoFloatTarget(camera, renderer.bounds(), width, height,
                                 [&](const glm::dmat4& m) { renderer.drawRadiance(m, style); });
}

Image8 renderImage(const SceneRenderer& renderer, const Camera& camera, int width, int height,
                   const SceneStyle& style) {
    ImageF img = renderRadiance(renderer, camera, width, height, style);
    if (!style.falseColour) return tonemapImage(img, style.tonemap);
    Image8 out(width, height); // false colour: the float target already holds display values
    for (size_t i = 0; i < size_t(width) * size_t(height); ++i) {
        for (size_t c = 0; c < 3; ++c)
            out.rgba[4 * i + c] =
                std::uint8_t(std::clamp(img.rgb[3 * i + c], 0.f, 1.f) * 255.f + 0.5f);
        out.rgba[4 * i + 3] = 255;
    }
    return out;
}

} // namespace rad
