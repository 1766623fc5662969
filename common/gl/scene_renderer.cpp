#include "gl/scene_renderer.h"

#include "core/display/camera_matrices.h"
#include "gl/context_check.h"
#include "gl/shader.h"

#include <algorithm>
#include <cstdint>
#include <iterator>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>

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
uniform sampler1D scaleTable;
float srgb(float x) {
    x = clamp(x, 0.0, 1.0);
    return x <= 0.0031308 ? 12.92 * x : 1.055 * pow(x, 1.0 / 2.4) - 0.055;
}
vec4 shade(vec3 value) {
#if OUTPUT == 2
    float l = dot(value, vec3(0.2126, 0.7152, 0.0722));
    float t = scaleLog != 0 ? (l > 0.0 ? (log2(l) - log2(scaleLo)) / (log2(scaleHi) - log2(scaleLo)) : 0.0)
                            : (l - scaleLo) / (scaleHi - scaleLo);
    return vec4(textureLod(scaleTable, (clamp(t, 0.0, 1.0) * 255.0 + 0.5) / 256.0, 0.0).rgb, 1.0);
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

const char* lineVs = R"(#version 330 core
layout(location = 0) in vec3 position;
uniform mat4 clipFromWorld;
void main() { gl_Position = clipFromWorld * vec4(position, 1.0); })";

const char* lineFs = R"(#version 330 core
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

