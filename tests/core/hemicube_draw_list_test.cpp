// What one item-buffer hemicube draws, worked out on the CPU (core/formfactors/hemicube_draw_list):
// each receiver as a fan carrying its id k + 1, in the faces whose pyramid it may enter, never
// below the horizon; no face ever misses a receiver that shows through one of its cells (checked
// by sampling points of random triangles and finding their cells with Hemicube::cellOf). No GL.
#include "core/formfactors/hemicube_draw_list.h"

#include "core/base/error.h"

#include <gtest/gtest.h>

#include <bit>
#include <random>

using namespace rad;

namespace {

Hemicube cubeOf(int R) {
    Hemicube c;
    c.resolution = R;
    c.init();
    return c;
}

Polygon polygon(std::vector<point3> v) {
    Polygon p;
    p.vertices = std::move(v);
    p.init();
    return p;
}

// A square of half side h centred on c, in the plane spanned by a and b.
Polygon square(const point3& c, const vec3& a, const vec3& b, double h) {
    return polygon({c - h * a - h * b, c + h * a - h * b, c + h * a + h * b, c - h * a + h * b});
}

// The faces on which the list puts receiver k (bit f for face f).
unsigned facesOf(const HemicubeDrawList& list, size_t k) {
    unsigned faces = 0;
    for (int f = 0; f < hemicubeFaceCount; ++f)
        for (size_t t = list.faceBegin(f) / 3; t < list.faceBegin(f + 1) / 3; ++t)
            if (list.ids()[t] == k + 1) faces |= 1u << f;
    return faces;
}

const unsigned top = 1u << int(HemicubeFace::top), posU = 1u << int(HemicubeFace::posU);

} // namespace

TEST(HemicubeDrawList, AReceiverOverheadGoesToTheTopFaceAlone) {
    const Hemicube cube = cubeOf(8);
    const HemicubeReceivers r = receiversOf({square({0, 0, 1}, {1, 0, 0}, {0, 1, 0}, 0.1)});
    HemicubeDrawList list;
    list.build(r, {1}, cube, tangentFrame({0, 0, 0}, {0, 0, 1}), true);
    EXPECT_EQ(facesOf(list, 0), top);
    ASSERT_EQ(list.triangleCount(), 2u); // a quad's fan
    EXPECT_EQ(list.ids(), (std::vector<std::uint32_t>{1, 1}));
    EXPECT_EQ(list.indices(), (std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3}));
    EXPECT_EQ(list.faceBegin(hemicubeFaceCount), list.indices().size());
}

TEST(HemicubeDrawList, NothingBelowTheHorizonAndASideFaceForWhatRisesBeside) {
    const Hemicube cube = cubeOf(8);
    const HemicubeReceivers r = receiversOf({
        square({0, 0, -0.5}, {1, 0, 0}, {0, 1, 0}, 3), // under the tangent plane
        square({2, 0, 0}, {0, 1, 0}, {0, 0, 1}, 0.5),  // a wall at x = 2 crossing the horizon
        square({0, 0, 0.5}, {1, 0, 0}, {0, 1, 0}, 3),  // a ceiling larger than the hemicube
    });
    HemicubeDrawList list;
    list.build(r, {1, 1, 1}, cube, tangentFrame({0, 0, 0}, {0, 0, 1}), true);
    EXPECT_EQ(facesOf(list, 0), 0u);
    EXPECT_EQ(facesOf(list, 1), posU);
    EXPECT_EQ(facesOf(list, 2), 31u); // seen through every face
    // The hemicube turned to face the wall: the wall is now overhead.
    list.build(r, {1, 1, 1}, cube, tangentFrame({0, 0, 0}, {1, 0, 0}), true);
    EXPECT_EQ(facesOf(list, 1), top);
}

TEST(HemicubeDrawList, WithoutCullingEveryFaceDrawsEveryReceiverAsked) {
    const Hemicube cube = cubeOf(4);
    const HemicubeReceivers r = receiversOf({square({0, 0, -1}, {1, 0, 0}, {0, 1, 0}, 0.1),
                                             square({0, 0, 1}, {1, 0, 0}, {0, 1, 0}, 0.1),
                                             polygon({{0, 0, 2}, {1, 0, 2}, {0, 1, 2}})});
    HemicubeDrawList list;
    list.build(r, drawnReceivers(3, {}, {1}), cube, tangentFrame({0, 0, 0}, {0, 0, 1}), false);
    EXPECT_EQ(facesOf(list, 0), 31u);
    EXPECT_EQ(facesOf(list, 1), 0u); // skipped
    EXPECT_EQ(facesOf(list, 2), 31u);
    EXPECT_EQ(list.triangleCount(), 5u * (2 + 1));
}

