#pragma once
/// @file files.hpp
/// Reading input files and writing outputs: the one reader and the one writer of files.
///
/// How an output path is treated (WriteOutput, OutputFile):
///  - `-` is standard output;
///  - a symbolic link to an existing file is followed, deliberately: its target is what gets
///    written (replaced as below), the link stays (a results folder may link to a shared file);
///  - a symbolic link to nothing (dangling, or links in a loop) is bad input (ConfigError naming the
///    option, the path and the rule): following it would create a file wherever it points, and
///    replacing it would turn the link into a regular file, and nothing but a regular file is
///    ever replaced;
///  - a regular file, or a path that does not exist yet, is written to a temporary file beside it
///    (`.NAME.tmp.PID`), flushed, then renamed over it: a reader never sees a half-written file, and
///    a failure (or SIGINT, SIGTERM) leaves the old file as it was and no temporary file behind;
///  - a character device, FIFO or socket (`/dev/null`, a named pipe) is written directly, never
///    replaced by a regular file;
///  - a folder, or a path in a folder that does not exist, is bad input (ConfigError).

#include <cstddef>
#include <cstdio>
#include <string>
#include <vector>

namespace auv::io {

/// The largest regular file ReadTextFile reads, 1 GiB (its size is checked before reading it).
/// Every input of auvtune (configuration files, logs, reports) is read whole into memory. Not
/// smaller: a CSV log of the paper's run at every control step (220,001 rows, 49 columns) is 184 MiB.
constexpr std::size_t kMaxInputBytes = std::size_t{1} << 30;
/// The most ReadTextFile reads of an input of unknown size (a device, a FIFO, standard input),
/// 64 MiB: an endless stream such as /dev/zero is refused once this much is read, never read to its
/// end (reading 1 GiB of it would hold 2 GiB of memory for a while).
constexpr std::size_t kMaxStreamBytes = std::size_t{64} << 20;

/// The whole content of a file. Throws ConfigError(path, "", "", rule) when it is a folder, cannot
/// be opened or read, or is larger than `max_bytes` (a regular file) or min(max_bytes,
/// kMaxStreamBytes) (any other input, checked as it is read); `what` names the file in the message
/// ("the tuning job", "the checkpoint").
std::string ReadTextFile(const std::string& path,
                         const std::string& what = "file",
                         std::size_t max_bytes = kMaxInputBytes);

/// Checks, before any work is done, that `path` can be an output (see the file comment): throws
/// ConfigError naming `option` (e.g. "--report") otherwise (a folder, a missing output folder, a
/// symbolic link to nothing). An empty path is "no output" here: the command line refuses an
/// explicitly empty value before this is called (app/commands/command.cpp).
void CheckOutputPath(const std::string& option, const std::string& path);

/// Checks that no path is given for two outputs, and that no output is one of the inputs (the
/// same file, by its resolved path): throws ConfigError naming both options otherwise. Pairs are
/// (option, path); empty paths and `-` are skipped.
void CheckDistinctPaths(const std::vector<std::pair<std::string, std::string>>& outputs,
                        const std::vector<std::pair<std::string, std::string>>& inputs);

/// An output being written: a temporary file renamed into place by Commit(), or the device,
/// FIFO or standard output itself. Destroyed without Commit(), it removes its temporary file.
class OutputFile {
 public:
  /// Opens the output (see the file comment). Throws ConfigError for a folder or a symbolic link to
  /// nothing, std::runtime_error naming the path on any other failure.
  explicit OutputFile(const std::string& path);
  ~OutputFile();
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  /// Appends bytes. Throws std::runtime_error on a write error.
  void Write(const char* data, std::size_t size);
  void Write(const std::string& s) { Write(s.data(), s.size()); }
  /// Flushes and moves the content into place. Throws std::runtime_error on failure (the old file stays).
  void Commit();
  const std::string& path() const { return path_; }

 private:
  void Abandon();
  std::string path_;    // as given
  std::string target_;  // what is replaced (the link's target for a symlink)
  std::string temp_;    // temporary file beside target_, or "" when written directly
  std::FILE* file_{nullptr};
  bool direct_{false};  // device, FIFO or standard output
  bool committed_{false};
};

/// Writes `content` as the whole output `path` (OutputFile + Commit).
void WriteOutput(const std::string& path, const std::string& content);

/// Removes the temporary files and folders of this process (outputs not committed, figure
/// staging folders) when SIGINT or SIGTERM arrives, then ends the process as the signal would
/// (exit status 128 + signal). Installed once by the command-line tool.
void RemoveTemporariesOnSignal();

/// Registers a temporary path (a file, or an empty-when-done folder: its files registered after
/// it) for removal on SIGINT/SIGTERM; Unregister when it was renamed or removed.
void RegisterTemporary(const std::string& path);
void UnregisterTemporary(const std::string& path);

}  // namespace auv::io
