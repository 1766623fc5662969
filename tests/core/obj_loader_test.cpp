// OBJ + MTL loading: good files load with their names and materials; every bad-input case gives
// an InputError naming the file and line.
#include "core/base/error.h"
#include "core/scene/builtin_scenes.h"
#include "core/scene/obj_loader.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

using namespace rad;

namespace {

const char* quadObj = "mtllib box.mtl\n"
                      "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
                      "o floor\nusemtl white\nf 1 2 3 4\n"
                      "o lamp\nusemtl lamp\nf -4 -1 -2\n";
const char* goodMtl = "newmtl white\nKd 0.7 0.7 0.7\nnewmtl lamp\nKd 0.5 0.5 0.5\nKe 10 10 10\n";

// Expects loading to fail with a message that contains every fragment.
void expectError(const std::string& obj, const std::string& mtl,
                 std::initializer_list<const char*> fragments) {
    try {
        loadObjText(obj, "scene.obj", mtl, true);
        ADD_FAILURE() << "no error for:\n" << obj;
    } catch (const InputError& e) {
        for (auto* f : fragments)
            EXPECT_NE(std::string(e.what()).find(f), std::string::npos) << e.what();
    }
}

} // namespace

TEST(ObjLoader, LoadsNamesMaterialsAndNegativeIndices) {
    Scene s = loadObjText(quadObj, "scene.obj", goodMtl, true);
    ASSERT_EQ(s.surfaces.size(), 2u);
    EXPECT_EQ(s.surfaces[0].name, "floor");
    EXPECT_DOUBLE_EQ(s.surfaces[0].area(), 1.0);
    EXPECT_DOUBLE_EQ(s.materialOf(s.surfaces[0]).rho.r, 0.7);
    EXPECT_EQ(s.surfaces[1].name, "lamp");
    EXPECT_DOUBLE_EQ(s.surfaces[1].area(), 0.5);
    EXPECT_DOUBLE_EQ(s.materialOf(s.surfaces[1]).emission.g, 10.0);
    EXPECT_TRUE(s.warnings.empty());
}

TEST(ObjLoader, BadInputNamesFileAndLine) {
    const std::string v = "v 0 0 0\nv 1 0 0\nv 1 1 0\n";
    expectError("v 0 0\n", "", {"scene.obj:1", "three coordinates"});
    expectError(v + "f 1 2 7\n", "", {"scene.obj:4", "out of range"});
    expectError(v + "f 1 2 0\n", "", {"scene.obj:4", "index 0"});
    expectError(v + "f -9 1 2\n", "", {"scene.obj:4", "out of range"});
    expectError(v + "f 1 2\n", "", {"scene.obj:4", "at least 3 vertices"});
    expectError("v 0 nan 0\n", "", {"scene.obj:1", "not finite"});
    expectError("v 0 inf 0\n", "", {"scene.obj:1", "not finite"});
    expectError("v 0 1e300 0\n", "", {"scene.obj:1", "too large"});
    expectError("v 0 x 0\n", "", {"scene.obj:1", "not a number"});
    expectError("vv 0 0 0\n", "", {"scene.obj:1", "unknown statement"});
    expectError(std::string("v 0 0 0\n\x01\x02garbage\0\n", 20), "", {"scene.obj:2", "binary"});
    expectError("", "", {"scene.obj", "empty"});
    expectError(v + "usemtl nothing\nf 1 2 3\n", "", {"scene.obj:4", "'nothing' is not defined"});
}

TEST(ObjLoader, BadMaterialsNameTheMtlLine) {
    const std::string obj = "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 1 1 0\nusemtl a\nf 1 2 3\n";
    expectError(obj, "newmtl a\nKd 1.0 0.5 0.5\n", {"m.mtl:2", "outside [0, 1)"});
    expectError(obj, "newmtl a\nKd -0.1 0.5 0.5\n", {"m.mtl:2", "outside [0, 1)"});
    expectError(obj, "newmtl a\nKd 0.5 0.5 0.5\nKe 1 -2 1\n", {"m.mtl:3", "negative"});
    expectError(obj, "newmtl a\nKd 0.5 0.5\n", {"m.mtl:2", "three numbers"});
    try {
        loadObjText(obj, "scene.obj", "", false);
        ADD_FAILURE();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("scene.obj:1"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("m.mtl"), std::string::npos) << e.what();
    }
}

TEST(ObjLoader, DegenerateFacesAreDroppedAndCounted) {
    std::string obj =
        "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 2 0 0\nusemtl a\nf 1 2 3\nf 1 2 4\nf 1 4 2\n";
    Scene s = loadObjText(obj, "scene.obj", "newmtl a\nKd 0.5 0.5 0.5\nKe 1 1 1\n", true);
    ASSERT_EQ(s.surfaces.size(), 1u);
    EXPECT_EQ(s.surfaces[0].polygons.size(), 1u);
    ASSERT_FALSE(s.warnings.empty());
    EXPECT_NE(s.warnings[0].find("2 degenerate"), std::string::npos) << s.warnings[0];
    // All degenerate: an error, not an empty scene.
    expectError("v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n", "", {"degenerate"});
}

TEST(ObjLoader, NoEmitterIsAWarningNotAnError) {
    Scene s = loadObjText("v 0 0 0\nv 1 0 0\nv 1 1 0\nf 1 2 3\n", "scene.obj");
    bool warned = false;
    for (auto& w : s.warnings) warned |= w.find("no surface emits") != std::string::npos;
    EXPECT_TRUE(warned);
}

