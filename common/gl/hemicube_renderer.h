// The item-buffer hemicube (course steps 5 and 6): the receivers are uploaded once; for a point
// and a normal the whole scene is drawn with the Z-buffer into the five faces of a hemicube, each
// receiver k with its own id k + 1 in an integer colour target (R32UI: exact ids, no blending,
// dithering or sRGB), so each cell holds the nearest receiver seen through it. Reading the ids
// back and adding the cells' delta form factors per id gives the whole row F(dA -> j).
//
// The five faces share one framebuffer, laid out as the unfolded cross of
// core/formfactors/hemicube.h, and are read back at once. Which triangles each face draws is worked
// out on the CPU, without GL (core/formfactors/hemicube_draw_list.h). Needs a current OpenGL 3.3
// core context; creates none.
#pragma once

#include "core/formfactors/formfactor_row.h"
#include "core/formfactors/hemicube.h"
#include "core/formfactors/hemicube_draw_list.h"
#include "core/mesh/mesh.h"
#include "gl/gl.h"
#include "gl/stream_buffer.h"

#include <array>
#include <cstdint>
#include <memory>
#include <random>
#include <vector>

namespace rad {

struct HemicubeSettings {
    int resolution = 128; // R: cells along the top face's edge (even, 2 .. maxResolution)
    DeltaRule rule = DeltaRule::exact; // delta form factors: exact cell integrals or cell centres
    double nearFraction = 1e-3;        // near plane distance, as a fraction of the scene's diagonal
    bool cullFaces = true;             // draw each receiver only into the faces that may see it
    bool randomRotation = false; // turn the hemicube about the normal at random (anti-aliasing)
    uint64_t seed = 1;           // seed of those random turns (reproducible)

    static constexpr int maxResolution = 2048; // the cross image is 2R x 2R (4096^2 ids, doubles)
};

// What one hemicube draws.
struct HemicubeDraw {
    std::vector<int> skip; // receivers not drawn at all (the shooter's own elements)
    std::vector<int> only; // when not empty: draw only these receivers (no occlusion by others)
    bool readBack = true;  // false: draw and finish, keep no ids (the benchmark's bare draw)
};

class HemicubeRenderer {
  public:
    // Uploads the receivers (convex polygons; receiver k gets id k + 1). Throws InputError when
    // the settings are out of range or there are more than 2^32 - 2 receivers, GlContextError
    // when the context cannot hold a 2R x 2R integer target.
    HemicubeRenderer(const std::vector<Polygon>& receivers, const HemicubeSettings& settings = {});
    HemicubeRenderer(const Mesh& mesh, const HemicubeSettings& settings = {});
    ~HemicubeRenderer();
    HemicubeRenderer(const HemicubeRenderer&) = delete;
    HemicubeRenderer& operator=(const HemicubeRenderer&) = delete;

    // Draws the hemicube at `point` with unit `normal` into the five faces and reads the ids back.
    // Leaves the previous framebuffer, viewport and scissor; changes the program, the vertex
    // array, and leaves dithering off (an integer target is never dithered anyway).
    void render(const point3& point, const vec3& normal, const HemicubeDraw& draw = {});
    // Adds weight * (the delta form factors per id of the last render) to row (size
    // receiverCount()).
    void addRow(double weight, std::vector<double>& row) const;

    size_t receiverCount() const { return receiverCount_; }
    const HemicubeSettings& settings() const { return settings_; }
    const Hemicube& hemicube() const { return cube_; }       // faces, layout, delta table
    const TangentFrame& lastFrame() const { return frame_; } // the frame of the last render
    // The last item buffers: the cross image, (2R)^2 ids, rows bottom first (id 0 = nothing).
    const std::vector<uint32_t>& items() const { return items_; }
    // The last item buffer of one face, width x height ids, rows bottom first.
    std::vector<uint32_t> faceItems(HemicubeFace f) const;
    // The integer texture (GL_R32UI, 2R x 2R) the faces are drawn into, for a demo to show.
    GLuint itemTexture() const { return colour_; }
    double nearDistance() const { return near_; }
    // Triangles drawn by the last render, over all faces (for the benchmark's notes).
    size_t lastTriangleCount() const { return lastTriangles_; }

