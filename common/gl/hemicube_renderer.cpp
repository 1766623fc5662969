#include "gl/hemicube_renderer.h"

#include "core/base/error.h"
#include "core/formfactors/formfactor_analytic.h"
#include "core/geometry/clip_homogeneous.h"
#include "gl/context_check.h"
#include "gl/shader.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <array>
#include <cstddef>
#include <limits>
#include <string>
#include <utility>

namespace rad {

namespace {

// Every receiver in its own id; a back face writes depth (it occludes) but id 0 (it receives
// nothing). Integer output: exact, never blended, dithered or sRGB-encoded. Vertices are shared
// between receivers, so the id is the triangle's: the list of ids of this row's triangles, in
// drawing order, is read at firstTriangle + gl_PrimitiveID. OpenGL ES 3.0 (the web build) has
// neither gl_PrimitiveID nor texture buffers: there each triangle's three corners are written
// out with its id, passed on as a flat varying (GL_ES is defined by GLSL ES).
const char* vertexSource = R"(
layout(location = 0) in vec3 position;
#ifdef GL_ES
layout(location = 1) in uint triangleId;
flat out uint id;
#endif
uniform mat4 clipFromWorld;
void main() {
#ifdef GL_ES
    id = triangleId;
#endif
    gl_Position = clipFromWorld * vec4(position, 1.0);
})";

const char* fragmentSource = R"(
#ifdef GL_ES
flat in uint id;
#else
uniform usamplerBuffer triangleIds;
uniform int firstTriangle;
#endif
layout(location = 0) out uint item;
void main() {
#ifdef GL_ES
    item = gl_FrontFacing ? id : 0u;
#else
    item = gl_FrontFacing ? texelFetch(triangleIds, firstTriangle + gl_PrimitiveID).r : 0u;
#endif
})";

} // namespace

HemicubeRenderer::HemicubeRenderer(const std::vector<Polygon>& receivers,
                                   const HemicubeSettings& settings)
    : settings_(settings), rng_(settings.seed) {
    init(receiversOf(receivers));
}

HemicubeRenderer::HemicubeRenderer(const Mesh& mesh, const HemicubeSettings& settings)
    : settings_(settings), rng_(settings.seed) {
    init(receiversOf(mesh)); // the mesh's own shared vertices; each element's corners in order
}

void HemicubeRenderer::init(HemicubeReceivers receivers) {
    checkSettings(receivers.count());
    cube_.resolution = settings_.resolution;
    cube_.rule = settings_.rule;
    cube_.init();
    frame_ = tangentFrame({0, 0, 0}, {0, 0, 1});

    Bounds bounds;
    for (uint32_t c : receivers.corners) bounds.add(receivers.positions[c]);
    if (receivers.corners.empty()) bounds.add({0, 0, 0}), bounds.add({1, 1, 1});
    double diagonal = std::max(bounds.diagonal(), 1e-30);
    // Near: small next to the smallest gap between elements that matters; far: past the scene.
    near_ = settings_.nearFraction * diagonal;
    far_ = 2 * diagonal;
    receiverCount_ = receivers.count();
    receivers_ = std::move(receivers);
    upload(bounds);
    makeItemBuffer();
    makeProgram();
    checkGlError("hemicube renderer setup");
}

void HemicubeRenderer::checkSettings(size_t receiverCount) const {
    const int R = settings_.resolution;
    if (R < 2 || R % 2 != 0 || R > HemicubeSettings::maxResolution)
        throw InputError("hemicube resolution " + std::to_string(R) + ": must be even, from 2 to " +
                         std::to_string(HemicubeSettings::maxResolution));
    if (!(settings_.nearFraction > 0 && settings_.nearFraction < 1))
        throw InputError("hemicube near fraction must be in (0, 1)");
    checkItemIdCapacity(receiverCount);
    GLint maxSize = 0;
    glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &maxSize);
    GLint maxTexture = 0;
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &maxTexture);
    if (2 * R > std::min(maxSize, maxTexture))
        throw GlContextError("hemicube resolution " + std::to_string(R) + " needs a " +
                             std::to_string(2 * R) + "^2 target; this OpenGL allows " +
                             std::to_string(std::min(maxSize, maxTexture)));
}

void HemicubeRenderer::makeItemBuffer() {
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
    items_.assign(size_t(n) * size_t(n), 0u);
}