SceneRenderer::SceneRenderer(const Mesh& mesh) : lod_(mesh) {
    elementCount_ = int(mesh.elements.size());
    vertexCount_ = int(mesh.vertices.size());
    lineProgram_ = compileProgram(lineVs, lineFs, "scene wireframe");

    // Shared layout: the mesh's vertices, and each element as a fan of triangles over its corners.
    std::vector<float> positions;
    positions.reserve(mesh.vertices.size() * 3);
    for (const point3& p : mesh.vertices) {
        bounds_.add(p);
        positions.insert(positions.end(), {float(p.x), float(p.y), float(p.z)});
    }
    // Flat layout: a copy of every element's corners, so each can carry the element's value.
    std::vector<float> cornerPositions;
    std::vector<GLuint> triangles, flatTriangles;
    std::vector<std::pair<GLuint, GLuint>> edges;
    std::vector<GLuint> firstCorner(static_cast<size_t>(elementCount_));
    for (int e = 0; e < elementCount_; ++e) {
        const Element& el = mesh.elements[size_t(e)];
        GLuint first = GLuint(cornerElement_.size());
        firstCorner[size_t(e)] = first;
        for (int k = 0; k < el.cornerCount; ++k) {
            const point3& p = mesh.vertices[size_t(el.corners[size_t(k)])];
            cornerPositions.insert(cornerPositions.end(), {float(p.x), float(p.y), float(p.z)});
            cornerElement_.push_back(e);
        }
        for (int k = 1; k + 1 < el.cornerCount; ++k) {
            triangles.insert(triangles.end(), {GLuint(el.corners[0]), GLuint(el.corners[size_t(k)]),
                                               GLuint(el.corners[size_t(k + 1)])});
            flatTriangles.insert(flatTriangles.end(),
                                 {first, first + GLuint(k), first + GLuint(k + 1)});
        }
        for (int k = 0; k < el.cornerCount; ++k) {
            GLuint a = GLuint(el.corners[size_t(k)]),
                   b = GLuint(el.corners[size_t((k + 1) % el.cornerCount)]);
            edges.emplace_back(std::min(a, b), std::max(a, b));
        }
    }
    std::sort(edges.begin(), edges.end());
    edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
    std::vector<GLuint> edgeIndices;
    edgeIndices.reserve(edges.size() * 2);
    for (auto [a, b] : edges) edgeIndices.insert(edgeIndices.end(), {a, b});
    triangleCount_ = int(triangles.size() / 3);
    edgeCount_ = int(edges.size());
    orderedStart_.reserve(lod_.order().size() + 1);
    for (int e : lod_.order()) {
        const Element& el = mesh.elements[size_t(e)];
        orderedStart_.push_back(orderedShared_.size());
        const GLuint first = firstCorner[size_t(e)];
        for (int k = 1; k + 1 < el.cornerCount; ++k) {
            orderedShared_.insert(orderedShared_.end(),
                                  {GLuint(el.corners[0]), GLuint(el.corners[size_t(k)]),
                                   GLuint(el.corners[size_t(k + 1)])});
            orderedFlat_.insert(orderedFlat_.end(),
                                {first, first + GLuint(k), first + GLuint(k + 1)});
        }
    }
    orderedStart_.push_back(orderedShared_.size());
    // Each edge belongs to one element (the first in the mesh that has it), which draws it: an
    // edge is drawn once while both its elements are; when the other is merged into a block, the
    // block's outline draws it.
    std::vector<std::tuple<GLuint, GLuint, int>> owners;
    for (int e = 0; e < elementCount_; ++e) {
        const Element& el = mesh.elements[size_t(e)];
        for (int k = 0; k < el.cornerCount; ++k) {
            const GLuint a = GLuint(el.corners[size_t(k)]),
                         b = GLuint(el.corners[size_t((k + 1) % el.cornerCount)]);
            owners.emplace_back(std::min(a, b), std::max(a, b), e);
        }
    }
    std::sort(owners.begin(), owners.end());
    std::vector<std::vector<std::pair<GLuint, GLuint>>> owned(static_cast<size_t>(elementCount_));
    for (size_t k = 0; k < owners.size(); ++k)
        if (k == 0 || std::get<0>(owners[k]) != std::get<0>(owners[k - 1]) ||
            std::get<1>(owners[k]) != std::get<1>(owners[k - 1]))
            owned[size_t(std::get<2>(owners[k]))].push_back(
                {std::get<0>(owners[k]), std::get<1>(owners[k])});
    orderedEdgeStart_.reserve(lod_.order().size() + 1);
    for (int e : lod_.order()) {
        orderedEdgeStart_.push_back(orderedEdges_.size());
        for (auto [a, b] : owned[size_t(e)]) orderedEdges_.insert(orderedEdges_.end(), {a, b});
    }
    orderedEdgeStart_.push_back(orderedEdges_.size());

    const size_t floatBytes = sizeof(float);
    glGenVertexArrays(1, &sharedVao_);
    glBindVertexArray(sharedVao_);
    positions_ = makeBuffer(GL_ARRAY_BUFFER, positions.data(), positions.size() * floatBytes,
                            GL_STATIC_DRAW);
    attribute(0, positions_);
    std::vector<float> zeros(std::max(positions.size(), cornerPositions.size()), 0.f);
    vertexValues_ =
        makeBuffer(GL_ARRAY_BUFFER, zeros.data(), positions.size() * floatBytes, GL_DYNAMIC_DRAW);
    attribute(1, vertexValues_);
    triangles_ = makeBuffer(GL_ELEMENT_ARRAY_BUFFER, triangles.data(),
                            triangles.size() * sizeof(GLuint), GL_STATIC_DRAW);

    glGenVertexArrays(1, &flatVao_);
    glBindVertexArray(flatVao_);
    cornerPositions_ = makeBuffer(GL_ARRAY_BUFFER, cornerPositions.data(),
                                  cornerPositions.size() * floatBytes, GL_STATIC_DRAW);
    attribute(0, cornerPositions_);
    cornerValues_ = makeBuffer(GL_ARRAY_BUFFER, zeros.data(), cornerPositions.size() * floatBytes,
                               GL_DYNAMIC_DRAW);
    attribute(1, cornerValues_);
    flatTriangles_ = makeBuffer(GL_ELEMENT_ARRAY_BUFFER, flatTriangles.data(),
                                flatTriangles.size() * sizeof(GLuint), GL_STATIC_DRAW);

    // Level of detail: the same vertices, indices rewritten each frame; merged blocks carry their
    // own positions and values (6 floats a vertex).
    glGenVertexArrays(1, &lodFlatVao_);
    glBindVertexArray(lodFlatVao_);
    attribute(0, cornerPositions_);
    attribute(1, cornerValues_);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, lodIndices_.id());
    glGenVertexArrays(1, &lodSharedVao_);
    glBindVertexArray(lodSharedVao_);
    attribute(0, positions_);
    attribute(1, vertexValues_);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, lodIndices_.id());
    glGenVertexArrays(1, &coarseVao_);
    glBindVertexArray(coarseVao_);
    glBindBuffer(GL_ARRAY_BUFFER, coarseVertices_.id());
    const GLsizei stride = 6 * sizeof(float);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, nullptr);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride,
                          reinterpret_cast<const void*>(3 * sizeof(float)));
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, coarseIndices_.id());
    glGenVertexArrays(1, &lodLineVao_);
    glBindVertexArray(lodLineVao_);
    attribute(0, positions_);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, lodEdges_.id());
    glGenVertexArrays(1, &coarseLineVao_);
    glBindVertexArray(coarseLineVao_);
    glBindBuffer(GL_ARRAY_BUFFER, coarseVertices_.id());
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, nullptr);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, coarseOutlines_.id());

    glGenVertexArrays(1, &lineVao_);
    glBindVertexArray(lineVao_);
    attribute(0, positions_);
    edges_ = makeBuffer(GL_ELEMENT_ARRAY_BUFFER, edgeIndices.data(),
                        edgeIndices.size() * sizeof(GLuint), GL_STATIC_DRAW);
    glBindVertexArray(0);
    glBindBuffer(GL_ARRAY_BUFFER, 0);

    // The false-colour table, the same one the legend draws (core/colour_scale).
    std::vector<float> table;
    for (const Rgb& c : scaleTable(256))
        table.insert(table.end(), {float(c.r), float(c.g), float(c.b)});
    glGenTextures(1, &scaleTexture_);
    glBindTexture(GL_TEXTURE_1D, scaleTexture_);
    glTexImage1D(GL_TEXTURE_1D, 0, GL_RGB32F, 256, 0, GL_RGB, GL_FLOAT, table.data());
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glBindTexture(GL_TEXTURE_1D, 0);
    checkGlError("scene renderer upload");
}

