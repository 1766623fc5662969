// Invariants of the program, checked in every build (Release included). RAD_CHECK(cond, msg)
// prints file:line, the condition and the message to stderr and aborts: a broken invariant is a
// bug of the program, never of its input. Errors in the user's input throw InputError
// (core/base/error.h) instead, so that the command line can name them and exit 2.
#pragma once

namespace rad {

// Prints "file:line: check failed: condition (message)" to stderr and aborts.
[[noreturn]] void checkFailed(const char* file, int line, const char* condition,
                              const char* message);

} // namespace rad

#define RAD_CHECK(cond, msg)                                                                       \
    (__builtin_expect(static_cast<bool>(cond), 1)                                                  \
         ? void(0)                                                                                 \
         : ::rad::checkFailed(__FILE__, __LINE__, #cond, msg))
