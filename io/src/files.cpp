#include "auv/io/files.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <stdexcept>

#include "auv/fields.hpp"

namespace auv::io {
namespace fs = std::filesystem;

// ---------------------------------------------------------------- temporaries removed on a signal

namespace {

// a fixed table the signal handler can walk without allocating (async-signal-safe: unlink, rmdir)
constexpr int kMaxTemporaries = 256;
constexpr std::size_t kMaxPath = 4096;
char g_temporaries[kMaxTemporaries][kMaxPath];
volatile sig_atomic_t g_used[kMaxTemporaries];
std::mutex g_mutex;

extern "C" void RemoveAndReraise(int sig) {
  // newest first: the files of a staging folder before the folder
  for (int i = kMaxTemporaries - 1; i >= 0; --i) {
    if (!g_used[i]) continue;
    if (::unlink(g_temporaries[i]) != 0) ::rmdir(g_temporaries[i]);
  }
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

bool IsDirect(const fs::file_status& st) {
  return st.type() == fs::file_type::character || st.type() == fs::file_type::fifo ||
         st.type() == fs::file_type::socket || st.type() == fs::file_type::block;
}

// a symbolic link to nothing: its target does not exist (dangling) or cannot be resolved (a loop)
bool IsBrokenLink(const std::string& path) {
  std::error_code ec;
  if (!fs::is_symlink(fs::symlink_status(path, ec))) return false;
  const fs::file_status st = fs::status(path, ec);
  return ec || !fs::exists(st);
}

const char* const kBrokenLinkRule =
    "is a symbolic link to nothing (its target does not exist, or the links loop): an output is written "
    "through a link only to an existing file, and a link is never replaced by a file";

}  // namespace

void RegisterTemporary(const std::string& path) {
  if (path.size() + 1 > kMaxPath) return;
  const std::lock_guard<std::mutex> lock(g_mutex);
  for (int i = 0; i < kMaxTemporaries; ++i) {
    if (g_used[i]) continue;
    std::memcpy(g_temporaries[i], path.c_str(), path.size() + 1);
    g_used[i] = 1;
    return;
  }
}

void UnregisterTemporary(const std::string& path) {
  const std::lock_guard<std::mutex> lock(g_mutex);
  for (int i = kMaxTemporaries - 1; i >= 0; --i) {
    if (g_used[i] && path == g_temporaries[i]) {
      g_used[i] = 0;
      return;
    }
  }
}

void RemoveTemporariesOnSignal() {
  std::signal(SIGINT, RemoveAndReraise);
  std::signal(SIGTERM, RemoveAndReraise);
}

// ---------------------------------------------------------------- reading

namespace {

// "1 GiB", "64 MiB", "1000 bytes"
std::string SizeText(std::size_t bytes) {
  constexpr std::size_t kMiB = std::size_t{1} << 20;
  if (bytes >= (std::size_t{1} << 30) && bytes % (std::size_t{1} << 30) == 0) {
    return std::to_string(bytes >> 30) + " GiB";
  }
  if (bytes >= kMiB && bytes % kMiB == 0) return std::to_string(bytes / kMiB) + " MiB";
  return std::to_string(bytes) + " bytes";
}

}  // namespace

std::string ReadTextFile(const std::string& path, const std::string& what, std::size_t max_bytes) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw ConfigError(path, "", "", "is a folder, not " + what);
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) throw ConfigError(path, "", "", "cannot open " + what + " (" + std::strerror(errno) + ")");
  auto too_large = [&] {
    std::fclose(f);
    return ConfigError(path, "", "", "is larger than " + SizeText(max_bytes) + ", the most auvtune reads of " + what);
  };
  std::string out;
  struct stat st {};
  if (::fstat(::fileno(f), &st) == 0 && S_ISREG(st.st_mode)) {
    if (static_cast<std::uintmax_t>(st.st_size) > max_bytes) throw too_large();
    out.reserve(static_cast<std::size_t>(st.st_size));
  } else {
    max_bytes = std::min(max_bytes, kMaxStreamBytes);  // a device or a FIFO: its size is unknown
  }
  // at most max_bytes + 1 bytes are read (a file may grow): one more than the limit tells it is larger
  char buf[1 << 16];
  std::size_t n = 0;
  while (out.size() <= max_bytes &&
         (n = std::fread(buf, 1, std::min(sizeof(buf), max_bytes + 1 - out.size()), f)) > 0) {
    out.append(buf, n);
  }
  if (out.size() > max_bytes) throw too_large();
  const bool failed = std::ferror(f) != 0;
  std::fclose(f);
  if (failed) throw ConfigError(path, "", "", "cannot read " + what);
  return out;
}

// ---------------------------------------------------------------- checking output paths

