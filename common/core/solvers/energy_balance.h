// Energy bookkeeping of a solution (docs/ANALYTIC.md §3.1): in a closed scene, at convergence, the
// power absorbed by the surfaces equals the power emitted. Watts per colour band (areas are
// converted from scene units with Scene::metresPerUnit).
#pragma once

#include "core/geometry/math.h"

namespace rad {

struct EnergyBalance {
    Rgb emitted{0, 0, 0};  // sum of E_i A_i
    Rgb absorbed{0, 0, 0}; // sum of (1 - rho_i) x (power arriving on i)
    Rgb unshot{0, 0, 0};   // received but not yet passed on (progressive: sum dB_i A_i;
                           // iterative: the residual power sum (E_i + rho_i H_i - B_i) A_i)
    // What is left: light that left the scene (an open scene) or the form factors' row-sum error.
    Rgb escaped() const { return emitted - absorbed - unshot; }
};

} // namespace rad
