// Reliability, run as a user would: the same command gives the same bytes; bad scene files and
// unwritable outputs get one clear message and a non-zero exit from every program, and leave no
// file (whole or partial) behind.
#include "support/run_command.h"

#include <gtest/gtest.h>

#include <csignal>
#include <fcntl.h>
#include <filesystem>
#include <regex>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <sys/wait.h>
#include <unistd.h>

using namespace radtest;
namespace fs = std::filesystem;

namespace {
const std::string exe = binary("radiosity");

std::string outDir(const std::string& name) {
    fs::path d = fs::path(RAD_TEST_OUT) / name;
    fs::remove_all(d);
    fs::create_directories(d);
    return d.string() + "/";
}

// The JSON text with every "seconds" object blanked: timings are the only thing allowed to move.
std::string withoutTimings(std::string json) {
    return std::regex_replace(json, std::regex("\"seconds\"\\s*:\\s*\\{[^}]*\\}"),
                              "\"seconds\":{}");
}
} // namespace

TEST(Reproducible, SolveCornellTwiceGivesIdenticalFiles) {
    std::string out[2] = {outDir("repro-a"), outDir("repro-b")};
    for (auto& o : out) {
        auto r = runCommand(exe + " solve cornell --quiet --element-size 70 --size 96x96 --image " +
                            o + "c.png --hdr " + o + "c.pfm --export " + o + "c.ply --stats " + o +
                            "c.json");
        ASSERT_EQ(r.status, 0) << r.err;
    }
    for (const char* f : {"c.png", "c.pfm", "c.ply"}) {
        std::string a = slurp(out[0] + f), b = slurp(out[1] + f);
        EXPECT_FALSE(a.empty()) << f;
        EXPECT_TRUE(a == b) << f << " differs between two identical runs";
    }
    std::string ja = slurp(out[0] + "c.json"), jb = slurp(out[1] + "c.json");
    ASSERT_NE(ja.find("\"seconds\""), std::string::npos);
    EXPECT_EQ(withoutTimings(ja), withoutTimings(jb));
}

TEST(Reproducible, ADemoTwiceGivesIdenticalImages) {
    std::string o = outDir("repro-demo");
    for (const char* name : {"a.png", "b.png"}) {
        auto r = runCommand(binary("09_progressive-offscreen") +
                            " --size 320x180 --keys tt --out " + o + name);
        ASSERT_EQ(r.status, 0) << r.err;
    }
    std::string a = slurp(o + "a.png");
    EXPECT_FALSE(a.empty());
    EXPECT_TRUE(a == slurp(o + "b.png"));
}

TEST(BadInput, EveryCommandNamesTheBadSceneFile) {
    std::string o = outDir("bad-scenes");
    std::string garbage =
        writeTestFile("bad-scenes/garbage.obj", std::string("\x7f"
                                                            "ELF\x02\x01\x01\0\0\0",
                                                            10));
    std::string truncated =
        writeTestFile("bad-scenes/truncated.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nf 1 2");
    std::string rhoObj = writeTestFile(
        "bad-scenes/rho.obj", "mtllib rho.mtl\nv 0 0 0\nv 1 0 0\nv 1 1 0\nusemtl w\nf 1 2 3\n");
    writeTestFile("bad-scenes/rho.mtl", "newmtl w\nKd 0.5 1.0 0.5\n");
    std::string noMtl = writeTestFile("bad-scenes/nomtl.obj",
                                      "mtllib missing.mtl\nv 0 0 0\nv 1 0 0\nv 1 1 0\nf 1 2 3\n");
    struct Case {
        std::string scene, fragment;
    } cases[] = {
        {o + "does-not-exist.obj", "does-not-exist.obj"},
        {o, "directory"},
        {garbage, "garbage.obj:1"},
        {truncated, "truncated.obj:4"},
        {rhoObj, "rho.mtl:2"},
        {noMtl, "missing.mtl"},
    };
    for (const char* command : {" info ", " formfactors ", " solve --quiet "}) {
        for (auto& c : cases) {
            auto r = runCommand(exe + command + "'" + c.scene + "'");
            EXPECT_EQ(r.status, 1) << command << c.scene << ": " << r.err;
            EXPECT_NE(r.err.find(c.fragment), std::string::npos)
                << command << c.scene << ": " << r.err;
            EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1)
                << command << c.scene << ": " << r.err;
        }
    }
}