SceneRenderer::~SceneRenderer() {
    GLuint buffers[] = {positions_,    vertexValues_,  triangles_, cornerPositions_,
                        cornerValues_, flatTriangles_, edges_};
    glDeleteBuffers(GLsizei(std::size(buffers)), buffers);
    glDeleteTextures(1, &scaleTexture_);
    GLuint vaos[] = {sharedVao_,    flatVao_,   lineVao_,    lodFlatVao_,
                     lodSharedVao_, coarseVao_, lodLineVao_, coarseLineVao_};
    glDeleteVertexArrays(GLsizei(std::size(vaos)), vaos);
    for (auto& row : programs_)
        for (GLuint p : row)
            if (p) glDeleteProgram(p);
    glDeleteProgram(lineProgram_);
}

GLuint SceneRenderer::program(bool flat, int output) const {
    GLuint& p = programs_[flat ? 1 : 0][output];
    if (!p) {
        std::string head = "#version 330 core\n#define FLAT " + std::to_string(flat ? 1 : 0) +
                           "\n#define OUTPUT " + std::to_string(output) + "\n";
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
    lod_.setElementValues(values);
    std::vector<float> packed;
    packed.reserve(cornerElement_.size() * 3);
    for (int e : cornerElement_) {
        const Rgb& v = values[size_t(e)];
        packed.insert(packed.end(), {float(v.r), float(v.g), float(v.b)});
    }
    glBindBuffer(GL_ARRAY_BUFFER, cornerValues_);
    glBufferSubData(GL_ARRAY_BUFFER, 0, GLsizeiptr(packed.size() * sizeof(float)), packed.data());
    glBindBuffer(GL_ARRAY_BUFFER, 0);
}

void SceneRenderer::setVertexValues(const std::vector<Rgb>& values) {
    if (int(values.size()) != vertexCount_)
        throw std::invalid_argument("scene renderer: " + std::to_string(values.size()) +
                                    " vertex values for " + std::to_string(vertexCount_) +
                                    " vertices");
    lod_.setVertexValues(values);
    std::vector<float> packed;
    packed.reserve(values.size() * 3);
    for (const Rgb& v : values) packed.insert(packed.end(), {float(v.r), float(v.g), float(v.b)});
    glBindBuffer(GL_ARRAY_BUFFER, vertexValues_);
    glBufferSubData(GL_ARRAY_BUFFER, 0, GLsizeiptr(packed.size() * sizeof(float)), packed.data());
    glBindBuffer(GL_ARRAY_BUFFER, 0);
}

void SceneRenderer::drawFill(const glm::dmat4& clipFromWorld, const SceneStyle& style,
                             int output) const {
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    if (style.cullBackFaces) { // counter-clockwise seen from the front, as the elements are
        glEnable(GL_CULL_FACE);
        glCullFace(GL_BACK);
        glFrontFace(GL_CCW);
    } else {
        glDisable(GL_CULL_FACE); // both sides: a wall seen from behind still shows its radiosity
    }
    glDisable(GL_BLEND);
    bool flat = style.shading == Shading::flat;
    GLuint p = program(flat, style.falseColour ? 2 : output);
    glUseProgram(p);
    glm::mat4 m = toFloat(clipFromWorld);
    glUniformMatrix4fv(glGetUniformLocation(p, "clipFromWorld"), 1, GL_FALSE, &m[0][0]);
    glUniform1f(glGetUniformLocation(p, "valueToRadiance"), float(style.valueToRadiance));
    glUniform1f(glGetUniformLocation(p, "exposure"), float(style.tonemap.exposure));
    glUniform1f(glGetUniformLocation(p, "scaleLo"), float(style.scale.lo));
    glUniform1f(glGetUniformLocation(p, "scaleHi"), float(style.scale.hi));
    glUniform1i(glGetUniformLocation(p, "scaleLog"), style.scale.log ? 1 : 0);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_1D, scaleTexture_);
    if (style.wireframe) {
        glEnable(GL_POLYGON_OFFSET_FILL); // push the fill back so the outlines win the depth test
        glPolygonOffset(1.f, 1.f);
    }
    if (style.lodPixels > 0) {
        drawLevelOfDetail(clipFromWorld, style);
    } else {
        glBindVertexArray(flat ? flatVao_ : sharedVao_);
        glDrawElements(GL_TRIANGLES, GLsizei(triangleCount_ * 3), GL_UNSIGNED_INT, nullptr);
        lastDraw_ = {triangleCount_, 0, 0, 0};
    }
    glDisable(GL_POLYGON_OFFSET_FILL);
    glDisable(GL_CULL_FACE);
}

