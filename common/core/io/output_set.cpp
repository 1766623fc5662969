#include "core/io/output_set.h"

#include "core/base/check.h"
#include "core/base/error.h"
#include "core/io/input_files.h"

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <climits>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <iostream>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

namespace rad {

namespace {

std::string errnoText(int e) {
    return std::strerror(e);
}

// Staged temporary files, removed by the signal handler: fixed storage, no allocation there.
constexpr int maxTemps = 64;
struct TempEntry {
    volatile std::sig_atomic_t used = 0;
    char path[PATH_MAX] = {};
};
TempEntry temps[maxTemps];
// Every signal whose default action ends the process and that a user or a limit sends: the
// terminal's (INT, QUIT, HUP), kill's (TERM, USR1, USR2), timers' (ALRM, VTALRM, PROF), a
// closed pipe (PIPE) and the resource limits (XCPU under ulimit -t, XFSZ under ulimit -f).
// Faults (SEGV, BUS, ABRT) are bugs: the program's state cannot be trusted there.
constexpr int cleanedSignals[] = {SIGINT,  SIGTERM, SIGHUP,    SIGPIPE, SIGQUIT, SIGUSR1,
                                  SIGUSR2, SIGALRM, SIGVTALRM, SIGPROF, SIGXCPU, SIGXFSZ};

extern "C" void removeTempsAndDie(int sig) {
    for (TempEntry& t : temps)
        if (t.used) unlink(t.path);
    // SA_RESETHAND restored the default action: raised again, it ends the program on return
    raise(sig);
}

// Installed once, on the first staged file; a signal the caller ignores stays ignored.
void installSignalCleanup() {
    static bool installed = false;
    if (installed) return;
    installed = true;
    for (int sig : cleanedSignals) {
        struct sigaction old {};
        if (sigaction(sig, nullptr, &old) != 0 || old.sa_handler != SIG_DFL) continue;
        struct sigaction sa {};
        sa.sa_handler = removeTempsAndDie;
        sigemptyset(&sa.sa_mask);
        sa.sa_flags = SA_RESETHAND;
        sigaction(sig, &sa, nullptr);
    }
}

int registerTemp(const std::string& path) {
    installSignalCleanup();
    if (path.size() >= PATH_MAX) return -1;
    for (int k = 0; k < maxTemps; ++k)
        if (!temps[k].used) {
            std::memcpy(temps[k].path, path.c_str(), path.size() + 1);
            std::atomic_signal_fence(std::memory_order_seq_cst);
            temps[k].used = 1;
            return k;
        }
    return -1;
}

void unregisterTemp(const std::string& path) {
    for (TempEntry& t : temps)
        if (t.used && path == t.path) t.used = 0;
}

void removeTemp(std::string& path) {
    if (path.empty()) return;
    unlink(path.c_str());
    unregisterTemp(path);
    path.clear();
}

// The folder part and the name part of a path ("a" -> ".", "a"; "/a" -> "/", "a").
std::pair<std::string, std::string> splitPath(const std::string& path) {
    const size_t slash = path.rfind('/');
    if (slash == std::string::npos) return {".", path};
    return {slash == 0 ? "/" : path.substr(0, slash), path.substr(slash + 1)};
}

// Whether a folder lies in /proc, where a link (/proc/self/fd/1) names an open file, not a path.
bool inProc(const std::string& folder) {
    char real[PATH_MAX];
    if (!realpath(folder.c_str(), real)) return false;
    return std::strncmp(real, "/proc/", 6) == 0 || std::strcmp(real, "/proc") == 0;
}

// Follows the symbolic links of the last part of the path: the file they end at is the target.
// Sets throughProc when a link is one of /proc's open-file links (/dev/stdout, /dev/fd/N).
std::string followLinks(const std::string& path, bool& throughProc, std::string& why) {
    std::string p = path;
    for (int hop = 0; hop < 40; ++hop) {
        struct stat st {};
        if (lstat(p.c_str(), &st) != 0 || !S_ISLNK(st.st_mode)) return p;
        const std::string folder = splitPath(p).first;
        if (inProc(folder)) {
            throughProc = true;
            return p;
        }
        char buf[PATH_MAX];
        const ssize_t n = readlink(p.c_str(), buf, sizeof buf - 1);
        if (n < 0) {
            why = "cannot read the link: " + errnoText(errno);
            return p;
        }
        const std::string link(buf, size_t(n));
        p = link.front() == '/' ? link : folder + "/" + link;
    }
    why = errnoText(ELOOP);
    return p;
}

// A short unique name beside the target: ".NAME.tmpPID-K", or ".radiosity.tmpPID-K" where the
// name is too long for the folder's limit.
std::string tempName(const std::string& folder, const std::string& name) {
    static std::atomic<unsigned> counter{0};
    const std::string suffix =
        ".tmp" + std::to_string(getpid()) + "-" + std::to_string(counter.fetch_add(1));
    long limit = pathconf(folder.c_str(), _PC_NAME_MAX);
    if (limit <= 0) limit = NAME_MAX;
    std::string temp = "." + name + suffix;
    if (temp.size() > size_t(limit)) temp = ".radiosity" + suffix;
    return folder + "/" + temp;
}

void writeAll(int fd, const std::string& bytes, const std::string& what) {
    size_t done = 0;
    while (done < bytes.size()) {
        const ssize_t n = write(fd, bytes.data() + done, bytes.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) throw InputError(what + ": write failed: " + errnoText(n < 0 ? errno : EIO));
        done += size_t(n);
    }
}

// Holds the lock of each folder written into, taken in one order (no deadlock), until the end.
class FolderLocks {
  public:
    explicit FolderLocks(std::vector<std::string> folders) {
        std::vector<std::pair<std::pair<dev_t, ino_t>, int>> found;
        for (const std::string& f : folders) {
            const int fd = open(f.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
            struct stat st {};
            if (fd < 0) continue; // best effort: the renames still happen
            if (fstat(fd, &st) != 0) {
                close(fd);
                continue;
            }
            found.push_back({{st.st_dev, st.st_ino}, fd});
        }
        std::sort(found.begin(), found.end());
        for (auto& [id, fd] : found) {
            if (!fds_.empty() && id == last_) {
                close(fd); // the same folder spelt twice
                continue;
            }
            while (flock(fd, LOCK_EX) != 0 && errno == EINTR) {
            }
            fds_.push_back(fd);
            last_ = id;
        }
    }
    FolderLocks(const FolderLocks&) = delete;
    FolderLocks& operator=(const FolderLocks&) = delete;
    ~FolderLocks() {
        for (int fd : fds_) close(fd); // closing releases the lock
    }

  private:
    std::vector<int> fds_;
    std::pair<dev_t, ino_t> last_{};
};

} // namespace

OutputSet::~OutputSet() {
    discard();
}

void OutputSet::discard() {
    for (Output& o : outputs_) removeTemp(o.temp);
}

size_t OutputSet::add(const std::string& option, const std::string& path) {
    const std::string who = option.empty() ? path : option + " " + (path.empty() ? "''" : path);
    auto refuse = [&](const std::string& why) { throw InputError(who + ": " + why); };
    Output o;
    o.option = option;
    o.path = path;
    o.who = who;
    struct stat st {};
    if (path.empty()) refuse("an empty file name");
    if (path == "-") {
        // Standard output, written through
        o.kind = Kind::stream;
        o.streamFd = STDOUT_FILENO;
        if (fstat(STDOUT_FILENO, &st) != 0) refuse("standard output: " + errnoText(errno));
        o.device = st.st_dev, o.inode = st.st_ino;
    } else {
        bool throughProc = false;
        std::string why;
        o.target = followLinks(path, throughProc, why);
        if (!why.empty()) refuse(why);
        const auto [folder, name] = splitPath(o.target);
        if (stat(o.target.c_str(), &st) != 0) {
            if (errno != ENOENT || throughProc) refuse(errnoText(errno));
            // A new file: its folder must exist and be writable
            if (name.empty() || name == "." || name == "..") refuse("names a folder, not a file");
            // /dev/stdout, /dev/fd/N: /proc's entry of a descriptor that is not open
            if (inProc(folder))
                refuse("names file descriptor " + name +
                       ", which is not open (a closed standard output, or /dev/fd/N never opened)");
            struct stat fs {};
            if (stat(folder.c_str(), &fs) != 0) {
                if (errno == ENOENT) refuse("folder '" + folder + "' does not exist");
                refuse("folder '" + folder + "': " + errnoText(errno));
            }
            if (!S_ISDIR(fs.st_mode)) refuse("'" + folder + "' is not a folder");
            long limit = pathconf(folder.c_str(), _PC_NAME_MAX);
            if (limit > 0 && name.size() > size_t(limit)) refuse(errnoText(ENAMETOOLONG));
            o.device = fs.st_dev, o.inode = fs.st_ino;
            o.newName = name;
        } else if (S_ISREG(st.st_mode) && !throughProc) {
            // An existing file: replaced only where its mode lets it be written
            if ((st.st_mode & 0222) == 0) {
                char mode[8];
                std::snprintf(mode, sizeof mode, "%04o", unsigned(st.st_mode & 07777));
                refuse(std::string("the file is read-only (mode ") + mode + "): not replaced");
            }
            if (access(o.target.c_str(), W_OK) != 0)
                refuse("the file is not writable: " + errnoText(errno));
            o.mode = unsigned(st.st_mode & 07777);
            o.device = st.st_dev, o.inode = st.st_ino;
        } else if (S_ISDIR(st.st_mode)) {
            refuse("is a directory, not a file");
        } else if (S_ISCHR(st.st_mode) || S_ISFIFO(st.st_mode) || S_ISREG(st.st_mode)) {
            // A device, a FIFO or an open file of /proc: written through at commit
            if (access(path.c_str(), W_OK) != 0) refuse("not writable: " + errnoText(errno));
            o.kind = Kind::stream;
            o.device = st.st_dev, o.inode = st.st_ino;
        } else {
            refuse(S_ISBLK(st.st_mode) ? "is a block device: not written"
                                       : "is a socket: not written");
        }
        if (o.kind == Kind::file) {
            o.folder = folder;
            if (access(folder.c_str(), W_OK | X_OK) != 0)
                refuse("cannot write in folder '" + folder + "': " + errnoText(errno));
        }
    }
    refuseAnInput(o);
    // The same file twice, however spelt: only the last would be kept
    for (const Output& other : outputs_)
        if (other.device == o.device && other.inode == o.inode && other.newName == o.newName)
            refuse("the same file as " + (other.option.empty() ? other.path : other.option) + " " +
                   other.path);
    outputs_.push_back(std::move(o));
    return outputs_.size() - 1;
}

void OutputSet::stage(size_t slot, std::string bytes) {
    RAD_CHECK(slot < outputs_.size() && !committed_, "stage: a slot of this set, before commit");
    Output& o = outputs_[slot];
    RAD_CHECK(!o.staged, "stage: each slot once");
    o.staged = true;
    if (o.kind == Kind::stream) {
        o.bytes = std::move(bytes);
        return;
    }
    o.temp = tempName(o.folder, splitPath(o.target).second);
    registerTemp(o.temp);
    unlink(o.temp.c_str()); // a stale one, left by a killed process of the same id
    const int fd = open(o.temp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd < 0) {
        const int e = errno;
        unregisterTemp(o.temp);
        o.temp.clear();
        throw InputError(o.who + ": cannot write in folder '" + o.folder + "': " + errnoText(e));
    }
    try {
        writeAll(fd, bytes, o.who);
        if (o.mode != 0 && fchmod(fd, mode_t(o.mode)) != 0)
            throw InputError(o.who + ": cannot keep the file's mode: " + errnoText(errno));
        if (fsync(fd) != 0) throw InputError(o.who + ": write failed: " + errnoText(errno));
    } catch (...) {
        close(fd);
        removeTemp(o.temp);
        throw;
    }
    if (close(fd) != 0) {
        const int e = errno;
        removeTemp(o.temp);
        throw InputError(o.who + ": write failed: " + errnoText(e));
    }
}

void OutputSet::refuseAnInput(const Output& o) {
    if (!o.newName.empty()) return; // a new file is no input
    if (const auto input = inputFileWithIdentity(o.device, o.inode))
        throw InputError(o.who + ": is " + *input + ", an input of this run: not replaced");
}

void OutputSet::commit() {
    RAD_CHECK(!committed_, "commit: once");
    for (const Output& o : outputs_) RAD_CHECK(o.staged, "commit: every slot staged");
    try {
        // An input read after the outputs were added (a library the scene names) is still kept
        for (const Output& o : outputs_) refuseAnInput(o);
        // The streams, once every file is staged: a failure here still leaves no file
        std::fflush(stdout);
        for (Output& o : outputs_) {
            if (o.kind != Kind::stream) continue;
            int fd = o.streamFd;
            if (fd < 0) {
                fd = open(o.path.c_str(), O_WRONLY | O_APPEND | O_NONBLOCK | O_CLOEXEC);
                if (fd < 0 && errno == ENXIO)
                    throw InputError(o.who + ": no process reads this FIFO");
                if (fd < 0) throw InputError(o.who + ": cannot open: " + errnoText(errno));
                fcntl(fd, F_SETFL, fcntl(fd, F_GETFL) & ~O_NONBLOCK);
            }
            try {
                writeAll(fd, o.bytes, o.who);
            } catch (...) {
                if (fd != o.streamFd) close(fd);
                throw;
            }
            if (fd != o.streamFd && close(fd) != 0)
                throw InputError(o.who + ": write failed: " + errnoText(errno));
            o.bytes.clear();
        }
        // The renames, under the folders' locks: concurrent runs leave one run's set
        std::vector<std::string> folders;
        for (const Output& o : outputs_)
            if (o.kind == Kind::file) folders.push_back(o.folder);
        const FolderLocks locks(folders);
        for (Output& o : outputs_) {
            if (o.kind != Kind::file) continue;
            if (rename(o.temp.c_str(), o.target.c_str()) != 0)
                throw InputError(o.who + ": cannot replace the file: " + errnoText(errno));
            unregisterTemp(o.temp);
            o.temp.clear();
        }
    } catch (...) {
        discard();
        throw;
    }
    committed_ = true;
}

void writeFileAtomically(const std::string& path, const std::string& bytes) {
    OutputSet one;
    const size_t slot = one.add("", path);
    one.stage(slot, bytes);
    one.commit();
}

void finishStandardOutput() {
    // An earlier failed write leaves only the stream's error flag (its errno is gone)
    const bool earlier = std::ferror(stdout) || !std::cout;
    errno = 0;
    const bool failed = std::fflush(stdout) != 0; // before std::cout, which shares the buffer
    const int e = errno;
    std::cout.flush();
    if (!earlier && failed && e != 0)
        throw InputError("standard output: write failed: " + errnoText(e));
    if (earlier || failed || std::ferror(stdout) || !std::cout)
        throw InputError("standard output: a write failed, part of the output was lost");
}

} // namespace rad