  private:
    void init(HemicubeReceivers receivers);
    void checkSettings(size_t receiverCount) const; // throws as the constructors say
    void makeItemBuffer(); // the 2R x 2R integer target and its depth buffer
    void makeProgram();
    void upload(const Bounds& bounds);
    void drawFaces(bool readBack); // the draw list into the five faces, then the ids read back
    void clearItemBuffer();        // bound, cleared, with the state a render needs
    std::array<glm::dmat4, hemicubeFaceCount> faceTransforms() const; // clip from local, per face
    // This row's triangles and ids to the GPU; faceBegin[f]: face f's first index or corner
    void uploadList(const std::array<glm::dmat4, hemicubeFaceCount>& clipFromLocal,
                    std::array<size_t, hemicubeFaceCount + 1>& faceBegin);
    void readItems(); // the cross image of ids into items_
#if RAD_GLES
    // The ES path's corners of this row, face by face, cut where a GPU's clipping cannot be
    // trusted; faceBegin[f] is face f's first corner.
    void writeCorners(const std::array<glm::dmat4, hemicubeFaceCount>& clipFromLocal,
                      std::array<size_t, hemicubeFaceCount + 1>& faceBegin);
#endif

    HemicubeSettings settings_;
    Hemicube cube_;
    TangentFrame frame_;
    std::mt19937_64 rng_;
    size_t receiverCount_ = 0;
    double near_ = 0, far_ = 0;
    point3 origin_{0, 0, 0}; // vertex positions are uploaded relative to the scene's centre
    HemicubeReceivers receivers_;
    HemicubeDrawList list_; // this row's triangles per face and their receivers' ids
    std::vector<uint32_t> items_;
    size_t lastTriangles_ = 0;
    GLuint program_ = 0, vao_ = 0, vbo_ = 0, fbo_ = 0, colour_ = 0, depth_ = 0;
    StreamBuffer indexBuffer_, idBuffer_; // this row's triangles and their ids, rewritten per row
    GLuint idTexture_ = 0;
#if RAD_GLES
    struct IdCorner { // a triangle's corner as the ES path draws it, with the triangle's id
        float x, y, z;
        uint32_t id;
    };
    std::vector<float> localPositions_; // the shared vertices, for the corners written per row
    std::vector<IdCorner> corners_;
    std::vector<uint32_t> readRgba_;
#endif
    GLint clipFromWorldLoc_ = -1, firstTriangleLoc_ = -1, maxTriangles_ = 0;
};

// The hemicube row for the solvers: one hemicube per sample point of the shooter, each weighted
// by its share of the patch; the shooter's own receivers (skipReceivers) are not drawn.
class HemicubeRow : public FormFactorRow {
  public:
    // Uses a renderer the caller keeps (a demo that also shows its faces).
    explicit HemicubeRow(HemicubeRenderer& renderer) : renderer_(&renderer) {}
    // Owns a renderer of the mesh's elements (needs a current context).
    explicit HemicubeRow(const Mesh& mesh, const HemicubeSettings& settings = {})
        : owned_(std::make_unique<HemicubeRenderer>(mesh, settings)), renderer_(owned_.get()) {}
    HemicubeRenderer& renderer() { return *renderer_; }

    size_t receiverCount() const override { return renderer_->receiverCount(); }
    void computeRow(const Shooter& shooter, std::vector<double>& row) override;
    const char* name() const override { return "hemicube"; }

  private:
    std::unique_ptr<HemicubeRenderer> owned_;
    HemicubeRenderer* renderer_;
};

} // namespace rad
