// The subcommands of `radiosity`, one file each. Each add*Command registers its options on the
// app and a callback that runs it; a callback throws rad::InputError for bad input.
#pragma once

#include <CLI/CLI.hpp>

namespace rad {

void addInfoCommand(CLI::App& app);
void addSolveCommand(CLI::App& app);
void addFormFactorsCommand(CLI::App& app);
void addPathTraceCommand(CLI::App& app);
void addCompareCommand(CLI::App& app);
void addRenderCommand(CLI::App& app);

} // namespace rad
