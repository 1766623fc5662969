// Showing a solution while it changes (steps 7 to 11): the element values for flat shading and
// the vertex values for Gouraud go to the scene renderer together, and the exposure stays fixed
// while the solver runs (core/display/equilibrium_exposure.h).
#pragma once

#include "core/display/equilibrium_exposure.h"
#include "core/mesh/mesh.h"
#include "gl/scene_renderer.h"

#include <vector>

namespace rad {

// Element radiosities to the renderer: as they are (flat) and averaged at the vertices (Gouraud).
void showRadiosity(SceneRenderer& renderer, const Mesh& mesh, const std::vector<Radiosity>& B);

} // namespace rad
