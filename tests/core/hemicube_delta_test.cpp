// Hemicube geometry and delta form factors against docs/ANALYTIC.md §2.
#include "core/formfactors/hemicube.h"

#include "core/formfactors/formfactor_analytic.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace rad;

namespace {
Hemicube makeCube(int R, DeltaRule rule) {
    Hemicube h;
    h.resolution = R;
    h.rule = rule;
    h.init();
    return h;
}
} // namespace

// The cell-centre sums of docs/ANALYTIC.md §2.1. The table's sums carry 10 digits and the excess 4:
// tolerance half a unit of the last digit of each (5e-11 on the sums, 5e-9 relative on the excess).
TEST(HemicubeDelta, CellCentreSumsReproduceTheTable) {
    struct Row {
        int N;
        double top, side, excess;
    };
    for (Row r : {Row{8, 0.5564008050, 0.1130419988, 8.569e-03},
                  Row{32, 0.5542688814, 0.1115651903, 5.296e-04},
                  Row{64, 0.5541620419, 0.1114925743, 1.323e-04},
                  Row{128, 0.5541353287, 0.1114744379, 3.308e-05},
                  Row{256, 0.5541286502, 0.1114699049, 8.270e-06}}) {
        Hemicube h = makeCube(r.N, DeltaRule::cellCentre);
        EXPECT_NEAR(h.faceSum(HemicubeFace::top), r.top, 5e-11) << r.N;
        for (auto f :
             {HemicubeFace::posU, HemicubeFace::negU, HemicubeFace::posV, HemicubeFace::negV})
            EXPECT_NEAR(h.faceSum(f), r.side, 5e-11) << r.N;
        EXPECT_NEAR(h.totalSum() - 1, r.excess, 5e-4 * r.excess) << r.N;
    }
}

// The exact table integrates the kernel over each cell: it sums to 1 up to rounding, for every
// R, and each face to its B-3 total (docs/ANALYTIC.md §2).
TEST(HemicubeDelta, ExactTableSumsToOneAndFacesToTheirTotals) {
    for (int R : {2, 8, 64, 128, 512}) {
        Hemicube h = makeCube(R, DeltaRule::exact);
        EXPECT_NEAR(h.totalSum(), 1.0, 1e-12) << R;
        EXPECT_NEAR(h.faceSum(HemicubeFace::top), 4 * formFactorB3(1, 1, 1), 1e-12) << R;
        EXPECT_NEAR(h.faceSum(HemicubeFace::negV), (1 - 4 * formFactorB3(1, 1, 1)) / 4, 1e-12) << R;
    }
}

// The example cells of docs/ANALYTIC.md §2.1 at N = 64 (11 significant digits: 5e-15 absolute at
// these magnitudes would be too tight for 1e-4..1e-6 values, so 1e-9 relative).
TEST(HemicubeDelta, ExampleCellsMatchMidpointAndExactColumns) {
    Hemicube mid = makeCube(64, DeltaRule::cellCentre), ex = makeCube(64, DeltaRule::exact);
    struct Cell {
        bool top;
        double a, b, midpoint, exact;
    }; // a, b: the cell's lower corner
    const double s = 2.0 / 64;
    for (Cell c : {Cell{true, 0, 0, 3.1054615646e-04, 3.1044529885e-04},
                   Cell{true, 0.96875, 0.96875, 3.6012233076e-05, 3.6016139235e-05},
                   Cell{true, 0.5, 0.25, 1.7404457086e-04, 1.7403418951e-04},
                   Cell{false, 0, 0, 4.8522836946e-06, 4.8491301230e-06},
                   Cell{false, 0, 0.96875, 7.8906759200e-05, 7.8899930569e-05},
                   Cell{false, 0.96875, 0, 1.2524882413e-06, 1.2523798099e-06},
                   Cell{false, 0.96875, 0.96875, 3.5449541934e-05, 3.5449458886e-05}}) {
        // Top: cell x in [a, a+s], y in [b, b+s]; side x = +1: y in [a, a+s], height z in [b, b+s].
        vec3 centre = c.top ? vec3{c.a + s / 2, c.b + s / 2, 1} : vec3{1, c.a + s / 2, c.b + s / 2};
        HemicubeFace f;
        int i, j;
        mid.cellOf(centre, f, i, j);
        EXPECT_EQ(f, c.top ? HemicubeFace::top : HemicubeFace::posU);
        vec3 back = mid.cellDirection(f, i + 0.5, j + 0.5);
        EXPECT_NEAR(glm::length(back - centre), 0, 1e-12);
        EXPECT_NEAR(mid.cellDelta(f, i, j), c.midpoint, 1e-9 * c.midpoint);
        EXPECT_NEAR(ex.cellDelta(f, i, j), c.exact, 1e-9 * c.exact);
        EXPECT_NEAR(cellCentreDelta(centre, s * s), c.midpoint, 1e-9 * c.midpoint);
    }
}