void SceneRenderer::drawLevelOfDetail(const glm::dmat4& clipFromWorld,
                                      const SceneStyle& style) const {
    const bool flat = style.shading == Shading::flat;
    GLint viewport[4] = {0, 0, 1, 1};
    glGetIntegerv(GL_VIEWPORT, viewport);
    LodOptions options;
    options.pixels = style.lodPixels;
    options.cullBackFaces = style.cullBackFaces;
    options.flat = flat;
    lod_.select({clipFromWorld, double(viewport[2]), double(viewport[3])}, options, frame_);

    // The elements drawn as they are: their runs of indices, copied in the order given (nearest
    // grids first).
    const std::vector<GLuint>& source = flat ? orderedFlat_ : orderedShared_;
    frameIndices_.clear();
    for (const DisplayLod::Span& s : frame_.fine)
        frameIndices_.insert(frameIndices_.end(),
                             source.begin() + std::ptrdiff_t(orderedStart_[size_t(s.begin)]),
                             source.begin() + std::ptrdiff_t(orderedStart_[size_t(s.end)]));
    glBindVertexArray(flat ? lodFlatVao_ : lodSharedVao_);
    if (!frameIndices_.empty()) {
        lodIndices_.upload(GL_ELEMENT_ARRAY_BUFFER, frameIndices_.data(),
                           frameIndices_.size() * sizeof(GLuint));
        glDrawElements(GL_TRIANGLES, GLsizei(frameIndices_.size()), GL_UNSIGNED_INT, nullptr);
    }
    // The merged blocks.
    if (!frame_.coarseTriangles.empty()) {
        glBindVertexArray(coarseVao_);
        coarseVertices_.upload(GL_ARRAY_BUFFER, frame_.coarseVertices.data(),
                               frame_.coarseVertices.size() * sizeof(float));
        glBindBuffer(GL_ARRAY_BUFFER, 0);
        coarseIndices_.upload(GL_ELEMENT_ARRAY_BUFFER, frame_.coarseTriangles.data(),
                              frame_.coarseTriangles.size() * sizeof(std::uint32_t));
        glDrawElements(GL_TRIANGLES, GLsizei(frame_.coarseTriangles.size()), GL_UNSIGNED_INT,
                       nullptr);
    }
    lastDraw_ = {int((frameIndices_.size() + frame_.coarseTriangles.size()) / 3),
                 frame_.mergedElements, frame_.coarseBlocks, frame_.culledElements};
}

