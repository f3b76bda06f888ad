#pragma once
// Shared plumbing of the `auvtune` subcommands: each command lives in its own commands/*.cpp and
// registers itself with Add*Command(app), returning the function main() calls when it was chosen.
//
// Exit codes: 0 success; 1 any other failure (or `check` found a regression); 2 bad input
// (config, arguments); 3 a run diverged; 130 interrupted (SIGINT, SIGTERM; `tune` writes its
// checkpoint first).

#include <functional>
#include <string>
#include <vector>

namespace CLI {
class App;
}  // namespace CLI

namespace auv::app {

constexpr int kExitFailure = 1;
constexpr int kExitBadInput = 2;
constexpr int kExitDiverged = 3;
constexpr int kExitInterrupted = 130;

/// A registered subcommand: the parsed CLI11 sub-app and what to run when it was selected.
struct Command {
  CLI::App* app{nullptr};
  std::function<int()> run;
};

/// The arguments of one subcommand, bound to the command's own variables. The CLI11 headers are
/// compiled once, in commands/command.cpp and main.cpp, not in every command.
class Arguments {
 public:
  explicit Arguments(CLI::App* cmd) : cmd_(cmd) {}
  CLI::App* app() const { return cmd_; }
  /// A positional argument (a file, a name); its current value is shown as the default. Text
  /// arguments and options given explicitly empty ('') are refused ("must not be empty", exit 2).
  Arguments& Positional(const std::string& name, std::string* value, const std::string& help, bool required = false);
  /// One or more positional arguments (required).
  Arguments& Positionals(const std::string& name, std::vector<std::string>* values, const std::string& help);
  /// An option with a value ("--out,-o"); a non-empty current value is shown as the default.
  Arguments& Option(const std::string& flags, std::string* value, const std::string& help, bool required = false);
  Arguments& Option(const std::string& flags, int* value, const std::string& help);
  Arguments& Option(const std::string& flags, long long* value, const std::string& help);
  Arguments& Option(const std::string& flags, double* value, const std::string& help);
  /// An option without a value.
  Arguments& Flag(const std::string& flags, bool* value, const std::string& help);

 private:
  CLI::App* cmd_;
};

/// A new subcommand of the tool.
Arguments AddSubcommand(CLI::App& app, const std::string& name, const std::string& help);
/// True when the user chose this subcommand.
bool Selected(const CLI::App* cmd);
/// True when `option` ("--seed") was given on the command line of `cmd`, whatever its value: for
/// options whose default is a value the user could also give (`excite --seed -1`), and options
/// that have no effect in a mode (`tune --score --resume`).
bool Given(const CLI::App* cmd, const std::string& option);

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

/// Adds the --progress and --quiet flags of a long-running command.
void AddProgressFlags(Arguments* args, bool* progress, bool* quiet);

Command AddRunCommand(CLI::App& app);
Command AddCompareCommand(CLI::App& app);
Command AddPlotCommand(CLI::App& app);
Command AddFieldsCommand(CLI::App& app);
Command AddTuneCommand(CLI::App& app);
Command AddCampaignCommand(CLI::App& app);
Command AddExciteCommand(CLI::App& app);
Command AddRescaleCommand(CLI::App& app);
Command AddFitCommand(CLI::App& app);
Command AddCheckCommand(CLI::App& app);
Command AddBenchCommand(CLI::App& app);
Command AddEvaluateCommand(CLI::App& app);

}  // namespace auv::app
