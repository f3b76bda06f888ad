#include "auv/tuner/checkpoint.hpp"

#include "auv/io/field_io.hpp"
#include "auv/io/files.hpp"
#include "auv/io/hash.hpp"
#include "auv/tuner/tune.hpp"

namespace auv::tuner {
namespace {

// the evaluations alone, whose text the checksum covers
struct Evaluations {
  std::vector<CheckpointEvaluation> evaluations;
  void VisitFields(FieldVisitor& v) {
    v.Objects("evaluations", &evaluations, "Checkpoint evaluation (`evaluations/N`)", "");
  }
};

std::string Checksum(const std::vector<CheckpointEvaluation>& evaluations) {
  return io::Fnv1aHex(io::ToJson(Evaluations{evaluations}).Dump());
}

}  // namespace

std::string CheckpointJson(const TuneJob& job, const OptimizeResult& partial, double elapsed_s) {
  Checkpoint c;
  c.job = job.name;
  c.job_hash = io::Fnv1aHex(job.text);
  c.elapsed_s = elapsed_s;
  for (const EvaluationRecord& e : partial.history) {
    c.evaluations.push_back({e.x, e.value.objective, e.value.constraints, e.value.failed});
  }
  c.evaluations_checksum = Checksum(c.evaluations);
  c.best_evaluation = partial.best_index;
  c.best_objective = partial.best_index >= 0 ? partial.best.objective : 0.0;
  return io::ToJson(c).Dump(1) + "\n";
}

std::vector<EvaluationRecord> ReadCheckpoint(const std::string& path, const TuneJob& job, double* elapsed_s) {
  return ParseCheckpoint(io::ReadTextFile(path, "the checkpoint"), path, job, elapsed_s);
}

std::vector<EvaluationRecord> ParseCheckpoint(const std::string& text,
                                              const std::string& path,
                                              const TuneJob& job,
                                              double* elapsed_s) {
  const io::Json doc = io::ParseJson(text, path);
  Checkpoint c;
  io::ReadStruct(doc, {path, ""}, &c);
  const io::Location root{path, ""};
  if (c.job_hash != io::Fnv1aHex(job.text)) {
    throw root.At("job_hash")
        .Error("\"" + c.job_hash + "\"",
               "belongs to another job or an edited job file (" + c.job + "); resume needs the same job");
  }
  if (c.evaluations_checksum != Checksum(c.evaluations)) {
    throw root.At("evaluations_checksum")
        .Error("\"" + c.evaluations_checksum + "\"",
               "does not match the evaluations: the checkpoint was edited or damaged");
  }
  *elapsed_s = c.elapsed_s;
  std::vector<EvaluationRecord> out;
  const int seen = job.SearchConstraintCount();
  for (std::size_t i = 0; i < c.evaluations.size(); ++i) {
    const CheckpointEvaluation& e = c.evaluations[i];
    const io::Location at = root.At("evaluations").At(i);
    if (e.x.size() != job.parameters.size()) {
      throw at.At("x").Error(std::to_string(e.x.size()) + " coordinates",
                             "must have one coordinate per parameter (" + std::to_string(job.parameters.size()) + ")");
    }
    if (static_cast<int>(e.constraints.size()) != seen) {
      throw at.At("constraints")
          .Error(std::to_string(e.constraints.size()) + " values",
                 "must have one value per constraint the search sees (" + std::to_string(seen) + ")");
    }
    EvaluationRecord r;
    r.index = static_cast<int>(i);
    r.x = e.x;
    r.value.objective = e.objective;
    r.value.constraints = e.constraints;
    r.value.failed = e.failed;
    out.push_back(std::move(r));
  }
  return out;
}

void WriteCheckpoint(const CheckpointPolicy& policy,
                     const TuneJob& job,
                     const OptimizeResult& partial,
                     double elapsed_s,
                     const std::string& note) {
  if (!policy.checkpoint.empty()) io::WriteOutput(policy.checkpoint, CheckpointJson(job, partial, elapsed_s));
  if (!policy.best_so_far.empty() && partial.best_index >= 0) {
    io::WriteOutput(policy.best_so_far, TunedGainsFile(job, job.Values(partial.best_x), note).Dump(2) + "\n");
  }
}

std::string CheckpointFieldReference() {
  return io::FieldDocs("Tuning checkpoints (`OUT/NAME.checkpoint.json`, `auvtune tune --resume`)",
                       "Written by `tune`; read back only for the same job. Shown for reference: edit nothing.",
                       Checkpoint{});
}

}  // namespace auv::tuner