void SceneRenderer::draw(const glm::dmat4& clipFromWorld, const SceneStyle& style) const {
    drawFill(clipFromWorld, style, 1);
    if (style.wireframe) {
        glUseProgram(lineProgram_);
        glm::mat4 m = toFloat(clipFromWorld);
        glUniformMatrix4fv(glGetUniformLocation(lineProgram_, "clipFromWorld"), 1, GL_FALSE,
                           &m[0][0]);
        glUniform3f(glGetUniformLocation(lineProgram_, "lineColour"), float(style.wireColour.r),
                    float(style.wireColour.g), float(style.wireColour.b));
        glDepthFunc(GL_LEQUAL);
        if (style.lodPixels > 0) {
            drawLevelOfDetailLines();
        } else {
            glBindVertexArray(lineVao_);
            glDrawElements(GL_LINES, GLsizei(edgeCount_ * 2), GL_UNSIGNED_INT, nullptr);
        }
        glDepthFunc(GL_LESS);
    }
    glBindVertexArray(0);
    glUseProgram(0);
}

void SceneRenderer::drawLevelOfDetailLines() const {
    // The edges owned by the elements drawn as they are, then the merged blocks' outlines.
    frameEdges_.clear();
    for (const DisplayLod::Span& s : frame_.fine)
        frameEdges_.insert(
            frameEdges_.end(),
            orderedEdges_.begin() + std::ptrdiff_t(orderedEdgeStart_[size_t(s.begin)]),
            orderedEdges_.begin() + std::ptrdiff_t(orderedEdgeStart_[size_t(s.end)]));
    if (!frameEdges_.empty()) {
        glBindVertexArray(lodLineVao_);
        lodEdges_.upload(GL_ELEMENT_ARRAY_BUFFER, frameEdges_.data(),
                         frameEdges_.size() * sizeof(GLuint));
        glDrawElements(GL_LINES, GLsizei(frameEdges_.size()), GL_UNSIGNED_INT, nullptr);
    }
    if (!frame_.coarseOutlines.empty()) {
        glBindVertexArray(coarseLineVao_); // the block vertices drawLevelOfDetail() uploaded
        coarseOutlines_.upload(GL_ELEMENT_ARRAY_BUFFER, frame_.coarseOutlines.data(),
                               frame_.coarseOutlines.size() * sizeof(std::uint32_t));
        glDrawElements(GL_LINES, GLsizei(frame_.coarseOutlines.size()), GL_UNSIGNED_INT, nullptr);
    }
}

void SceneRenderer::drawRadiance(const glm::dmat4& clipFromWorld, const SceneStyle& style) const {
    drawFill(clipFromWorld, style, 0);
    glBindVertexArray(0);
    glUseProgram(0);
}

FloatTarget::FloatTarget(int width, int height) : width_(width), height_(height) {
    if (width <= 0 || height <= 0)
        throw GlContextError("float target: size " + std::to_string(width) + "x" +
                             std::to_string(height));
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
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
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
    glClearDepth(1);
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

ImageF renderRadiance(const SceneRenderer& renderer, const Camera& camera, int width, int height,
                      const SceneStyle& style) {
    FloatTarget target(width, height);
    target.bind();
    renderer.drawRadiance(
        clipFromWorld(camera, double(width) / height, depthRangeFor(camera, renderer.bounds())),
        style);
    ImageF img = target.read();
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    return img;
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
