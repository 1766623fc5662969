// The exposure fixed before solving (core/display/equilibrium_exposure): in a closed room of one
// reflectance ρ with emission E, the solution is B = E / (1 − ρ) everywhere (the white furnace),
// so the exposure must show that radiance B/π at exactly the display value asked. Where only the
// floor emits, the estimate is the area-weighted mean emission over (1 − ρ), whatever the mesh.
#include "core/display/equilibrium_exposure.h"
#include "core/geometry/math.h"
#include "core/mesh/mesh.h"
#include "core/scene/builtin_scenes.h"

#include <gtest/gtest.h>

using namespace rad;

TEST(EquilibriumExposure, ShowsTheFurnaceSolutionAtTheGreyAsked) {
    // furnaceCube: E = 1, ρ = 0.5 on every face, so B = 2 W/m² and the radiance is 2/π.
    const Mesh mesh = meshScene(furnaceCube(), {0.5, 0.25});
    for (double grey : {0.3, 0.18, 1.0})
        EXPECT_NEAR(equilibriumExposure(mesh, grey) * 2 / pi, grey, 1e-12 * grey);
}

TEST(EquilibriumExposure, WeighsTheEmissionByAreaWhateverTheMesh) {
    // emittingFloorCube: the floor (1 m² of 6) emits E = 1, ρ = 0.5: mean B = (1/6) / 0.5 = 1/3.
    for (double size : {0.5, 0.2, 0.1}) {
        const Mesh mesh = meshScene(emittingFloorCube(), {0, size});
        EXPECT_NEAR(equilibriumExposure(mesh), 0.3 / (1.0 / 3 / pi), 1e-9) << size;
    }
}

TEST(EquilibriumExposure, ARoomWithoutLightKeepsExposureOne) {
    Scene s;
    s.addMaterial(Material{"grey", {0.5, 0.5, 0.5}, {0, 0, 0}});
    s.addSurface("square", 0, {{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}});
    EXPECT_EQ(equilibriumExposure(meshScene(s, {0, 0.5})), 1.0);
    EXPECT_EQ(equilibriumExposure(Mesh{}), 1.0);
}