TEST(BadInput, OutputIntoAMissingFolderFailsAndLeavesNothing) {
    std::string o = outDir("bad-outputs");
    for (const char* option : {"--image", "--hdr", "--stats", "--export"}) {
        std::string target = o + "no-such-folder/out.file";
        auto r = runCommand(exe + " solve two-squares --quiet --element-size 0.5 " + option + " " +
                            target);
        EXPECT_NE(r.status, 0) << option;
        EXPECT_NE(r.err.find("no-such-folder"), std::string::npos) << option << ": " << r.err;
        EXPECT_FALSE(fs::exists(o + "no-such-folder")) << option;
    }
    // A folder that exists but cannot be written (skipped as root, who may write anywhere).
    fs::create_directories(o + "read-only");
    fs::permissions(o + "read-only", fs::perms::owner_read | fs::perms::owner_exec);
    if (geteuid() != 0) {
        auto r = runCommand(exe + " solve two-squares --quiet --image " + o + "read-only/x.png");
        EXPECT_NE(r.status, 0);
        EXPECT_NE(r.err.find("read-only"), std::string::npos) << r.err;
    }
    fs::permissions(o + "read-only", fs::perms::owner_all);
    // No temporary file is ever left beside the outputs.
    auto r = runCommand(exe + " solve two-squares --quiet --element-size 0.5 --image " + o +
                        "ok.png --stats " + o + "ok.json");
    ASSERT_EQ(r.status, 0) << r.err;
    for (auto& e : fs::directory_iterator(o))
        EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << e.path();
}

TEST(BadInput, OffscreenDemoNamesABadOutputOrSize) {
    auto r = runCommand(binary("01_form_factor-offscreen") + " --out /no/such/folder/x.png");
    EXPECT_EQ(r.status, 1) << r.err;
    EXPECT_NE(r.err.find("/no/such/folder"), std::string::npos) << r.err;
    auto s = runCommand(binary("01_form_factor-offscreen") + " --size 0x0 --out " +
                        std::string(RAD_TEST_OUT) + "/x.png");
    EXPECT_NE(s.status, 0);
    EXPECT_NE(s.err.find("--size"), std::string::npos) << s.err;
}

// Outputs: what a path may name (docs/RELIABILITY.md, "Outputs"). The checks read the files'
// modes with stat, never by trying to write, since the tests may run as root.
namespace {
const std::string twoSquares = exe + " solve two-squares --quiet --element-size 0.5 ";

struct stat statOf(const std::string& path, bool follow = true) {
    struct stat st {};
    if ((follow ? stat(path.c_str(), &st) : lstat(path.c_str(), &st)) != 0) st.st_mode = 0;
    return st;
}

// The names of the hidden temporary files left in a folder.
std::vector<std::string> tempsIn(const std::string& dir) {
    std::vector<std::string> left;
    for (auto& e : fs::directory_iterator(dir))
        if (e.path().filename().string().find(".tmp") != std::string::npos)
            left.push_back(e.path().filename().string());
    return left;
}

bool startsWith(const std::string& s, const std::string& prefix) {
    return s.compare(0, prefix.size(), prefix) == 0;
}

// Starts a command through the shell's exec, so that the pid is the program's own.
pid_t startCommand(const std::string& command) {
    const pid_t pid = fork();
    if (pid == 0) {
        execl("/bin/sh", "sh", "-c", ("exec " + command + " </dev/null 2>/dev/null").c_str(),
              static_cast<char*>(nullptr));
        _exit(127);
    }
    return pid;
}
} // namespace

