// Seconds of the wall clock since a start: the phase times of a solve, the progress line.
#pragma once

#include <chrono>

namespace rad {

class Stopwatch {
  public:
    double seconds() const { // since it was made (or last assigned a new one)
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    }

  private:
    std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

} // namespace rad
