// Course step 8, the display: a meshed scene drawn with the Z-buffer, each element in its own
// radiosity (flat shading) or the radiosity interpolated between its vertices (Gouraud), with an
// optional wireframe of the elements and a false-colour mode (log radiosity, see the legend in
// gl/legend.h). Geometry is uploaded once (indexed triangles over the mesh's shared vertices);
// new values only rewrite their buffers, so moving the viewer costs one Z-buffer pass.
//
// Values are radiosities B in W/m² per band: the display shows radiance B/pi. A FloatTarget
// (RGBA32F) receives that linear radiance exactly, for HDR (PFM) output; renderImage() tone-maps
// it with core/tonemap for PNG. Needs a current OpenGL 3.3 core context.
//
// Two vertex layouts: Gouraud draws the mesh's shared vertices with their values; flat draws each
// element's own copy of its corners, all holding the element's value (a flat varying), so no
// per-fragment lookup is needed (llvmpipe pays for every one).
#pragma once

#include "core/display/camera.h"
#include "core/display/colour_scale.h"
#include "core/display/display_lod.h"
#include "core/io/image.h"
#include "core/mesh/mesh.h"
#include "core/display/tonemap.h"
#include "gl/gl.h"
#include "gl/stream_buffer.h"

#include <vector>

namespace rad {

enum class Shading {
    flat,   // one colour per element: its own radiosity
    gouraud // radiosity at the vertices, interpolated across each element
};

struct SceneStyle {
    Shading shading = Shading::gouraud;
    bool wireframe = false;        // element outlines over the shading
    Rgb wireColour{0.9, 0.9, 0.9}; // display colour of the outlines (sRGB values in [0,1])
    bool falseColour = false; // show luminance(B) on `scale` instead of the tone-mapped radiance
    ColourScale scale;        // the false-colour scale, in the values' units (W/m²)
    Tonemap tonemap;          // exposure for the ordinary display
    double valueToRadiance = 1 / pi; // radiance per unit value: B/pi for radiosities
    // For walking through large scenes (core/display_lod). cullBackFaces leaves out the surfaces
    // seen from behind: radiosity lives on a surface's front side, and in a closed interior the
    // backs are never in sight. lodPixels > 0 draws a block of elements as one polygon when its
    // sides span at most that many pixels, and leaves out the blocks outside the view. Both off
    // by default: batch images and reference images draw every element, both sides. With the
    // level of detail on, the wireframe outlines what is drawn: elements, and merged blocks.
    bool cullBackFaces = false;
    double lodPixels = 0;
};

class SceneRenderer {
  public:
    // Uploads the mesh (positions, triangles, edges). The values start at zero.
    explicit SceneRenderer(const Mesh& mesh);
    ~SceneRenderer();
    SceneRenderer(const SceneRenderer&) = delete;
    SceneRenderer& operator=(const SceneRenderer&) = delete;

    // One value per element (Mesh::elements), for flat shading. Throws std::invalid_argument on a
    // size mismatch.
    void setElementValues(const std::vector<Rgb>& values);
    // One value per vertex (Mesh::vertices), for Gouraud shading (core/vertex_radiosity).
    void setVertexValues(const std::vector<Rgb>& values);

    // Draws into the bound framebuffer and viewport with the depth test; does not clear.
    // Colours are display values (tone-mapped and sRGB-encoded, or false colour).
    void draw(const glm::dmat4& clipFromWorld, const SceneStyle& style) const;
    // The same, but writing linear radiance (value * valueToRadiance), for a FloatTarget. In false
    // colour mode the scale's display colours are written instead. Wireframe is left out.
    void drawRadiance(const glm::dmat4& clipFromWorld, const SceneStyle& style) const;

    const Bounds& bounds() const { return bounds_; }
    int elementCount() const { return elementCount_; }
    int vertexCount() const { return vertexCount_; }
    int triangleCount() const { return triangleCount_; }

