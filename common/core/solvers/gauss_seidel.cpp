#include "core/solvers/gauss_seidel.h"

namespace rad {

void GaussSeidel::update(std::vector<Radiosity>& B) const {
    // Each element gathers from all others, the ones before it already updated this sweep
    for (size_t i = 0; i < system_.size(); ++i)
        B[i] = system_.emission(i) + system_.rho(i) * system_.gather(i, B);
}

} // namespace rad
