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
    void readItems(); // the cross image of ids into items_
    // This row's corners, face by face, in device coordinates, cut to each face's guard region
    // and snapped to 1/16 of a cell, and their indices; faceBegin[f]: face f's first index
    void writeCorners(const std::array<glm::dmat4, hemicubeFaceCount>& clipFromLocal,
                      std::array<size_t, hemicubeFaceCount + 1>& faceBegin);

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
    GLuint program_ = 0, vao_ = 0, fbo_ = 0, colour_ = 0, depth_ = 0;
    struct IdCorner { // a triangle's corner as drawn: device coordinates and the triangle's id
        float x, y, z;
        uint32_t id;
    };
    std::vector<point3> localPositions_; // the shared vertices, relative to origin_
    struct FaceVertex {                  // a shared vertex as one face sees it
        glm::dvec4 clip;
        glm::vec3 ndc; // snapped to 1/16 of a cell
        bool inside;   // within the face's guard region
        uint32_t slot; // where its corner is in corners_ (when inside)
    };
    class FaceVertexCache { // each shared vertex transformed at most once per face
      public:
        void next(size_t vertexCount) {
            if (stamp_.size() != vertexCount || ++now_ == 0) {
                stamp_.assign(vertexCount, 0);
                vertices_.resize(vertexCount);
                now_ = 1;
            }
        }
        template <class Make> const FaceVertex& get(uint32_t v, Make&& make) {
            if (stamp_[v] != now_) make(vertices_[v]), stamp_[v] = now_;
            return vertices_[v];
        }

      private:
        std::vector<FaceVertex> vertices_;
        std::vector<uint32_t> stamp_;
        uint32_t now_ = 0;
    } faceVertices_;
    std::vector<IdCorner> corners_;           // this row's corners
    std::vector<uint32_t> cornerIndices_;     // three per triangle; the last carries the id
    StreamBuffer cornerBuffer_, indexBuffer_; // both on the GPU, rewritten per row
#if RAD_GLES
    std::vector<uint32_t> readRgba_;
#endif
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
