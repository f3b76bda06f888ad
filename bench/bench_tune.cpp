// One tuner evaluation batch: the training set of a tuning job (table1, table2 and two variations,
// four full 2200 s runs) simulated at the job's starting gains on 1 or 2 threads.
// items/s = scenario runs per second.
// The search's own cost: the default search of a shipped job (8 parameters, one constraint, 160
// evaluations) on an evaluation that costs nothing (a constrained quadratic); time per evaluation
// is what the search adds to each (compare with BM_TuneEvaluationBatch).

#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "auv/tuner/optimizer.hpp"
#include "auv/tuner/tune.hpp"
#include "auv/tuner/tune_job.hpp"

namespace {

using namespace auv;
using namespace auv::tuner;

void BM_TuneEvaluationBatch(benchmark::State& state, const std::string& controller) {
  const TuneJob job = LoadTuneJob(std::string(AUV_SOURCE_DIR) + "/configs/tune/equal/" + controller + ".json");
  const int threads = static_cast<int>(state.range(0));
  const std::vector<ScenarioRun> start = RunGains(job, *job.start_gains, job.training, threads);  // warm-up
  const TuneObjective objective(job, threads, start);
  std::vector<double> x;
  for (const TuneParameter& p : job.parameters) x.push_back(p.ToUnit(p.start));
  for (auto _ : state) {
    const PointValue v = objective(x);
    benchmark::DoNotOptimize(v.objective);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<long>(job.training.size()));
  state.counters["runs_per_batch"] = static_cast<double>(job.training.size());
}
BENCHMARK_CAPTURE(BM_TuneEvaluationBatch, gappc, std::string("gappc"))
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_TuneEvaluationBatch, los_pid, std::string("los_pid"))
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void BM_SearchOverhead(benchmark::State& state) {
  constexpr int kN = 8;
  OptimizationProblem p;
  p.dimension = kN;
  p.constraint_count = 1;
  p.start = std::vector<double>(kN, 0.5);
  p.constraint_margins = {SearchOptions{}.constraint_margin};
  p.evaluate = [](const std::vector<double>& x) {
    double f = 0, g = -3.0;
    for (int i = 0; i < kN; ++i) {
      f += (i + 1) * (x[i] - 0.6) * (x[i] - 0.6);
      g += x[i] * 0.9;
    }
    return PointValue{f, {g / 3.0}};
  };
  SearchOptions o;  // the default search
  o.max_evaluations = 160;
  long evaluations = 0;
  for (auto _ : state) {
    const OptimizeResult r = Optimize(p, o, {});
    evaluations += r.evaluations;
    benchmark::DoNotOptimize(r.best.objective);
  }
  state.SetItemsProcessed(evaluations);
  // seconds of the search's own work per evaluation
  state.counters["s_per_evaluation"] =
      benchmark::Counter(static_cast<double>(evaluations), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_SearchOverhead)->Unit(benchmark::kMillisecond);

}  // namespace
