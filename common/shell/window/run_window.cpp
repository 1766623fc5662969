// The window runner: a freeglut window driving the shell. Redraws on input (and continuously
// while the demo animates or a message shows); `n` / `p` replace this program by the next or
// previous course step's (exec, keeping the language, the size and full screen).
#include "core/base/error.h"
#include "shell/common/options.h"
#include "shell/common/shell.h"
#include "shell/window/window_context.h"

#include <GL/freeglut.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <unistd.h>

namespace rad {

namespace {

std::unique_ptr<Shell> shell;
ShellOptions options;
int frames = 0;
bool fullscreen = false;
bool started = false; // the demo's setup is done (before: the "computing" frame only)
bool waitingShown = false;
int windowedWidth = 1280, windowedHeight = 720; // the size to return to from full screen

void quit() {
    shell.reset(); // GL objects go while the context is current
    glutLeaveMainLoop();
}

// Starts the course step next to this one (delta = +1 or -1) in place of this program.
void switchStep(int delta) {
    const CourseStep* here = shell->courseStep();
    std::filesystem::path dir = std::filesystem::read_symlink("/proc/self/exe").parent_path();
    const auto& steps = courseSteps();
    int at = 0;
    for (size_t i = 0; i < steps.size(); ++i)
        if (here && steps[i].number == here->number) at = int(i);
    for (int i = at + delta; i >= 0 && i < int(steps.size()); i += delta) {
        std::filesystem::path next = dir / steps[size_t(i)].program;
        if (!std::filesystem::exists(next)) continue;
        std::string lang = shell->language() == Language::fr ? "fr" : "en";
        // The windowed size, not the full screen's: leaving full screen in the next program
        // gives a window that fits the screen
        std::string size = std::to_string(windowedWidth) + "x" + std::to_string(windowedHeight);
        std::string nextPath = next.string();
        std::vector<const char*> args{nextPath.c_str(), "--lang", lang.c_str(), "--size",
                                      size.c_str()};
        if (fullscreen) args.push_back("--fullscreen");
        args.push_back(nullptr);
        const std::string self = shell->program(); // for the message: the shell goes first
        shell.reset();
        std::fflush(stdout);
        execv(nextPath.c_str(), const_cast<char* const*>(args.data()));
        std::fprintf(stderr, "%s: cannot start %s\n", self.c_str(), nextPath.c_str());
        std::exit(1);
    }
    shell->message(
        shell->tr(delta > 0 ? "C’est la dernière étape construite." : "C’est la première étape.",
                  delta > 0 ? "This is the last step built." : "This is the first step."));
}

void act(ShellAction a) {
    switch (a) {
    case ShellAction::none:
        break;
    case ShellAction::quit:
        quit();
        return;
    case ShellAction::fullScreen:
        if (fullscreen) {
            setFullScreen(false);
            // freeglut returns to the size the window had when it went full screen, which is
            // the screen's when it opened full screen: ask for the windowed size, centred
            glutReshapeWindow(windowedWidth, windowedHeight);
            glutPositionWindow((screenWidth() - windowedWidth) / 2,
                               (screenHeight() - windowedHeight) / 2);
        } else {
            setFullScreen(true);
        }
        fullscreen = !fullscreen;
        break;
    case ShellAction::screenshot: {
        std::string name = shell->nextScreenshotName();
        try {
            shell->render(true); // the picture without the message of the last screenshot
            writePng(name, readWindowPixels(shell->width(), shell->height()));
            const std::filesystem::path where = std::filesystem::absolute(name);
            shell->message(shell->tr("Capture enregistrée : ", "Screenshot saved: ") +
                           where.filename().string() + shell->tr(" dans ", " in ") +
                           where.parent_path().string());
        } catch (const InputError& e) {
            shell->message(shell->tr("Capture impossible : ", "Screenshot failed: ") + e.what());
        }
        break;
    }
    case ShellAction::nextStep:
        switchStep(+1);
        return;
    case ShellAction::previousStep:
        switchStep(-1);
        return;
    }
    glutPostRedisplay();
}

void display() {
    if (!shell) return;
    if (!started) { // the window is up before the demo's setup: say it is computing
        shell->renderWaiting();
        glutSwapBuffers();
        waitingShown = true;
        return;
    }
    shell->render();
    glutSwapBuffers();
    ++frames;
    if (options.quitAfterFrames && frames >= options.quitAfterFrames) {
        act(shell->key('q'));
        return;
    }
    if (shell->animating() || options.quitAfterFrames) glutPostRedisplay();
}

void reshape(int w, int h) {
    if (!fullscreen && w < screenWidth() && h < screenHeight())
        windowedWidth = w, windowedHeight = h;
    if (shell) shell->resize(w, h);
    glutPostRedisplay();
}

void keyboard(unsigned char k, int, int) {
    if (shell && started) act(shell->key(k));
}

void special(int k, int, int) {
    int code = k == GLUT_KEY_LEFT        ? key::left
               : k == GLUT_KEY_RIGHT     ? key::right
               : k == GLUT_KEY_UP        ? key::up
               : k == GLUT_KEY_DOWN      ? key::down
               : k == GLUT_KEY_PAGE_UP   ? key::pageUp
               : k == GLUT_KEY_PAGE_DOWN ? key::pageDown
                                         : 0;
    if (shell && started && code) act(shell->key(code));
}

void mouse(int button, int state, int x, int y) {
    if (!shell || !started) return;
    if (button == 3 || button == 4) { // the wheel, as freeglut reports it
        if (state == GLUT_DOWN) shell->wheel(button == 3 ? 1 : -1);
    } else {
        int b = button == GLUT_LEFT_BUTTON ? 0 : button == GLUT_RIGHT_BUTTON ? 2 : 1;
        if (state == GLUT_DOWN)
            shell->mouseDown(b, x, y);
        else
            shell->mouseUp(b, x, y);
    }
    glutPostRedisplay();
}

void motion(int x, int y) {
    if (!shell || !started) return;
    shell->mouseMove(x, y);
    glutPostRedisplay();
}

} // namespace

int runDemo(int argc, char** argv, DemoFactory make) {
    std::string program = programName(argc > 0 ? argv[0] : nullptr);
    try {
        options = parseShellOptions(argc, argv, false);
    } catch (const InputError& e) {
        std::fprintf(stderr, "%s: %s\n%s\n", program.c_str(), e.what(),
                     shellUsage(program, false).c_str());
        return 2;
    }
    if (options.help) {
        std::printf("%s\n", shellUsage(program, false).c_str());
        // Where the step lives in the library
        if (const std::string code = make()->code(); !code.empty())
            std::printf("code: %s\n", code.c_str());
        return 0;
    }
    shell = std::make_unique<Shell>(make(), program, options.language, false);
    WindowOptions w;
    const CourseStep* step = shell->courseStep();
    w.title = step ? std::to_string(step->number) + ". " + step->titleFr + " — " + step->titleEn
                   : program;
    w.width = options.width;
    w.height = options.height;
    w.program = program;
    w.offscreenTwin = program + "-offscreen";
    w.fullscreen = options.fullscreen;
    int glutArgc = 1;
    openWindow(glutArgc, argv, w);
    // The windowed size fits the screen (a full screen's size passed on is not a window's)
    windowedWidth = std::min(options.width, screenWidth() * 9 / 10);
    windowedHeight = std::min(options.height, screenHeight() * 9 / 10);
    fullscreen = options.fullscreen;
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutKeyboardFunc(keyboard);
    glutSpecialFunc(special);
    glutMouseFunc(mouse);
    glutMotionFunc(motion);
    try {
        // A first frame at once, before the demo's setup (which may take seconds): the title
        // and "computing"; up to a second for the window manager to show the window
        shell->prepare(glutGet(GLUT_WINDOW_WIDTH), glutGet(GLUT_WINDOW_HEIGHT));
        for (int k = 0; k < 100 && !waitingShown; ++k) {
            glutPostRedisplay();
            glutMainLoopEvent();
            if (!waitingShown) usleep(10000);
        }
        shell->start(glutGet(GLUT_WINDOW_WIDTH), glutGet(GLUT_WINDOW_HEIGHT));
        started = true;
        for (ShellAction a : shell->replay(options.keys))
            if (a == ShellAction::quit) {
                shell.reset();
                return 0;
            }
    } catch (const InputError& e) {
        std::fprintf(stderr, "%s: %s\n", program.c_str(), e.what());
        return 2;
    } catch (const GlContextError& e) {
        std::fprintf(stderr, "%s: %s\n", program.c_str(), e.what());
        return 3;
    }
    glutPostRedisplay();
    glutMainLoop();
    shell.reset();
    return 0;
}

} // namespace rad
