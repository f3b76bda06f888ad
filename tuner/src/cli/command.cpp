#include "cli/command.hpp"

#include <cstdio>
#include <filesystem>

#include <unistd.h>

#include "auv/config_io.hpp"
#include "auv/fields.hpp"

namespace auv::cli {

void Progress::operator()(double f) const {
  if (!enabled_) return;
  std::fprintf(stderr, "\r%s %3.0f %%", label_.c_str(), 100.0 * f);
  if (f >= 1.0) std::fprintf(stderr, "\n");
  std::fflush(stderr);
}

bool ShowProgress(bool forced, bool quiet) { return forced || (!quiet && ::isatty(2)); }

void CheckOutputPath(const std::string& option, const std::string& path) {
  namespace fs = std::filesystem;
  if (path.empty()) return;
  const fs::path parent = fs::path(path).parent_path();
  if (!parent.empty() && !fs::is_directory(parent)) {
    throw ConfigError("", option, path, "the output folder " + parent.string() + " does not exist");
  }
  if (fs::is_directory(path)) throw ConfigError("", option, path, "is a folder, not a file name");
}

std::string ControllerList() {
  std::string s;
  for (const auto& n : ControllerNames()) s += (s.empty() ? "" : ", ") + n;
  return s;
}

}  // namespace auv::cli
