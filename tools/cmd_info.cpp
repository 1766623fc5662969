// radiosity info SCENE: the surfaces of a scene, their areas and materials, the emitted power.
#include "commands.h"

#include "core/base/error.h"
#include "core/io/text_parse.h"
#include "core/mesh/mesh.h"
#include "core/scene/builtin_scenes.h"

#include <cstdio>
#include <memory>

namespace rad {

namespace {

void listBuiltins() {
    std::printf("Built-in scenes (use the name where a scene file is expected):\n");
    for (auto& b : builtinScenes())
        std::printf("  %-22s %s\n", b.name.c_str(), b.description.c_str());
}

void printInfo(const Scene& s) {
    std::printf("scene %s: %zu surfaces, %zu polygons, total area %.6g\n", s.name.c_str(),
                s.surfaces.size(), s.polygonCount(), s.totalArea());
    std::printf("%-16s %8s %14s  %-26s %s\n", "surface", "polygons", "area", "reflectance rho",
                "emission E (W/m^2)");
    for (auto& surf : s.surfaces) {
        const Material& m = s.materialOf(surf);
        std::printf("%-16s %8zu %14.6g  %-26s %.6g %.6g %.6g\n", surf.name.c_str(),
                    surf.polygons.size(), surf.area(),
                    (std::to_string(m.rho.r).substr(0, 5) + " " +
                     std::to_string(m.rho.g).substr(0, 5) + " " +
                     std::to_string(m.rho.b).substr(0, 5))
                        .c_str(),
                    m.emission.r, m.emission.g, m.emission.b);
    }
    Rgb p = s.emittedPower();
    std::printf("emitted power (sum of E*A): %.6g %.6g %.6g W per band (1 scene unit = %g m)\n",
                p.r, p.g, p.b, s.metresPerUnit);
    Bounds b = s.bounds();
    std::printf("bounding box: (%g, %g, %g) .. (%g, %g, %g)\n", b.lo.x, b.lo.y, b.lo.z, b.hi.x,
                b.hi.y, b.hi.z);
    for (auto& w : s.warnings) std::printf("warning: %s\n", w.c_str());
}

} // namespace

void addInfoCommand(CLI::App& app) {
    auto* cmd =
        app.add_subcommand("info", "Describe a scene: surfaces, areas, materials, emitted power");
    auto scene = std::make_shared<std::string>();
    auto list = std::make_shared<bool>(false);
    auto elementSize = std::make_shared<std::string>();
    cmd->add_option("SCENE", *scene, "an .obj file, or the name of a built-in scene");
    cmd->add_flag("--list", *list, "list the built-in scenes");
    cmd->add_option(
        "--element-size", *elementSize,
        "also mesh the scene uniformly with elements this size (scene units) and count them");
    cmd->callback([scene, list, elementSize] {
        if (*list) return listBuiltins();
        if (scene->empty()) throw CLI::RequiredError("SCENE (or --list)");
        // The element size, checked before the scene is read: a finite number > 0
        double size = 0;
        if (!elementSize->empty()) {
            size = parseNumber(*elementSize, "--element-size");
            if (!(size > 0))
                throw InputError("--element-size: expected a size > 0 (scene units), got '" +
                                 *elementSize + "'");
        }
        Scene s = loadSceneArgument(*scene);
        MeshOptions options;
        options.elementSize = size;
        options.sizeHint = "raise --element-size";
        if (size > 0) checkElementCount(estimateElements(s, options), options, "the mesh");
        printInfo(s);
        if (size > 0) {
            Mesh m = meshScene(s, options);
            std::printf("uniform mesh, element size %g: %zu elements, %zu vertices\n", size,
                        m.elements.size(), m.vertices.size());
        }
    });
}

} // namespace rad
