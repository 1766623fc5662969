#include "core/scene/builtin_scenes.h"

#include "core/base/error.h"
#include "core/scene/large_scenes.h"
#include "core/scene/obj_loader.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

namespace rad {

using Loop = std::vector<point3>;

// The Cornell box (docs/ANALYTIC.md §4): the published millimetre coordinates and camera, McGuire's
// RGB reflectances, and the light cut out of the ceiling so that no two polygons overlap.
Scene cornellBox() {
    Scene s;
    s.name = "cornell";
    s.metresPerUnit = 0.001; // published in millimetres
    int white = s.addMaterial({"white", {0.725, 0.71, 0.68}, {0, 0, 0}});
    int red = s.addMaterial({"red", {0.63, 0.065, 0.05}, {0, 0, 0}});
    int green = s.addMaterial({"green", {0.14, 0.45, 0.091}, {0, 0, 0}});
    // Radiance (17, 12, 4) W/(m² sr) leaving a Lambertian emitter is an exitance of pi times it.
    int light = s.addMaterial({"light", {0.78, 0.78, 0.78}, pi * Rgb{17, 12, 4}});

    //            name          material  vertex loops (x y z, mm), normals point into the room
    s.addSurface("floor", white, {{{552.8, 0, 0}, {0, 0, 0}, {0, 0, 559.2}, {549.6, 0, 559.2}}});
    s.addSurface("light", light,
                 {{{343, 548.8, 227}, {343, 548.8, 332}, {213, 548.8, 332}, {213, 548.8, 227}}});
    // Ceiling: the published quad x in [0,556], z in [0,559.2] less the light's rectangle, as a
    // 3 x 3 grid of quads without its centre (so edges meet vertex to vertex, no T-junctions).
    {
        const double xs[4] = {556, 343, 213, 0}, zs[4] = {0, 227, 332, 559.2};
        std::vector<Loop> pieces;
        for (int i = 0; i < 3; ++i)
            for (int k = 0; k < 3; ++k) {
                if (i == 1 && k == 1) continue; // the light
                const double y = 548.8;
                pieces.push_back({{xs[i], y, zs[k]},
                                  {xs[i], y, zs[k + 1]},
                                  {xs[i + 1], y, zs[k + 1]},
                                  {xs[i + 1], y, zs[k]}});
            }
        s.addSurface("ceiling", white, pieces);
    }
    s.addSurface("back_wall", white,
                 {{{549.6, 0, 559.2}, {0, 0, 559.2}, {0, 548.8, 559.2}, {556, 548.8, 559.2}}});
    s.addSurface("right_wall", green,
                 {{{0, 0, 559.2}, {0, 0, 0}, {0, 548.8, 0}, {0, 548.8, 559.2}}});
    // Not planar (1.6 mm): addSurface splits it into two triangles.
    s.addSurface("left_wall", red,
                 {{{552.8, 0, 0}, {549.6, 0, 559.2}, {556, 548.8, 559.2}, {556, 548.8, 0}}});
    s.addSurface("short_block", white,
                 {{{130, 165, 65}, {82, 165, 225}, {240, 165, 272}, {290, 165, 114}},
                  {{290, 0, 114}, {290, 165, 114}, {240, 165, 272}, {240, 0, 272}},
                  {{130, 0, 65}, {130, 165, 65}, {290, 165, 114}, {290, 0, 114}},
                  {{82, 0, 225}, {82, 165, 225}, {130, 165, 65}, {130, 0, 65}},
                  {{240, 0, 272}, {240, 165, 272}, {82, 165, 225}, {82, 0, 225}}});
    s.addSurface("tall_block", white,
                 {{{423, 330, 247}, {265, 330, 296}, {314, 330, 456}, {472, 330, 406}},
                  {{423, 0, 247}, {423, 330, 247}, {472, 330, 406}, {472, 0, 406}},
                  {{472, 0, 406}, {472, 330, 406}, {314, 330, 456}, {314, 0, 456}},
                  {{314, 0, 456}, {314, 330, 456}, {265, 330, 296}, {265, 0, 296}},
                  {{265, 0, 296}, {265, 330, 296}, {423, 330, 247}, {423, 0, 247}}});

    // The published camera: at (278, 273, -800) looking down +z; 35 mm lens on 25 mm film.
    Camera cam;
    cam.eye = {278, 273, -800};
    cam.target = {278, 273, 0};
    cam.up = {0, 1, 0};
    cam.fovYDegrees = 2 * std::atan(0.0125 / 0.035) * 180 / pi; // 39.3077 degrees
    s.camera = cam;
    return s;
}

namespace {

// A sphere as `segments` x `segments / 2` planar faces (quads between two latitudes, triangles
// at the poles), normals outward, vertices on the exact sphere.
std::vector<Loop> sphereLoops(const point3& centre, double radius, int segments) {
    const int rings = segments / 2;
    auto at = [&](int ring, int seg) {
        const double theta = pi * ring / rings, phi = 2 * pi * seg / segments;
        return centre + radius * vec3(std::sin(theta) * std::cos(phi), std::cos(theta),
                                      -std::sin(theta) * std::sin(phi));
    };
    std::vector<Loop> loops;
    for (int r = 0; r < rings; ++r)
        for (int k = 0; k < segments; ++k) {
            Loop l = r == 0 ? Loop{at(0, 0), at(1, k), at(1, k + 1)}
                     : r == rings - 1
                         ? Loop{at(r, k), at(r + 1, 0), at(r, k + 1)}
                         : Loop{at(r, k), at(r + 1, k), at(r + 1, k + 1), at(r, k + 1)};
            // Front outward: the right-hand rule's normal must point away from the centre.
            point3 mid(0);
            for (auto& p : l) mid += p / double(l.size());
            if (glm::dot(newellNormal(l), mid - centre) < 0) std::reverse(l.begin(), l.end());
            loops.push_back(l);
        }
    return loops;
}

// The exact normals of a sphere's loops at their vertices (shading normals: a mirror sphere of
// flat faces then reflects as the round one does).
std::vector<std::vector<vec3>> sphereNormals(const std::vector<Loop>& loops, const point3& centre) {
    std::vector<std::vector<vec3>> out;
    for (const Loop& l : loops) {
        out.emplace_back();
        for (const point3& p : l) out.back().push_back(glm::normalize(p - centre));
    }
    return out;
}

} // namespace

// The Cornell box with its blocks replaced by a mirror sphere (back left, where the tall block
// stood) and a glass sphere (front right, where the short block stood), each of radius 100 mm
// resting on the floor: the classic scene of two-pass methods.
Scene cornellSpecular() {
    Scene s = cornellBox();
    s.name = "cornell-specular";
    s.surfaces.erase(std::remove_if(s.surfaces.begin(), s.surfaces.end(),
                                    [](const Surface& f) {
                                        return f.name == "short_block" || f.name == "tall_block";
                                    }),
                     s.surfaces.end());
    Material mirror{"mirror", {0, 0, 0}, {0, 0, 0}};
    mirror.specular.kind = SpecularKind::mirror;
    mirror.specular.ks = {0.95, 0.95, 0.95};
    mirror.specular.illum = 3;
    Material glass{"glass", {0, 0, 0}, {0, 0, 0}};
    glass.specular.kind = SpecularKind::glass;
    glass.specular.ior = 1.5;
    glass.specular.illum = 7;
    const int m = s.addMaterial(mirror), g = s.addMaterial(glass);
    const point3 mirrorCentre(390, 100, 370), glassCentre(170, 100, 170);
    const std::vector<Loop> mirrorLoops = sphereLoops(mirrorCentre, 100, 64),
                            glassLoops = sphereLoops(glassCentre, 100, 64);
    s.addSurface("mirror_sphere", m, mirrorLoops, sphereNormals(mirrorLoops, mirrorCentre));
    s.addSurface("glass_sphere", g, glassLoops, sphereNormals(glassLoops, glassCentre));
    return s;
}

namespace {

// The six inward faces of the unit cube [0,1]³, y up, as (name, loop) rows.
std::vector<std::pair<std::string, Loop>> unitCubeFaces() {
    return {
        {"floor", {{0, 0, 0}, {0, 0, 1}, {1, 0, 1}, {1, 0, 0}}},   // y = 0, normal +y
        {"ceiling", {{0, 1, 0}, {1, 1, 0}, {1, 1, 1}, {0, 1, 1}}}, // y = 1, normal -y
        {"wall_x0", {{0, 0, 0}, {0, 1, 0}, {0, 1, 1}, {0, 0, 1}}}, // x = 0, normal +x
        {"wall_x1", {{1, 0, 0}, {1, 0, 1}, {1, 1, 1}, {1, 1, 0}}}, // x = 1, normal -x
        {"wall_z0", {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}}, // z = 0, normal +z
        {"wall_z1", {{0, 0, 1}, {0, 1, 1}, {1, 1, 1}, {1, 0, 1}}}, // z = 1, normal -z
    };
}

Camera cubeCamera() {
    // Inside the cube, near the open side of a student's mental picture: looking at wall_z0.
    Camera c;
    c.eye = {0.5, 0.5, 0.98};
    c.target = {0.5, 0.5, 0};
    c.fovYDegrees = 80;
    return c;
}

} // namespace

Scene furnaceCube() {
    Scene s;
    s.name = "furnace";
    int m = s.addMaterial({"grey_emitter", {0.5, 0.5, 0.5}, {1, 1, 1}});
    for (auto& [name, loop] : unitCubeFaces()) s.addSurface(name, m, {loop});
    s.camera = cubeCamera();
    return s;
}

Scene emittingFloorCube() {
    Scene s;
    s.name = "cube";
    int grey = s.addMaterial({"grey", {0.5, 0.5, 0.5}, {0, 0, 0}});
    int lit = s.addMaterial({"emitter", {0.5, 0.5, 0.5}, {1, 1, 1}});
    for (auto& [name, loop] : unitCubeFaces())
        s.addSurface(name, name == "floor" ? lit : grey, {loop});
    s.camera = cubeCamera();
    return s;
}

Scene twoSquares() {
    Scene s;
    s.name = "two-squares";
    int lit = s.addMaterial({"emitter", {0.5, 0.5, 0.5}, {1, 1, 1}});
    int grey = s.addMaterial({"grey", {0.5, 0.5, 0.5}, {0, 0, 0}});
    s.addSurface("bottom", lit, {{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}}); // z = 0, +z
    s.addSurface("top", grey, {{{0, 0, 1}, {0, 1, 1}, {1, 1, 1}, {1, 0, 1}}});   // z = 1, -z
    Camera c;
    c.eye = {2.6, -1.8, 2.2};
    c.target = {0.5, 0.5, 0.5};
    c.up = {0, 0, 1};
    c.fovYDegrees = 40;
    s.camera = c;
    return s;
}

Scene perpendicularSquares() {
    Scene s;
    s.name = "perpendicular-squares";
    int lit = s.addMaterial({"emitter", {0.5, 0.5, 0.5}, {1, 1, 1}});
    int grey = s.addMaterial({"grey", {0.5, 0.5, 0.5}, {0, 0, 0}});
    s.addSurface("floor", lit, {{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}}); // z = 0, +z
    s.addSurface("wall", grey, {{{0, 0, 0}, {0, 0, 1}, {1, 0, 1}, {1, 0, 0}}}); // y = 0, +y
    Camera c;
    c.eye = {2.4, 2.8, 2.0};
    c.target = {0.5, 0.3, 0.3};
    c.up = {0, 0, 1};
    c.fovYDegrees = 40;
    s.camera = c;
    return s;
}

const std::vector<BuiltinScene>& builtinScenes() {
    static const std::vector<BuiltinScene> all = {
        {"cornell",
         "the Cornell box: published geometry (mm) and camera, light cut out of the ceiling",
         cornellBox},
        {"cornell-specular",
         "the Cornell box with a mirror sphere and a glass sphere in place of the blocks",
         cornellSpecular},
        {"furnace", "closed unit cube, rho = 0.5 and E = 1 on every face: B = 2 exactly",
         furnaceCube},
        {"cube", "closed unit cube, only the floor emits (E = 1), rho = 0.5", emittingFloorCube},
        {"two-squares", "two opposed unit squares at distance 1", twoSquares},
        {"perpendicular-squares", "two unit squares sharing an edge at 90 degrees",
         perpendicularSquares},
        {"cathedral",
         "a Gothic nave with aisles, columns, windows as area lights; cathedral:BAYS (1-100, "
         "default 6)",
         [] { return cathedral(); }},
        {"factory",
         "a sawtooth-roofed hall, skylights, machines, lamps; factory:SPANS (1-20, default 4)",
         [] { return factory(); }},
    };
    return all;
}

const BuiltinScene* findBuiltinScene(const std::string& name) {
    for (auto& b : builtinScenes())
        if (b.name == name) return &b;
    return nullptr;
}

Scene loadSceneArgument(const std::string& arg) {
    namespace fs = std::filesystem;
    // Built-in names win: a folder or file named "cornell" in the working directory must not
    // change what "cornell" means.
    if (auto large = largeSceneArgument(arg)) { // cathedral[:BAYS], factory[:SPANS]
        large->validate();
        return *large;
    }
    if (auto* b = findBuiltinScene(arg)) {
        Scene s = b->make();
        s.validate();
        return s;
    }
    std::error_code ec;
    if (fs::status(arg, ec).type() != fs::file_type::not_found) return loadObj(arg);
    std::string names;
    for (auto& b : builtinScenes()) names += (names.empty() ? "" : ", ") + b.name;
    throw InputError(
        arg + ": no such file, and no built-in scene of that name (built-in: " + names + ")");
}

} // namespace rad