TEST(HemicubeGeometry, FacesTileTheCrossAndTransformsInvert) {
    Hemicube h = makeCube(16, DeltaRule::exact);
    // Every cell of the cross belongs to at most one face; the faces cover 3R^2 cells.
    std::vector<int> owner(size_t(h.imageSize() * h.imageSize()), 0);
    for (int f = 0; f < hemicubeFaceCount; ++f) {
        const auto& F = h.faces[size_t(f)];
        for (int j = 0; j < F.height; ++j)
            for (int i = 0; i < F.width; ++i) ++owner[h.cellIndex(HemicubeFace(f), i, j)];
    }
    int covered = 0;
    for (size_t c = 0; c < owner.size(); ++c) {
        EXPECT_LE(owner[c], 1);
        covered += owner[c];
        if (!owner[c]) {
            EXPECT_EQ(h.delta[c], 0.0);
        }
    }
    EXPECT_EQ(covered, 3 * 16 * 16);
    // Eye frames are right-handed rotations: right x up = -forward.
    for (auto& F : h.faces)
        EXPECT_NEAR(glm::length(glm::cross(F.right, F.up) + F.forward), 0, 1e-15);
    // Side faces stand on the horizon, their cells above it; neighbours in the cross are
    // neighbours on the cube: the top's +u border meets the +u face's border near the top.
    vec3 topEdge = h.cellDirection(HemicubeFace::top, 16, 8),
         sideEdge = h.cellDirection(HemicubeFace::posU, 0, 8);
    EXPECT_NEAR(glm::length(topEdge - sideEdge), 0, 1e-15);
    EXPECT_NEAR(h.cellDirection(HemicubeFace::posU, 8, 8).z, 0, 1e-15); // outer border: horizon

    // worldFromHemicube and hemicubeFromWorld invert each other; n maps to the frame's z.
    TangentFrame t = tangentFrame({1, 2, 3}, {0.3, -0.2, 1}, 0.7);
    glm::dmat4 a = worldFromHemicube(t), b = hemicubeFromWorld(t);
    glm::dmat4 id = a * b;
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) EXPECT_NEAR(id[c][r], c == r ? 1 : 0, 1e-14);
    glm::dvec4 up = b * glm::dvec4(t.origin + t.n, 1);
    EXPECT_NEAR(up.z, 1, 1e-14);
    // A face's projection maps its corners to the clip square's corners.
    for (int f = 0; f < hemicubeFaceCount; ++f) {
        const auto& F = h.faces[size_t(f)];
        glm::dmat4 clip = clipFromEye(F, 0.01, 100) * eyeFromHemicube(F);
        glm::dvec4 c0 = clip * glm::dvec4(h.cellDirection(HemicubeFace(f), 0, 0), 1);
        glm::dvec4 c1 = clip * glm::dvec4(h.cellDirection(HemicubeFace(f), F.width, F.height), 1);
        EXPECT_NEAR(c0.x / c0.w, -1, 1e-12);
        EXPECT_NEAR(c0.y / c0.w, -1, 1e-12);
        EXPECT_NEAR(c1.x / c1.w, 1, 1e-12);
        EXPECT_NEAR(c1.y / c1.w, 1, 1e-12);
    }
}

