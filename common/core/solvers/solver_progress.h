// What a long solver phase reports while it works: the phase, how far it is, and the quantity
// that tells when it will stop (the residual, or the unshot fraction). A command line prints it
// on one line; a demo draws it.
#pragma once

#include <cstddef>
#include <functional>

namespace rad {

struct SolverProgress {
    const char* phase = ""; // "matrix", "gauss-seidel", "jacobi", "progressive", "regather"
    size_t done = 0;        // rows, sweeps or shots done so far
    size_t total = 0;       // how many there will be at most (0: unknown)
    double measure = 0;     // residual (iterative solvers) or unshot fraction (progressive)
};

// Called now and then by a solver; never required (an empty function is fine).
using ProgressCallback = std::function<void(const SolverProgress&)>;

} // namespace rad
