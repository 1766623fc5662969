// Loading a scene from an OBJ file and its MTL materials (read by the suite itself).
// Kd is the reflectance rho, Ke the emitted radiosity E in W/m²; `o`/`g` name the surfaces.
// Face-vertex normals (`vn`, used as v//vn or v/vt/vn) become the surfaces' shading normals
// (Surface::normals, normalised); faces without them are facets.
#pragma once

#include "core/scene/scene.h"

#include <string>

namespace rad {

// Reads `path` (and the MTL files it names, relative to it). Every problem throws an
// InputError whose message names the file and line. Zero-area faces are dropped, counted in
// Scene::warnings.
Scene loadObj(const std::string& path);

// The same, from text in memory (for tests and the fuzzer); `name` stands for the file in
// messages, and `mtlText` is the content of any MTL file the OBJ names (empty: none exists).
Scene loadObjText(const std::string& objText, const std::string& name,
                  const std::string& mtlText = {}, bool mtlExists = false);

} // namespace rad
