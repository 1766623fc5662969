// The headless context (shell/common/headless.h, OSMesa or EGL): a 3.3 core context that really
// draws. A known triangle covers the pixels inside it and none outside.
#include "shell/common/headless.h"

#include "gl/default_framebuffer.h"
#include "gl/gl.h"
#include "gl/scene_renderer.h"
#include "gl/shader.h"

#include <gtest/gtest.h>

using namespace rad;

TEST(Offscreen, ContextIsCoreProfile33AndNamed) {
    const auto ctx = makeHeadlessContext(64, 48);
    EXPECT_FALSE(ctx->info().version.empty());
    EXPECT_FALSE(ctx->info().renderer.empty());
    GLint major = 0, minor = 0, mask = 0;
    glGetIntegerv(GL_MAJOR_VERSION, &major);
    glGetIntegerv(GL_MINOR_VERSION, &minor);
    glGetIntegerv(GL_CONTEXT_PROFILE_MASK, &mask);
    EXPECT_GE(major * 10 + minor, 33);
    EXPECT_TRUE(mask & GL_CONTEXT_CORE_PROFILE_BIT);
}

TEST(Offscreen, DrawsAKnownTriangle) {
    const int w = 100, h = 80;
    const auto ctx = makeHeadlessContext(w, h);
    GLuint prog = compileProgram(R"(
layout(location = 0) in vec2 p;
void main() { gl_Position = vec4(p, 0.0, 1.0); })",
                                 R"(
out vec4 c;
void main() { c = vec4(0.0, 1.0, 0.0, 1.0); })",
                                 "test triangle");
    // Lower-left half of the viewport: the triangle (-1,-1) (1,-1) (-1,1).
    const float tri[] = {-1, -1, 1, -1, -1, 1};
    GLuint vao, vbo;
    glGenVertexArrays(1, &vao);
    glBindVertexArray(vao);
    glGenBuffers(1, &vbo);
    glBindBuffer(GL_ARRAY_BUFFER, vbo);
    glBufferData(GL_ARRAY_BUFFER, sizeof tri, tri, GL_STATIC_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, nullptr);
    glClearColor(0.5f, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glUseProgram(prog);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glFinish();
    checkGlError("triangle draw");
    Image8 img = ctx->readPixels();       // top row first
    const auto* in = img.at(10, h - 10);  // near the bottom-left corner: inside
    const auto* out = img.at(w - 10, 10); // near the top-right corner: outside
    EXPECT_EQ(in[1], 255);
    EXPECT_EQ(in[0], 0);
    EXPECT_EQ(out[0], 128);
    EXPECT_EQ(out[1], 0);
    // Half of the pixels, give or take the diagonal.
    int green = 0;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) green += img.at(x, y)[1] == 255;
    EXPECT_NEAR(green, w * h / 2, w + h);
    glDeleteBuffers(1, &vbo);
    glDeleteVertexArrays(1, &vao);
    glDeleteProgram(prog);
}

TEST(Offscreen, RefusesAbsurdSizes) {
    EXPECT_THROW(makeHeadlessContext(0, 10), GlContextError);
    EXPECT_THROW(makeHeadlessContext(10, maxHeadlessSize() + 1), GlContextError);
}

// The tests run with RAD_GL_DEBUG=1 (tests/CMakeLists.txt): a GL error must abort the program
// with its message, so that no test can pass with a GL error in it.
TEST(OffscreenDeathTest, AGlErrorAbortsUnderRadGlDebug) {
    GTEST_FLAG_SET(death_test_style, "threadsafe");
    EXPECT_DEATH(
        {
            setenv("RAD_GL_DEBUG", "1", 1);
            const auto ctx = makeHeadlessContext(8, 8);
            glEnable(GLenum(0x7fff)); // not a capability: GL_INVALID_ENUM
        },
        "OpenGL error");
}

// Leaving a target of the GL layer rebinds the context's own draw target
// (gl/default_framebuffer.h): framebuffer 0 for OSMesa, the shell's framebuffer object for EGL,
// where 0 has no storage and a clear after a float-target render would vanish.
TEST(Offscreen, AFloatTargetRenderLeavesTheContextsTargetBound) {
    const auto ctx = makeHeadlessContext(32, 24);
    const Camera camera{{0, 0, 3}, {0, 0, 0}, {0, 1, 0}, 40};
    renderIntoFloatTarget(camera, Bounds{{-1, -1, -1}, {1, 1, 1}}, 16, 16,
                          [](const glm::dmat4&) {});
    GLint bound = -1;
    glGetIntegerv(GL_FRAMEBUFFER_BINDING, &bound);
    EXPECT_EQ(GLuint(bound), defaultFramebuffer());
    glViewport(0, 0, ctx->width(), ctx->height());
    glClearColor(0, 0, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    const Image8 img = ctx->readPixels();
    EXPECT_EQ(img.at(5, 5)[2], 255);
    EXPECT_EQ(img.at(5, 5)[0], 0);
}

// resize keeps the context and gives its target the new size: a clear covers all of it.
TEST(Offscreen, ResizeGivesTheTargetTheNewSize) {
    const auto ctx = makeHeadlessContext(16, 16);
    ctx->resize(40, 30);
    glClearColor(0, 1, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    const Image8 img = ctx->readPixels();
    ASSERT_EQ(img.width, 40);
    ASSERT_EQ(img.height, 30);
    EXPECT_EQ(img.at(39, 29)[1], 255);
    EXPECT_EQ(img.at(0, 0)[1], 255);
}

// The EGL context draws into a pbuffer up to the display's largest (4096 a side on llvmpipe) and
// into its own framebuffer object above it; OSMesa into its buffer at every size. Going across
// that limit and back, after a float-target render (which binds a target of its own) a clear
// still covers the whole target and nothing else is read back.
TEST(Offscreen, ResizeAcrossThePbufferLimitKeepsTheWholeTarget) {
    const auto ctx = makeHeadlessContext(16, 16);
    const float colours[][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    const int sizes[][2] = {{4100, 4}, {24, 20}, {8, 4200}};
    const Camera camera{{0, 0, 3}, {0, 0, 0}, {0, 1, 0}, 40};
    for (int k = 0; k < 3; ++k) {
        const int w = sizes[k][0], h = sizes[k][1];
        ctx->resize(w, h);
        renderIntoFloatTarget(camera, Bounds{{-1, -1, -1}, {1, 1, 1}}, 8, 8,
                              [](const glm::dmat4&) {});
        glViewport(0, 0, w, h);
        GLint bound = -1;
        glGetIntegerv(GL_FRAMEBUFFER_BINDING, &bound);
        EXPECT_EQ(GLuint(bound), defaultFramebuffer());
        glClearColor(colours[k][0], colours[k][1], colours[k][2], 1);
        glClear(GL_COLOR_BUFFER_BIT);
        const Image8 img = ctx->readPixels();
        ASSERT_EQ(img.width, w);
        ASSERT_EQ(img.height, h);
        long wrong = 0;
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x)
                for (int c = 0; c < 3; ++c)
                    wrong += img.at(x, y)[c] != (colours[k][c] > 0 ? 255 : 0);
        EXPECT_EQ(wrong, 0) << w << "x" << h;
    }
}
