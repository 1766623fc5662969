// The course's large examples (step "Examples and conclusion", demo 11_scenes), built in and
// parametric: the size parameter sets how many elements a uniform mesh makes of them.
//
//   cathedral[:BAYS]   BAYS in [1, 100], default 6: a nave with aisles, BAYS bays of 6 m
//   factory[:SPANS]    SPANS in [1, 30], default 4: a sawtooth-roofed hall of SPANS x SPANS
//                      machine bays of 8 x 8 m
//
// Elements of meshScene(scene, {0, size}) (measured: `radiosity info NAME --elements SIZE`):
//   scene          polygons   size 0.5 m   size 0.25 m
//   (see below)
#pragma once

#include "core/scene.h"

#include <optional>
#include <string>

namespace rad {

constexpr int cathedralDefaultBays = 6, cathedralMaxBays = 100;
constexpr int factoryDefaultSpans = 4, factoryMaxSpans = 30;

Scene cathedral(int bays = cathedralDefaultBays);
Scene factory(int spans = factoryDefaultSpans);

// "cathedral", "cathedral:12", "factory:8": the scene. std::nullopt when the name before the
// colon is neither. Throws InputError naming the argument when the size is not a whole number
// in range.
std::optional<Scene> largeSceneArgument(const std::string& arg);

} // namespace rad
