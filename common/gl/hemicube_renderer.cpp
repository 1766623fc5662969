#include "gl/hemicube_renderer.h"

#include "core/error.h"
#include "core/formfactor_analytic.h"
#include "gl/context_check.h"
#include "gl/shader.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <string>

namespace rad {

namespace {

// Every receiver in its own id; a back face writes depth (it occludes) but id 0 (it receives
// nothing). Integer output: exact, never blended, dithered or sRGB-encoded.
const char* vertexSource = R"(#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in uint id;
uniform mat4 clipFromWorld;
flat out uint itemId;
void main() {
    itemId = id;
    gl_Position = clipFromWorld * vec4(position, 1.0);
})";

const char* fragmentSource = R"(#version 330 core
flat in uint itemId;
layout(location = 0) out uint item;
void main() { item = gl_FrontFacing ? itemId : 0u; })";

struct Vertex {
    float x, y, z;
    uint32_t id;
};

} // namespace

void checkItemIdCapacity(size_t count) {
    if (count > size_t(0xFFFFFFFEu))
        throw InputError("too many receivers for 32-bit hemicube item ids: " +
                         std::to_string(count) + " (at most 4294967294)");
}

HemicubeRenderer::HemicubeRenderer(const Mesh& mesh, const HemicubeSettings& settings)
    : HemicubeRenderer(elementPolygons(mesh), settings) {}

HemicubeRenderer::HemicubeRenderer(const std::vector<Polygon>& receivers,
                                   const HemicubeSettings& settings)
    : settings_(settings), rng_(settings.seed) {
    const int R = settings.resolution;
    if (R < 2 || R % 2 != 0 || R > HemicubeSettings::maxResolution)
        throw InputError("hemicube resolution " + std::to_string(R) + ": must be even, from 2 to " +
                         std::to_string(HemicubeSettings::maxResolution));
    if (!(settings.nearFraction > 0 && settings.nearFraction < 1))
        throw InputError("hemicube near fraction must be in (0, 1)");
    checkItemIdCapacity(receivers.size());
    GLint maxSize = 0;
    glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &maxSize);
    GLint maxTexture = 0;
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &maxTexture);
    if (2 * R > std::min(maxSize, maxTexture))
        throw GlContextError("hemicube resolution " + std::to_string(R) + " needs a " +
                             std::to_string(2 * R) + "^2 target; this OpenGL allows " +
                             std::to_string(std::min(maxSize, maxTexture)));
    cube_.resolution = R;
    cube_.rule = settings.rule;
    cube_.init();
    frame_ = tangentFrame({0, 0, 0}, {0, 0, 1});

    Bounds bounds;
    for (auto& p : receivers)
        for (auto& v : p.vertices) bounds.add(v);
    if (receivers.empty()) bounds.add({0, 0, 0}), bounds.add({1, 1, 1});
    double diagonal = std::max(bounds.diagonal(), 1e-30);
    // Near: small next to the smallest gap between elements that matters; far: past the scene.
    near_ = settings.nearFraction * diagonal;
    far_ = 2 * diagonal;
    upload(receivers, bounds);

    // One framebuffer for the five faces: an R32UI colour texture and a depth buffer, 2R x 2R.
    const int n = cube_.imageSize();
    GLint previous = 0;
    glGetIntegerv(GL_FRAMEBUFFER_BINDING, &previous);
    glGenTextures(1, &colour_);
    glBindTexture(GL_TEXTURE_2D, colour_);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_R32UI, n, n, 0, GL_RED_INTEGER, GL_UNSIGNED_INT, nullptr);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glBindTexture(GL_TEXTURE_2D, 0);
    glGenRenderbuffers(1, &depth_);
    glBindRenderbuffer(GL_RENDERBUFFER, depth_);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT32F, n, n);
    glGenFramebuffers(1, &fbo_);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, colour_, 0);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_);
    GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    glBindFramebuffer(GL_FRAMEBUFFER, GLuint(previous));
    if (status != GL_FRAMEBUFFER_COMPLETE)
        throw GlContextError("hemicube framebuffer incomplete (status 0x" + std::to_string(status) +
                             ")");

    program_ = compileProgram(vertexSource, fragmentSource, "hemicube item buffer");
    clipFromWorldLoc_ = glGetUniformLocation(program_, "clipFromWorld");
    items_.assign(size_t(n) * size_t(n), 0u);
    checkGlError("hemicube renderer setup");
}