TEST(ObjLoader, FilesOnDiskMissingDirectoryAndRelativeMtl) {
    namespace fs = std::filesystem;
    fs::path dir = fs::path(RAD_TEST_OUT) / "objdir";
    fs::create_directories(dir / "sub");
    std::ofstream(dir / "sub" / "box.mtl") << goodMtl;
    std::ofstream(dir / "sub" / "box.obj") << quadObj;
    Scene s = loadObj((dir / "sub" / "box.obj").string()); // MTL found beside the OBJ, not in cwd
    EXPECT_EQ(s.surfaces.size(), 2u);
    EXPECT_THROW(loadObj((dir / "missing.obj").string()), InputError);
    try {
        loadObj(dir.string());
        ADD_FAILURE();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("directory"), std::string::npos);
    }
    try {
        loadSceneArgument("no-such-scene");
        ADD_FAILURE();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("no-such-scene"), std::string::npos);
        EXPECT_NE(std::string(e.what()).find("cornell"), std::string::npos); // lists the built-ins
    }
}

// Face-vertex normals (vn): kept per vertex, normalised, in the order of the polygon's vertices,
// through v//vn and v/vt/vn, negative indices and a concave face split into triangles.
TEST(ObjLoader, VertexNormalsAreKeptPerFaceVertex) {
    const std::string obj = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\n"
                            "vn 0 0 2\nvn 0.6 0 0.8\nvn 0 -0.6 0.8\n"
                            "o a\nf 1//1 2//2 3//3\n"
                            "o b\nf 1/1/-1 3/1/-2 4/1/-3\n"
                            "o c\nf 2 3 4\n";
    const Scene s = loadObjText(obj, "scene.obj");
    ASSERT_EQ(s.surfaces.size(), 3u);
    const Surface& a = s.surfaces[0];
    ASSERT_EQ(a.polygons.size(), 1u);
    const std::vector<vec3>& n = a.normalsOf(0);
    ASSERT_EQ(n.size(), 3u);
    // Each normal goes with its vertex, wherever the loader started the loop.
    for (size_t k = 0; k < 3; ++k) {
        const point3 v = a.polygons[0].vertices[k];
        const vec3 expected = v == point3(0, 0, 0)   ? vec3(0, 0, 1)
                              : v == point3(1, 0, 0) ? vec3(0.6, 0, 0.8)
                                                     : vec3(0, -0.6, 0.8);
        EXPECT_NEAR(glm::length(n[k] - expected), 0, 1e-12) << k;
    }
    const Surface& b = s.surfaces[1];
    ASSERT_EQ(b.normalsOf(0).size(), 3u);
    for (size_t k = 0; k < 3; ++k) {
        const point3 v = b.polygons[0].vertices[k];
        const vec3 expected = v == point3(0, 0, 0)   ? vec3(0, -0.6, 0.8)
                              : v == point3(1, 1, 0) ? vec3(0.6, 0, 0.8)
                                                     : vec3(0, 0, 1);
        EXPECT_NEAR(glm::length(b.normalsOf(0)[k] - expected), 0, 1e-12) << k;
    }
    EXPECT_TRUE(s.surfaces[2].normalsOf(0).empty()); // no vn: a facet
    EXPECT_TRUE(s.surfaces[2].normals.empty());
    // A concave face with normals: each triangle keeps its vertices' normals.
    const Scene l = loadObjText("v 0 0 0\nv 2 0 0\nv 2 2 0\nv 1 1 0\nv 0 2 0\n"
                                "vn 0 0 1\nvn 1 0 1\nvn 1 1 1\nvn 0 1 1\nvn -1 0 1\n"
                                "f 1//1 2//2 3//3 4//4 5//5\n",
                                "concave.obj");
    const Surface& c = l.surfaces[0];
    ASSERT_GT(c.polygons.size(), 1u);
    for (size_t p = 0; p < c.polygons.size(); ++p) {
        ASSERT_EQ(c.normalsOf(p).size(), 3u);
        for (size_t k = 0; k < 3; ++k) {
            const point3 v = c.polygons[p].vertices[k];
            const vec3 given = v == point3(0, 0, 0)   ? vec3(0, 0, 1)
                               : v == point3(2, 0, 0) ? vec3(1, 0, 1)
                               : v == point3(2, 2, 0) ? vec3(1, 1, 1)
                               : v == point3(1, 1, 0) ? vec3(0, 1, 1)
                                                      : vec3(-1, 0, 1);
            EXPECT_NEAR(glm::length(c.normalsOf(p)[k] - glm::normalize(given)), 0, 1e-12);
        }
    }
}

TEST(ObjLoader, BadVertexNormalsNameFileAndLine) {
    const std::string tri = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
    expectError(tri + "vn 0 0 1\nf 1//1 2//2 3//2\n", "",
                {"scene.obj:5", "normal index 2", "out of range", "1 normals"});
    expectError(tri + "vn 0 0 1\nf 1//1 2//1 3//-2\n", "", {"scene.obj:5", "out of range"});
    expectError(tri + "vn 0 0 0\nf 1//1 2//1 3//1\n", "", {"scene.obj:4", "zero length"});
    expectError(tri + "vn nan 0 1\n", "", {"scene.obj:4", "not finite"});
    expectError(tri + "vn inf 0 1\n", "", {"scene.obj:4", "not finite"});
    expectError(tri + "vn 1e999 0 1\n", "", {"scene.obj:4", "not finite"});
    expectError(tri + "vn 0 0\n", "", {"scene.obj:4", "three coordinates"});
    expectError(tri + "vn 0 0 x\n", "", {"scene.obj:4", "'x' is not a number"});
    expectError(tri + "vn 0 0 1\nf 1//1 2 3//1\n", "", {"scene.obj:5", "for 2 of its 3"});
    expectError(tri + "vn 0 0 1\nf 1//0 2//1 3//1\n", "", {"scene.obj:5", "normal index 0"});
}
