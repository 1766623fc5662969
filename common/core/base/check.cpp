#include "core/base/check.h"

#include <cstdio>
#include <cstdlib>

namespace rad {

void checkFailed(const char* file, int line, const char* condition, const char* message) {
    std::fflush(stdout);
    std::fprintf(stderr, "%s:%d: check failed: %s (%s)\n", file, line, condition, message);
    std::fflush(stderr);
    std::abort();
}

} // namespace rad
