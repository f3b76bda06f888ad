#pragma once
// Shared plumbing of the `auvtune` subcommands: each command lives in its own cli/*.cpp and
// registers itself with Add*Command(app), returning the function main() calls when it was chosen.
//
// Exit codes: 0 success; 1 any other failure (or `check` found a regression); 2 bad input
// (config, arguments); 3 a run diverged.

#include <CLI/CLI.hpp>

#include <functional>
#include <string>
#include <vector>

namespace auv::cli {

constexpr int kExitFailure = 1;
constexpr int kExitBadInput = 2;
constexpr int kExitDiverged = 3;

/// A registered subcommand: the parsed CLI11 sub-app and what to run when it was selected.
struct Command {
  CLI::App* app{nullptr};
  std::function<int()> run;
};

/// Prints "label  42 %" on stderr, overwriting the line, when enabled.
class Progress {
 public:
  Progress(std::string label, bool enabled) : label_(std::move(label)), enabled_(enabled) {}
  void operator()(double f) const;
  bool enabled() const { return enabled_; }

 private:
  std::string label_;
  bool enabled_;
};

/// True when progress should be shown: forced by --progress, or stderr is a terminal and not --quiet.
bool ShowProgress(bool forced, bool quiet);

/// An output path must name a file in an existing folder: checked before any work is done.
/// Throws ConfigError naming the option otherwise.
void CheckOutputPath(const std::string& option, const std::string& path);

/// "a, b, c" of the controller names (for help texts).
std::string ControllerList();

Command AddRunCommand(CLI::App& app);
Command AddCompareCommand(CLI::App& app);
Command AddPlotCommand(CLI::App& app);
Command AddFieldsCommand(CLI::App& app);
Command AddTuneCommand(CLI::App& app);
Command AddExciteCommand(CLI::App& app);
Command AddFitCommand(CLI::App& app);
Command AddCheckCommand(CLI::App& app);
Command AddBenchCommand(CLI::App& app);

}  // namespace auv::cli
