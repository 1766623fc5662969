// The course's large examples (step "Examples and conclusion", demo 11_scenes), built in and
// parametric: the size parameter sets how many elements a uniform mesh makes of them.
//
//   cathedral[:BAYS]   BAYS in [1, 100], default 6: a nave with aisles, BAYS bays of 6 m
//   factory[:SPANS]    SPANS in [1, 20], default 4: a sawtooth-roofed hall of SPANS x SPANS
//                      machine bays of 8 x 8 m
//
// Elements of the uniform mesh meshScene(scene, {0, size}), measured with
// `radiosity info NAME --element-size SIZE` (0.5 m suits a solve, 1 m a quick look):
//   scene           polygons   size 1 m   size 0.5 m   size 0.25 m
//   cathedral:1          162      2 738       10 040        38 468
//   cathedral:6          622      8 593       30 420       113 928
//   cathedral:24       2 278     29 671      103 788       385 584
//   cathedral:100      9 270    118 667      413 564     1 532 576
//   factory:1             63        638        2 221         8 496
//   factory:2            192      1 723        5 926        22 608
//   factory:4            702      5 547       18 473        69 994
//   factory:8          2 682     19 297       63 548       239 764
//   factory:12         5 942     41 520      135 788
//   factory:20        16 302    110 773      359 932
// The cathedral grows linearly with its bays, the factory with the square of its spans.
#pragma once

#include "core/scene/scene.h"

#include <optional>
#include <string>

namespace rad {

constexpr int cathedralDefaultBays = 6, cathedralMaxBays = 100;
constexpr int factoryDefaultSpans = 4, factoryMaxSpans = 20;

Scene cathedral(int bays = cathedralDefaultBays);
Scene factory(int spans = factoryDefaultSpans);

// "cathedral", "cathedral:12", "factory:8": the scene. std::nullopt when the name before the
// colon is neither. Throws InputError naming the argument when the size is not a whole number
// in range.
std::optional<Scene> largeSceneArgument(const std::string& arg);

} // namespace rad
