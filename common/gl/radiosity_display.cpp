#include "gl/radiosity_display.h"

#include "core/mesh/vertex_radiosity.h"

namespace rad {

void showRadiosity(SceneRenderer& renderer, const Mesh& mesh, const std::vector<Radiosity>& B) {
    renderer.setElementValues(B);
    renderer.setVertexValues(vertexRadiosity(mesh, B));
}

} // namespace rad
