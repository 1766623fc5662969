// Opens a freeglut window (3.3 core), draws a known triangle, reads the back buffer, checks that
// the triangle is there and the background is not, writes the read-back as a PNG, and quits.
#include "shell/window/window_context.h"

#include "gl/gl.h"
#include "gl/shader.h"

#include <GL/freeglut.h>

#include <cstdio>
#include <cstdlib>

namespace {

const char* vs = R"(
layout(location = 0) in vec2 p;
void main() { gl_Position = vec4(p, 0.0, 1.0); })";
const char* fs = R"(
out vec4 colour;
void main() { colour = vec4(1.0, 0.5, 0.0, 1.0); })";

const char* outPath = nullptr;
int frames = 0;

void display() {
    static GLuint program = 0, vao = 0, vbo = 0;
    if (!program) {
        program = rad::compileProgram(vs, fs, "window check");
        const float tri[] = {-0.5f, -0.5f, 0.5f, -0.5f, 0.0f, 0.5f};
        glGenVertexArrays(1, &vao);
        glBindVertexArray(vao);
        glGenBuffers(1, &vbo);
        glBindBuffer(GL_ARRAY_BUFFER, vbo);
        glBufferData(GL_ARRAY_BUFFER, sizeof tri, tri, GL_STATIC_DRAW);
        glEnableVertexAttribArray(0);
        glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, nullptr);
    }
    int w = glutGet(GLUT_WINDOW_WIDTH), h = glutGet(GLUT_WINDOW_HEIGHT);
    glViewport(0, 0, w, h);
    glClearColor(0, 0, 0.2f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glUseProgram(program);
    glBindVertexArray(vao);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glFinish();
    if (++frames == 3) {
        rad::Image8 img = rad::readWindowPixels(w, h);
        const unsigned char* inside = img.at(w / 2, h / 2);
        const unsigned char* outside = img.at(5, 5);
        bool ok = inside[0] > 240 && inside[1] > 100 && inside[1] < 150 && inside[2] < 10 &&
                  outside[0] < 10 && outside[2] > 40;
        if (outPath) rad::writePng(outPath, img);
        std::printf("window %dx%d: centre (%d,%d,%d), corner (%d,%d,%d): %s\n", w, h, inside[0],
                    inside[1], inside[2], outside[0], outside[1], outside[2], ok ? "ok" : "WRONG");
        std::exit(ok ? 0 : 1);
    }
    glutSwapBuffers();
    glutPostRedisplay();
}

} // namespace

int main(int argc, char** argv) {
    outPath = argc > 1 ? argv[1] : nullptr;
    rad::WindowOptions opt;
    opt.title = "window check";
    opt.width = 320;
    opt.height = 240;
    opt.program = "window_check";
    opt.offscreenTwin = "window_check-offscreen";
    rad::openWindow(argc, argv, opt);
    glutDisplayFunc(display);
    glutMainLoop();
    return 1;
}
