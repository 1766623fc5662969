#include "gl/debug_output.h"

#include "gl/gl.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace rad {

#if !RAD_GLES
namespace {
void GLAPIENTRY onDebugMessage(GLenum source, GLenum type, GLuint id, GLenum severity,
                               GLsizei length, const GLchar* message, const void* user) {
    (void)source, (void)id, (void)severity, (void)length, (void)user;
    if (type != GL_DEBUG_TYPE_ERROR) return; // performance hints and the like are not errors
    std::fprintf(stderr, "OpenGL error (RAD_GL_DEBUG): %s\n", message);
    std::fflush(stderr);
    std::abort();
}
} // namespace
#endif

bool enableGlDebugOutput(bool force) {
    const char* env = std::getenv("RAD_GL_DEBUG");
    if (!force && !(env && *env && std::strcmp(env, "0") != 0)) return false;
#if RAD_GLES
    return false; // WebGL2 has no debug callback: the browser's console shows GL errors
#else
    glEnable(GL_DEBUG_OUTPUT);
    glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS); // report inside the faulty call
    glDebugMessageCallback(onDebugMessage, nullptr);
    return true;
#endif
}

} // namespace rad
