// The numbers at their limits, run as a user would: every value that makes no physical sense,
// or that the machine cannot hold, is refused with one line naming the option and the limit,
// before any work; what is accepted gives finite, visible results; problems reach stderr even
// with --quiet.
#include "support/run_command.h"

#include "core/io/image.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>

using namespace radtest;
namespace fs = std::filesystem;

namespace {
const std::string exe = binary("radiosity");

std::string outPath(const std::string& name) {
    return std::string(RAD_TEST_OUT) + "/numbers_" + name;
}

// A closed unit box seen from inside: the floor emits E = ke, every face reflects rho.
std::string closedBox(const std::string& name, const std::string& rho, const std::string& ke) {
    const std::string obj = outPath(name + ".obj"), mtl = outPath(name + ".mtl");
    std::ofstream(mtl) << "newmtl lamp\nKd " << rho << " " << rho << " " << rho << "\nKe " << ke
                       << " " << ke << " " << ke << "\nnewmtl wall\nKd " << rho << " " << rho << " "
                       << rho << "\n";
    std::ofstream(obj) << "mtllib " << fs::path(mtl).filename().string() << "\n"
                       << "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
                       << "v 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
                       << "o floor\nusemtl lamp\nf 1 5 6 2\n"
                       << "o walls\nusemtl wall\nf 4 3 7 8\nf 1 2 3 4\nf 5 8 7 6\nf 1 4 8 5\n"
                       << "f 2 6 7 3\n";
    return obj;
}

// Exit 1, one line, naming each of `words`.
void expectRefused(const std::string& args, std::initializer_list<const char*> words) {
    const CommandResult r = runCommand(exe + " " + args);
    EXPECT_EQ(r.status, 1) << args << "\n" << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << args << "\n" << r.err;
    for (const char* w : words)
        EXPECT_NE(r.err.find(w), std::string::npos) << args << "\n" << r.err;
}
} // namespace

// Class: render targets above what the context allocates (16384x8192 crashed in glReadPixels)
TEST(CliNumbers, ImageSizesAboveTheContextsLimitAreRefusedBeforeTheSolve) {
    const std::string png = outPath("huge.png");
    fs::remove(png);
    for (const char* size : {"16384x8192", "16384x16384", "8193x8192"})
        expectRefused(std::string("solve cornell --element-size 300 --quiet --image ") + png +
                          " --size " + size,
                      {"--size", size, "67108864"});
    EXPECT_FALSE(fs::exists(png));
}

// Class: tiny element sizes (3e-7 aborted with length_error, 1e-9 overflowed to 24 elements)
TEST(CliNumbers, TinyElementSizesAreRefusedWithTheirCount) {
    for (const char* size : {"3e-7", "1e-9", "1e-320"}) {
        expectRefused(std::string("info cornell --element-size ") + size,
                      {"elements, above the limit", "--element-size"});
        expectRefused(std::string("solve cornell --quiet --element-size ") + size,
                      {"elements, above the limit", "--element-size"});
    }
    // A size the machine holds is still meshed as before
    const CommandResult r = runCommand(exe + " info cornell --element-size 100");
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("elements"), std::string::npos);
}

// Class: memory while building the outputs (formfactors' JSON of 16302² numbers), the history
TEST(CliNumbers, FormFactorsAreRefusedAboveTheMatrixMemoryBeforeAnyRow) {
    expectRefused("formfactors factory:20 --method analytic --json",
                  {"16302 patches", "--matrix-memory"});
    expectRefused("formfactors cornell --matrix-memory 0", {"--matrix-memory"});
    const CommandResult r = runCommand(exe + " formfactors cornell --method analytic --json");
    EXPECT_EQ(r.status, 0) << r.err;
}

TEST(CliNumbers, TheHistoryOfALongRunStaysBounded) {
    // rho = 0.999999: the residual falls by a millionth a sweep, so all 20000 sweeps run
    const std::string box = closedBox("long", "0.999999", "1"), stats = outPath("long.json");
    const CommandResult r = runCommand(exe + " solve " + box +
                                       " --method jacobi --element-size 0.5 --tolerance 1e-9 "
                                       "--max-iterations 20000 --quiet --stats " +
                                       stats);
    ASSERT_EQ(r.status, 0) << r.err;
    const auto j = nlohmann::json::parse(slurp(stats));
    EXPECT_EQ(j["iterations"], 20000);
    EXPECT_LE(j["history"].size(), 4096u);
    EXPECT_GT(j["history"].size(), 1000u);
    EXPECT_EQ(j["history"].back()["iteration"], 20000); // evenly spaced up to the last sweep
}

// Class: Ke 1e308 gave emitted null, absorbed 0, an all-zero HDR
TEST(CliNumbers, EmissionAboveTheBoundIsRefusedAtItsLine) {
    const std::string obj = closedBox("ke", "0.5", "1e308");
    expectRefused("info " + obj, {"ke.mtl:3", "Ke", "1e9"});
    expectRefused("solve " + obj + " --quiet", {"ke.mtl:3", "Ke"});
    // At the bound, every number of the stats is finite (JSON has no null)
    const std::string ok = closedBox("ke-max", "0.5", "1e9"), stats = outPath("ke-max.json");
    const CommandResult r = runCommand(exe + " solve " + ok + " --quiet --stats " + stats);
    ASSERT_EQ(r.status, 0) << r.err;
    const std::string text = slurp(stats);
    EXPECT_EQ(text.find("null"), std::string::npos);
    EXPECT_GT(nlohmann::json::parse(text)["energy_watts"]["emitted"][0].get<double>(), 9.9e8);
}

