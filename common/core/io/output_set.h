// The files a run writes, as one set: every path is checked when it is added (before the work),
// each file is staged in a temporary file beside its target, and commit() renames them all
// together, so a run leaves all its outputs or none of them.
//
// What a path may name (docs/RELIABILITY.md, "Outputs"):
//   a new file in an existing folder, or a regular file that is writable by its mode
//                       -> staged, then renamed over the target (old content intact until then)
//   a symbolic link     -> the file it points to is the target; the link stays
//   "-", /dev/stdout, a character device (/dev/null), a FIFO with a reader
//                       -> written through, after every file is staged, before the renames
//   a directory, a block device, a socket, a read-only file, a FIFO nobody reads -> refused
//   the same file as another output of the set (whatever the spelling)            -> refused
//   a file this run reads (the scene, its materials, an image, the program itself) -> refused
// SIGINT, SIGTERM, SIGHUP and SIGPIPE remove the staged temporary files before the program dies.
// Commits into the same folder hold its lock, so concurrent runs leave one run's set whole.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace rad {

class OutputSet {
  public:
    OutputSet() = default;
    OutputSet(const OutputSet&) = delete;
    OutputSet& operator=(const OutputSet&) = delete;
    ~OutputSet(); // removes what is staged and not committed

    // Checks path now and returns its slot; throws InputError "OPTION PATH: why" (the errno's
    // text where a system call refused).
    size_t add(const std::string& option, const std::string& path);
    // Writes the content of a slot to its temporary file (a stream's content waits for commit).
    void stage(size_t slot, std::string bytes);
    // Writes the streams, then renames every staged file over its target; on any failure
    // removes the staged files and throws InputError.
    void commit();

    // The path given for a slot, as typed.
    const std::string& path(size_t slot) const { return outputs_[slot].path; }

  private:
    enum class Kind { file, stream };
    struct Output {
        std::string option, path; // as typed
        std::string who;          // "OPTION PATH", for the messages
        Kind kind = Kind::file;
        std::string target;  // file: the path renamed onto (symbolic links followed)
        std::string folder;  // file: the target's folder, where the temporary file goes
        std::string temp;    // file: the staged temporary file ("" until staged)
        unsigned mode = 0;   // file: the permissions of the file replaced (0: a new file)
        bool staged = false; // stage() was called
        std::string bytes;   // stream: the content to write at commit
        int streamFd = -1;   // stream: 1 for standard output, else -1 (opened at commit)
        unsigned long long device = 0, inode = 0; // the file's identity, for duplicates
        std::string newName; // a new file: its name in the folder (with device, inode)
    };
    // Throws InputError when o names a file this run reads (core/io/input_files.h).
    static void refuseAnInput(const Output& o);
    void discard();
    std::vector<Output> outputs_;
    bool committed_ = false;
};

// Writes bytes to path as a set of one (see OutputSet).
void writeFileAtomically(const std::string& path, const std::string& bytes);

// Flushes standard output; throws InputError with the errno's text if anything written to it
// was lost (a full disk, /dev/full, a closed stream).
void finishStandardOutput();

} // namespace rad
