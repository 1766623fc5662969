// The window runner: a freeglut window driving the shell. Redraws on input (and continuously
// while the demo animates or a message shows).
//
// `n` / `p` hand the screen over to the next or previous course step without a gap: this program
// starts that step's program (fork and exec, with the language, the window's size and place, and
// full screen) and keeps its own window, its last frame redrawn with "computing…" over it,
// until the new program says that its first frame is on screen; then this one ends. The new
// program's window has no background of its own (WindowOptions::keepScreen), so until it draws
// it shows what the screen held: this window's last frame. The signal is one byte on a pipe
// whose write end the new program inherits, named with the place by the environment variable
// RAD_HANDOVER="FD X Y" (X, Y: where the window's frame was; -1 -1 in full screen). If the new
// program ends without a frame (it cannot start, a bad option), this one stays and says so.
#include "core/base/error.h"
#include "shell/common/failure.h"
#include "shell/common/options.h"
#include "shell/common/shell.h"
#include "shell/window/window_context.h"

#include <GL/freeglut.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace rad {

namespace {

// The hand-over to another course step (see the top of this file)
struct Handover {
    pid_t child = -1;   // the next step's program, started by n / p
    int fromChild = -1; // read end: one byte once the child's first frame is on screen
    int toParent = -1;  // in a program started by a hand-over: the write end, until that frame
    bool waiting() const { return fromChild >= 0; }
};

// What the window's callbacks share (freeglut's callbacks take no argument to carry it): one
// object for the program's life.
struct WindowState {
    std::unique_ptr<Shell> shell;
    ShellOptions options;
    int frames = 0;
    bool fullscreen = false;
    bool started = false; // the demo's setup is done (before: the "computing" frame only)
    bool waitingShown = false;
    int windowedWidth = 1280, windowedHeight = 720; // the size to return to from full screen
    Handover handover;
};
WindowState window;

void quit() {
    window.shell.reset(); // GL objects go while the context is current
    glutLeaveMainLoop();
}

// Polls the pipe of the hand-over, every 10 ms while it lasts: a byte, the next step is on screen
// and this program ends; end of file, the next program ended without a frame and this one stays.
void pollHandover(int) {
    if (!window.handover.waiting()) return;
    pollfd p{window.handover.fromChild, POLLIN, 0};
    if (poll(&p, 1, 0) == 0) {
        glutTimerFunc(10, pollHandover, 0);
        return;
    }
    char byte = 0;
    const ssize_t got = read(window.handover.fromChild, &byte, 1);
    close(window.handover.fromChild);
    window.handover.fromChild = -1;
    if (got == 1) {
        quit();
        return;
    }
    int status = 0;
    waitpid(window.handover.child, &status, 0);
    window.shell->progress("");
    window.shell->message(window.shell->tr("L’étape n’a pas pu démarrer (voir le terminal).",
                                           "The step could not start (see the terminal)."));
    glutPostRedisplay();
}

// Starts `next` for the hand-over; false when it could not be started.
bool startHandover(const std::filesystem::path& next, const CourseStep& step) {
    const std::string lang = window.shell->language() == Language::fr ? "fr" : "en";
    // The windowed size, not the full screen's: leaving full screen in the next program gives a
    // window that fits the screen
    const std::string size =
        std::to_string(window.windowedWidth) + "x" + std::to_string(window.windowedHeight);
    const std::string path = next.string();
    std::vector<const char*> args{path.c_str(), "--lang", lang.c_str(), "--size", size.c_str()};
    if (window.fullscreen) args.push_back("--fullscreen");
    args.push_back(nullptr);
    int fds[2];
    if (pipe2(fds, O_CLOEXEC) != 0) return false;
    // The window's frame where it is now (the client's corner less the decorations)
    const int x = window.fullscreen ? -1
                                    : glutGet(GLUT_WINDOW_X) - glutGet(GLUT_WINDOW_BORDER_WIDTH),
              y = window.fullscreen ? -1
                                    : glutGet(GLUT_WINDOW_Y) - glutGet(GLUT_WINDOW_HEADER_HEIGHT);
    const std::string variable = "RAD_HANDOVER=" + std::to_string(fds[1]) + " " +
                                 std::to_string(std::max(x, -1)) + " " +
                                 std::to_string(std::max(y, -1));
    // The environment is built before fork: the child only calls async-signal-safe functions
    std::vector<char*> env;
    for (char** e = environ; *e; ++e)
        if (std::strncmp(*e, "RAD_HANDOVER=", 13) != 0) env.push_back(*e);
    env.push_back(const_cast<char*>(variable.c_str()));
    env.push_back(nullptr);
    std::fflush(stdout);
    const pid_t pid = fork();
    if (pid == 0) {
        fcntl(fds[1], F_SETFD, 0); // the write end survives the exec
        execve(path.c_str(), const_cast<char* const*>(args.data()), env.data());
        _exit(127);
    }
    close(fds[1]);
    if (pid < 0) {
        close(fds[0]);
        return false;
    }
    window.handover.child = pid;
    window.handover.fromChild = fds[0];
    window.shell->progress(window.shell->tr("calcul en cours… étape ", "computing… step ") +
                           std::to_string(step.number) + " — " +
                           window.shell->tr(step.titleFr, step.titleEn));
    glutTimerFunc(10, pollHandover, 0);
    return true;
}

// Hands the screen over to the course step next to this one (delta = +1 or -1).
void switchStep(int delta) {
    if (window.handover.waiting()) return; // one hand-over at a time
    const std::filesystem::path dir = std::filesystem::read_symlink("/proc/self/exe").parent_path();
    const CourseStep* next =
        nextCourseStep(window.shell->courseStep(), delta, [&](const std::string& program) {
            return std::filesystem::exists(dir / program);
        });
    if (next) {
        if (!startHandover(dir / next->program, *next))
            window.shell->message(window.shell->tr("Impossible de lancer ", "Cannot start ") +
                                  (dir / next->program).string());
        return;
    }
    window.shell->message(window.shell->tr(
        delta > 0 ? "C’est la dernière étape construite." : "C’est la première étape.",
        delta > 0 ? "This is the last step built." : "This is the first step."));
}

// In a program started by a hand-over: its first frame is on screen, the previous step's
// program may end.
void signalHandedOver() {
    if (window.handover.toParent < 0) return;
    glFinish();
    const char byte = 'R';
    if (write(window.handover.toParent, &byte, 1) != 1) std::perror("RAD_HANDOVER");
    close(window.handover.toParent);
    window.handover.toParent = -1;
}

// RAD_HANDOVER="FD X Y" (see the top of this file): the pipe to signal and the window's place.
// The variable is taken out of the environment, so that no later program reads it.
void readHandover(WindowOptions& w) {
    const char* v = std::getenv("RAD_HANDOVER");
    if (!v) return;
    int fd = -1, x = -1, y = -1;
    if (std::sscanf(v, "%d %d %d", &fd, &x, &y) == 3 && fd > 2 && fcntl(fd, F_GETFD) != -1) {
        fcntl(fd, F_SETFD, FD_CLOEXEC);
        window.handover.toParent = fd;
        w.x = x, w.y = y;
        w.keepScreen = true;
    }
    unsetenv("RAD_HANDOVER");
}

void act(ShellAction a) {
    switch (a) {
    case ShellAction::none:
        break;
    case ShellAction::quit:
        quit();
        return;
    case ShellAction::fullScreen:
        if (window.fullscreen) {
            setFullScreen(false);
            // freeglut returns to the size the window had when it went full screen, which is
            // the screen's when it opened full screen: ask for the windowed size, centred
            glutReshapeWindow(window.windowedWidth, window.windowedHeight);
            glutPositionWindow((screenWidth() - window.windowedWidth) / 2,
                               (screenHeight() - window.windowedHeight) / 2);
        } else {
            setFullScreen(true);
        }
        window.fullscreen = !window.fullscreen;
        break;
    case ShellAction::screenshot: {
        std::string name = window.shell->nextScreenshotName();
        try {
            window.shell->render(true); // the picture without the message of the last screenshot
            writePng(name, readWindowPixels(window.shell->width(), window.shell->height()));
            const std::filesystem::path where = std::filesystem::absolute(name);
            window.shell->message(window.shell->tr("Capture enregistrée : ", "Screenshot saved: ") +
                                  where.filename().string() + window.shell->tr(" dans ", " in ") +
                                  where.parent_path().string());
        } catch (const InputError& e) {
            window.shell->message(window.shell->tr("Capture impossible : ", "Screenshot failed: ") +
                                  e.what());
        }
        break;
    }
    case ShellAction::nextStep:
        switchStep(+1);
        break;
    case ShellAction::previousStep:
        switchStep(-1);
        break;
    }
    glutPostRedisplay();
}

void display() {
    if (!window.shell) return;
    if (!window.started) { // the window is up before the demo's setup: say it is computing
        if (window.handover.toParent < 0) { // (after a hand-over, the last step's frame stays)
            window.shell->renderWaiting();
            glutSwapBuffers();
        }
        window.waitingShown = true;
        return;
    }
    window.shell->render();
    glutSwapBuffers();
    signalHandedOver();
    ++window.frames;
    if (window.options.quitAfterFrames && window.frames >= window.options.quitAfterFrames) {
        act(window.shell->key('q'));
        return;
    }
    // While handing over, the last frame stays as drawn (with "computing…")
    if (!window.handover.waiting() && (window.shell->animating() || window.options.quitAfterFrames))
        glutPostRedisplay();
}

void reshape(int w, int h) {
    if (!window.fullscreen && w < screenWidth() && h < screenHeight())
        window.windowedWidth = w, window.windowedHeight = h;
    if (window.shell) window.shell->resize(w, h);
    glutPostRedisplay();
}

void keyboard(unsigned char k, int, int) {
    if (window.shell && window.started && !window.handover.waiting()) act(window.shell->key(k));
}

void special(int k, int, int) {
    int code = k == GLUT_KEY_LEFT        ? key::left
               : k == GLUT_KEY_RIGHT     ? key::right
               : k == GLUT_KEY_UP        ? key::up
               : k == GLUT_KEY_DOWN      ? key::down
               : k == GLUT_KEY_PAGE_UP   ? key::pageUp
               : k == GLUT_KEY_PAGE_DOWN ? key::pageDown
                                         : 0;
    if (window.shell && window.started && !window.handover.waiting() && code)
        act(window.shell->key(code));
}

void mouse(int button, int state, int x, int y) {
    if (!window.shell || !window.started || window.handover.waiting()) return;
    if (button == 3 || button == 4) { // the wheel, as freeglut reports it
        if (state == GLUT_DOWN) window.shell->wheel(button == 3 ? 1 : -1);
    } else {
        int b = button == GLUT_LEFT_BUTTON ? 0 : button == GLUT_RIGHT_BUTTON ? 2 : 1;
        if (state == GLUT_DOWN)
            window.shell->mouseDown(b, x, y);
        else
            window.shell->mouseUp(b, x, y);
    }
    glutPostRedisplay();
}

void motion(int x, int y) {
    if (!window.shell || !window.started) return;
    window.shell->mouseMove(x, y);
    glutPostRedisplay();
}

// Opens the step's window (with the hand-over's place and look when one started this program)
// and registers the callbacks.
void openDemoWindow(char** argv, const std::string& program) {
    WindowOptions w;
    const CourseStep* step = window.shell->courseStep();
    w.title = step ? std::to_string(step->number) + ". " + step->titleFr + " — " + step->titleEn
                   : program;
    w.width = window.options.width;
    w.height = window.options.height;
    w.program = program;
    w.offscreenTwin = program + "-offscreen";
    w.fullscreen = window.options.fullscreen;
    readHandover(w);
    int glutArgc = 1;
    openWindow(glutArgc, argv, w);
    // The windowed size fits the screen (a full screen's size passed on is not a window's)
    window.windowedWidth = std::min(window.options.width, screenWidth() * 9 / 10);
    window.windowedHeight = std::min(window.options.height, screenHeight() * 9 / 10);
    window.fullscreen = window.options.fullscreen;
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutKeyboardFunc(keyboard);
    glutSpecialFunc(special);
    glutMouseFunc(mouse);
    glutMotionFunc(motion);
}

// The demo's setup and the --keys replay; false when a scripted quit ended the program.
bool startDemo() {
    // A first frame at once, before the demo's setup (which may take seconds): the title and
    // "computing" (after a hand-over, the previous step's last frame stays instead); up to a
    // second for the window manager to show the window
    window.shell->prepare(glutGet(GLUT_WINDOW_WIDTH), glutGet(GLUT_WINDOW_HEIGHT));
    for (int k = 0; k < 100 && !window.waitingShown; ++k) {
        glutPostRedisplay();
        glutMainLoopEvent();
        if (!window.waitingShown) usleep(10000);
    }
    window.shell->start(glutGet(GLUT_WINDOW_WIDTH), glutGet(GLUT_WINDOW_HEIGHT));
    window.started = true;
    for (ShellAction a : window.shell->replay(window.options.keys)) {
        if (a == ShellAction::quit) return false;
        // A scripted n / p hands over as the keys would (the hand-over's test)
        if (a == ShellAction::nextStep || a == ShellAction::previousStep) act(a);
    }
    return true;
}

} // namespace

int runDemo(int argc, char** argv, DemoFactory make) {
    std::string program = programName(argc > 0 ? argv[0] : nullptr);
    installOutOfMemoryHandler(program);
    try {
        window.options = parseShellOptions(argc, argv, false);
    } catch (const InputError& e) {
        std::fprintf(stderr, "%s: %s\n%s\n", program.c_str(), e.what(),
                     shellUsage(program, false).c_str());
        return 2;
    }
    if (window.options.help) {
        std::printf("%s\n", shellUsage(program, false).c_str());
        // Where the step lives in the library
        if (const std::string code = make()->code(); !code.empty())
            std::printf("code: %s\n", code.c_str());
        return 0;
    }
    // Bad --keys: 2; the rest as every runner ends (shell/common/failure.h)
    return runReportingFailures(program, 2, [&] {
        window.shell = std::make_unique<Shell>(make(), program, window.options.language, false);
        openDemoWindow(argv, program);
        if (startDemo()) {
            glutPostRedisplay();
            glutMainLoop();
        }
        window.shell.reset();
        return 0;
    });
}

} // namespace rad