// Class: option values outside what makes physical sense
TEST(CliNumbers, OptionsOutsideTheirPhysicalRangeAreRefusedNamingThemselves) {
    const std::string s = "solve cornell --quiet --element-size 300 ";
    expectRefused(s + "--tolerance 10", {"--tolerance", "(0, 1)", "'10'"});
    expectRefused(s + "--tolerance 1", {"--tolerance"});
    expectRefused(s + "--method jacobi --tolerance 2", {"--tolerance", "residual"});
    expectRefused("solve cornell --quiet --element-size nan", {"--element-size", "'nan'"});
    expectRefused("solve cornell --quiet --element-size inf", {"--element-size", "'inf'"});
    expectRefused("info cornell --element-size inf", {"--element-size", "'inf'"});
    expectRefused("info cornell --element-size nan", {"--element-size", "'nan'"});
    expectRefused(s + "--method jacobi --matrix-memory 1e14", {"--matrix-memory", "2^40"});
    expectRefused(s + "--eye 1e300,0,0", {"--eye", "diagonals"});
    expectRefused(s + "--target 0,-1e300,0", {"--target", "diagonals"});
    expectRefused(s + "--fov 1e-300", {"--fov", "[0.01, 175]"});
    expectRefused(s + "--fov 179.9999", {"--fov", "[0.01, 175]"});
    expectRefused(s + "--up 0,0,0", {"--up", "zero"});
}

TEST(CliNumbers, AHugeButValidUpVectorGivesTheSameImage) {
    const std::string a = outPath("up-unit.png"), b = outPath("up-huge.png");
    const std::string s = "solve cornell --quiet --element-size 150 --size 48x48 --image ";
    ASSERT_EQ(runCommand(exe + " " + s + a + " --up 0,1,0").status, 0);
    const CommandResult r = runCommand(exe + " " + s + b + " --up 1e-200,1e200,0");
    ASSERT_EQ(r.status, 0) << r.err;
    const rad::Image8 ia = rad::readPng(a), ib = rad::readPng(b);
    EXPECT_EQ(ia.rgba, ib.rgba); // the same direction, scaled: not a black image
    long lit = 0;
    for (size_t i = 0; i < ib.rgba.size(); i += 4) lit += ib.rgba[i] + ib.rgba[i + 1] > 0;
    EXPECT_GT(lit, 48 * 48 / 2);
}

// Class: an unconverged solve, and --quiet
TEST(CliNumbers, AnUnconvergedSolveWarnsOnStderrEvenWhenQuiet) {
    const CommandResult r =
        runCommand(exe + " solve cornell --element-size 150 --max-iterations 5 --quiet");
    EXPECT_EQ(r.status, 0); // the documented choice: the outputs hold the solution so far
    EXPECT_NE(r.err.find("warning: not converged"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("--max-iterations 5"), std::string::npos) << r.err;
}

// Class: adaptive growth (--adaptive 1e-9 --adaptive-passes 20), the matrix checked up front
TEST(CliNumbers, AdaptiveGrowthIsCappedSoEveryPassFitsTheMatrixMemory) {
    const std::string stats = outPath("adaptive.json");
    const CommandResult r =
        runCommand(exe +
                   " solve cornell --method jacobi --element-size 120 --adaptive 1e-9 "
                   "--adaptive-passes 20 --min-element-size 1e-3 --matrix-memory 1 --stats " +
                   stats);
    ASSERT_EQ(r.status, 0) << r.err; // once refused after the first solve
    EXPECT_NE(r.err.find("adaptive subdivision stops at 512 elements"), std::string::npos) << r.err;
    const auto j = nlohmann::json::parse(slurp(stats));
    EXPECT_LE(j["elements"].get<long>(), 512); // 512² floats = 1 MiB
}

// Class: rho = 0.999999 in a closed room ran 100000 shots for minutes, silently
TEST(CliNumbers, ASlowSolveIsAnnouncedUpFrontFromRho) {
    const std::string bright = closedBox("bright", "0.999999", "1");
    const CommandResult slow =
        runCommand(exe + " solve " + bright + " --quiet --element-size 0.5 --max-iterations 200");
    EXPECT_EQ(slow.status, 0);
    const size_t said = slow.err.find("will be slow");
    ASSERT_NE(said, std::string::npos) << slow.err;
    EXPECT_LT(said, slow.err.find("not converged")) << slow.err; // before the solve's end
    // A dim room of the same size needs few shots: no such warning
    const std::string dim = closedBox("dim", "0.5", "1");
    const CommandResult fast =
        runCommand(exe + " solve " + dim + " --quiet --element-size 0.5 --max-iterations 200");
    EXPECT_EQ(fast.status, 0);
    EXPECT_EQ(fast.err.find("will be slow"), std::string::npos) << fast.err;
}

// Class: out of memory anywhere ends in one line and exit 4 (not an abort)
#if defined(__SANITIZE_ADDRESS__)
#define RAD_NUMBERS_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define RAD_NUMBERS_ASAN 1
#endif
#endif
#ifndef RAD_NUMBERS_ASAN // AddressSanitizer reserves more address space than the limit
TEST(CliNumbers, OutOfMemoryIsOneLineAndExitFour) {
    // 5942² entries and their JSON, allowed by --matrix-memory, in 1.2 GB of address space
    const CommandResult r =
        runCommand("sh -c 'ulimit -v 1200000; exec " + exe +
                   " formfactors factory:12 --method analytic --json --matrix-memory 100000 "
                   ">/dev/null'");
    EXPECT_EQ(r.status, 4) << r.err;
    EXPECT_EQ(r.err, "radiosity: out of memory\n");
}
#endif