void CheckOutputPath(const std::string& option, const std::string& path) {
  if (path.empty() || path == "-") return;
  if (IsBrokenLink(path)) throw ConfigError("", option, path, kBrokenLinkRule);
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);  // follows a symlink
  if (fs::is_directory(st)) throw ConfigError("", option, path, "is a folder, not a file name");
  if (IsDirect(st)) return;
  const fs::path target =
      fs::is_symlink(fs::symlink_status(path, ec)) ? fs::weakly_canonical(path, ec) : fs::path(path);
  const fs::path parent = target.parent_path();
  if (!parent.empty() && !fs::is_directory(parent, ec)) {
    throw ConfigError("", option, path, "the output folder " + parent.string() + " does not exist");
  }
}

void CheckDistinctPaths(const std::vector<std::pair<std::string, std::string>>& outputs,
                        const std::vector<std::pair<std::string, std::string>>& inputs) {
  auto resolved = [](const std::string& p) {
    std::error_code ec;
    const fs::path r = fs::weakly_canonical(fs::absolute(p, ec), ec);
    return ec ? fs::path(p).lexically_normal().string() : r.string();
  };
  auto is_regular_or_new = [](const std::string& p) {
    std::error_code ec;
    const fs::file_status st = fs::status(p, ec);
    return !IsDirect(st);  // /dev/null twice is fine
  };
  for (std::size_t i = 0; i < outputs.size(); ++i) {
    const auto& [opt, path] = outputs[i];
    if (path.empty() || path == "-" || !is_regular_or_new(path)) continue;
    const std::string a = resolved(path);
    for (std::size_t k = i + 1; k < outputs.size(); ++k) {
      if (outputs[k].second.empty() || outputs[k].second == "-") continue;
      if (resolved(outputs[k].second) == a) {
        throw ConfigError("",
                          outputs[k].first,
                          outputs[k].second,
                          "is also the output of " + opt + ": give each output its own file");
      }
    }
    for (const auto& [in_opt, in_path] : inputs) {
      if (in_path.empty() || in_path == "-") continue;
      if (resolved(in_path) == a) {
        throw ConfigError("", opt, path, "is also an input (" + in_opt + "): an output must not overwrite an input");
      }
    }
  }
}

// ---------------------------------------------------------------- writing

OutputFile::OutputFile(const std::string& path) : path_(path), target_(path) {
  if (path == "-") {
    file_ = stdout;
    direct_ = true;
    return;
  }
  if (IsBrokenLink(path)) throw ConfigError("", "", path, kBrokenLinkRule);
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (fs::is_directory(st)) throw ConfigError("", "", path, "is a folder, not a file name");
  if (IsDirect(st)) {
    file_ = std::fopen(path.c_str(), "wb");
    if (!file_) throw std::runtime_error(path + ": cannot open for writing (" + std::strerror(errno) + ")");
    direct_ = true;
    return;
  }
  // a symlink (to an existing file) is followed: the temporary file goes beside its target, which
  // the rename replaces
  if (fs::is_symlink(fs::symlink_status(path, ec))) {
    const fs::path t = fs::weakly_canonical(path, ec);
    if (!ec) target_ = t.string();
  }
  const fs::path target(target_);
  const fs::path tmp = target.parent_path() / ("." + target.filename().string() + ".tmp." + std::to_string(::getpid()));
  temp_ = tmp.string();
  RegisterTemporary(temp_);
  file_ = std::fopen(temp_.c_str(), "wb");
  if (!file_) {
    const std::string why = std::strerror(errno);
    UnregisterTemporary(temp_);
    throw std::runtime_error(path + ": cannot create the temporary file " + temp_ + " (" + why + ")");
  }
}

OutputFile::~OutputFile() {
  if (!committed_) Abandon();
}

void OutputFile::Abandon() {
  if (file_ && file_ != stdout) std::fclose(file_);
  if (file_ == stdout) std::fflush(stdout);
  file_ = nullptr;
  if (!temp_.empty()) {
    ::unlink(temp_.c_str());
    UnregisterTemporary(temp_);
  }
}

void OutputFile::Write(const char* data, std::size_t size) {
  if (!file_ || size == 0) return;
  if (std::fwrite(data, 1, size, file_) != size) {
    const std::string why = std::strerror(errno);
    Abandon();
    throw std::runtime_error(path_ + ": write failed (" + why + ")");
  }
}

void OutputFile::Commit() {
  if (committed_ || !file_) return;
  if (direct_) {
    const bool ok = std::fflush(file_) == 0;
    if (file_ != stdout) std::fclose(file_);
    file_ = nullptr;
    committed_ = true;
    if (!ok) throw std::runtime_error(path_ + ": write failed");
    return;
  }
  const bool ok = std::fflush(file_) == 0;
  const bool closed = std::fclose(file_) == 0;
  file_ = nullptr;
  if (!ok || !closed) {
    Abandon();
    throw std::runtime_error(path_ + ": write failed");
  }
  if (std::rename(temp_.c_str(), target_.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    Abandon();
    throw std::runtime_error(path_ + ": cannot rename the temporary file into place (" + why + ")");
  }
  UnregisterTemporary(temp_);
  committed_ = true;
}

void WriteOutput(const std::string& path, const std::string& content) {
  OutputFile out(path);
  out.Write(content);
  out.Commit();
}

}  // namespace auv::io
