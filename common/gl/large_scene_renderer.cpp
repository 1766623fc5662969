#include "gl/large_scene_renderer.h"

#include "core/display/camera_matrices.h"
#include "gl/context_check.h"

#include <cstdint>
#include <iterator>

namespace rad {

LargeSceneRenderer::LargeSceneRenderer(const Mesh& mesh)
    : LargeSceneRenderer(mesh, sceneIndices(mesh)) {}

LargeSceneRenderer::LargeSceneRenderer(const Mesh& mesh, const SceneIndices& indices)
    : SceneRenderer(indices), lod_(mesh), indices_(lodIndices(mesh, indices, lod_.order())) {
    makeVertexArrays();
    checkGlError("large scene renderer upload");
}

void LargeSceneRenderer::makeVertexArrays() {
    // The elements drawn as they are: the same vertices, indices rewritten each frame.
    glGenVertexArrays(1, &lodFlatVao_);
    glBindVertexArray(lodFlatVao_);
    attachVertices(true);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, lodIndices_.id());
    glGenVertexArrays(1, &lodSharedVao_);
    glBindVertexArray(lodSharedVao_);
    attachVertices(false);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, lodIndices_.id());
    // The merged blocks carry their own positions and values (6 floats a vertex).
    const GLsizei stride = 6 * sizeof(float);
    glGenVertexArrays(1, &coarseVao_);
    glBindVertexArray(coarseVao_);
    glBindBuffer(GL_ARRAY_BUFFER, coarseVertices_.id());
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, nullptr);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride,
                          reinterpret_cast<const void*>(3 * sizeof(float)));
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, coarseIndices_.id());
    // Their wireframe: the edges of the elements drawn as they are, the blocks' outlines.
    glGenVertexArrays(1, &lodLineVao_);
    glBindVertexArray(lodLineVao_);
    attachVertices(false);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, lodEdges_.id());
    glGenVertexArrays(1, &coarseLineVao_);
    glBindVertexArray(coarseLineVao_);
    glBindBuffer(GL_ARRAY_BUFFER, coarseVertices_.id());
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, nullptr);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, coarseOutlines_.id());
    glBindVertexArray(0);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
}

LargeSceneRenderer::~LargeSceneRenderer() {
    GLuint vaos[] = {lodFlatVao_, lodSharedVao_, coarseVao_, lodLineVao_, coarseLineVao_};
    glDeleteVertexArrays(GLsizei(std::size(vaos)), vaos);
}

void LargeSceneRenderer::setElementValues(const std::vector<Rgb>& values) {
    SceneRenderer::setElementValues(values);
    lod_.setElementValues(values);
}

void LargeSceneRenderer::setVertexValues(const std::vector<Rgb>& values) {
    SceneRenderer::setVertexValues(values);
    lod_.setVertexValues(values);
}

void LargeSceneRenderer::draw(const glm::dmat4& clipFromWorld, const LargeSceneStyle& style) const {
    beginFill(clipFromWorld, style, Output::display, style.cullBackFaces);
    drawTriangles(clipFromWorld, style);
    endFill();
    if (style.wireframe) {
        beginLines(clipFromWorld, style);
        if (style.lodPixels > 0)
            drawLevelOfDetailLines();
        else
            drawAllEdges();
        endLines();
    }
    glBindVertexArray(0);
    glUseProgram(0);
}

void LargeSceneRenderer::drawRadiance(const glm::dmat4& clipFromWorld,
                                      const LargeSceneStyle& style) const {
    beginFill(clipFromWorld, style, Output::radiance, style.cullBackFaces);
    drawTriangles(clipFromWorld, style);
    endFill();
    glBindVertexArray(0);
    glUseProgram(0);
}

void LargeSceneRenderer::drawTriangles(const glm::dmat4& clipFromWorld,
                                       const LargeSceneStyle& style) const {
    if (style.lodPixels > 0) {
        drawLevelOfDetail(clipFromWorld, style);
    } else {
        drawAllTriangles(style.shading == Shading::flat);
        lastDraw_ = {triangleCount(), 0, 0, 0};
    }
}

void LargeSceneRenderer::drawLevelOfDetail(const glm::dmat4& clipFromWorld,
                                           const LargeSceneStyle& style) const {
    // Choose the blocks for this view and viewport.
    const bool flat = style.shading == Shading::flat;
    GLint viewport[4] = {0, 0, 1, 1};
    glGetIntegerv(GL_VIEWPORT, viewport);
    LodOptions options;
    options.pixels = style.lodPixels;
    options.cullBackFaces = style.cullBackFaces;
    options.flat = flat;
    lod_.select({clipFromWorld, double(viewport[2]), double(viewport[3])}, options, frame_);

    // The elements drawn as they are: their runs of indices, in the order given (nearest grids
    // first).
    gatherSpans(flat ? indices_.flatTriangles : indices_.sharedTriangles, indices_.triangleStart,
                frame_.fine, frameIndices_);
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

void LargeSceneRenderer::drawLevelOfDetailLines() const {
    // The edges owned by the elements drawn as they are, then the merged blocks' outlines.
    gatherSpans(indices_.edges, indices_.edgeStart, frame_.fine, frameEdges_);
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

ImageF renderRadiance(const LargeSceneRenderer& renderer, const Camera& camera, int width,
                      int height, const LargeSceneStyle& style) {
    return renderIntoFloatTarget(camera, renderer.bounds(), width, height,
                                 [&](const glm::dmat4& m) { renderer.drawRadiance(m, style); });
}

} // namespace rad
