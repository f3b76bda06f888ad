#pragma once
/// @file checkpoint.hpp
/// Checkpoints of a running search: every evaluation so far, so `--resume` can replay them through
/// the same seeded search, which retraces its path and continues. A checkpoint names its job by a
/// hash of the job file and holds a checksum of its evaluations: an edited checkpoint, a point
/// outside the search box or a checkpoint of another job is refused.

#include <string>
#include <vector>

#include "auv/fields.hpp"
#include "auv/tuner/optimizer.hpp"
#include "auv/tuner/tune_job.hpp"

namespace auv::tuner {

/// The checkpoint format this auvtune writes and reads.
constexpr int kCheckpointVersion = 2;

/// One recorded evaluation.
struct CheckpointEvaluation {
  std::vector<double> x;  // unit-cube point
  double objective{0};
  std::vector<double> constraints;
  int failed{0};

  void VisitFields(FieldVisitor& v) {
    v.Field(
        "x", &x, Closed(0.0, 1.0), "-", "the point, in unit-cube coordinates of the parameters", Presence::kRequired);
    v.Field("objective", &objective, AnyFinite(), "-", "the objective there", Presence::kRequired);
    v.Field(
        "constraints", &constraints, AnyFinite(), "-", "the constraint values there (<= 0: met)", Presence::kRequired);
    v.Field("failed", &failed, Closed(0, 1000000000), "-", "training runs there that diverged or could not start");
  }
};

/// The checkpoint file.
struct Checkpoint {
  int checkpoint_version{kCheckpointVersion};
  std::string job;       // the job's name
  std::string job_hash;  // FNV-1a of the job file
  double elapsed_s{0};   // wall time spent so far
  std::vector<CheckpointEvaluation> evaluations;
  std::string evaluations_checksum;  // FNV-1a of the evaluations as written
  int best_evaluation{-1};
  double best_objective{0};

  void VisitFields(FieldVisitor& v) {
    v.Field("checkpoint_version",
            &checkpoint_version,
            Closed(kCheckpointVersion, kCheckpointVersion),
            "-",
            "format version",
            Presence::kRequired);
    v.Text("job", &job, "name of the job", Presence::kRequired);
    v.Text(
        "job_hash", &job_hash, "FNV-1a of the job file: a checkpoint resumes only the same job", Presence::kRequired);
    v.Field("elapsed_s", &elapsed_s, NonNegative(), "s", "wall time spent so far", Presence::kRequired);
    v.Objects("evaluations",
              &evaluations,
              "Checkpoint evaluation (`evaluations/N`)",
              "every evaluation so far",
              Presence::kRequired);
    v.Text("evaluations_checksum",
           &evaluations_checksum,
           "FNV-1a of the evaluations: edits are refused",
           Presence::kRequired);
    v.Field("best_evaluation", &best_evaluation, AtLeast(-1), "-", "index of the best evaluation (-1: none)");
    v.Field("best_objective", &best_objective, AnyFinite(), "-", "its objective");
  }
};

/// Where checkpoints go; empty paths write none.
struct CheckpointPolicy {
  std::string checkpoint;   // OUT/NAME.checkpoint.json
  std::string best_so_far;  // OUT/NAME.best-so-far.gains.json
};

/// The checkpoint text of a search in progress.
std::string CheckpointJson(const TuneJob& job, const OptimizeResult& partial, double elapsed_s);
/// Reads a checkpoint of `job` strictly: the field table, then the job hash, the checksum, one
/// coordinate per parameter inside the box and one value per constraint. Throws ConfigError
/// (file, JSON path, value, rule).
std::vector<EvaluationRecord> ReadCheckpoint(const std::string& path, const TuneJob& job, double* elapsed_s);
/// The same from a checkpoint's text.
std::vector<EvaluationRecord> ParseCheckpoint(const std::string& text,
                                              const std::string& display_name,
                                              const TuneJob& job,
                                              double* elapsed_s);
/// Writes the checkpoint and the best-so-far gains of `policy` (atomically).
void WriteCheckpoint(const CheckpointPolicy& policy,
                     const TuneJob& job,
                     const OptimizeResult& partial,
                     double elapsed_s,
                     const std::string& note);

/// Markdown table of the checkpoint file (for `auvtune fields`).
std::string CheckpointFieldReference();

}  // namespace auv::tuner
