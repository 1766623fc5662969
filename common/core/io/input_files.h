// The files a run reads, by identity (device and inode, after following links), so that no
// output of the run can replace one of them: the scene, the material libraries it names, the
// images compared, and the running program itself. OutputSet refuses an output that is one of
// them, however its path is spelt (docs/RELIABILITY.md, "Outputs never replace an input").
#pragma once

#include <optional>
#include <string>

namespace rad {

// Records the file at `path` (links followed) as an input of this run, described by `what`
// ("scene file", "material library", "PFM image"). A path that cannot be stat'ed is not
// recorded (the read reports it). Safe from several threads.
void noteInputFile(const std::string& path, const std::string& what);

// What the file of this identity is to this run, "the scene file s.obj" or "this program's own
// executable", if it is one of the run's inputs.
std::optional<std::string> inputFileWithIdentity(unsigned long long device,
                                                 unsigned long long inode);

} // namespace rad
