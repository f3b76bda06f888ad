#include "auv/file_io.hpp"

#include <algorithm>

#include <charconv>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <unistd.h>

namespace auv {

void WriteFileAtomically(const std::string& path, const std::string& content) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  const fs::path tmp = target.parent_path() / ("." + target.filename().string() + ".tmp." + std::to_string(::getpid()));
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error(path + ": cannot create temporary file " + tmp.string());
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
    out.flush();
    if (!out) {
      std::error_code ec;
      fs::remove(tmp, ec);
      throw std::runtime_error(path + ": write failed");
    }
  }
  std::error_code ec;
  fs::rename(tmp, target, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw std::runtime_error(path + ": cannot rename the temporary file into place");
  }
}

std::string LogToCsv(const Log& log) {
  std::string out;
  const std::size_t nc = log.columns.size();
  out.reserve(log.data.size() * 12 + 256);
  for (std::size_t c = 0; c < nc; ++c) out += (c ? "," : "") + log.columns[c];
  out += '\n';
  char buf[40];
  for (std::size_t r = 0; r < log.rows(); ++r) {
    for (std::size_t c = 0; c < nc; ++c) {
      if (c) out += ',';
      const auto res = std::to_chars(buf, buf + sizeof(buf), log.data[r * nc + c]);
      out.append(buf, res.ptr);
    }
    out += '\n';
  }
  return out;
}

Log LogFromCsv(const std::string& text, const std::string& display_name) {
  Log log;
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line)) throw ConfigError(display_name, "line 1", "", "a log needs a header row");
  {
    std::stringstream ss(line);
    std::string col;
    while (std::getline(ss, col, ',')) log.columns.push_back(col);
  }
  long lineno = 1;
  while (std::getline(in, line)) {
    ++lineno;
    if (line.empty()) continue;
    std::size_t count = 0;
    const char* p = line.data();
    const char* end = p + line.size();
    while (p <= end) {
      const char* comma = std::find(p, end, ',');
      double v = 0;
      const auto res = std::from_chars(p, comma, v);
      if (res.ec != std::errc() || res.ptr != comma) {
        throw ConfigError(display_name, "line " + std::to_string(lineno) + ", column " + std::to_string(count + 1),
                          "\"" + std::string(p, comma) + "\"", "every cell must be a number");
      }
      log.data.push_back(v);
      ++count;
      p = comma + 1;
      if (comma == end) break;
    }
    if (count != log.columns.size()) {
      throw ConfigError(display_name, "line " + std::to_string(lineno), std::to_string(count) + " cells",
                        "every row must have as many cells as the header (" + std::to_string(log.columns.size()) + ")");
    }
  }
  return log;
}

}  // namespace auv
