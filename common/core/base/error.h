// Errors the user can fix (bad scene, bad option, missing file). Invariants of the program use
// RAD_CHECK (core/base/check.h) instead, which aborts in every build.
#pragma once

#include <stdexcept>
#include <string>

namespace rad {

// An error in the user's input. what() is the whole message, ready to print:
// it names the file (and line) or the option at fault.
class InputError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

// Builds "file:line: message" (line 0 means the whole file).
std::string located(const std::string& file, int line, const std::string& message);

} // namespace rad
