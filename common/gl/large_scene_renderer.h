// Walking through a large scene (course step 11, with step 8's display): the scene renderer of
// gl/scene_renderer.h, drawing fewer triangles per frame. cullBackFaces leaves out the surfaces
// seen from behind: radiosity lives on a surface's front side, and in a closed interior the backs
// are never in sight. lodPixels > 0 draws a block of elements as one polygon when its sides span
// at most that many pixels, and leaves out the blocks outside the view: the blocks are chosen per
// view by core/display/display_lod.h (no cracks, means kept), from the index runs of
// core/display/lod_indices.h. With the level of detail on, the wireframe outlines what is drawn:
// elements, and merged blocks. Both off by default, where it draws what SceneRenderer draws.
#pragma once

#include "core/display/display_lod.h"
#include "core/display/lod_indices.h"
#include "gl/scene_renderer.h"
#include "gl/stream_buffer.h"

#include <cstdint>
#include <vector>

namespace rad {

struct LargeSceneStyle : SceneStyle {
    bool cullBackFaces = false; // leave out the surfaces seen from behind
    double lodPixels = 0;       // merge blocks of elements at most this many pixels a side; 0: off
};

class LargeSceneRenderer : public SceneRenderer {
  public:
    // Uploads the mesh as SceneRenderer does, and lays out its elements for the level of detail.
    explicit LargeSceneRenderer(const Mesh& mesh);
    ~LargeSceneRenderer() override;

    // As SceneRenderer's; the level of detail keeps them too, for the merged blocks.
    void setElementValues(const std::vector<Rgb>& values) override;
    void setVertexValues(const std::vector<Rgb>& values) override;

    // As SceneRenderer's, with back faces left out and the level of detail as the style asks.
    void draw(const glm::dmat4& clipFromWorld, const LargeSceneStyle& style) const;
    void drawRadiance(const glm::dmat4& clipFromWorld, const LargeSceneStyle& style) const;

    // What the last draw sent to the Z-buffer: with the level of detail on, fewer triangles than
    // triangleCount(), and the elements merged into blocks or left out.
    struct DrawStats {
        int triangles = 0, mergedElements = 0, coarseBlocks = 0, culledElements = 0;
    };
    const DrawStats& lastDraw() const { return lastDraw_; }

  private:
    LargeSceneRenderer(const Mesh& mesh, const SceneIndices& indices);
    void makeVertexArrays();
    void drawTriangles(const glm::dmat4& clipFromWorld, const LargeSceneStyle& style) const;
    void drawLevelOfDetail(const glm::dmat4& clipFromWorld, const LargeSceneStyle& style) const;
    void drawLevelOfDetailLines() const; // the last level-of-detail frame's wireframe

    DisplayLod lod_;
    LodIndices indices_; // each element's triangles and edges in lod_.order()
    // A frame copies the runs it draws into lodIndices_ (the fill) and lodEdges_ (the wireframe),
    // and its merged blocks into coarseVertices_ (6 floats a vertex), coarseIndices_ and
    // coarseOutlines_.
    mutable StreamBuffer lodIndices_, coarseVertices_, coarseIndices_, lodEdges_, coarseOutlines_;
    GLuint lodFlatVao_ = 0, lodSharedVao_ = 0, coarseVao_ = 0, lodLineVao_ = 0, coarseLineVao_ = 0;
    // The frame being drawn (storage reused from frame to frame).
    mutable DisplayLod::Frame frame_;
    mutable std::vector<std::uint32_t> frameIndices_, frameEdges_;
    mutable DrawStats lastDraw_;
};

// The radiance B/pi seen by the camera, linear (for PFM), drawn as the style asks. Rebinds
// framebuffer 0 afterwards.
ImageF renderRadiance(const LargeSceneRenderer& renderer, const Camera& camera, int width,
                      int height, const LargeSceneStyle& style);

} // namespace rad