void HemicubeRenderer::upload(const std::vector<Polygon>& receivers, const Bounds& bounds) {
    // Each receiver's own vertices (its id on every one), a fan of triangles per convex polygon.
    receiverCount_ = receivers.size();
    origin_ = bounds.centre();
    std::vector<Vertex> vertices;
    firstVertex_.clear();
    for (size_t k = 0; k < receivers.size(); ++k) {
        firstVertex_.push_back(uint32_t(positions_.size()));
        for (const point3& v : receivers[k].vertices) {
            positions_.push_back(v);
            point3 local = v - origin_;
            vertices.push_back({float(local.x), float(local.y), float(local.z), uint32_t(k + 1)});
        }
    }
    firstVertex_.push_back(uint32_t(positions_.size()));
    outcodes_.assign(positions_.size(), 0u);

    glGenVertexArrays(1, &vao_);
    glBindVertexArray(vao_);
    glGenBuffers(1, &vbo_);
    glBindBuffer(GL_ARRAY_BUFFER, vbo_);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(vertices.size() * sizeof(Vertex)), vertices.data(),
                 GL_STATIC_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex), nullptr);
    glEnableVertexAttribArray(1);
    glVertexAttribIPointer(1, 1, GL_UNSIGNED_INT, sizeof(Vertex),
                           reinterpret_cast<void*>(3 * sizeof(float)));
    glGenBuffers(1, &ibo_);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ibo_);
    glBindVertexArray(0);
}

HemicubeRenderer::~HemicubeRenderer() {
    glDeleteProgram(program_);
    glDeleteFramebuffers(1, &fbo_);
    glDeleteRenderbuffers(1, &depth_);
    glDeleteTextures(1, &colour_);
    glDeleteBuffers(1, &ibo_);
    glDeleteBuffers(1, &vbo_);
    glDeleteVertexArrays(1, &vao_);
}

