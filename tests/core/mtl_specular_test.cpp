// The MTL statements of the ray tracer's materials (Ks, Ns, Ni, d/Tr, Tf, illum): each read into
// Material::specular, each refused with the file and line when out of its range, and the
// whole-material rules (a mirror needs Ks, glass needs Ni and no diffuse part, a highlight
// needs its exponent). A material without them stays purely diffuse.
#include "core/base/error.h"
#include "core/scene/builtin_scenes.h"
#include "core/scene/obj_loader.h"

#include <gtest/gtest.h>

using namespace rad;

namespace {

const std::string obj = "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 1 1 0\nusemtl a\nf 1 2 3\n";

Material load(const std::string& mtl) {
    Scene s = loadObjText(obj, "scene.obj", mtl, true);
    return s.materialOf(s.surfaces[0]);
}

void expectError(const std::string& mtl, std::initializer_list<const char*> fragments) {
    try {
        load(mtl);
        ADD_FAILURE() << "no error for:\n" << mtl;
    } catch (const InputError& e) {
        for (auto* f : fragments)
            EXPECT_NE(std::string(e.what()).find(f), std::string::npos) << e.what();
    }
}

} // namespace

TEST(MtlSpecular, DiffuseByDefault) {
    const Material m = load("newmtl a\nKd 0.5 0.5 0.5\n");
    EXPECT_EQ(m.specular.kind, SpecularKind::none);
    EXPECT_EQ(m.specular.illum, -1);
    EXPECT_DOUBLE_EQ(m.specular.ior, 1.0);
    EXPECT_DOUBLE_EQ(m.specular.dissolve, 1.0);
    for (const Material& c : cornellBox().materials) EXPECT_EQ(c.specular.kind, SpecularKind::none);
    // illum 2 with Ks = 0, and illum 1 with Ks > 0 (the model says: no highlight), stay diffuse.
    EXPECT_EQ(load("newmtl a\nKd 0.5 0.5 0.5\nKs 0 0 0\nillum 2\n").specular.kind,
              SpecularKind::none);
    EXPECT_EQ(load("newmtl a\nKd 0.5 0.5 0.5\nKs 0.3 0.3 0.3\nillum 1\n").specular.kind,
              SpecularKind::none);
}

TEST(MtlSpecular, ReadsEveryKeyword) {
    const Material mirror = load("newmtl a\nKd 0 0 0\nKs 0.9 0.8 0.7\nillum 3\nd 0.5\n");
    EXPECT_EQ(mirror.specular.kind, SpecularKind::mirror);
    EXPECT_DOUBLE_EQ(mirror.specular.ks.g, 0.8);
    EXPECT_EQ(mirror.specular.illum, 3);
    EXPECT_DOUBLE_EQ(mirror.specular.dissolve, 0.5);
    EXPECT_EQ(load("newmtl a\nKs 1 1 1\nillum 5\n").specular.kind, SpecularKind::mirror);

    const Material glass = load("newmtl a\nKd 0 0 0\nNi 1.5\nTf 0.9 1 0.8\nillum 7\nTr 0.25\n");
    EXPECT_EQ(glass.specular.kind, SpecularKind::glass);
    EXPECT_DOUBLE_EQ(glass.specular.ior, 1.5);
    EXPECT_DOUBLE_EQ(glass.specular.tf.b, 0.8);
    EXPECT_DOUBLE_EQ(glass.specular.dissolve, 0.75); // d = 1 - Tr
    EXPECT_EQ(load("newmtl a\nNi 1.33\nillum 4\n").specular.kind, SpecularKind::glass);
    EXPECT_EQ(load("newmtl a\nillum 6\nNi 2.4\n").specular.kind, SpecularKind::glass);

    const Material glossy = load("newmtl a\nKd 0.5 0.4 0.3\nKs 0.2 0.2 0.2\nNs 50\nillum 2\n");
    EXPECT_EQ(glossy.specular.kind, SpecularKind::glossy);
    EXPECT_DOUBLE_EQ(glossy.specular.ns, 50);
    EXPECT_DOUBLE_EQ(glossy.rho.r, 0.5); // the diffuse part the radiosity solve keeps
    // Without illum, Ks with Ns is a highlight too (the common exporter output).
    EXPECT_EQ(load("newmtl a\nKd 0.5 0.5 0.5\nKs 0.2 0.2 0.2\nNs 10\n").specular.kind,
              SpecularKind::glossy);
}

TEST(MtlSpecular, OutOfRangeValuesNameTheLine) {
    expectError("newmtl a\nKs 1.2 0 0\n", {"m.mtl:2", "Ks 1.2", "[0, 1]"});
    expectError("newmtl a\nKs 0.5 0.5\n", {"m.mtl:2", "three numbers"});
    expectError("newmtl a\nTf 0.5 -1 0.5\n", {"m.mtl:2", "Tf -1"});
    expectError("newmtl a\nTf xyz 1 1 1\n", {"m.mtl:2", "not a finite number"});
    expectError("newmtl a\nNs -3\n", {"m.mtl:2", "Ns -3"});
    expectError("newmtl a\nNs 1 2\n", {"m.mtl:2", "one number"});
    expectError("newmtl a\nNi 0.5\n", {"m.mtl:2", "Ni 0.5", "[1, 10]"});
    expectError("newmtl a\nNi nan\n", {"m.mtl:2", "not a finite number"});
    expectError("newmtl a\nd 1.5\n", {"m.mtl:2", "'d' 1.5"});
    expectError("newmtl a\nTr -0.1\n", {"m.mtl:2", "'Tr' -0.1"});
    expectError("newmtl a\nillum 2.5\n", {"m.mtl:2", "illumination model"});
    expectError("newmtl a\nillum 11\n", {"m.mtl:2", "illumination model"});
    expectError("Ks 1 1 1\n", {"m.mtl:1", "before any 'newmtl'"});
}

TEST(MtlSpecular, WholeMaterialRulesNameTheLine) {
    expectError("newmtl a\nKd 0 0 0\nillum 3\n", {"m.mtl:3", "mirror", "needs Ks"});
    expectError("newmtl a\nKs 0.5 0.5 0.5\nillum 4\n", {"m.mtl:3", "glass", "needs Ni"});
    expectError("newmtl a\nKd 0.2 0.2 0.2\nNi 1.5\nillum 6\n", {"m.mtl:2", "Kd 0 0 0"});
    expectError("newmtl a\nKd 0.5 0.5 0.5\nKs 0.3 0.3 0.3\nillum 2\n", {"m.mtl:3", "needs Ns"});
    expectError("newmtl a\nKd 0.6 0.5 0.5\nKs 0.5 0.2 0.2\nillum 3\n", {"m.mtl:3", "above 1"});
    // The rule is checked when the material ends: at the next newmtl, not only at the end.
    expectError("newmtl b\nillum 5\nnewmtl a\nKd 0.5 0.5 0.5\n", {"m.mtl:2", "'b'"});
}
