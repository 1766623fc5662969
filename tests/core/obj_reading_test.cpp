// One reading of OBJ and MTL text for every check and every value: line ends, byte-order mark,
// faces of any size, names that run to the end of the line, every library named, faces that
// touch themselves, face-vertex syntax, the encoding of names. Each case once read silently
// wrong (a different polygon, a lost material, an escaped check) or failed with a bad message.
#include "core/base/error.h"
#include "core/io/text_file.h"
#include "core/scene/obj_loader.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>

using namespace rad;

namespace {

// The message of the InputError that loading gives, or "" when it loads.
std::string errorOf(const std::string& obj, const std::string& mtl = {}, bool hasMtl = false) {
    try {
        loadObjText(obj, "scene.obj", mtl, hasMtl);
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

const std::string triangle = "v 0 0 0\nv 1 0 0\nv 1 1 0\n";

const std::string lampMtl = "newmtl lamp   # the light\nKd 0.5 0.5 0.5\nKe 10 20 30\n";

} // namespace

// A regular n-gon of circumradius 1 has area (n/2) sin(2 pi / n); the face after it survives.
TEST(ObjReading, FacesOfAnySizeKeepEveryVertex) {
    for (int n : {255, 256, 300, 1000}) {
        std::string obj;
        for (int k = 0; k < n; ++k) {
            double a = 2 * std::numbers::pi * k / n;
            char line[96];
            std::snprintf(line, sizeof line, "v %.17g 0 %.17g\n", std::cos(a), -std::sin(a));
            obj += line;
        }
        obj += "v 5 0 0\nv 6 0 0\nv 6 0 -1\no circle\nf";
        for (int k = 1; k <= n; ++k) obj.append(" ").append(std::to_string(k));
        obj += "\nf -3 -2 -1\n";
        Scene s = loadObjText(obj, "circle.obj");
        ASSERT_EQ(s.surfaces.size(), 1u);
        double expected = n / 2.0 * std::sin(2 * std::numbers::pi / n) + 0.5;
        // 17 digits round-trip: only the summation's rounding is left.
        EXPECT_NEAR(s.surfaces[0].area(), expected, 1e-12) << n << " vertices";
    }
}

TEST(ObjReading, ALoneCarriageReturnEndsALineForEveryCheck) {
    Scene s = loadObjText("v 0 0 0\rv 1 0 0\rv 1 1 0\rf 1 2 3\r", "mac.obj");
    EXPECT_DOUBLE_EQ(s.totalArea(), 0.5);
    // The second line is checked like any other: its huge coordinate is refused at its line.
    std::string e = errorOf("v 0 0 0\rv 1e100 0 0\rv 1 1 0\rf 1 2 3\r");
    EXPECT_NE(e.find("scene.obj:2:"), std::string::npos) << e;
    EXPECT_NE(e.find("too large"), std::string::npos) << e;
    e = errorOf("v 0 0 0\r\nv 1 0 0\r\rv 1 1 nan\nf 1 2 3\n"); // CRLF, then an empty line
    EXPECT_NE(e.find("scene.obj:4:"), std::string::npos) << e;
}

TEST(ObjReading, MaterialNamesRunToTheEndOfTheLine) {
    // A comment after the name is not part of it.
    Scene s = loadObjText("mtllib m.mtl\n" + triangle + "usemtl lamp # lit\nf 1 2 3\n", "scene.obj",
                          lampMtl, true);
    EXPECT_DOUBLE_EQ(s.materialOf(s.surfaces[0]).emission.b, 30.0);
    // A name with a space is the whole name, in the MTL and in the OBJ alike.
    s = loadObjText("mtllib m.mtl\n" + triangle + "usemtl my lamp\nf 1 2 3\n", "scene.obj",
                    "newmtl my lamp\nKe 1 2 3\n", true);
    EXPECT_DOUBLE_EQ(s.materialOf(s.surfaces[0]).emission.g, 2.0);
    std::string e = errorOf("mtllib m.mtl\n" + triangle + "usemtl my\nf 1 2 3\n",
                            "newmtl my lamp\nKe 1 2 3\n", true);
    EXPECT_NE(e.find("scene.obj:5:"), std::string::npos) << e;
}

TEST(ObjReading, EveryLibraryOfOneMtllibLineIsRead) {
    namespace fs = std::filesystem;
    fs::path dir = fs::path(RAD_TEST_OUT) / "two-mtl";
    fs::create_directories(dir);
    std::ofstream(dir / "a.mtl") << "newmtl white\nKd 0.7 0.7 0.7\n";
    std::ofstream(dir / "b.mtl") << lampMtl;
    std::ofstream(dir / "s.obj") << "mtllib a.mtl b.mtl\n" + triangle +
                                        "v 0 0 1\nusemtl white\nf 1 2 3\nusemtl lamp\nf 1 3 4\n";
    Scene s = loadObj((dir / "s.obj").string());
    ASSERT_EQ(s.surfaces.size(), 2u);
    EXPECT_DOUBLE_EQ(s.materialOf(s.surfaces[0]).rho.r, 0.7);
    EXPECT_DOUBLE_EQ(s.materialOf(s.surfaces[1]).emission.r, 10.0);
}

// A 4 x 4 square with a 2 x 2 hole joined by a bridge has area 12, never 16 or 24; a bow tie
// has no area at all. Both are refused at their line; a concave L still loads.
TEST(ObjReading, FacesThatTouchOrCrossThemselvesAreRefused) {
    std::string keyhole = "v 0 0 0\nv 4 0 0\nv 4 4 0\nv 0 4 0\n"
                          "v 1 1 0\nv 1 3 0\nv 3 3 0\nv 3 1 0\n"
                          "f 1 2 3 4 5 6 7 8 5 4\n";
    std::string e = errorOf(keyhole);
    EXPECT_NE(e.find("scene.obj:9:"), std::string::npos) << e;
    EXPECT_NE(e.find("touches or crosses itself"), std::string::npos) << e;
    e = errorOf("v 0 0 0\nv 2 2 0\nv 2 0 0\nv 0 1 0\nf 1 2 3 4\n"); // a bow tie
    EXPECT_NE(e.find("scene.obj:5:"), std::string::npos) << e;
    Scene l = loadObjText("v 0 0 0\nv 2 0 0\nv 2 1 0\nv 1 1 0\nv 1 2 0\nv 0 2 0\n"
                          "f 1 2 3 4 5 6\n",
                          "l.obj");
    EXPECT_DOUBLE_EQ(l.totalArea(), 3.0);
}

TEST(ObjReading, AByteOrderMarkIsSkipped) {
    const std::string bom = "\xEF\xBB\xBF";
    Scene s = loadObjText(bom + "mtllib m.mtl\n" + triangle + "usemtl lamp\nf 1 2 3\n", "scene.obj",
                          bom + lampMtl, true);
    EXPECT_DOUBLE_EQ(s.materialOf(s.surfaces[0]).emission.r, 10.0);
}

TEST(ObjReading, FaceVertexSyntaxGetsOneLocatedLine) {
    for (const char* face : {"f 1/0 2/0 3/0\n", "f 1//0 2//0 3//0\n"}) {
        std::string e = errorOf(triangle + face);
        EXPECT_NE(e.find("scene.obj:4:"), std::string::npos) << e;
        EXPECT_NE(e.find("index 0"), std::string::npos) << e;
        EXPECT_EQ(e.find('\n'), std::string::npos) << e;
    }
    for (const char* face : {"f 1/a 2/a 3/a\n", "f 1/1/1/1 2 3\n", "f a 2 3\n"}) {
        std::string e = errorOf(triangle + face);
        EXPECT_NE(e.find("scene.obj:4:"), std::string::npos) << e;
        EXPECT_NE(e.find("is not an index"), std::string::npos) << e;
        EXPECT_EQ(e.find("zero"), std::string::npos) << e;
    }
    Scene s = loadObjText("vt 0 0\nvn 0 0 1\n" + triangle + "f 1/1/1 2//1 3/1/1\n", "scene.obj");
    EXPECT_DOUBLE_EQ(s.totalArea(), 0.5);
    // Normals are kept (shading normals): a face gives one for every vertex, or none.
    const std::string e = errorOf("vt 0 0\nvn 0 0 1\n" + triangle + "f 1/1/1 2//1 3/1\n");
    EXPECT_NE(e.find("scene.obj:6:"), std::string::npos) << e;
    EXPECT_NE(e.find("for 2 of its 3 vertices"), std::string::npos) << e;
}

// Names must be UTF-8 (every JSON output holds them); a file name is shown with U+FFFD.
TEST(ObjReading, NamesMustBeUtf8) {
    std::string e = errorOf(triangle + "o caf\xE9\nf 1 2 3\n");
    EXPECT_NE(e.find("scene.obj:4:"), std::string::npos) << e;
    EXPECT_NE(e.find("0xE9"), std::string::npos) << e;
    e = errorOf("mtllib m.mtl\n" + triangle + "usemtl lamp\nf 1 2 3\n", "newmtl l\xE4mpe\n", true);
    EXPECT_NE(e.find("m.mtl:1:"), std::string::npos) << e;
    // A comment is not read: its bytes may be anything.
    Scene s = loadObjText(triangle + "# cr\xE9\xE9 \no caf\xC3\xA9\nf 1 2 3\n", "caf\xE9.obj");
    EXPECT_EQ(s.surfaces[0].name, "caf\xC3\xA9");
    EXPECT_EQ(s.name, "caf\xEF\xBF\xBD");
}

TEST(ObjReading, TextFilesAreRegularAndBounded) {
    namespace fs = std::filesystem;
    fs::path dir = fs::path(RAD_TEST_OUT) / "text-files";
    fs::create_directories(dir);
    std::ofstream(dir / "ten.obj") << "0123456789";
    EXPECT_EQ(readTextFile((dir / "ten.obj").string(), "scene file", 10), "0123456789");
    try {
        readTextFile((dir / "ten.obj").string(), "scene file", 9);
        ADD_FAILURE();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("limit of 9 bytes"), std::string::npos) << e.what();
    }
    for (const char* special : {"/dev/zero", "/dev/null"}) {
        try {
            readTextFile(special, "scene file");
            ADD_FAILURE() << special;
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find("not a regular file"), std::string::npos)
                << e.what();
        }
    }
    try {
        readTextFile(dir.string(), "scene file");
        ADD_FAILURE();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("is a directory, not a scene file"), std::string::npos)
            << e.what();
    }
}

