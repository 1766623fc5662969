// Scenes built into the suite, by name, so that tests and demos never depend on the working
// directory. Each is one small function in builtin_scenes.cpp: a table, one row per surface.
#pragma once

#include "core/scene/scene.h"

#include <string>
#include <vector>

namespace rad {

struct BuiltinScene {
    std::string name;
    std::string description;
    Scene (*make)();
};

const std::vector<BuiltinScene>& builtinScenes();

// Returns nullptr when no built-in scene has that name.
const BuiltinScene* findBuiltinScene(const std::string& name);

// A scene argument: the name of a built-in scene (cornell, cathedral:12, ...) always means the
// built-in, whatever the working directory holds; anything else is a path to an .obj file
// (write ./cornell to read a file of a built-in's name). Throws InputError naming the argument
// when it is neither.
Scene loadSceneArgument(const std::string& arg);

Scene cornellBox();           // Cornell University's published box, millimetres
Scene cornellSpecular();      // the box with a mirror and a glass sphere for its blocks
Scene furnaceCube();          // closed unit cube, faces inward, rho = 0.5, E = 1 everywhere
Scene emittingFloorCube();    // closed unit cube, only the floor emits (E = 1), rho = 0.5
Scene twoSquares();           // opposed unit squares at distance 1
Scene perpendicularSquares(); // unit squares sharing an edge at 90 degrees

} // namespace rad
