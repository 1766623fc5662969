// Runs a program as a user would, capturing its exit status, stdout and stderr (for CLI tests).
#pragma once

#include <array>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

namespace radtest {

struct CommandResult {
    int status = -1; // the exit status, or 128 + signal
    std::string out, err;
};

inline std::string binary(const std::string& name) {
    return std::string(RAD_BIN_DIR) + "/" + name;
}

inline std::string slurp(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream os;
    os << in.rdbuf();
    return os.str();
}

// `command` is a shell command line; stdin is /dev/null.
inline CommandResult runCommand(const std::string& command) {
    static int counter = 0;
    std::string errPath = std::string(RAD_TEST_OUT) + "/stderr-" + std::to_string(getpid()) + "-" +
                          std::to_string(counter++) + ".txt";
    CommandResult r;
    FILE* p = popen((command + " </dev/null 2>" + errPath).c_str(), "r");
    if (!p) return r;
    std::array<char, 4096> buf;
    size_t n;
    while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) r.out.append(buf.data(), n);
    int st = pclose(p);
    r.status = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
    r.err = slurp(errPath);
    std::remove(errPath.c_str());
    return r;
}

// Writes text to a file under the test output folder and returns its path.
inline std::string writeTestFile(const std::string& name, const std::string& text) {
    std::string path = std::string(RAD_TEST_OUT) + "/" + name;
    std::ofstream(path, std::ios::binary) << text;
    return path;
}

} // namespace radtest
