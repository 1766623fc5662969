// Showing a solution while it changes (steps 7 to 11): the exposure stays fixed while the solver
// runs, so a student sees the picture brighten as the light bounces instead of an automatic
// exposure hiding it. It is chosen before solving, for the converged solution.
#pragma once

#include "core/mesh/mesh.h"

namespace rad {

// An exposure for the converged solution, known before solving: the mean radiosity of a closed
// room at equilibrium, B ≈ (Σ E A / Σ A) / (1 − ρ̄) (ρ̄ the area-weighted mean reflectance, the
// same estimate as the progressive solver's ambient term), shown at display value `grey`.
double equilibriumExposure(const Mesh& mesh, double grey = 0.3);

} // namespace rad
