#pragma once
/// @file ident_log.hpp
/// A logged manoeuvre checked for identification: uniformly sampled states and held inputs.

#include <string>
#include <vector>

#include "auv/log.hpp"
#include "auv/state.hpp"

namespace auv::fitter {

/// States and inputs of one log in the standard CSV format (log.hpp: columns t, x, y, z,
/// theta, psi, u, v, w, q, r, tau1, tau2, tau3, optionally tau_cmd1..3 (all three or none),
/// further columns ignored). Row k's input is the one
/// held over [t_k, t_k+1] (zero-order hold, as the simulator logs it).
struct IdentLog {
  std::string name;        // file name, for messages and reports
  double dt{0.0};          // s, sample period (uniform)
  std::vector<double> t;   // s, sample times
  std::vector<State> x;    // logged states
  std::vector<Input> tau;  // logged inputs (tau1..3: applied, when the log also holds the commands)
  /// commanded inputs (columns tau_cmd1..3, as a run with actuators logs them beside the applied
  /// tau1..3); empty when the log has none of these columns
  std::vector<Input> tau_cmd;
  std::size_t rows() const { return t.size(); }
  double duration() const { return t.empty() ? 0.0 : t.back() - t.front(); }
};

/// Checks and converts a parsed log. Throws ConfigError(name, "row N, column C", value, rule) for
/// a missing column (row "header"), a non-finite cell, time not strictly increasing, a non-uniform
/// sample period (relative deviation above 1e-6), or fewer than `min_rows` rows. Rows count from 1
/// after the header (row N is line N + 1 of the file).
IdentLog ToIdentLog(const Log& log, const std::string& name, std::size_t min_rows);

/// Reads a CSV log file (LogFromCsv) and converts it with ToIdentLog.
IdentLog LoadIdentLog(const std::string& path, std::size_t min_rows);

}  // namespace auv::fitter
