#include "gl/shader.h"

#include "gl/context_check.h"

#include <string>

namespace rad {

namespace {
GLuint compileStage(GLenum stage, const char* source, const char* name) {
    GLuint s = glCreateShader(stage);
    glShaderSource(s, 1, &source, nullptr);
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
