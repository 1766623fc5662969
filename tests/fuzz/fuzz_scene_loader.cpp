// Fuzzes the OBJ + MTL loader and the mesher on what it loads. The input is an OBJ text,
// optionally followed by a line "===MTL===" and the text of the MTL file the OBJ names.
// Any outcome but a scene or an InputError (a crash, another exception, a sanitizer report,
// a hang) is a bug.
#include "core/base/error.h"
#include "core/mesh/mesh.h"
#include "core/scene/obj_loader.h"

#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    std::string input(reinterpret_cast<const char*>(data), size);
    std::string obj = input, mtl;
    bool hasMtl = false;
    if (auto sep = input.find("===MTL===\n"); sep != std::string::npos) {
        obj = input.substr(0, sep);
        mtl = input.substr(sep + 10);
        hasMtl = true;
    }
    try {
        rad::Scene scene = rad::loadObjText(obj, "fuzz.obj", mtl, hasMtl);
        rad::Mesh mesh = rad::meshScene(scene, {}); // one patch per polygon: bounded work
        (void)mesh;
    } catch (const rad::InputError&) {
    }
    return 0;
}
