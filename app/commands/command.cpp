#include "commands/command.hpp"

#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cstdio>

namespace auv::app {

namespace {

// An explicitly empty value (`--report ''`, `-c ''`) is refused as the command line is parsed:
// the commands take "" for "not given", so it would silently be ignored (no output written, the
// default controller). The validator has no description, so the help text stays as it was.
const CLI::Validator kNotEmpty(
    [](std::string& value) { return value.empty() ? std::string("must not be empty") : std::string(); }, "", "");

}  // namespace

void Progress::operator()(double f) const {
  if (!enabled_) return;
  std::fprintf(stderr, "\r%s %3.0f %%", label_.c_str(), 100.0 * f);
  if (f >= 1.0) std::fprintf(stderr, "\n");
  std::fflush(stderr);
}

bool ShowProgress(bool forced, bool quiet) { return forced || (!quiet && ::isatty(2)); }

void AddProgressFlags(Arguments* args, bool* progress, bool* quiet) {
  args->Flag("--progress", progress, "Show progress on stderr even when it is not a terminal");
  args->Flag("--quiet,-q", quiet, "No progress output");
}

Arguments AddSubcommand(CLI::App& app, const std::string& name, const std::string& help) {
  return Arguments(app.add_subcommand(name, help));
}

bool Selected(const CLI::App* cmd) { return cmd->parsed(); }

bool Given(const CLI::App* cmd, const std::string& option) { return cmd->count(option) > 0; }

Arguments& Arguments::Positional(const std::string& name, std::string* value, const std::string& help, bool required) {
  CLI::Option* o = cmd_->add_option(name, *value, help)->check(kNotEmpty);
  if (required) o->required();
  if (!value->empty()) o->capture_default_str();
  return *this;
}

Arguments& Arguments::Positionals(const std::string& name, std::vector<std::string>* values, const std::string& help) {
  cmd_->add_option(name, *values, help)->required()->check(kNotEmpty);
  return *this;
}

Arguments& Arguments::Option(const std::string& flags, std::string* value, const std::string& help, bool required) {
  CLI::Option* o = cmd_->add_option(flags, *value, help)->check(kNotEmpty);
  if (required) o->required();
  if (!value->empty()) o->capture_default_str();
  return *this;
}

Arguments& Arguments::Option(const std::string& flags, int* value, const std::string& help) {
  cmd_->add_option(flags, *value, help)->capture_default_str();
  return *this;
}

Arguments& Arguments::Option(const std::string& flags, long long* value, const std::string& help) {
  cmd_->add_option(flags, *value, help);
  return *this;
}

Arguments& Arguments::Option(const std::string& flags, double* value, const std::string& help) {
  cmd_->add_option(flags, *value, help);
  return *this;
}

Arguments& Arguments::Flag(const std::string& flags, bool* value, const std::string& help) {
  cmd_->add_flag(flags, *value, help);
  return *this;
}

}  // namespace auv::app