TEST(Outputs, SpecialFilesAreWrittenThroughAndLinksKept) {
    std::string o = outDir("out-special");
    // A FIFO someone reads gets the bytes and stays a FIFO
    const std::string fifo = o + "stats.fifo";
    ASSERT_EQ(mkfifo(fifo.c_str(), 0644), 0);
    const int reader = open(fifo.c_str(), O_RDWR | O_NONBLOCK);
    ASSERT_GE(reader, 0);
    auto r = runCommand(twoSquares + "--stats " + fifo);
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_TRUE(S_ISFIFO(statOf(fifo).st_mode)) << "the FIFO was replaced";
    std::string got(1 << 16, '\0');
    const ssize_t n = read(reader, got.data(), got.size());
    close(reader);
    EXPECT_GT(n, 0);
    EXPECT_TRUE(startsWith(got, "{")) << got.substr(0, 40);
    // A character device of our own (a null device, made where root may): written through
    const std::string device = o + "null";
    if (mknod(device.c_str(), S_IFCHR | 0666, makedev(1, 3)) == 0) {
        auto d = runCommand(twoSquares + "--image " + device);
        EXPECT_EQ(d.status, 0) << d.err;
        EXPECT_TRUE(S_ISCHR(statOf(device).st_mode)) << "the device was replaced by a file";
    }
    // "-" is standard output
    auto s = runCommand(twoSquares + "--stats -");
    EXPECT_EQ(s.status, 0) << s.err;
    EXPECT_NE(s.out.find("\"elements\""), std::string::npos) << s.out.substr(0, 80);
    // A link is kept and its target written, an existing file's mode is kept
    writeTestFile("out-special/real.png", "old");
    fs::permissions(o + "real.png", fs::perms(0640));
    fs::create_symlink("real.png", o + "link.png");
    fs::create_symlink("new.png", o + "dangling.png");
    auto l = runCommand(twoSquares + "--image " + o + "link.png --hdr " + o + "dangling.png");
    EXPECT_EQ(l.status, 0) << l.err;
    EXPECT_TRUE(fs::is_symlink(o + "link.png"));
    EXPECT_TRUE(fs::is_symlink(o + "dangling.png"));
    EXPECT_TRUE(startsWith(slurp(o + "real.png"), "\x89PNG"));
    EXPECT_TRUE(startsWith(slurp(o + "new.png"), "PF\n"));
    EXPECT_EQ(statOf(o + "real.png").st_mode & 07777, 0640u);
    // A read-only file (by its mode: root could write it) is refused and left as it was
    writeTestFile("out-special/ro.json", "keep");
    fs::permissions(o + "ro.json", fs::perms(0444));
    auto ro = runCommand(twoSquares + "--stats " + o + "ro.json");
    EXPECT_EQ(ro.status, 1);
    EXPECT_NE(ro.err.find("read-only"), std::string::npos) << ro.err;
    EXPECT_EQ(slurp(o + "ro.json"), "keep");
    EXPECT_EQ(statOf(o + "ro.json").st_mode & 07777, 0444u);
    EXPECT_TRUE(tempsIn(o).empty());
}

TEST(Outputs, EveryPathIsCheckedBeforeTheWorkAndTheSetIsWholeOrAbsent) {
    std::string o = outDir("out-set");
    fs::create_directories(o + "isdir");
    // A folder given as a file: refused before the mesh (no progress note), naming why
    const std::string solve = exe + " solve two-squares --element-size 0.5 ";
    for (const std::string& bad : {"--image " + o + "a.png --export " + o + "isdir",
                                   std::string("--image /"), std::string("--stats .")}) {
        auto r = runCommand(solve + bad);
        EXPECT_EQ(r.status, 1) << bad << ": " << r.err;
        EXPECT_NE(r.err.find("directory"), std::string::npos) << bad << ": " << r.err;
        EXPECT_EQ(r.err.find("Success"), std::string::npos) << bad << ": " << r.err;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << bad << ": " << r.err;
    }
    EXPECT_FALSE(fs::exists(o + "a.png"));
    auto demo = runCommand(binary("01_form_factor-offscreen") + " --out " + o + "isdir");
    EXPECT_EQ(demo.status, 1) << demo.err;
    EXPECT_NE(demo.err.find("directory"), std::string::npos) << demo.err;
    EXPECT_EQ(demo.err.find("Success"), std::string::npos) << demo.err;
    // A failure while writing the set (a FIFO nobody reads) leaves none of its files
    const std::string fifo = o + "nobody.fifo";
    ASSERT_EQ(mkfifo(fifo.c_str(), 0644), 0);
    auto f =
        runCommand(twoSquares + "--image " + o + "b.png --export " + o + "b.ply --stats " + fifo);
    EXPECT_EQ(f.status, 1) << f.err;
    EXPECT_NE(f.err.find("nobody.fifo"), std::string::npos) << f.err;
    EXPECT_FALSE(fs::exists(o + "b.png"));
    EXPECT_FALSE(fs::exists(o + "b.ply"));
    EXPECT_TRUE(S_ISFIFO(statOf(fifo).st_mode));
    EXPECT_TRUE(tempsIn(o).empty());
}