void HemicubeRenderer::makeProgram() {
    program_ = compileProgram(vertexSource, fragmentSource, "hemicube item buffer");
    clipFromWorldLoc_ = glGetUniformLocation(program_, "clipFromWorld");
    firstTriangleLoc_ = glGetUniformLocation(program_, "firstTriangle");
#if !RAD_GLES
    glUseProgram(program_);
    glUniform1i(glGetUniformLocation(program_, "triangleIds"), 0);
    glUseProgram(0);
#endif
}

void HemicubeRenderer::upload(const Bounds& bounds) {
    // The shared vertices once, relative to the scene's centre (float precision); the index
    // and triangle-id lists are filled per row.
    origin_ = bounds.centre();
    std::vector<float> vertices;
    vertices.reserve(receivers_.positions.size() * 3);
    for (const point3& v : receivers_.positions) {
        point3 local = v - origin_;
        vertices.insert(vertices.end(), {float(local.x), float(local.y), float(local.z)});
    }

    glGenVertexArrays(1, &vao_);
    glBindVertexArray(vao_);
#if RAD_GLES
    // The corners of this row's triangles with their ids, rewritten per row (drawFaces)
    localPositions_ = std::move(vertices);
    const IdCorner none{};
    idBuffer_.upload(GL_ARRAY_BUFFER, &none, sizeof none);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(IdCorner), nullptr);
    glEnableVertexAttribArray(1);
    glVertexAttribIPointer(1, 1, GL_UNSIGNED_INT, sizeof(IdCorner),
                           reinterpret_cast<void*>(offsetof(IdCorner, id)));
    glBindVertexArray(0);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    maxTriangles_ = std::numeric_limits<GLint>::max();
#else
    glGenBuffers(1, &vbo_);
    glBindBuffer(GL_ARRAY_BUFFER, vbo_);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(vertices.size() * sizeof(float)), vertices.data(),
                 GL_STATIC_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 3 * sizeof(float), nullptr);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, indexBuffer_.id());
    glBindVertexArray(0);
    const uint32_t none = 0;
    idBuffer_.upload(GL_TEXTURE_BUFFER, &none, sizeof none);
    glGenTextures(1, &idTexture_);
    glBindTexture(GL_TEXTURE_BUFFER, idTexture_);
    glTexBuffer(GL_TEXTURE_BUFFER, GL_R32UI, idBuffer_.id());
    glBindTexture(GL_TEXTURE_BUFFER, 0);
    glBindBuffer(GL_TEXTURE_BUFFER, 0);
    glGetIntegerv(GL_MAX_TEXTURE_BUFFER_SIZE, &maxTriangles_);
#endif
}

HemicubeRenderer::~HemicubeRenderer() {
    glDeleteProgram(program_);
    glDeleteFramebuffers(1, &fbo_);
    glDeleteRenderbuffers(1, &depth_);
    glDeleteTextures(1, &colour_);
    glDeleteTextures(1, &idTexture_);
    glDeleteBuffers(1, &vbo_);
    glDeleteVertexArrays(1, &vao_);
}

void HemicubeRenderer::render(const point3& point, const vec3& normal, const HemicubeDraw& draw) {
    // Place the hemicube on the point, turned about the normal at random if asked.
    double angle = 0;
    if (settings_.randomRotation) angle = std::uniform_real_distribution<double>(0, 2 * pi)(rng_);
    frame_ = tangentFrame(point, normal, angle);
    // Which triangles each face may see (on the CPU): every receiver asked for, in the faces
    // whose pyramid it may enter, never below the horizon.
    list_.build(receivers_, drawnReceivers(receiverCount_, draw.only, draw.skip), cube_, frame_,
                settings_.cullFaces);
    lastTriangles_ = list_.triangleCount();
    if (lastTriangles_ > size_t(maxTriangles_))
        throw GlContextError("hemicube: " + std::to_string(lastTriangles_) +
                             " triangles in one row exceed this OpenGL's texture buffer size " +
                             std::to_string(maxTriangles_));
    // Draw them with the Z-buffer into the five faces, and read the ids back.
    drawFaces(draw.readBack);
}

