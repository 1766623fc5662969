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
