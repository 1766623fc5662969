// scenePolygons (core/geometry/ray_caster.h): shared by both ray-casting backends.
#include "core/geometry/ray_caster.h"
#include "core/scene/scene.h"

namespace rad {

ScenePolygons scenePolygons(const Scene& scene) {
    ScenePolygons out;
    for (size_t s = 0; s < scene.surfaces.size(); ++s)
        for (size_t p = 0; p < scene.surfaces[s].polygons.size(); ++p) {
            out.polygons.push_back(scene.surfaces[s].polygons[p]);
            out.surface.push_back(int(s));
            out.localPolygon.push_back(int(p));
        }
    return out;
}

} // namespace rad