TEST(HemicubeDrawList, OnlyAndSkipChooseTheReceivers) {
    EXPECT_EQ(drawnReceivers(4, {}, {}), (std::vector<char>{1, 1, 1, 1}));
    EXPECT_EQ(drawnReceivers(4, {}, {1, 7, -2}), (std::vector<char>{1, 0, 1, 1}));
    EXPECT_EQ(drawnReceivers(4, {2, 3, 9}, {3}), (std::vector<char>{0, 0, 1, 0}));
}

// Ids are k + 1 in 32 bits, 0 meaning nothing: at most 2^32 - 2 receivers.
TEST(HemicubeDrawList, IdsMustFitIn32Bits) {
    EXPECT_THROW(checkItemIdCapacity(size_t(0xFFFFFFFFu)), InputError);
    EXPECT_NO_THROW(checkItemIdCapacity(size_t(0xFFFFFFFEu)));
}

TEST(HemicubeDrawList, ReceiversShareExactlyEqualVertices) {
    const HemicubeReceivers r = receiversOf({polygon({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}),
                                             polygon({{1, 0, 0}, {2, 0, 0}, {2, 1, 0}, {1, 1, 0}}),
                                             polygon({{2, 0, 0}, {3, 0, 1e-12}, {2, 1, 0}})});
    ASSERT_EQ(r.count(), 3u);
    EXPECT_EQ(r.positions.size(), 7u); // 4 + 2 new + 1 new (1e-12 apart is not equal)
    EXPECT_EQ(r.corners.size(), 11u);
    EXPECT_EQ(r.firstCorner, (std::vector<std::uint32_t>{0, 4, 8, 11}));
    EXPECT_EQ(r.corners[4], r.corners[1]);
    EXPECT_EQ(r.corners[7], r.corners[2]);
}

// Conservative culling: every point of a receiver above the horizon lies in the pyramid of the
// face that shows it, so the list must hold the receiver for that face. Random triangles around
// the hemicube, many straddling faces and the horizon; and culling must leave most faces out.
TEST(HemicubeDrawList, NoFaceMissesAReceiverSeenThroughItsCells) {
    const Hemicube cube = cubeOf(16);
    const TangentFrame frame = tangentFrame({0.3, -0.2, 0.1}, glm::normalize(vec3(1, 2, 3)), 0.7);
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> coord(-3, 3), small(-0.4, 0.4), unit(0, 1);
    std::vector<Polygon> triangles;
    for (int k = 0; k < 400; ++k) {
        const point3 c(coord(rng), coord(rng), coord(rng));
        triangles.push_back(polygon({c, c + vec3(small(rng), small(rng), small(rng)),
                                     c + vec3(small(rng), small(rng), small(rng))}));
    }
    const HemicubeReceivers r = receiversOf(triangles);
    HemicubeDrawList list;
    list.build(r, std::vector<char>(r.count(), 1), cube, frame, true);
    int faceCount = 0, seen = 0;
    for (size_t k = 0; k < triangles.size(); ++k) {
        const unsigned listed = facesOf(list, k);
        faceCount += std::popcount(listed);
        unsigned shown = 0;
        const auto& v = triangles[k].vertices;
        for (int s = 0; s < 300; ++s) {
            double a = unit(rng), b = unit(rng);
            if (a + b > 1) a = 1 - a, b = 1 - b;
            const vec3 d = frame.toLocal(v[0] + a * (v[1] - v[0]) + b * (v[2] - v[0]));
            if (d.z <= 1e-9) continue; // below the horizon: on no face
            HemicubeFace f;
            int i = 0, j = 0;
            cube.cellOf(d, f, i, j);
            shown |= 1u << int(f);
        }
        seen += shown != 0;
        EXPECT_EQ(shown & ~listed, 0u)
            << "triangle " << k << " shows on a face it is not listed for";
    }
    EXPECT_GT(seen, 100); // the test saw many receivers above the horizon
    EXPECT_LT(faceCount, 2 * int(triangles.size())); // and culling left out most of the 5 faces
}
