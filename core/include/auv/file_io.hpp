#pragma once
/// @file file_io.hpp
/// Crash-safe output files and the CSV log format.

#include <string>

#include "auv/fields.hpp"
#include "auv/simulator.hpp"

namespace auv {

/// Writes `content` to a temporary file beside `path`, flushes it, then renames it over `path`,
/// so a reader never sees a half-written file and a failure leaves `path` untouched.
/// Throws std::runtime_error naming the path on failure.
void WriteFileAtomically(const std::string& path, const std::string& content);

/// CSV text of a log: one header row of column names, then one row per sample; numbers in
/// shortest round-trip form (parsing them back gives the same doubles).
std::string LogToCsv(const Log& log);

/// Parses CSV produced by LogToCsv (or any CSV with a header row and numeric cells).
/// Throws ConfigError naming the file, the line and the offending cell on malformed input.
Log LogFromCsv(const std::string& text, const std::string& display_name);

}  // namespace auv
