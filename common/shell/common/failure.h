// How a runner ends on a failure: one policy for the window and the offscreen twin. Each kind of
// exception has its exit status and one line on stderr, "PROGRAM: what":
//   InputError                          `inputStatus` (the runner says which: 2 for a window's
//                                       bad --keys, 1 for an offscreen output not written)
//   GlContextError                      3 (no usable GL context)
//   std::bad_alloc, std::length_error   4, "out of memory" (a size beyond what a container holds)
//   any other std::logic_error          4 (a programming error: a demo declaring a shell's key)
// Out of memory where no handler catches it (a worker thread, a destructor) ends the same way
// through the terminate handler.
#pragma once

#include <functional>
#include <string>

namespace rad {

// Installs the terminate handler that ends an uncaught out-of-memory with "SHOWN: out of memory"
// and status 4 (anything else uncaught: abort, as without it). `shown`: the program as its lines
// name it ("07_full_solve" or "07_full_solve-offscreen").
void installOutOfMemoryHandler(const std::string& shown);

// Runs `body` and returns its status, or the status of the exception it threw (above), after
// printing its line.
int runReportingFailures(const std::string& shown, int inputStatus,
                         const std::function<int()>& body);

} // namespace rad