TEST(HemicubeCulling, OutcodesKeepWhatAFaceSeesAndDropTheRest) {
    Hemicube h = makeCube(8, DeltaRule::exact);
    // A small square straight above: the top face only.
    vec3 above[] = {{-0.1, -0.1, 2}, {0.1, -0.1, 2}, {0.1, 0.1, 2}, {-0.1, 0.1, 2}};
    EXPECT_EQ(facesThatMaySee(above, 4, h), 1u << int(HemicubeFace::top));
    // Below the horizon: no face.
    vec3 below[] = {{-1, -1, -0.5}, {1, -1, -0.5}, {1, 1, -0.5}};
    EXPECT_EQ(facesThatMaySee(below, 3, h), 0u);
    // A wall at x = 2 from z = 0 to 0.5, y in [-0.3, 0.3]: the +u face only.
    vec3 wall[] = {{2, -0.3, 0}, {2, 0.3, 0}, {2, 0.3, 0.5}, {2, -0.3, 0.5}};
    EXPECT_EQ(facesThatMaySee(wall, 4, h), 1u << int(HemicubeFace::posU));
    // A large ceiling over everything: all five.
    vec3 ceiling[] = {{-10, -10, 1}, {10, -10, 1}, {10, 10, 1}, {-10, 10, 1}};
    EXPECT_EQ(facesThatMaySee(ceiling, 4, h), 31u);
}

// Summing a row on synthetic item buffers: each id collects exactly its cells' delta sum.
TEST(HemicubeRowSum, SyntheticBuffersGiveTheirCellsSums) {
    Hemicube h = makeCube(8, DeltaRule::exact);
    // The whole top face is receiver 0, the +u face receiver 2, the rest receiver 1; 0 = nothing
    // on the -v face.
    std::array<std::vector<uint32_t>, hemicubeFaceCount> faces;
    for (int f = 0; f < hemicubeFaceCount; ++f) {
        const auto& F = h.faces[size_t(f)];
        uint32_t id = f == 0                         ? 1
                      : f == int(HemicubeFace::posU) ? 3
                      : f == int(HemicubeFace::negV) ? 0
                                                     : 2;
        faces[size_t(f)].assign(size_t(F.width * F.height), id);
    }
    std::vector<uint32_t> cross(h.delta.size(), 7u); // the five faces in the cross layout
    for (int f = 0; f < hemicubeFaceCount; ++f) {
        const auto& F = h.faces[size_t(f)];
        for (int j = 0; j < F.height; ++j)
            for (int i = 0; i < F.width; ++i)
                cross[h.cellIndex(HemicubeFace(f), i, j)] =
                    faces[size_t(f)][size_t(j * F.width + i)];
    }
    std::vector<double> row(3, 0.0);
    h.addRow(cross.data(), 1.0, row);
    double side = (1 - 4 * formFactorB3(1, 1, 1)) / 4;
    EXPECT_NEAR(row[0], 4 * formFactorB3(1, 1, 1), 1e-12);
    EXPECT_NEAR(row[1], 2 * side, 1e-12);
    EXPECT_NEAR(row[2], side, 1e-12);
    // Weighted: half of everything (out-of-range ids, the cross's unused corners, ignored).
    std::vector<double> half(3, 0.0);
    h.addRow(cross.data(), 0.5, half);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(half[size_t(k)], 0.5 * row[size_t(k)], 1e-15);
    // One lit cell: its own delta.
    std::vector<uint32_t> one(h.delta.size(), 0u);
    one[h.cellIndex(HemicubeFace::posV, 3, 1)] = 2;
    std::vector<double> single(2, 0.0);
    h.addRow(one.data(), 1.0, single);
    EXPECT_EQ(single[1], h.cellDelta(HemicubeFace::posV, 3, 1));
    EXPECT_EQ(single[0], 0.0);
}
