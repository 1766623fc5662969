#include "core/io/input_files.h"

#include <mutex>
#include <sys/stat.h>
#include <vector>

namespace rad {

namespace {

struct InputFile {
    unsigned long long device, inode;
    std::string description;
};

struct Inputs {
    std::mutex mutex;
    std::vector<InputFile> files;
    bool programNoted = false;
};

Inputs& inputs() {
    static Inputs registry;
    return registry;
}

void add(Inputs& r, const std::string& path, const std::string& description) {
    struct stat st {};
    if (stat(path.c_str(), &st) != 0) return;
    r.files.push_back({st.st_dev, st.st_ino, description});
}

} // namespace

void noteInputFile(const std::string& path, const std::string& what) {
    Inputs& r = inputs();
    const std::lock_guard<std::mutex> lock(r.mutex);
    add(r, path, "the " + what + " " + path);
}

std::optional<std::string> inputFileWithIdentity(unsigned long long device,
                                                 unsigned long long inode) {
    Inputs& r = inputs();
    const std::lock_guard<std::mutex> lock(r.mutex);
    if (!r.programNoted) { // the running program, where the system names it
        r.programNoted = true;
        add(r, "/proc/self/exe", "this program's own executable");
    }
    for (const InputFile& f : r.files)
        if (f.device == device && f.inode == inode) return f.description;
    return std::nullopt;
}

} // namespace rad