namespace {

// The GL state a hemicube render changes and puts back (framebuffer, viewport, scissor, the
// depth, cull and blend switches, and on desktop GL the texture-buffer binding of unit 0).
struct SavedGlState {
    GLint fbo = 0, viewport[4] = {}, scissor[4] = {};
    GLboolean depth = GL_FALSE, cull = GL_FALSE, blend = GL_FALSE, scissorTest = GL_FALSE;
#if !RAD_GLES
    GLint texture = 0, unit = 0;
#endif
    SavedGlState() {
        glGetIntegerv(GL_FRAMEBUFFER_BINDING, &fbo);
        glGetIntegerv(GL_VIEWPORT, viewport);
        glGetIntegerv(GL_SCISSOR_BOX, scissor);
        depth = glIsEnabled(GL_DEPTH_TEST), cull = glIsEnabled(GL_CULL_FACE);
        blend = glIsEnabled(GL_BLEND), scissorTest = glIsEnabled(GL_SCISSOR_TEST);
#if !RAD_GLES
        glGetIntegerv(GL_ACTIVE_TEXTURE, &unit);
        glActiveTexture(GL_TEXTURE0);
        glGetIntegerv(GL_TEXTURE_BINDING_BUFFER, &texture);
        glActiveTexture(GLenum(unit));
#endif
    }
    void restore() const {
#if !RAD_GLES
        glActiveTexture(GL_TEXTURE0);
        glBindTexture(GL_TEXTURE_BUFFER, GLuint(texture));
        glActiveTexture(GLenum(unit));
#endif
        glBindFramebuffer(GL_FRAMEBUFFER, GLuint(fbo));
        glViewport(viewport[0], viewport[1], viewport[2], viewport[3]);
        if (!scissorTest) glDisable(GL_SCISSOR_TEST);
        glScissor(scissor[0], scissor[1], scissor[2], scissor[3]);
        if (!depth) glDisable(GL_DEPTH_TEST);
        if (cull) glEnable(GL_CULL_FACE);
        if (blend) glEnable(GL_BLEND);
    }
};

} // namespace

void HemicubeRenderer::clearItemBuffer() {
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
    const int n = cube_.imageSize();
    glViewport(0, 0, n, n);
    glDisable(GL_SCISSOR_TEST); // the clear covers the whole cross
    glDisable(GL_CULL_FACE);    // back faces must write depth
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
}

std::array<glm::dmat4, hemicubeFaceCount> HemicubeRenderer::faceTransforms() const {
    // Each face through its own camera into its part of the cross. The vertices are relative to
    // origin_: world = origin_ + local.
    const glm::dmat4 hemicubeFromLocal =
        hemicubeFromWorld(frame_) * glm::translate(glm::dmat4(1.0), origin_);
    std::array<glm::dmat4, hemicubeFaceCount> clipFromLocal;
    for (int f = 0; f < hemicubeFaceCount; ++f) {
        const HemicubeFaceFrame& F = cube_.faces[size_t(f)];
        clipFromLocal[size_t(f)] =
            clipFromEye(F, near_, far_) * eyeFromHemicube(F) * hemicubeFromLocal;
    }
    return clipFromLocal;
}

void HemicubeRenderer::uploadList(const std::array<glm::dmat4, hemicubeFaceCount>& clipFromLocal,
                                  std::array<size_t, hemicubeFaceCount + 1>& faceBegin) {
#if RAD_GLES
    writeCorners(clipFromLocal, faceBegin);
    idBuffer_.upload(GL_ARRAY_BUFFER, corners_.data(), corners_.size() * sizeof(IdCorner));
#else
    (void)clipFromLocal;
    for (int f = 0; f <= hemicubeFaceCount; ++f) faceBegin[size_t(f)] = list_.faceBegin(f);
    const std::vector<uint32_t>& indices = list_.indices();
    const std::vector<uint32_t>& ids = list_.ids();
    // The whole list in one index buffer, the ids in a texture buffer read by the fragments.
    indexBuffer_.upload(GL_ELEMENT_ARRAY_BUFFER, indices.data(), indices.size() * sizeof(uint32_t));
    idBuffer_.upload(GL_TEXTURE_BUFFER, ids.data(), ids.size() * sizeof(uint32_t));
    glBindBuffer(GL_TEXTURE_BUFFER, 0);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_BUFFER, idTexture_);
#endif
}

void HemicubeRenderer::readItems() {
    // The five faces at once: the cross image of ids.
    const int n = cube_.imageSize();
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
#if RAD_GLES
    // ES reads an integer target only as RGBA_INTEGER: four words a cell, the id first
    readRgba_.resize(items_.size() * 4);
    glReadPixels(0, 0, n, n, GL_RGBA_INTEGER, GL_UNSIGNED_INT, readRgba_.data());
    for (size_t k = 0; k < items_.size(); ++k) items_[k] = readRgba_[4 * k];
#else
    glReadPixels(0, 0, n, n, GL_RED_INTEGER, GL_UNSIGNED_INT, items_.data());
#endif
}

