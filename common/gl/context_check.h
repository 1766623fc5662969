// Checks that a freshly made context really draws: the libGL/libOSMesa trap (docs/DESIGN.md §5)
// gives a context whose glGetString returns NULL and whose draws silently vanish.
#pragma once

#include <stdexcept>
#include <string>

namespace rad {

class GlContextError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

struct GlInfo {
    std::string version, renderer, vendor;
};

// Throws GlContextError, naming `shell`, unless GL_VERSION and GL_RENDERER are set, the version
// is at least 3.3, and a clear colour reads back from the bound framebuffer. Leaves the
// framebuffer cleared to black.
GlInfo verifyContext(const std::string& shell);

// Throws GlContextError naming `where` if glGetError reports anything (all pending errors).
void checkGlError(const char* where);

} // namespace rad
