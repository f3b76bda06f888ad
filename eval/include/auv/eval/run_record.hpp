#pragma once
/// @file run_record.hpp
/// The record of one run of an evaluation: which entry on which scenario, and how the simulation
/// ended (the RolloutResult). `compare`, `run`, `tune`, campaigns and `evaluate` keep this one
/// record; its field table is the one binary form that MPI ranks exchange (io/field_bytes.hpp).

#include <string>

#include "auv/fields.hpp"
#include "auv/simulator.hpp"

namespace auv::eval {

/// Run `run` of an evaluation of E entries: entry run % E on scenario run / E of the set.
struct RunRecord : RolloutResult {
  long run{0};
  int entry{0};
  int scenario_index{0};
  std::string scenario;       // the scenario's name
  double duration{0};         // s, the scenario's planned duration
  bool invalid_gains{false};  // the gains broke a cross-field rule of the controller: not simulated
  double wall_time_s{0};      // s, of the simulation (varies run to run: never in rows or hashes)

  /// Completed, and with valid gains.
  bool completed() const { return outcome == Outcome::kCompleted && !invalid_gains; }
  /// The fields, for the binary form (every field).
  void VisitFields(FieldVisitor& v);
};

}  // namespace auv::eval
