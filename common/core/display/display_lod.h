// The display of large scenes (course step 11, with step 8's Z-buffer): a level of detail that
// depends on the view. Once the radiosities are known, drawing costs the Z-buffer a fixed price
// per triangle, and in a 100k-element interior the elements far down the nave cover less than a
// pixel: of the 71k cathedral:24 elements facing its camera in view, 34k are under one pixel in
// area. Drawing them one by one shows nothing more than drawing their block as one polygon.
//
// So each grid of a quadrilateral polygon (core/display/display_grids.h) is cut, for each view,
// into blocks of cells: a block whose sides all project to at most `pixels` pixels is drawn as one
// polygon, in flat shading with the area-weighted mean of its elements' radiosities (what its pixel
// would average), in Gouraud shading with the vertex radiosities along its outline. A block may be
// long and thin: far down the nave a floor element is six pixels wide and a fifth of a pixel deep,
// so five of them in depth make one polygon one pixel deep, six wide. Blocks are halved (in the
// direction that is too long) until they are small enough or single cells, which are drawn as
// they are.
//
// No cracks: where a merged block meets smaller ones, its outline takes in their corners (the
// T-vertices), so every edge inside a grid is drawn by the two triangles beside it; at a grid's
// border a merged block keeps every vertex a coplanar neighbour shares, so the two meet vertex to
// vertex as in the full mesh (at a crease the two planes never shared vertices). Blocks outside the
// view, and (on request) grids seen from behind, are left out. Grids are returned nearest first,
// which lets the depth test reject more hidden fragments early.
//
// Pure geometry, no GL: the scene renderer (gl/scene_renderer) uploads what select() returns.
#pragma once

#include "core/mesh/mesh.h"

#include <array>
#include <cstdint>
#include <vector>

namespace rad {

struct LodView {
    glm::dmat4 clipFromWorld{1.0}; // a perspective camera's (core/camera_matrices)
    double width = 1, height = 1;  // the viewport, pixels
};

struct LodOptions {
    double pixels = 1.5;        // merge a block when each of its sides spans at most this (> 0)
    bool cullBackFaces = false; // leave out the grids whose front side faces away from the eye
    bool flat = true; // merged blocks carry their mean (flat) or their vertices' values (Gouraud)
};

class DisplayLod {
  public:
    // Finds the grids whose cells are still the uniform mesh's elements (an adaptive pass
    // replaces some: those grids are drawn element by element).
    explicit DisplayLod(const Mesh& mesh);

    // Every element of the mesh exactly once: each grid's cells row by row (cell (i, j) at
    // i * nv + j), then every other element. select() names runs of this order.
    const std::vector<int>& order() const { return order_; }
    int gridCount() const { return int(grids_.size()); }

    // The values the merged blocks show. Element values: one per element (flat shading); vertex
    // values: one per mesh vertex (Gouraud). Throw std::invalid_argument on a size mismatch.
    void setElementValues(const std::vector<Rgb>& values);
    void setVertexValues(const std::vector<Rgb>& values);

    struct Span {
        int begin = 0, end = 0; // elements order()[begin .. end) are drawn as they are
    };
    struct Frame {
        std::vector<Span> fine;
        // The merged blocks as indexed triangles: 6 floats a vertex (x, y, z, r, g, b).
        std::vector<float> coarseVertices;
        std::vector<std::uint32_t> coarseTriangles;
        std::vector<std::uint32_t> coarseOutlines; // their outlines, as pairs (for a wireframe)
        int fineElements = 0;                      // drawn as they are
        int mergedElements = 0;                    // drawn inside merged blocks
        int coarseBlocks = 0;                      // merged blocks
        int culledElements = 0; // left out (outside the view, or seen from behind)
    };
    // What to draw for this view, into `frame` (its storage is reused from call to call).
    void select(const LodView& view, const LodOptions& options, Frame& frame) const;

  private:
    struct Grid {
        int nu = 0, nv = 0;             // cells
        int first = 0;                  // where its cells start in order_
        std::vector<int> points, cells; // as in DisplayGrid
        vec3 normal{0, 0, 0};
        std::array<point3, 4> corners; // points (0, 0), (nu, 0), (nu, nv), (0, nv)
        std::vector<double> sums;      // summed-area table of (value * area, area), 4 a point
        std::vector<char> sharedPoint; // per point on its border: met by another element there
        double shortestSide = 0;       // of its cells
        std::array<std::vector<int>, 4> keptPrefix; // shared points along each border line
    };
    struct Walk; // one select() call's state

    std::vector<Grid> grids_;
    std::vector<int> order_;
    int restBegin_ = 0; // order_[restBegin_ ..): the elements of no grid
    std::vector<point3> vertices_;
    std::vector<Rgb> vertexValues_;
    std::vector<double> elementArea_;
    bool haveElementValues_ = false;
};

} // namespace rad
