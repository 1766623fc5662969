#include "gl/shader.h"

#include "gl/context_check.h"

#include <string>

namespace rad {

const char* glslHeader() {
#if RAD_GLES
    // GLSL ES 3.00 (WebGL2) has no default precision for floats in fragment shaders nor for
    // integer samplers: every shader gets the highest, as desktop GL gives.
    return "#version 300 es\n"
           "precision highp float;\n"
           "precision highp int;\n"
           "precision highp sampler2D;\n"
           "precision highp usampler2D;\n";
#else
    return "#version 330 core\n";
#endif
}

namespace {
GLuint compileStage(GLenum stage, const char* source, const char* name) {
    GLuint s = glCreateShader(stage);
    const char* parts[2] = {glslHeader(), source};
    glShaderSource(s, 2, parts, nullptr);
    glCompileShader(s);
    GLint ok = 0;
    glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        char log[2048] = {0};
        glGetShaderInfoLog(s, sizeof log, nullptr, log);
        glDeleteShader(s);
        throw GlContextError(std::string("shader '") + name + "' (" +
                             (stage == GL_VERTEX_SHADER ? "vertex" : "fragment") +
                             ") does not compile: " + log);
    }
    return s;
}
} // namespace

GLuint compileProgram(const char* vertexSource, const char* fragmentSource, const char* name) {
    GLuint vs = compileStage(GL_VERTEX_SHADER, vertexSource, name);
    GLuint fs = compileStage(GL_FRAGMENT_SHADER, fragmentSource, name);
    GLuint p = glCreateProgram();
    glAttachShader(p, vs);
    glAttachShader(p, fs);
    glLinkProgram(p);
    glDeleteShader(vs);
    glDeleteShader(fs);
    GLint ok = 0;
    glGetProgramiv(p, GL_LINK_STATUS, &ok);
    if (!ok) {
        char log[2048] = {0};
        glGetProgramInfoLog(p, sizeof log, nullptr, log);
        glDeleteProgram(p);
        throw GlContextError(std::string("shader '") + name + "' does not link: " + log);
    }
    return p;
}

} // namespace rad