void HemicubeRenderer::render(const point3& point, const vec3& normal, const HemicubeDraw& draw) {
    // Place the hemicube on the point, turned about the normal at random if asked.
    double angle = 0;
    if (settings_.randomRotation) angle = std::uniform_real_distribution<double>(0, 2 * pi)(rng_);
    frame_ = tangentFrame(point, normal, angle);

    // Which receivers are drawn: all, or only those asked; never the skipped ones.
    std::vector<char> drawn(receiverCount_, draw.only.empty() ? 1 : 0);
    for (int k : draw.only)
        if (k >= 0 && size_t(k) < receiverCount_) drawn[size_t(k)] = 1;
    for (int k : draw.skip)
        if (k >= 0 && size_t(k) < receiverCount_) drawn[size_t(k)] = 0;

    // Cull: each receiver goes only to the faces whose pyramid it may enter (never below the
    // horizon).
    for (auto& list : indices_) list.clear();
    if (settings_.cullFaces) {
        for (size_t v = 0; v < positions_.size(); ++v)
            outcodes_[v] = hemicubeOutcode(frame_.toLocal(positions_[v]), cube_);
    }
    for (size_t k = 0; k < receiverCount_; ++k) {
        if (!drawn[k]) continue;
        uint32_t first = firstVertex_[k], end = firstVertex_[k + 1];
        unsigned faces = 31u;
        if (settings_.cullFaces) {
            uint32_t all = ~0u;
            for (uint32_t v = first; v < end; ++v) all &= outcodes_[v];
            faces = facesFromOutcode(all);
        }
        for (int f = 0; f < hemicubeFaceCount; ++f) {
            if (!(faces & (1u << f))) continue;
            auto& list = indices_[f];
            for (uint32_t v = first + 1; v + 1 < end; ++v)
                list.insert(list.end(), {first, v, v + 1});
        }
    }
    std::vector<uint32_t> all;
    size_t offsets[hemicubeFaceCount + 1] = {0};
    for (int f = 0; f < hemicubeFaceCount; ++f) offsets[f + 1] = offsets[f] + indices_[f].size();
    all.reserve(offsets[hemicubeFaceCount]);
    for (auto& list : indices_) all.insert(all.end(), list.begin(), list.end());
    lastTriangles_ = all.size() / 3;

    // Draw the whole scene with the Z-buffer into the five faces of one framebuffer.
    GLint previousFbo = 0, viewport[4];
    glGetIntegerv(GL_FRAMEBUFFER_BINDING, &previousFbo);
    glGetIntegerv(GL_VIEWPORT, viewport);
    GLboolean depthWasOn = glIsEnabled(GL_DEPTH_TEST), cullWasOn = glIsEnabled(GL_CULL_FACE),
              blendWasOn = glIsEnabled(GL_BLEND);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
    const int n = cube_.imageSize();
    glViewport(0, 0, n, n);
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_CULL_FACE); // back faces must write depth
    glDisable(GL_BLEND);
    glDisable(GL_DITHER);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    const GLuint nothing[4] = {0, 0, 0, 0};
    glClearBufferuiv(GL_COLOR, 0, nothing);
    const GLfloat farthest = 1.0f;
    glClearBufferfv(GL_DEPTH, 0, &farthest);

    glUseProgram(program_);
    glBindVertexArray(vao_);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ibo_);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(all.size() * sizeof(uint32_t)), all.data(),
                 GL_STREAM_DRAW);
    // The vertices are relative to origin_: world = origin_ + local.
    glm::dmat4 worldFromLocal = glm::translate(glm::dmat4(1.0), origin_);
    glm::dmat4 hemicubeFromLocal = hemicubeFromWorld(frame_) * worldFromLocal;
    for (int f = 0; f < hemicubeFaceCount; ++f) {
        size_t count = offsets[f + 1] - offsets[f];
        if (count == 0) continue;
        const HemicubeFaceFrame& F = cube_.faces[size_t(f)];
        glViewport(F.x0, F.y0, F.width, F.height);
        glm::mat4 clip(clipFromEye(F, near_, far_) * eyeFromHemicube(F) * hemicubeFromLocal);
        glUniformMatrix4fv(clipFromWorldLoc_, 1, GL_FALSE, &clip[0][0]);
        glDrawElements(GL_TRIANGLES, GLsizei(count), GL_UNSIGNED_INT,
                       reinterpret_cast<void*>(offsets[f] * sizeof(uint32_t)));
    }

    if (draw.readBack) {
        // Read the five faces back at once: the cross image of ids.
        glPixelStorei(GL_PACK_ALIGNMENT, 4);
        glReadPixels(0, 0, n, n, GL_RED_INTEGER, GL_UNSIGNED_INT, items_.data());
    } else {
        glFinish();
    }
    glBindVertexArray(0);
    glBindFramebuffer(GL_FRAMEBUFFER, GLuint(previousFbo));
    glViewport(viewport[0], viewport[1], viewport[2], viewport[3]);
    if (!depthWasOn) glDisable(GL_DEPTH_TEST);
    if (cullWasOn) glEnable(GL_CULL_FACE);
    if (blendWasOn) glEnable(GL_BLEND);
    checkGlError("hemicube render");
}

void HemicubeRenderer::addRow(double weight, std::vector<double>& row) const {
    cube_.addRow(items_.data(), weight, row);
}

std::vector<uint32_t> HemicubeRenderer::faceItems(HemicubeFace f) const {
    const HemicubeFaceFrame& F = cube_.face(f);
    std::vector<uint32_t> out(size_t(F.width) * size_t(F.height));
    for (int j = 0; j < F.height; ++j)
        for (int i = 0; i < F.width; ++i)
            out[size_t(j * F.width + i)] = items_[cube_.cellIndex(f, i, j)];
    return out;
}

void HemicubeRow::computeRow(const Shooter& shooter, std::vector<double>& row) {
    row.assign(renderer_->receiverCount(), 0.0);
    HemicubeDraw draw;
    draw.skip = shooter.skipReceivers;
    // One hemicube per sample point of the shooter, weighted by its share of the area.
    for (const SamplePoint& s : samplePoints(shooter.polygon, shooter.samples)) {
        renderer_->render(s.position, shooter.polygon.normal, draw);
        renderer_->addRow(s.weight, row);
    }
}

} // namespace rad
