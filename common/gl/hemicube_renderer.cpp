#include "gl/hemicube_renderer.h"

#include "core/base/error.h"
#include "core/formfactors/formfactor_analytic.h"
#include "core/geometry/clip_homogeneous.h"
#include "gl/context_check.h"
#include "gl/shader.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <utility>

namespace rad {

namespace {

// Every receiver in its own id; a back face writes depth (it occludes) but id 0 (it receives
// nothing). Integer output: exact, never blended, dithered or sRGB-encoded. The corners arrive
// already in normalised device coordinates: the CPU has cut each triangle to the face's guard
// region and placed its corners on the 1/16-cell grid (writeCorners), so the GPU only
// rasterises, and any two GPUs draw the same cells. The id is a flat varying, which OpenGL takes
// from a triangle's last corner (the provoking vertex): each triangle's last corner is a copy of
// its own carrying the id, its first two are the face's shared vertices.
const char* vertexSource = R"(
layout(location = 0) in vec3 ndc;
layout(location = 1) in uint triangleId;
flat out uint id;
void main() {
    id = triangleId;
    gl_Position = vec4(ndc, 1.0);
})";

const char* fragmentSource = R"(
flat in uint id;
layout(location = 0) out uint item;
void main() {
    item = gl_FrontFacing ? id : 0u;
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
}

void HemicubeRenderer::upload(const Bounds& bounds) {
    // The shared vertices stay on the CPU, relative to the scene's centre; each row's corners are
    // transformed, cut and written out with their ids (writeCorners) into one stream buffer.
    origin_ = bounds.centre();
    localPositions_.clear();
    localPositions_.reserve(receivers_.positions.size());
    for (const point3& v : receivers_.positions) localPositions_.push_back(v - origin_);

    glGenVertexArrays(1, &vao_);
    glBindVertexArray(vao_);
    const IdCorner none{};
    cornerBuffer_.upload(GL_ARRAY_BUFFER, &none, sizeof none);
    const uint32_t first = 0;
    indexBuffer_.upload(GL_ELEMENT_ARRAY_BUFFER, &first, sizeof first); // kept by the vertex array
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(IdCorner), nullptr);
    glEnableVertexAttribArray(1);
    glVertexAttribIPointer(1, 1, GL_UNSIGNED_INT, sizeof(IdCorner),
                           reinterpret_cast<void*>(offsetof(IdCorner, id)));
    glBindVertexArray(0);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
}

HemicubeRenderer::~HemicubeRenderer() {
    glDeleteProgram(program_);
    glDeleteFramebuffers(1, &fbo_);
    glDeleteRenderbuffers(1, &depth_);
    glDeleteTextures(1, &colour_);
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
    // Draw them with the Z-buffer into the five faces, and read the ids back.
    drawFaces(draw.readBack);
}