namespace {

// A regular n-gon of circumradius 1 as one face, with vertices k and k + 1 swapped when
// `crossAt` >= 0 (their two chords then cross: a small bow tie in a large face).
std::string circleFace(int n, int crossAt = -1) {
    std::vector<int> order(static_cast<size_t>(n));
    for (int k = 0; k < n; ++k) order[size_t(k)] = k;
    if (crossAt >= 0) std::swap(order[size_t(crossAt)], order[size_t(crossAt + 1)]);
    std::string obj, face = "f";
    for (int k = 0; k < n; ++k) {
        const double a = 2 * std::numbers::pi * order[size_t(k)] / n;
        obj += "v ";
        obj += std::to_string(std::cos(a)) + " " + std::to_string(std::sin(a)) + " 0\n";
        face += ' ';
        face += std::to_string(k + 1);
    }
    return obj + face + "\n";
}

} // namespace

// Issue 26, class 12: the check compared every edge with every other (10 000 vertices: 3.7 s a
// face). A sweep along x compares only edges whose extents meet: a large face loads at once,
// and a crossing anywhere in it is still found.
TEST(ObjReading, TheSimplicityCheckOfALargeFaceIsFastAndStillExact) {
    const auto start = std::chrono::steady_clock::now();
    Scene s = loadObjText(circleFace(10000), "circle.obj");
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_NEAR(s.totalArea(), std::numbers::pi, 1e-3);
    EXPECT_LT(seconds, 3.0) << "a 10 000-vertex face took " << seconds << " s";
    for (int at : {0, 5000, 9998}) {
        const std::string e = errorOf(circleFace(10000, at));
        EXPECT_NE(e.find("touches or crosses itself"), std::string::npos) << at << ": " << e;
    }
}

