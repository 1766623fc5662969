// Course step 8, the display: a meshed scene drawn with the Z-buffer, each element in its own
// radiosity (flat shading) or the radiosity interpolated between its vertices (Gouraud), with an
// optional wireframe of the elements and a false-colour mode (log radiosity, see the legend in
// gl/legend.h). Geometry is uploaded once (indexed triangles over the mesh's shared vertices);
// new values only rewrite their buffers, so moving the viewer costs one Z-buffer pass.
//
// Values are radiosities B in W/m² per band: the display shows radiance B/pi. A FloatTarget
// (RGBA32F) receives that linear radiance exactly, for HDR (PFM) output; renderImage() tone-maps
// it with core/display/tonemap.h for PNG. Needs a current OpenGL 3.3 core context.
//
// Two vertex layouts (core/display/scene_indices.h, built there without GL): Gouraud draws the
// mesh's shared vertices with their values; flat draws each element's own copy of its corners,
// all holding the element's value (a flat varying), so no per-fragment lookup is needed. Large
// scenes add a level of detail on top of this renderer: gl/large_scene_renderer.h.
#pragma once

#include "core/display/camera.h"
#include "core/display/colour_scale.h"
#include "core/display/scene_indices.h"
#include "core/display/tonemap.h"
#include "core/io/image.h"
#include "core/mesh/mesh.h"
#include "gl/gl.h"

#include <functional>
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
};

class SceneRenderer {
  public:
    // Uploads the mesh (positions, triangles, edges). The values start at zero.
    explicit SceneRenderer(const Mesh& mesh);
    virtual ~SceneRenderer();
    SceneRenderer(const SceneRenderer&) = delete;
    SceneRenderer& operator=(const SceneRenderer&) = delete;

    // One value per element (Mesh::elements), for flat shading. Throws std::invalid_argument on a
    // size mismatch.
    virtual void setElementValues(const std::vector<Rgb>& values);
    // One value per vertex (Mesh::vertices), for Gouraud shading (core/vertex_radiosity).
    virtual void setVertexValues(const std::vector<Rgb>& values);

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

  protected:
    // Uploads what core/display/scene_indices.h built.
    explicit SceneRenderer(const SceneIndices& indices);

    // The steps of a draw, for a renderer that draws other triangles of the same mesh with the
    // same shading (gl/large_scene_renderer.h).
    enum class Output { radiance = 0, display = 1, falseColour = 2 };
    // The depth test, the sides drawn, the shading program and its uniforms, and the polygon
    // offset that lets a wireframe win the depth test.
    void beginFill(const glm::dmat4& clipFromWorld, const SceneStyle& style, Output output,
                   bool cullBackFaces) const;
    void endFill() const;
    void drawAllTriangles(bool flat) const;
    // The wireframe's program and colour, drawn where it ties with the fill.
    void beginLines(const glm::dmat4& clipFromWorld, const SceneStyle& style) const;
    void endLines() const;
    void drawAllEdges() const;
    // Attaches one layout's vertex buffers (attribute 0 positions, 1 values) to the bound vertex
    // array.
    void attachVertices(bool flat) const;

  private:
    void uploadSharedLayout(const SceneIndices& indices);
    void uploadFlatLayout(const SceneIndices& indices);
    void uploadWireframe(const SceneIndices& indices);
    void uploadScaleTable();
    GLuint program(bool flat, Output output) const; // compiled on first use

    mutable GLuint programs_[2][3] = {{0, 0, 0}, {0, 0, 0}}; // [flat][output]
    GLuint lineProgram_ = 0;
    GLuint sharedVao_ = 0, positions_ = 0, vertexValues_ = 0, triangles_ = 0;         // Gouraud
    GLuint flatVao_ = 0, cornerPositions_ = 0, cornerValues_ = 0, flatTriangles_ = 0; // flat
    GLuint lineVao_ = 0, edges_ = 0;
    GLuint scaleTexture_ = 0;        // the false-colour table (1D, RGB)
    std::vector<int> cornerElement_; // flat layout: the element of each corner copy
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

// Draws one frame into a float target of width x height and reads it back: `draw` is given the
// camera's clip-from-world matrix (depth range fitted to `bounds`). Rebinds framebuffer 0 after.
ImageF renderIntoFloatTarget(const Camera& camera, const Bounds& bounds, int width, int height,
                             const std::function<void(const glm::dmat4& clipFromWorld)>& draw);
// The radiance B/pi seen by the camera, linear (for PFM). Rebinds framebuffer 0 afterwards.
ImageF renderRadiance(const SceneRenderer& renderer, const Camera& camera, int width, int height,
                      const SceneStyle& style);
// The same image tone-mapped for a PNG (through core/display/tonemap.h), or in false colour.
Image8 renderImage(const SceneRenderer& renderer, const Camera& camera, int width, int height,
                   const SceneStyle& style);

} // namespace rad
