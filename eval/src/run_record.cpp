#include "auv/eval/run_record.hpp"

namespace auv::eval {

void RunRecord::VisitFields(FieldVisitor& v) {
  v.Field("run", &run, NonNegative(), "-", "run index (scenario x entries + entry)");
  v.Field("entry", &entry, AtLeast(0), "-", "entry of the evaluation");
  v.Field("scenario_index", &scenario_index, AtLeast(0), "-", "scenario of the set");
  v.Text("scenario", &scenario, "the scenario's name");
  v.Field("duration", &duration, NonNegative(), "s", "the scenario's planned duration");
  v.Flag("invalid_gains", &invalid_gains, "the gains broke a cross-field rule (not simulated)");
  v.Choice("outcome", &outcome, kOutcomeNames, "how the run ended");
  v.Text("message", &message, "why it diverged");
  v.Field("t_end", &t_end, AnyFinite(), "s", "time of the last sample");
  v.Field("steps", &steps, NonNegative(), "-", "control steps taken");
  for (const MetricInfo& m : MetricTable()) v.Field(m.name, &(metrics.*m.member), OrUnset(AnyFinite()), m.unit, m.doc);
  v.Field("samples", &metrics.samples, NonNegative(), "-", "samples of the metrics");
  v.Objects("legs", &legs, "Leg metrics", "the track metrics of each leg");
  v.Field("wall_time_s", &wall_time_s, NonNegative(), "s", "wall-clock time of the simulation");
}

}  // namespace auv::eval
