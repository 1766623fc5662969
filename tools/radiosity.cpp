// radiosity: the suite's batch command line.
//   radiosity info SCENE | info --list      what a scene holds
//   radiosity solve SCENE [options]          mesh, form factors, solve, image/HDR/PLY/stats
//   radiosity formfactors SCENE [--method hemicube|analytic|montecarlo] ...  the matrix F[i][j]
//   radiosity --list-devices                 what the headless provider can draw on
//   radiosity pathtrace SCENE --hdr ref.pfm   a path-traced reference image
//   radiosity compare SCENE a.pfm ref.pfm     per-surface error and RMSE against a reference
//   radiosity render SCENE [options]         two-pass: radiosity, then ray tracing (step 13)
// Errors (docs/DESIGN.md, "Errors"): one line naming what is wrong, non-zero exit:
//   1  bad input: a scene file, an option's value outside what it allows (--hemicube 3), an
//      output path, or output lost on a full or closed standard output (rad::InputError);
//   2  a command line that does not parse: an unknown option (--hemicub 3), a missing argument
//      or value, a repeated option, with the usage line (CLI11's ParseError);
//   3  no GL context (rad::GlContextError);
//   4  out of memory, wherever it happens (std::bad_alloc, std::length_error);
//   70 an internal error: any other exception is a bug of the program, reported as one
//      (EX_SOFTWARE of sysexits.h); a broken invariant (RAD_CHECK) aborts.
// A solve stopped by --max-iterations exits 0 with a warning on stderr (even with --quiet).
#include "commands.h"

#include "core/base/error.h"
#include "core/io/output_set.h"
#include "core/io/utf8.h"
#include "gl/context_check.h"
#include "shell/common/headless.h"

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <iostream>
#include <new>
#include <stdexcept>

namespace {

constexpr int internalError = 70; // EX_SOFTWARE: a bug of the program, not of its input

// Out of memory where no handler can catch it (a destructor, a noexcept function): the same
// line and exit status as everywhere else.
[[noreturn]] void onTerminate() {
    const std::exception_ptr e = std::current_exception();
    if (e) {
        try {
            std::rethrow_exception(e);
        } catch (const std::bad_alloc&) {
            std::fputs("radiosity: out of memory\n", stderr);
            std::_Exit(4);
        } catch (const std::length_error&) {
            std::fputs("radiosity: out of memory\n", stderr);
            std::_Exit(4);
        } catch (const std::exception& x) {
            std::fprintf(stderr,
                         "radiosity: internal error (a bug of the program, not of its input): "
                         "%s\n",
                         rad::messageLine(x.what()).c_str());
            std::_Exit(internalError);
        } catch (...) {
        }
    }
    std::abort();
}

// A command line that does not parse: the cause, the usage of the subcommand whose options were
// wrong, and where the options are described. Exit status 2.
int reportParseError(CLI::App& app, const CLI::ParseError& e, int argc, char** argv) {
    // Name the subcommand whose options were wrong, and show how it is used.
    CLI::App* at = &app;
    for (auto* sub : app.get_subcommands()) at = sub;
    // A first word that names no subcommand is the cause, not the subcommand missing.
    std::string known;
    bool named = false;
    for (auto* sub : app.get_subcommands({})) {
        known += (known.empty() ? "" : ", ") + sub->get_name();
        named = named || (argc > 1 && sub->get_name() == argv[1]);
    }
    std::string cause = rad::messageLine(e.what());
    if (at == &app && argc > 1 && argv[1][0] != '-' && !named)
        cause = "unknown subcommand '" + rad::messageLine(argv[1]) +
                "' (the subcommands: " + known + ")";
    std::string usage = at->help();
    if (auto u = usage.find("Usage:"); u != std::string::npos)
        usage = usage.substr(u + 7, usage.find('\n', u) - u - 7);
    std::string name = at->get_parent() ? "radiosity " + at->get_name() : "radiosity";
    std::cerr << "radiosity: " << cause << "\n"
              << "usage: " << (at->get_parent() ? "radiosity " : "") << usage << "\n"
              << "Run '" << name << " --help' for the options.\n";
    return 2;
}

int run(int argc, char** argv) {
    CLI::App app{"radiosity: batch radiosity for diffuse scenes (see README.md)", "radiosity"};
    app.require_subcommand(1);
    // Lists and stops before any subcommand runs, as --help does
    app.add_flag_callback(
           "--list-devices",
           [] {
               std::cout << rad::headlessDevices();
               throw CLI::Success();
           },
           "List the devices the headless GL provider can draw on (EGL: pick one with "
           "RAD_EGL_DEVICE=N) and exit")
        ->trigger_on_parse();
    rad::addInfoCommand(app);
    rad::addSolveCommand(app);
    rad::addFormFactorsCommand(app);
    rad::addPathTraceCommand(app);
    rad::addCompareCommand(app);
    rad::addRenderCommand(app);
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::Success&) { // --list-devices has printed
        return 0;
    } catch (const CLI::ParseError& e) {
        return reportParseError(app, e, argc, argv);
    } catch (const rad::InputError& e) {
        std::cerr << "radiosity: " << rad::messageLine(e.what()) << "\n";
        return 1;
    } catch (const rad::GlContextError& e) {
        std::cerr << "radiosity: " << rad::messageLine(e.what()) << "\n";
        return 3;
    } catch (const std::bad_alloc&) {
        std::cerr << "radiosity: out of memory\n";
        return 4;
    } catch (const std::length_error&) { // a size beyond what a container can hold
        std::cerr << "radiosity: out of memory\n";
        return 4;
    } catch (const std::exception& e) { // Embree's runtime_error, invalid_argument, out_of_range
        std::cerr << "radiosity: internal error (a bug of the program, not of its input): "
                  << rad::messageLine(e.what()) << "\n";
        return internalError;
    }
    return 0;
}

} // namespace

int main(int argc, char** argv) {
    std::set_terminate(onTerminate);
    int status = run(argc, argv);
    // What was printed reached standard output, or the run failed
    try {
        rad::finishStandardOutput();
    } catch (const rad::InputError& e) {
        std::cerr << "radiosity: " << rad::messageLine(e.what()) << "\n";
        if (status == 0) status = 1;
    }
    return status;
}