    // What the last draw sent to the Z-buffer: with the level of detail on, fewer triangles than
    // triangleCount(), and the elements merged into blocks or left out.
    struct DrawStats {
        int triangles = 0, mergedElements = 0, coarseBlocks = 0, culledElements = 0;
    };
    const DrawStats& lastDraw() const { return lastDraw_; }

  private:
    GLuint program(bool flat, int output) const; // compiled on first use
    void drawFill(const glm::dmat4& clipFromWorld, const SceneStyle& style, int output) const;
    void drawLevelOfDetail(const glm::dmat4& clipFromWorld, const SceneStyle& style) const;
    void drawLevelOfDetailLines() const; // the last level-of-detail frame's wireframe

    mutable GLuint programs_[2][3] = {{0, 0, 0}, {0, 0, 0}}; // [flat][output]
    GLuint lineProgram_ = 0;
    GLuint sharedVao_ = 0, positions_ = 0, vertexValues_ = 0, triangles_ = 0;         // Gouraud
    GLuint flatVao_ = 0, cornerPositions_ = 0, cornerValues_ = 0, flatTriangles_ = 0; // flat
    GLuint lineVao_ = 0, edges_ = 0;
    GLuint scaleTexture_ = 0;        // the false-colour table (1D, RGB)
    std::vector<int> cornerElement_; // flat layout: the element of each corner copy
    // Level of detail: each element's triangles in lod_.order(), in both layouts; a frame copies
    // the runs it draws into lodIndices_, and its merged blocks into coarseVertices_/Indices_.
    DisplayLod lod_;
    std::vector<GLuint> orderedFlat_, orderedShared_;
    std::vector<size_t> orderedStart_; // where order()[k]'s indices start (one more at the end)
    mutable StreamBuffer lodIndices_, coarseVertices_, coarseIndices_;
    GLuint lodFlatVao_ = 0, lodSharedVao_ = 0, coarseVao_ = 0;
    // Its wireframe: the edges of the elements drawn as they are, and the merged blocks'
    // outlines (so the overlay shows what is drawn).
    std::vector<GLuint> orderedEdges_;     // each element's edges in lod_.order(), as pairs
    std::vector<size_t> orderedEdgeStart_; // where order()[k]'s edges start (one more at the end)
    mutable StreamBuffer lodEdges_, coarseOutlines_;
    GLuint lodLineVao_ = 0, coarseLineVao_ = 0;
    mutable std::vector<GLuint> frameEdges_;
    mutable DisplayLod::Frame frame_;
    mutable std::vector<GLuint> frameIndices_;
    mutable DrawStats lastDraw_;
    int elementCount_ = 0, vertexCount_ = 0, triangleCount_ = 0, edgeCount_ = 0;
    Bounds bounds_;
};

// A framebuffer object with an RGBA32F colour target and a depth buffer: what the scene
// renderer draws into when the caller wants the float values back.
class FloatTarget {
  public:
    FloatTarget(int width, int height); // throws GlContextError if the FBO is incomplete
    ~FloatTarget();
    FloatTarget(const FloatTarget&) = delete;
    FloatTarget& operator=(const FloatTarget&) = delete;

    void bind() const;   // binds it, sets the viewport, clears colour (to black) and depth
    ImageF read() const; // its RGB, top row first
    int width() const { return width_; }
    int height() const { return height_; }

  private:
    GLuint fbo_ = 0, colour_ = 0, depth_ = 0;
    int width_ = 0, height_ = 0;
};

// The radiance B/pi seen by the camera, linear (for PFM). Rebinds framebuffer 0 afterwards.
ImageF renderRadiance(const SceneRenderer& renderer, const Camera& camera, int width, int height,
                      const SceneStyle& style);
// The same image tone-mapped for a PNG (through core/tonemap), or in false colour.
Image8 renderImage(const SceneRenderer& renderer, const Camera& camera, int width, int height,
                   const SceneStyle& style);

} // namespace rad