TEST(Outputs, OneFileNamedTwiceIsRefusedWhateverTheSpelling) {
    std::string o = outDir("out-twice");
    fs::create_directories(o + "sub");
    writeTestFile("out-twice/old.png", "old");
    fs::create_symlink("old.png", o + "link.png");
    fs::create_hard_link(o + "old.png", o + "hard.png");
    const std::pair<std::string, std::string> twice[] = {
        {"--image " + o + "x.png", "--stats " + o + "x.png"},
        {"--image " + o + "x.png", "--hdr " + o + "./x.png"},
        {"--image " + o + "x.png", "--export " + o + "sub/../x.png"},
        {"--image " + o + "link.png", "--stats " + o + "old.png"},
        {"--image " + o + "hard.png", "--export " + o + "old.png"},
        {"--stats -", "--export /dev/stdout"},
    };
    for (auto& [a, b] : twice) {
        auto r = runCommand(twoSquares + a + " " + b);
        EXPECT_EQ(r.status, 1) << a << " " << b << ": " << r.err;
        EXPECT_NE(r.err.find("the same file"), std::string::npos) << a << " " << b << ": " << r.err;
    }
    EXPECT_FALSE(fs::exists(o + "x.png"));
    EXPECT_EQ(slurp(o + "old.png"), "old");
}

TEST(Outputs, SignalsDuringTheWriteRemoveTheTemporaryFiles) {
    std::string o = outDir("out-signal");
    for (int sig : {SIGTERM, SIGINT}) {
        // The HDR (768 KiB) fills a FIFO that is opened but never read: the run blocks in its
        // write, after the PNG is staged beside its target
        const std::string fifo = o + "stuck.fifo";
        fs::remove(fifo);
        ASSERT_EQ(mkfifo(fifo.c_str(), 0644), 0);
        const int reader = open(fifo.c_str(), O_RDWR | O_NONBLOCK);
        ASSERT_GE(reader, 0);
        const pid_t pid =
            startCommand(twoSquares + "--size 256x256 --image " + o + "a.png --hdr " + fifo);
        ASSERT_GT(pid, 0);
        bool staged = false;
        for (int k = 0; k < 600 && !staged; ++k) {
            staged = !tempsIn(o).empty();
            if (!staged) usleep(50000);
        }
        EXPECT_TRUE(staged) << "no staged file appeared within 30 s";
        kill(pid, sig);
        int status = 0;
        waitpid(pid, &status, 0);
        close(reader);
        EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == sig) << status;
        EXPECT_TRUE(tempsIn(o).empty()) << tempsIn(o).front();
        EXPECT_FALSE(fs::exists(o + "a.png"));
    }
    // A name of 250 bytes: the temporary name beside it must still fit in 255
    const std::string longName = o + std::string(246, 'n') + ".png";
    auto r = runCommand(twoSquares + "--image " + longName);
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_TRUE(fs::exists(longName));
    EXPECT_TRUE(tempsIn(o).empty());
}

TEST(Outputs, AFullStandardOutputIsAnError) {
    if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full";
    for (const std::string& command :
         {exe + " info cornell", exe + " formfactors cornell --json", exe + " info --list"}) {
        auto r = runCommand(command + " >/dev/full");
        EXPECT_EQ(r.status, 1) << command << ": " << r.err;
        EXPECT_NE(r.err.find("standard output"), std::string::npos) << command << ": " << r.err;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << command << ": " << r.err;
    }
    auto s = runCommand(twoSquares + "--stats - >/dev/full");
    EXPECT_EQ(s.status, 1) << s.err;
}

TEST(Outputs, ConcurrentRunsLeaveOneRunsSetWhole) {
    // Two runs of different meshes into the same files: the PLY's faces and the JSON's element
    // count come from one run (the renames of a set hold its folder's lock)
    std::string o = outDir("out-concurrent");
    for (int round = 0; round < 8; ++round) {
        pid_t pids[2];
        int k = 0;
        for (const char* size : {"0.5", "0.25"})
            pids[k++] = startCommand(exe + " solve two-squares --quiet --element-size " + size +
                                     " --export " + o + "c.ply --stats " + o + "c.json");
        for (pid_t pid : pids) {
            int status = 0;
            waitpid(pid, &status, 0);
            EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << status;
        }
        const std::string ply = slurp(o + "c.ply"), json = slurp(o + "c.json");
        std::smatch faces, elements;
        ASSERT_TRUE(std::regex_search(ply, faces, std::regex("element face (\\d+)")));
        ASSERT_TRUE(std::regex_search(json, elements, std::regex("\"elements\": (\\d+)")));
        EXPECT_EQ(faces[1].str(), elements[1].str()) << "round " << round;
    }
    EXPECT_TRUE(tempsIn(o).empty());
}
