#include "core/solvers/jacobi.h"

namespace rad {

void Jacobi::update(std::vector<Radiosity>& B) const {
    // Every element gathers from the previous values only
    std::vector<Radiosity> next(B.size());
    for (size_t i = 0; i < system_.size(); ++i)
        next[i] = system_.emission(i) + system_.rho(i) * system_.gather(i, B);
    B = std::move(next);
}

} // namespace rad