void HemicubeRenderer::drawFaces(bool readBack) {
    const SavedGlState saved;
    clearItemBuffer();
    glUseProgram(program_);
    glBindVertexArray(vao_);
    const std::array<glm::dmat4, hemicubeFaceCount> clipFromLocal = faceTransforms();
    std::array<size_t, hemicubeFaceCount + 1> faceBegin{};
    uploadList(clipFromLocal, faceBegin);
    for (int f = 0; f < hemicubeFaceCount; ++f) {
        const size_t begin = faceBegin[size_t(f)], count = faceBegin[size_t(f) + 1] - begin;
        if (count == 0) continue;
        const HemicubeFaceFrame& F = cube_.faces[size_t(f)];
        glViewport(F.x0, F.y0, F.width, F.height);
        // Each face's fragments in its own rectangle of the cross, whatever a rasteriser's guard
        // band does at the viewport's edge (the scissor state is put back afterwards).
        glEnable(GL_SCISSOR_TEST);
        glScissor(F.x0, F.y0, F.width, F.height);
        const glm::mat4 clip(clipFromLocal[size_t(f)]);
        glUniformMatrix4fv(clipFromWorldLoc_, 1, GL_FALSE, &clip[0][0]);
#if RAD_GLES
        glDrawArrays(GL_TRIANGLES, GLint(begin), GLsizei(count));
#else
        glUniform1i(firstTriangleLoc_, GLint(begin / 3));
        glDrawElements(GL_TRIANGLES, GLsizei(count), GL_UNSIGNED_INT,
                       reinterpret_cast<void*>(begin * sizeof(uint32_t)));
#endif
    }
    if (readBack)
        readItems();
    else
        glFinish();
    glBindVertexArray(0);
    saved.restore();
    checkGlError("hemicube render");
}

#if RAD_GLES
void HemicubeRenderer::writeCorners(const std::array<glm::dmat4, hemicubeFaceCount>& clipFromLocal,
                                    std::array<size_t, hemicubeFaceCount + 1>& faceBegin) {
    // Every corner written out with its triangle's id, face by face. A triangle that reaches
    // beyond twice a face's extent (or behind its near plane) is cut here first: SwiftShader's
    // guard band loses such triangles where they cross the eye's plane, a column of cells at
    // the face's edge (core/geometry/clip_homogeneous.h); the cuts lie outside the face.
    constexpr double guard = 2;
    const std::vector<uint32_t>& indices = list_.indices();
    const std::vector<uint32_t>& ids = list_.ids();
    corners_.clear();
    for (int f = 0; f < hemicubeFaceCount; ++f) {
        faceBegin[size_t(f)] = corners_.size();
        const glm::dmat4& m = clipFromLocal[size_t(f)];
        for (size_t k = list_.faceBegin(f); k < list_.faceBegin(f + 1); k += 3) {
            std::array<ClipCorner, 3> t;
            for (size_t c = 0; c < 3; ++c) {
                const float* p = &localPositions_[size_t(indices[k + c]) * 3];
                t[c].point = point3(p[0], p[1], p[2]);
                t[c].clip = m * glm::dvec4(t[c].point, 1.0);
            }
            const uint32_t id = ids[k / 3];
            if (insideGuard(t, guard)) { // as it is: the same floats as its neighbours
                for (size_t c = 0; c < 3; ++c) {
                    const float* p = &localPositions_[size_t(indices[k + c]) * 3];
                    corners_.push_back({p[0], p[1], p[2], id});
                }
                continue;
            }
            const std::vector<ClipCorner> kept = clipToGuard(t, guard);
            for (size_t c = 1; c + 1 < kept.size(); ++c) // a fan
                for (const ClipCorner* q : {&kept[0], &kept[c], &kept[c + 1]})
                    corners_.push_back(
                        {float(q->point.x), float(q->point.y), float(q->point.z), id});
        }
    }
    faceBegin[hemicubeFaceCount] = corners_.size();
}
#endif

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
    for (const SamplePoint& s : shooterPoints(shooter)) {
        renderer_->render(s.position, shooter.polygon.normal, draw);
        renderer_->addRow(s.weight, row);
    }
}

} // namespace rad