namespace {

// The GL state a hemicube render changes and puts back (framebuffer, viewport, scissor, the
// depth, cull and blend switches).
struct SavedGlState {
    GLint fbo = 0, viewport[4] = {}, scissor[4] = {};
    GLboolean depth = GL_FALSE, cull = GL_FALSE, blend = GL_FALSE, scissorTest = GL_FALSE;
    SavedGlState() {
        glGetIntegerv(GL_FRAMEBUFFER_BINDING, &fbo);
        glGetIntegerv(GL_VIEWPORT, viewport);
        glGetIntegerv(GL_SCISSOR_BOX, scissor);
        depth = glIsEnabled(GL_DEPTH_TEST), cull = glIsEnabled(GL_CULL_FACE);
        blend = glIsEnabled(GL_BLEND), scissorTest = glIsEnabled(GL_SCISSOR_TEST);
    }
    void restore() const {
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
    std::array<size_t, hemicubeFaceCount + 1> faceBegin{};
    writeCorners(faceTransforms(), faceBegin);
    cornerBuffer_.upload(GL_ARRAY_BUFFER, corners_.data(), corners_.size() * sizeof(IdCorner));
    indexBuffer_.upload(GL_ELEMENT_ARRAY_BUFFER, cornerIndices_.data(),
                        cornerIndices_.size() * sizeof(uint32_t));
    for (int f = 0; f < hemicubeFaceCount; ++f) {
        const size_t begin = faceBegin[size_t(f)], count = faceBegin[size_t(f) + 1] - begin;
        if (count == 0) continue;
        const HemicubeFaceFrame& F = cube_.faces[size_t(f)];
        glViewport(F.x0, F.y0, F.width, F.height);
        // Each face's fragments in its own rectangle of the cross, whatever a rasteriser's guard
        // band does at the viewport's edge (the scissor state is put back afterwards).
        glEnable(GL_SCISSOR_TEST);
        glScissor(F.x0, F.y0, F.width, F.height);
        glDrawElements(GL_TRIANGLES, GLsizei(count), GL_UNSIGNED_INT,
                       reinterpret_cast<void*>(begin * sizeof(uint32_t)));
    }
    if (readBack)
        readItems();
    else
        glFinish();
    glBindVertexArray(0);
    saved.restore();
    checkGlError("hemicube render");
}

namespace {

// A corner's place in its face, in normalised device coordinates, on the grid of 1/16 of a cell:
// the coarsest sub-pixel grid OpenGL ES 3.0 allows (GL_SUBPIXEL_BITS >= 4; llvmpipe has 8,
// SwiftShader 4). Computed here in double precision, the same on every machine, and exact in
// float, so every rasteriser starts from the same window positions and decides each cell's
// centre the same way; the edge moves by at most 1/32 of a cell.
glm::vec3 snappedNdc(const glm::dvec4& clip, const HemicubeFaceFrame& face) {
    const double halfW = 0.5 * face.width, halfH = 0.5 * face.height; // cells per NDC unit
    const double x = std::round(clip.x / clip.w * halfW * 16) / 16;
    const double y = std::round(clip.y / clip.w * halfH * 16) / 16;
    return {float(x / halfW), float(y / halfH), float(clip.z / clip.w)};
}

} // namespace

void HemicubeRenderer::writeCorners(const std::array<glm::dmat4, hemicubeFaceCount>& clipFromLocal,
                                    std::array<size_t, hemicubeFaceCount + 1>& faceBegin) {
    // The corners of this row in device coordinates, face by face, and three indices per
    // triangle. A triangle that reaches beyond twice a face's extent (or behind its near plane)
    // is cut first (core/geometry/clip_homogeneous.h): the cuts at the sides lie outside the
    // face, the near cut is where a GPU would make it, and no corner is left at w <= 0. The GPU
    // clips nothing then: its own clipping and guard band differ between rasterisers
    // (SwiftShader's lost the triangles that cross the eye's plane, a column of cells at a
    // face's edge).
    constexpr double guard = 2;
    const std::vector<uint32_t>& indices = list_.indices();
    const std::vector<uint32_t>& ids = list_.ids();
    corners_.clear();
    cornerIndices_.clear();
    const auto corner = [&](const glm::vec3& p, uint32_t id) {
        corners_.push_back({p.x, p.y, p.z, id});
        return uint32_t(corners_.size() - 1);
    };
    for (int f = 0; f < hemicubeFaceCount; ++f) {
        faceBegin[size_t(f)] = cornerIndices_.size();
        const glm::dmat4& m = clipFromLocal[size_t(f)];
        const HemicubeFaceFrame& face = cube_.faces[size_t(f)];
        faceVertices_.next(localPositions_.size());
        // A shared vertex is transformed and written once per face, however many triangles it has
        const auto vertex = [&](uint32_t v) -> const FaceVertex& {
            return faceVertices_.get(v, [&](FaceVertex& out) {
                out.clip = m * glm::dvec4(localPositions_[v], 1.0);
                out.inside = insideGuard(out.clip, guard);
                out.ndc = snappedNdc(out.clip, face);
                out.slot = out.inside ? corner(out.ndc, 0) : 0;
            });
        };
        for (size_t k = list_.faceBegin(f); k < list_.faceBegin(f + 1); k += 3) {
            const uint32_t id = ids[k / 3];
            const FaceVertex* c[3] = {&vertex(indices[k]), &vertex(indices[k + 1]),
                                      &vertex(indices[k + 2])};
            if (c[0]->inside && c[1]->inside && c[2]->inside) {
                cornerIndices_.insert(cornerIndices_.end(),
                                      {c[0]->slot, c[1]->slot, corner(c[2]->ndc, id)});
                continue;
            }
            std::array<ClipCorner, 3> t;
            for (size_t i = 0; i < 3; ++i) t[i] = {c[i]->clip, localPositions_[indices[k + i]]};
            const std::vector<ClipCorner> kept = clipToGuard(t, guard);
            for (size_t i = 1; i + 1 < kept.size(); ++i) // a fan, each triangle its own corners
                for (const ClipCorner* q : {&kept[0], &kept[i], &kept[i + 1]})
                    cornerIndices_.push_back(corner(snappedNdc(q->clip, face), id));
        }
    }
    faceBegin[hemicubeFaceCount] = cornerIndices_.size();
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
    for (const SamplePoint& s : shooterPoints(shooter)) {
        renderer_->render(s.position, shooter.polygon.normal, draw);
        renderer_->addRow(s.weight, row);
    }
}

} // namespace rad