// Class 20: two vertices closer than the tolerance, or a face thinner than it, were refused as
// touching or crossing themselves; the message names the real cause.
TEST(ObjReading, ACloseVertexPairOrASliverIsNamedAsSuch) {
    std::string e = errorOf("v 0 0 0\nv 1 0 0\nv 1 1e-10 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4 5\n");
    EXPECT_NE(e.find("scene.obj:6:"), std::string::npos) << e;
    EXPECT_NE(e.find("two vertices 1e-10 apart"), std::string::npos) << e;
    EXPECT_EQ(e.find("crosses itself"), std::string::npos) << e;
    e = errorOf("v 0 0 0\nv 1 0 0\nv 1 1e-9 0\nv 0 1e-9 0\nf 1 2 3 4\n"); // 1e9:1
    EXPECT_NE(e.find("too thin"), std::string::npos) << e;
    EXPECT_EQ(e.find("crosses itself"), std::string::npos) << e;
    e = errorOf("v 0 0 0\nv 1 0 0\nv 0.5 5e-10 0\nf 1 2 3\n"); // a thin triangle
    EXPECT_NE(e.find("too thin"), std::string::npos) << e;
    // A real bow tie is still named as one
    e = errorOf("v 0 0 0\nv 2 2 0\nv 2 0 0\nv 0 1 0\nf 1 2 3 4\n");
    EXPECT_NE(e.find("touches or crosses itself"), std::string::npos) << e;
}

// Class 20: a material defined twice kept the first definition without a word.
TEST(ObjReading, AMaterialDefinedTwiceIsAWarning) {
    const std::string mtl = lampMtl + "newmtl lamp\nKd 0.1 0.1 0.1\nKe 1 1 1\n";
    Scene s =
        loadObjText("mtllib m.mtl\n" + triangle + "usemtl lamp\nf 1 2 3\n", "scene.obj", mtl, true);
    EXPECT_DOUBLE_EQ(s.materialOf(s.surfaces[0]).emission.r, 10.0); // the first is kept
    int said = 0;
    for (auto& w : s.warnings)
        said += w.find("'lamp' is defined more than once") != std::string::npos;
    EXPECT_EQ(said, 1);
}
