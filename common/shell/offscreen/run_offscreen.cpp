// The offscreen runner: NN_name-offscreen --out FILE.png [--size WxH] [--keys "KEYS"]
// [--lang fr|en] [--layout FILE] [--values FILE] [--live] replays the keys through the shell's
// handler, draws one frame, writes it; with --live, as a window runs: frames after each key while
// the work goes on. --check-keys prints Shell::checkKeys. Exit status: 0 written, 1 a file could
// not be written, 2 bad options or keys, 3 no GL context, 4 out of memory (also where no handler
// catches it) or a demo that declares a shell's key.
#include "core/base/error.h"
#include "core/io/image.h"
#include "core/io/output_set.h"
#include "shell/common/failure.h"
#include "shell/common/headless.h"
#include "shell/common/options.h"
#include "shell/common/shell.h"

#include <cstdio>
#include <functional>

namespace rad {

namespace {

// The frame of the replayed keys, written with its reports; its own key errors exit 2 here, and
// the rest throw to runDemo's handlers.
int drawDemo(const ShellOptions& options, const std::string& program, DemoFactory make) {
    // The output checked before the work
    if (options.checkKeys) {
        const auto context = makeHeadlessContext(options.width, options.height);
        Shell shell(make(), program, options.language, true);
        shell.start(options.width, options.height);
        std::printf("%s", shell.checkKeys().c_str());
        return 0;
    }
    OutputSet out;
    const size_t png = out.add("--out", options.out);
    const size_t layout = options.layout.empty() ? 0 : out.add("--layout", options.layout);
    const size_t values = options.values.empty() ? 0 : out.add("--values", options.values);
    const auto context = makeHeadlessContext(options.width, options.height);
    Shell shell(make(), program, options.language, !options.live);
    shell.start(options.width, options.height);
    // Live: frames while the work goes on, as the window's display loop draws them
    const auto frames = [&] {
        const double until = shell.now() + 120;
        do shell.render();
        while (shell.working() && shell.now() < until);
    };
    try {
        if (options.live) frames();
        for (ShellAction a : shell.replay(options.keys, options.live ? std::function<void()>(frames)
                                                                     : std::function<void()>()))
            if (a == ShellAction::nextStep || a == ShellAction::previousStep)
                std::fprintf(stderr,
                             "%s-offscreen: n / p start another program; ignored offscreen\n",
                             program.c_str());
            else if (a == ShellAction::screenshot || a == ShellAction::fullScreen)
                std::fprintf(stderr,
                             "%s-offscreen: s and f act on a window; ignored offscreen (the "
                             "image is --out)\n",
                             program.c_str());
    } catch (const InputError& e) {
        std::fprintf(stderr, "%s-offscreen: %s\n", program.c_str(), e.what());
        return 2;
    }
    // Two frames, as a window shows after its first refresh: what the overlay says about the
    // frame drawn (step 11's triangles drawn, its level of detail) comes from the frame before.
    shell.render();
    shell.render();
    glFinish();
    checkGlError("offscreen frame");
    out.stage(png, pngBytes(context->readPixels()));
    if (!options.layout.empty()) {
        out.stage(layout, shell.layoutReport() + shell.glyphReport());
    }
    if (!options.values.empty()) {
        std::string text;
        for (const auto& [name, value] : shell.values()) {
            char number[32];
            std::snprintf(number, sizeof number, "%.17g", value);
            text += name + " " + number + "\n";
        }
        out.stage(values, text);
    }
    out.commit();
    return 0;
}

} // namespace

int runDemo(int argc, char** argv, DemoFactory make) {
    std::string program = programName(argc > 0 ? argv[0] : nullptr);
    installOutOfMemoryHandler(program + "-offscreen");
    ShellOptions options;
    try {
        options = parseShellOptions(argc, argv, true);
    } catch (const InputError& e) {
        std::fprintf(stderr, "%s-offscreen: %s\n%s\n", program.c_str(), e.what(),
                     shellUsage(program, true).c_str());
        return 2;
    }
    if (options.help) {
        std::printf("%s\n", shellUsage(program, true).c_str());
        // Where the step lives in the library
        if (const std::string code = make()->code(); !code.empty())
            std::printf("code: %s\n", code.c_str());
        return 0;
    }
    // An output that cannot be written: 1 (shell/common/failure.h)
    return runReportingFailures(program + "-offscreen", 1,
                                [&] { return drawDemo(options, program, make); });
}

} // namespace rad
