#include "shell/common/failure.h"

#include "core/base/error.h"
#include "gl/context_check.h"

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <new>
#include <stdexcept>

namespace rad {

namespace {

std::string& terminateName() {
    static std::string name = "demo"; // for the terminate handler's line
    return name;
}

[[noreturn]] void onTerminate() {
    if (const std::exception_ptr e = std::current_exception()) {
        try {
            std::rethrow_exception(e);
        } catch (const std::bad_alloc&) {
            std::fprintf(stderr, "%s: out of memory\n", terminateName().c_str());
            std::_Exit(4);
        } catch (const std::length_error&) {
            std::fprintf(stderr, "%s: out of memory\n", terminateName().c_str());
            std::_Exit(4);
        } catch (...) {
        }
    }
    std::abort();
}

} // namespace

void installOutOfMemoryHandler(const std::string& shown) {
    terminateName() = shown;
    std::set_terminate(onTerminate);
}

int runReportingFailures(const std::string& shown, int inputStatus,
                         const std::function<int()>& body) {
    const auto fail = [&](const char* what, int status) {
        std::fprintf(stderr, "%s: %s\n", shown.c_str(), what);
        return status;
    };
    try {
        return body();
    } catch (const GlContextError& e) {
        return fail(e.what(), 3);
    } catch (const std::bad_alloc&) {
        return fail("out of memory", 4);
    } catch (const std::length_error&) { // a size beyond what a container holds (a logic_error)
        return fail("out of memory", 4);
    } catch (const std::logic_error& e) {
        return fail(e.what(), 4);
    } catch (const InputError& e) {
        return fail(e.what(), inputStatus);
    }
}

} // namespace rad
