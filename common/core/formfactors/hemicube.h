// The hemicube (course steps 3, 4 and 6): the upper half of a cube centred on the receiving
// point, one top face and four half side faces cut into square cells, each cell with its delta
// form factor; summing the delta form factors of the cells that see element j gives F(dA -> j).
//
// Geometry: the unit hemicube in the point's tangent frame (x = u, y = v, z = n): top face z = 1,
// x, y in [-1, 1]; side faces x = +-1 or y = +-1, height z in [0, 1]. Resolution R: R x R cells
// on the top, R x R/2 on each side, every cell 2/R on a side.
//
// The five faces are laid out as an unfolded cross in one image of 2R x 2R cells (rows bottom
// first, as glReadPixels returns them), seen from inside, looking out:
//
//              +-------+
//              |  -v   |        rows 3R/2 .. 2R
//      +-------+-------+-------+
//      |  -u   |  top  |  +u   |  rows R/2 .. 3R/2
//      +-------+-------+-------+
//              |  +v   |        rows 0 .. R/2
//              +-------+
//
// The top face's image right is +u and its image up is -v; each side face is joined to the top
// along the edge they share, its horizon (z = 0) on the cross's outer border. The four corners of
// the image belong to no face (delta form factor 0).
#pragma once

#include "core/formfactors/hemisphere.h"

#include <array>
#include <cstdint>
#include <vector>

namespace rad {

enum class HemicubeFace { top = 0, posU = 1, negU = 2, posV = 3, negV = 4 };
inline constexpr int hemicubeFaceCount = 5;

// One face as a pinhole camera at the hemicube's centre, in the hemicube frame.
struct HemicubeFaceFrame {
    vec3 right, up, forward;                 // right x up = -forward (a right-handed eye frame)
    double left, rightEdge, bottom, topEdge; // the face on the plane at distance 1, in (right, up)
    int x0, y0, width, height;               // its cells in the cross image (width x height)
};

// Which delta form factor a cell carries.
enum class DeltaRule {
    exact,     // the integral of cos.cos/(pi r^2) over the cell (B-3 superposition on the top,
               // Lambert's formula on the sides): the table sums to 1 up to rounding
    cellCentre // the course's formula at the cell centre times its area: sums to 1 + ~0.54/R^2
};

struct Hemicube {
    int resolution = 64;               // R: cells along the top face's edge; even, >= 2
    DeltaRule rule = DeltaRule::exact; // which delta form factors the table holds

    // Derived by init(): do not set by hand.
    std::array<HemicubeFaceFrame, hemicubeFaceCount> faces{};
    std::vector<double> delta; // (2R)^2 delta form factors, cross layout, 0 outside the faces

    void init(); // builds the face frames and the delta table; checks R even and >= 2

    int imageSize() const { return 2 * resolution; } // the cross image is imageSize^2 cells
    const HemicubeFaceFrame& face(HemicubeFace f) const { return faces[size_t(f)]; }
    // The index in the cross image of cell (i across, j up) of face f.
    size_t cellIndex(HemicubeFace f, int i, int j) const;
    // The delta form factor of that cell.
    double cellDelta(HemicubeFace f, int i, int j) const { return delta[cellIndex(f, i, j)]; }
    // The direction (hemicube frame, not normalised, on the unit cube) through a point of face f
    // given in cell units: (i + 0.5, j + 0.5) is the centre of cell (i, j).
    vec3 cellDirection(HemicubeFace f, double i, double j) const;
    // The face and cell that a direction (hemicube frame, z > 0) passes through.
    void cellOf(const vec3& direction, HemicubeFace& f, int& i, int& j) const;
    // Sum of the delta form factors of one face, and of the whole table.
    double faceSum(HemicubeFace f) const;
    double totalSum() const;

    // Summing a row (step 6): for every cell of the cross image whose item id is k + 1, adds
    // weight * delta to row[k]. Id 0 is nothing (or a back face); ids beyond row.size() are
    // ignored. `items` holds imageSize()^2 ids in the cross layout.
    void addRow(const uint32_t* items, double weight, std::vector<double>& row) const;
};

// The course's delta form factor at a cell centre d (hemicube frame, on the unit cube) for a
// cell of area dA: cos(theta_patch) cos(theta_cell) / (pi r^2) dA = d.z dA / (pi |d|^4).
double cellCentreDelta(const vec3& d, double dA);

// The 4x4 transforms between the world and a hemicube frame (columns u, v, n, origin).
glm::dmat4 worldFromHemicube(const TangentFrame& frame);
glm::dmat4 hemicubeFromWorld(const TangentFrame& frame);
// From the hemicube frame to face f's eye frame (x right, y up, looking down -z).
glm::dmat4 eyeFromHemicube(const HemicubeFaceFrame& f);
// Face f's perspective projection (OpenGL clip coordinates) for near and far distances.
glm::dmat4 clipFromEye(const HemicubeFaceFrame& f, double nearDistance, double farDistance);

// Culling: bit f of the result is set unless every point lies outside one and the same side
// plane of face f's pyramid (points in the hemicube frame). A polygon whose bit is clear cannot
// appear on that face; one below the horizon appears on none.
unsigned facesThatMaySee(const vec3* points, int count, const Hemicube& cube);
// The same test one point at a time: bit 4f + k is set when p is outside side plane k of face f,
// and horizonBit when p is on or below the tangent plane (z <= 0).
// AND the codes of a polygon's vertices; face f is culled when bits 4f..4f+3 of that are not 0.
inline constexpr uint32_t horizonBit = 1u << 20;
uint32_t hemicubeOutcode(const vec3& p, const Hemicube& cube);
// The faces a polygon may appear on, from the AND of its vertices' outcodes (5 bits).
unsigned facesFromOutcode(uint32_t andOfOutcodes);

} // namespace rad
