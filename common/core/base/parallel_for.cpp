#include "core/base/parallel_for.h"

#include <cstdlib>
#include <string>

namespace rad {

unsigned workerThreads() {
    static const unsigned count = [] {
#if defined(__EMSCRIPTEN__) && !defined(__EMSCRIPTEN_PTHREADS__)
        return 1u; // a web page without WebAssembly threads: every loop runs in place
#endif
        if (const char* env = std::getenv("RAD_THREADS")) {
            char* end = nullptr;
            const long v = std::strtol(env, &end, 10);
            if (end != env && *end == '\0' && v >= 1 && v <= 1024) return unsigned(v);
        }
        const unsigned hw = std::thread::hardware_concurrency();
        return hw == 0 ? 1u : hw;
    }();
    return count;
}

} // namespace rad
