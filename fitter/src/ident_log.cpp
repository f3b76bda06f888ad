#include "auv/fitter/ident_log.hpp"

#include <algorithm>
#include <cmath>

#include "auv/fields.hpp"
#include "auv/io/files.hpp"
#include "auv/log_csv.hpp"

namespace auv::fitter {
namespace {

const char* const kStateColumns[10] = {"x", "y", "z", "theta", "psi", "u", "v", "w", "q", "r"};
const char* const kInputColumns[3] = {"tau1", "tau2", "tau3"};
const char* const kCommandColumns[3] = {"tau_cmd1", "tau_cmd2", "tau_cmd3"};

std::size_t RequireColumn(const Log& log, const std::string& name, const char* column) {
  for (std::size_t i = 0; i < log.columns.size(); ++i) {
    if (log.columns[i] == column) return i;
  }
  throw ConfigError(name, std::string("row header, column ") + column, "", "required column is missing");
}

std::string Where(std::size_t row, const char* column) {
  return "row " + std::to_string(row + 1) + ", column " + column;
}

}  // namespace

IdentLog ToIdentLog(const Log& log, const std::string& name, std::size_t min_rows_in) {
  const std::size_t min_rows = std::max<std::size_t>(min_rows_in, 2);
  const std::size_t ct = RequireColumn(log, name, "t");
  std::size_t cs[10], ci[3];
  for (int i = 0; i < 10; ++i) cs[i] = RequireColumn(log, name, kStateColumns[i]);
  for (int i = 0; i < 3; ++i) ci[i] = RequireColumn(log, name, kInputColumns[i]);
  // the commanded inputs: all three columns or none
  std::size_t cc[3];
  int commands = 0;
  for (int i = 0; i < 3; ++i) {
    if (log.has(kCommandColumns[i])) {
      cc[i] = log.column(kCommandColumns[i]);
      ++commands;
    }
  }
  if (commands != 0 && commands != 3) {
    for (int i = 0; i < 3; ++i) {
      if (!log.has(kCommandColumns[i])) {
        throw ConfigError(name,
                          std::string("row header, column ") + kCommandColumns[i],
                          "",
                          "the commanded input needs all three columns tau_cmd1..3 (or none)");
      }
    }
  }
  const std::size_t n = log.rows();
  if (n < min_rows) {
    throw ConfigError(name,
                      "row " + std::to_string(n),
                      std::to_string(n) + " rows",
                      "too short to fit: at least " + std::to_string(min_rows) + " rows are needed");
  }
  IdentLog out;
  out.name = name;
  out.t.resize(n);
  out.x.resize(n);
  out.tau.resize(n);
  if (commands == 3) out.tau_cmd.resize(n);
  for (std::size_t r = 0; r < n; ++r) {
    auto cell = [&](std::size_t c, const char* col) {
      const double v = log.at(r, c);
      if (!std::isfinite(v)) throw ConfigError(name, Where(r, col), FormatNumber(v), "every cell must be finite");
      return v;
    };
    out.t[r] = cell(ct, "t");
    for (int i = 0; i < 10; ++i) out.x[r][i] = cell(cs[i], kStateColumns[i]);
    for (int i = 0; i < 3; ++i) out.tau[r][i] = cell(ci[i], kInputColumns[i]);
    if (commands == 3) {
      for (int i = 0; i < 3; ++i) out.tau_cmd[r][i] = cell(cc[i], kCommandColumns[i]);
    }
    if (r > 0 && !(out.t[r] > out.t[r - 1])) {
      throw ConfigError(name,
                        Where(r, "t"),
                        FormatNumber(out.t[r]),
                        "time must increase strictly (previous row: " + FormatNumber(out.t[r - 1]) + ")");
    }
  }
  // uniform sampling: every step equal to the first one
  const double first = out.t[1] - out.t[0];
  for (std::size_t r = 1; r < n; ++r) {
    const double step = out.t[r] - out.t[r - 1];
    if (std::abs(step - first) > 1e-6 * first) {
      throw ConfigError(
          name,
          Where(r, "t"),
          FormatNumber(out.t[r]),
          "samples must be uniform (step " + FormatNumber(step) + " s, first step " + FormatNumber(first) + " s)");
    }
  }
  out.dt = (out.t[n - 1] - out.t[0]) / static_cast<double>(n - 1);
  return out;
}

IdentLog LoadIdentLog(const std::string& path, std::size_t min_rows) {
  return ToIdentLog(LogFromCsv(io::ReadTextFile(path, "the log file"), path), path, min_rows);
}

}  // namespace auv::fitter
