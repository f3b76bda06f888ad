#include "auv/tuner/optimizer.hpp"

#include <nlopt.h>

#include <algorithm>
#include <cassert>
#include <chrono>
#include <cmath>
#include <cstring>
#include <exception>
#include <random>
#include <stdexcept>
#include <unordered_map>
#include <utility>

#include "auv/random.hpp"

namespace auv::tuner {

namespace {

struct AlgorithmInfo {
  const char* name;
  nlopt_algorithm id;
  bool global;
  bool constraints;  // takes inequality constraints natively
};

// derivative-free algorithms only: the objective is a simulation and has no gradient
constexpr AlgorithmInfo kAlgorithms[] = {
    {"GN_CRS2_LM", NLOPT_GN_CRS2_LM, true, false},
    {"GN_ISRES", NLOPT_GN_ISRES, true, true},
    {"GN_DIRECT", NLOPT_GN_DIRECT, true, false},
    {"GN_DIRECT_L", NLOPT_GN_DIRECT_L, true, false},
    {"GN_DIRECT_L_RAND", NLOPT_GN_DIRECT_L_RAND, true, false},
    {"GN_ORIG_DIRECT", NLOPT_GN_ORIG_DIRECT, true, true},
    {"GN_ORIG_DIRECT_L", NLOPT_GN_ORIG_DIRECT_L, true, true},
    {"GN_ESCH", NLOPT_GN_ESCH, true, false},
    {"LN_BOBYQA", NLOPT_LN_BOBYQA, false, false},
    {"LN_SBPLX", NLOPT_LN_SBPLX, false, false},
    {"LN_COBYLA", NLOPT_LN_COBYLA, false, true},
    {"LN_NELDERMEAD", NLOPT_LN_NELDERMEAD, false, false},
    {"LN_NEWUOA_BOUND", NLOPT_LN_NEWUOA_BOUND, false, false},
    {"LN_PRAXIS", NLOPT_LN_PRAXIS, false, false},
};

const AlgorithmInfo* Find(const std::string& name) {
  for (const AlgorithmInfo& a : kAlgorithms) {
    if (name == a.name) return &a;
  }
  return nullptr;
}

std::string Names(bool global) {
  std::string s;
  for (const AlgorithmInfo& a : kAlgorithms) {
    if (a.global == global) s += (s.empty() ? "" : ", ") + std::string(a.name);
  }
  return s;
}

// an NLopt optimizer handle, destroyed on every way out
class NloptHandle {
 public:
  explicit NloptHandle(nlopt_opt p) : p_(p) {
    if (!p_) throw std::runtime_error("NLopt could not create an optimizer");
  }
  ~NloptHandle() { nlopt_destroy(p_); }
  NloptHandle(const NloptHandle&) = delete;
  NloptHandle& operator=(const NloptHandle&) = delete;
  nlopt_opt get() const { return p_; }

 private:
  nlopt_opt p_;
};

// a unit-cube point as the key of the evaluation cache: its exact bits
std::string Key(unsigned n, const double* x) {
  return std::string(reinterpret_cast<const char*>(x), n * sizeof(double));
}
std::string Key(const std::vector<double>& x) { return Key(static_cast<unsigned>(x.size()), x.data()); }

// the radical inverse of i in base b (the Halton sequence's coordinate)
double RadicalInverse(unsigned long i, unsigned b) {
  double f = 1.0, r = 0.0;
  while (i > 0) {
    f /= b;
    r += f * static_cast<double>(i % b);
    i /= b;
  }
  return r;
}

// the given start point (clamped to the cube), then `count` - 1 random or spread points (Halton
// points shifted by one seeded random vector, modulo 1): the starts' points, or the screen's after
// the first; all drawn before any start runs so that every start's point is known wherever it runs
std::vector<std::vector<double>> StartPoints(const OptimizationProblem& problem, const SearchOptions& o, int count) {
  static constexpr unsigned kPrimes[] = {2,  3,  5,  7,  11, 13, 17, 19, 23, 29, 31,  37,  41,  43,  47,
                                         53, 59, 61, 67, 71, 73, 79, 83, 89, 97, 101, 103, 107, 109, 113};
  const std::size_t n = problem.start.size();
  std::mt19937_64 rng(static_cast<std::uint64_t>(o.seed));
  std::vector<std::vector<double>> points;
  std::vector<double> x0(problem.start);
  for (double& xi : x0) xi = std::clamp(xi, 0.0, 1.0);
  points.push_back(x0);
  const bool lds = o.start_points == "lds" && n <= std::size(kPrimes);
  std::vector<double> shift(n);
  if (lds) {
    for (double& v : shift) v = Uniform01(&rng);
  }
  for (int s = 1; s < count; ++s) {
    std::vector<double> x(n);
    for (std::size_t i = 0; i < n; ++i) {
      if (lds) {
        const double h = RadicalInverse(static_cast<unsigned long>(s), kPrimes[i]) + shift[i];
        x[i] = h - std::floor(h);
      } else {
        x[i] = Uniform01(&rng);
      }
    }
    points.push_back(std::move(x));
  }
  return points;
}

// the state shared by the NLopt callbacks of every phase
class Search {
 public:
  Search(const OptimizationProblem& p, const SearchOptions& o, const SearchHooks& h)
      : problem_(p), options_(o), hooks_(h), t0_(std::chrono::steady_clock::now()) {
    for (const auto& [x, v] : p.known) known_[Key(x)] = v;
    if (h.replay) {
      for (const EvaluationRecord& r : *h.replay) replay_.emplace(Key(r.x), r.value);
    }
  }

  OptimizeResult& result() { return result_; }

  struct Phase {
    nlopt_result code{NLOPT_SUCCESS};
    bool spent{false};  // the phase used its whole budget
  };

  // runs phase `index` from x (in place), answering from `cache` (grown with its evaluations)
  // (`step`: the local algorithm's initial step, unit cube)
  // (`bounds`: the phase sees each group of constraints as its max, OptimizationProblem::constraint_groups)
  Phase RunPhase(
      int index, const AlgorithmInfo& alg, int budget, bool local, double step, bool bounds, std::vector<double>* x) {
    const unsigned n = static_cast<unsigned>(problem_.dimension);
    const bool constrained = problem_.constraint_count > 0;
    grouped_ = bounds && !problem_.constraint_groups.empty();
    const int seen = grouped_ ? problem_.constraint_groups.back() + 1 : problem_.constraint_count;
    const bool auglag = constrained && !alg.constraints;
    const std::string what = std::string(local ? "local " : "global ") + alg.name;
    const std::string how =
        constrained ? auglag ? "; constraints by augmented Lagrangian (AUGLAG)" : "; constraints native" : "";
    BeginPhase(index, budget);
    result_.phases[index] = what + ", " + std::to_string(budget) + " evaluations budgeted" + how;

    // NLopt counts the calls answered from the cache too: its own limit only guards against a
    // phase that keeps asking for known points; the phase's budget ends it (forced stop)
    const int call_limit = 4 * budget + 50;
    const NloptHandle main(nlopt_create(auglag ? NLOPT_AUGLAG : alg.id, n));
    const std::vector<double> lo(n, 0.0), hi(n, 1.0);
    nlopt_set_lower_bounds(main.get(), lo.data());
    nlopt_set_upper_bounds(main.get(), hi.data());
    nlopt_set_min_objective(main.get(), &Search::Objective, this);
    if (constrained) {
      const std::vector<double> tol(seen, options_.constraint_tolerance);
      nlopt_add_inequality_mconstraint(main.get(), static_cast<unsigned>(seen), &Search::Constraints, this, tol.data());
    }
    nlopt_set_maxeval(main.get(), call_limit);
    if (local) {
      nlopt_set_initial_step1(main.get(), step);
      nlopt_set_xtol_rel(main.get(), options_.local_xtol);
    }
    if (auglag) {
      const NloptHandle sub(nlopt_create(alg.id, n));
      if (local) nlopt_set_initial_step1(sub.get(), step);
      nlopt_set_xtol_rel(sub.get(), options_.local_xtol);
      nlopt_set_lower_bounds(sub.get(), lo.data());
      nlopt_set_upper_bounds(sub.get(), hi.data());
      nlopt_set_maxeval(sub.get(), call_limit);
      nlopt_set_local_optimizer(main.get(), sub.get());  // copies sub
    }
    current_ = main.get();
    double f = 0;
    Phase out;
    out.code = nlopt_optimize(main.get(), x->data(), &f);
    current_ = nullptr;
    // an exception thrown in a callback stopped the search: it continues here, not through NLopt's C frames
    if (error_) std::rethrow_exception(std::exchange(error_, nullptr));
    out.spent = phase_spent_ >= budget;
    // what the phase spent, and how it ended
    const std::string ended = out.spent ? "budget spent"
                              : abandoned_
                                  ? "abandoned: its first " + std::to_string(phase_spent_) + " evaluations all failed"
                                  : std::string("NLopt ") + nlopt_result_to_string(out.code);
    const std::string hits = HitsText();
    result_.phases[index] = what + ": " + std::to_string(phase_spent_) + " of " + std::to_string(budget) +
                            " evaluations" + how + hits + "; " + ended;
    result_.cache_hits += phase_hits_;
    return out;
  }

  // the screen (phase 0): each point evaluated once, in order, before the starts; its records are
  // known to every start
  void Screen(const std::vector<std::vector<double>>& points) {
    BeginPhase(0, static_cast<int>(points.size()));
    cache_ = known_;
    const unsigned n = static_cast<unsigned>(problem_.dimension);
    for (const std::vector<double>& x : points) {
      if (!Value(n, x.data())) break;  // stopped
    }
    screen_ = result_.history;
    const std::string hits = HitsText();
    result_.phases[0] = "screen: " + std::to_string(phase_spent_) + " of " + std::to_string(points.size()) +
                        " spread points evaluated" + hits;
    result_.cache_hits += phase_hits_;
    screened_ = true;
    screen_hits_ = phase_hits_;
  }

  // start s (phase `index`), independent of every other: its own cache (what is known before the
  // search, the screen's points and its own evaluations), seed, point and budget
  StartResult RunStart(int s, int index, const AlgorithmInfo& alg, bool local, int budget, std::vector<double> x) {
    StartResult out;
    if (stopped_) {
      out.phase = std::string(local ? "local " : "global ") + alg.name + ": not run (the search was stopped)";
      out.stopped = true;
      out.stop_reason = stop_reason_;
      if (result_.phases.size() <= static_cast<std::size_t>(index)) result_.phases.resize(index + 1);
      result_.phases[index] = out.phase;
      return out;
    }
    cache_ = known_;
    for (const EvaluationRecord& r : screen_) cache_.emplace(Key(r.x), r.value);
    const std::size_t first = result_.history.size();
    const int hits_before = result_.cache_hits;
    nlopt_srand(static_cast<unsigned long>(options_.seed) * 7919ULL +
                static_cast<unsigned long>(s));  // CRS2, ISRES, ESCH
    abandon_after_ = options_.abandon_after >= 0 ? options_.abandon_after : problem_.dimension + 2;
    // a local start from a spread or screened point may take its own initial step
    const double step =
        s > 0 && options_.spread_initial_step > 0 ? options_.spread_initial_step : options_.local_initial_step;
    const Phase p = RunPhase(index, alg, budget, local, step, true, &x);
    abandon_after_ = 0;
    out.phase = result_.phases[index];
    out.records.assign(result_.history.begin() + static_cast<std::ptrdiff_t>(first), result_.history.end());
    out.cache_hits = result_.cache_hits - hits_before;
    out.stopped = stopped_;
    out.spent = p.spent;
    out.stop_reason = stop_reason_;
    out.code = static_cast<int>(p.code);
    return out;
  }

  // the whole search from the screen and its starts' results, in start order (as if they had run
  // one after the other)
  void Merge(const std::vector<StartResult>& starts) {
    OptimizeResult r;
    const std::size_t offset = screened_ ? 1 : 0;
    r.phases.resize(offset + starts.size());
    // appends a phase's records, numbered in the merged order
    const auto append = [this, &r](const std::vector<EvaluationRecord>& records, std::size_t phase) {
      for (EvaluationRecord rec : records) {
        rec.index = r.evaluations++;
        rec.phase = static_cast<int>(phase);
        r.replayed += rec.replayed ? 1 : 0;
        Consider(rec, &r);
        r.history.push_back(std::move(rec));
      }
    };
    if (offset > 0) {
      r.phases[0] = result_.phases[0];
      r.cache_hits = screen_hits_;
      append(screen_, 0);
    }
    for (std::size_t s = 0; s < starts.size(); ++s) {
      const StartResult& st = starts[s];
      r.phases[offset + s] = st.phase;
      r.cache_hits += st.cache_hits;
      r.start_groups = std::max(r.start_groups, st.group + 1);
      append(st.records, offset + s);
      if (st.stopped && !stopped_) {
        stopped_ = true;
        stop_reason_ = st.stop_reason;
      }
    }
    result_ = std::move(r);
  }

  // the polish answers every point evaluated so far
  void KnowAll() {
    cache_ = known_;
    for (const EvaluationRecord& r : result_.history) cache_.emplace(Key(r.x), r.value);
  }

  bool BudgetLeft() const { return result_.evaluations < options_.max_evaluations && !stopped_; }
  const std::string& stop_reason() const { return stop_reason_; }

 private:
  void Consider(const EvaluationRecord& rec, OptimizeResult* r) const {
    if (r->best_index < 0 || Better(rec.value, r->best, options_.constraint_tolerance)) {
      r->best = rec.value;
      r->best_x = rec.x;
      r->best_index = rec.index;
      r->feasible = rec.value.Violation() <= options_.constraint_tolerance;
    }
  }

  // NLopt's C callbacks: nothing is thrown through them; an exception is kept and the search stopped
  static double Objective(unsigned n, const double* x, double* grad, void* data) noexcept {
    (void)grad;  // derivative-free algorithms only
    Search* s = static_cast<Search*>(data);
    const PointValue* v = s->SafeValue(n, x);
    return v ? v->objective : HUGE_VAL;
  }

  static void Constraints(unsigned m, double* c, unsigned n, const double* x, double* grad, void* data) noexcept {
    (void)grad;
    Search* s = static_cast<Search*>(data);
    const PointValue* v = s->SafeValue(n, x);
    const std::vector<double>& margins = s->problem_.constraint_margins;
    const auto seen = [&](std::size_t k) {
      return v ? v->constraints[k] + (k < margins.size() ? margins[k] : 0.0) : HUGE_VAL;
    };
    if (!s->grouped_) {
      for (unsigned k = 0; k < m; ++k) c[k] = seen(k);
      return;
    }
    // each group as the max of its parts
    const std::vector<int>& groups = s->problem_.constraint_groups;
    for (unsigned g = 0; g < m; ++g) c[g] = -HUGE_VAL;
    for (std::size_t k = 0; k < groups.size(); ++k) c[groups[k]] = std::max(c[groups[k]], seen(k));
  }

  const PointValue* SafeValue(unsigned n, const double* x) noexcept {
    if (error_) return nullptr;
    try {
      return Value(n, x);
    } catch (...) {
      error_ = std::current_exception();
      Stop();
      return nullptr;
    }
  }

  // the value at x: from the cache when the phase knows the point (NLopt also asks for the
  // objective and the constraints of one point separately), from the replay record when the
  // interrupted run evaluated it, else evaluated; nullptr once the phase's budget is spent
  const PointValue* Value(unsigned n, const double* x) {
    std::string key = Key(n, x);
    if (const auto it = cache_.find(key); it != cache_.end()) {
      if (key != last_key_) ++phase_hits_;
      last_key_ = std::move(key);
      return &it->second;
    }
    if (phase_spent_ >= phase_budget_ || result_.evaluations >= options_.max_evaluations) {
      Stop();
      return nullptr;
    }
    EvaluationRecord rec;
    rec.index = result_.evaluations;
    rec.phase = phase_;
    rec.x.assign(x, x + n);
    if (const auto it = replay_.find(key); it != replay_.end()) {
      rec.value = it->second;
      rec.replayed = true;
      ++result_.replayed;
    } else {
      if (!Admit()) {
        Stop();
        return nullptr;
      }
      rec.value = problem_.evaluate(rec.x);
      if (static_cast<int>(rec.value.constraints.size()) != problem_.constraint_count) {
        throw std::logic_error("evaluate returned the wrong number of constraints");
      }
    }
    ++result_.evaluations;
    ++phase_spent_;
    Consider(rec, &result_);
    const PointValue* v = &cache_.emplace(key, rec.value).first->second;
    last_key_ = std::move(key);
    result_.history.push_back(std::move(rec));
    if (hooks_.on_evaluation) hooks_.on_evaluation(result_.history.back(), result_);
    phase_failed_ += result_.history.back().value.failed > 0 ? 1 : 0;
    if (phase_spent_ >= phase_budget_) Stop();  // this value is the phase's last
    // feasibility first: a start that has met only failing (diverging) points ends
    if (abandon_after_ > 0 && phase_spent_ == abandon_after_ && phase_failed_ == phase_spent_) {
      abandoned_ = true;
      Stop();
    }
    return v;
  }

  void BeginPhase(int index, int budget) {
    if (result_.phases.size() <= static_cast<std::size_t>(index)) result_.phases.resize(index + 1);
    phase_ = index;
    phase_budget_ = budget;
    phase_spent_ = 0;
    phase_hits_ = 0;
    phase_failed_ = 0;
    abandoned_ = false;
    last_key_.clear();
  }

  // the running phase's points asked for again, as its description says them
  std::string HitsText() const {
    return phase_hits_ > 0 ? "; " + std::to_string(phase_hits_) + " repeated points answered" : "";
  }

  // ends the running NLopt phase (the screen runs without one)
  void Stop() {
    if (current_) nlopt_force_stop(current_);
  }

  // may another evaluation run? records why not
  bool Admit() {
    if (stopped_) return false;
    const bool signal = hooks_.stop_requested && hooks_.stop_requested();
    const double elapsed =
        hooks_.elapsed_before_s + std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
    const bool wall = !signal && elapsed >= options_.max_wall_time_s;
    bool stop = signal || wall;
    if (hooks_.agree) stop = hooks_.agree(stop);
    if (stop) {
      stopped_ = true;
      stop_reason_ = signal ? "stopped on request (signal)"
                     : wall ? "wall-time budget reached"
                            : "stopped on request (signal, on another rank)";
      return false;
    }
    return true;
  }

  const OptimizationProblem& problem_;
  const SearchOptions& options_;
  const SearchHooks& hooks_;
  const std::chrono::steady_clock::time_point t0_;
  OptimizeResult result_;
  std::unordered_map<std::string, PointValue> known_;   // before the search
  std::unordered_map<std::string, PointValue> replay_;  // the interrupted run's evaluations
  std::unordered_map<std::string, PointValue> cache_;   // what the running phase knows
  std::vector<EvaluationRecord> screen_;                // the screen's evaluations (known to every start)
  bool screened_{false};                                // a screen ran (phase 0)
  int screen_hits_{0};
  std::string last_key_;
  nlopt_opt current_{nullptr};
  std::exception_ptr error_;  // thrown by an evaluation or a hook, rethrown after nlopt_optimize
  int phase_{0};
  int phase_budget_{0};
  int phase_spent_{0};
  int phase_hits_{0};
  int phase_failed_{0};
  int abandon_after_{0};  // this phase's rule (starts only)
  bool grouped_{false};   // this phase sees the groups of constraints as their max
  bool abandoned_{false};
  bool stopped_{false};
  std::string stop_reason_;
};

// the best `count` distinct points of a history and of the points known before it, best first
std::vector<std::vector<double>> BestPoints(const OptimizeResult& r,
                                            const std::vector<std::pair<std::vector<double>, PointValue>>& known,
                                            int count,
                                            double tolerance) {
  std::vector<std::pair<const std::vector<double>*, const PointValue*>> order;
  for (const auto& [x, v] : known) order.emplace_back(&x, &v);
  for (const EvaluationRecord& e : r.history) order.emplace_back(&e.x, &e.value);
  std::stable_sort(order.begin(), order.end(), [tolerance](const auto& a, const auto& b) {
    return Better(*a.second, *b.second, tolerance);
  });
  std::vector<std::vector<double>> out;
  std::unordered_map<std::string, bool> seen;
  for (const auto& [x, v] : order) {
    if (static_cast<int>(out.size()) >= count) break;
    if (seen.emplace(Key(*x), true).second) out.push_back(*x);
  }
  return out;
}

}  // namespace

double PointValue::Violation() const {
  double v = 0;
  for (const double c : constraints) v += std::max(0.0, c);
  return v;
}

bool Better(const PointValue& a, const PointValue& b, double tolerance) {
  const double va = a.Violation(), vb = b.Violation();
  const bool fa = va <= tolerance, fb = vb <= tolerance;
  if (fa != fb) return fa;
  if (!fa) return va < vb;
  return a.objective < b.objective;
}

bool IsGlobalAlgorithm(const std::string& name) {
  const AlgorithmInfo* a = Find(name);
  return a && a->global;
}
bool IsLocalAlgorithm(const std::string& name) {
  const AlgorithmInfo* a = Find(name);
  return a && !a->global;
}
bool SupportsConstraints(const std::string& name) {
  const AlgorithmInfo* a = Find(name);
  return a && a->constraints;
}
std::string GlobalAlgorithmNames() { return Names(true); }
std::string LocalAlgorithmNames() { return Names(false); }

void SearchOptions::Validate() const {
  SearchOptions copy = *this;
  CheckFieldRules(copy, "search");
  if (!global.empty() && !IsGlobalAlgorithm(global)) {
    throw ConfigError("",
                      "/global",
                      "\"" + global + "\"",
                      "unknown global algorithm; known: " + GlobalAlgorithmNames() + ", or \"\"");
  }
  if (!local.empty() && !IsLocalAlgorithm(local)) {
    throw ConfigError(
        "", "/local", "\"" + local + "\"", "unknown local algorithm; known: " + LocalAlgorithmNames() + ", or \"\"");
  }
  if (global.empty() && local.empty()) throw ConfigError("", "/global", "\"\"", "give a global or a local algorithm");
  if (start_points != "random" && start_points != "lds") {
    throw ConfigError("", "/start_points", "\"" + start_points + "\"", "must be \"random\" or \"lds\"");
  }
  if (worst_constraints != "worst" && worst_constraints != "each" && worst_constraints != "each_polish") {
    throw ConfigError(
        "", "/worst_constraints", "\"" + worst_constraints + "\"", "must be \"worst\", \"each\" or \"each_polish\"");
  }
}

OptimizeResult Optimize(const OptimizationProblem& problem, const SearchOptions& o, const SearchHooks& hooks) {
  // the options once, at the door (as Ceres's Solve checks IsValid); then the problem's own shape
  o.Validate();
  const int n = problem.dimension;
  if (n < 1) throw std::invalid_argument("the search needs at least one parameter");
  if (static_cast<int>(problem.start.size()) != n) throw std::invalid_argument("start has the wrong dimension");
  if (const std::vector<int>& g = problem.constraint_groups; !g.empty()) {
    bool ordered = static_cast<int>(g.size()) == problem.constraint_count && g.front() == 0;
    for (std::size_t k = 1; k < g.size() && ordered; ++k) ordered = g[k] == g[k - 1] || g[k] == g[k - 1] + 1;
    if (!ordered) throw std::invalid_argument("constraint_groups must number every constraint 0, 1, ... in order");
  }
  // valid options name known algorithms of the right kind, at least one of them
  const AlgorithmInfo* global = o.global.empty() ? nullptr : Find(o.global);
  const AlgorithmInfo* local = o.local.empty() ? nullptr : Find(o.local);
  assert((global || local) && (!global || global->global) && (!local || !local->global));

  Search search(problem, o, hooks);
  // the starts: global phases, or local ones without a global algorithm (multi-start local
  // search), each with a fixed share of its budget; without a local polish the global phases get
  // the whole budget
  const AlgorithmInfo& start_alg = global ? *global : *local;
  const double share = local ? o.global_share : 1.0;
  // after local starts, polish_share of the budget is kept for the polishes
  int start_budget = global ? std::max(1, static_cast<int>(share * o.max_evaluations))
                            : std::max(1, o.max_evaluations - static_cast<int>(o.polish_share * o.max_evaluations));
  std::vector<std::vector<double>> points = StartPoints(problem, o, o.starts);
  // the screen, out of the starts' budget (each start keeps one evaluation at least): the starts
  // after the first begin at its best points
  int offset = 0;
  const int screen = o.screen >= 0 ? o.screen : 3 * n;
  if (const int count = std::min(screen, start_budget - o.starts); count > 0) {
    std::vector<std::vector<double>> spread = StartPoints(problem, o, count + 1);
    spread.erase(spread.begin());  // the given start is start 0's
    search.Screen(spread);
    const std::vector<std::vector<double>> best = BestPoints(search.result(), {}, o.starts - 1, o.constraint_tolerance);
    for (std::size_t s = 1; s < points.size() && s - 1 < best.size(); ++s) points[s] = best[s - 1];
    start_budget -= search.result().evaluations;
    offset = 1;
  }
  const auto run_start = [&](int s) {
    const int budget = (start_budget * (s + 1)) / o.starts - (start_budget * s) / o.starts;
    if (budget < 1) {
      StartResult none;
      none.phase = std::string(global ? "global " : "local ") + start_alg.name + ": no budget";
      return none;
    }
    return search.RunStart(s, offset + s, start_alg, !global, budget, points[static_cast<std::size_t>(s)]);
  };
  std::vector<StartResult> starts;
  if (hooks.run_starts) {
    starts = hooks.run_starts(o.starts, run_start);
  } else {
    for (int s = 0; s < o.starts; ++s) starts.push_back(run_start(s));
  }
  search.Merge(starts);
  bool ran = false, last_spent = false;
  nlopt_result last_code = NLOPT_SUCCESS;
  for (const StartResult& st : starts) {
    if (st.records.empty() && st.code == 0) continue;
    ran = true;
    last_code = static_cast<nlopt_result>(st.code);
    last_spent = st.spent;
  }
  // local polishes from the best distinct points so far, sharing what is left of the budget (what
  // one leaves goes to the next); each answers every point evaluated before it. After local starts
  // they spend what the starts left (converged early, or abandoned as diverging).
  if (local && search.BudgetLeft() && (search.result().best_index >= 0 || !problem.known.empty())) {
    std::vector<std::vector<double>> from =
        BestPoints(search.result(), problem.known, o.polish_from, o.constraint_tolerance);
    const std::size_t unspent = static_cast<std::size_t>(o.max_evaluations - search.result().evaluations);
    if (from.size() > unspent) from.resize(unspent);  // at least one evaluation each
    for (std::size_t j = 0; j < from.size() && search.BudgetLeft(); ++j) {
      const int left = o.max_evaluations - search.result().evaluations;
      const int budget = left / static_cast<int>(from.size() - j);
      if (budget < 1) continue;
      search.KnowAll();
      std::vector<double> x = from[j];
      const Search::Phase p = search.RunPhase(
          offset + o.starts + static_cast<int>(j), *local, budget, true, o.local_initial_step, false, &x);
      last_code = p.code;
      last_spent = p.spent;
      ran = true;
    }
  }
  OptimizeResult out = std::move(search.result());
  // a point known before the search that no evaluation beat is the result (best_index -1)
  for (const auto& [x, v] : problem.known) {
    if (out.best_index < 0 ? out.best_x.empty() || Better(v, out.best, o.constraint_tolerance)
                           : Better(v, out.best, o.constraint_tolerance)) {
      out.best = v;
      out.best_x = x;
      out.best_index = -1;
      out.feasible = v.Violation() <= o.constraint_tolerance;
    }
  }
  const std::string spent =
      std::to_string(out.evaluations) + " of " + std::to_string(o.max_evaluations) + " evaluations";
  if (!search.stop_reason().empty()) {
    out.termination = search.stop_reason() + " after " + spent;
  } else if (out.evaluations >= o.max_evaluations) {
    out.termination = "evaluation budget reached (" + spent + ")";
  } else if (!ran) {
    out.termination = "no phase ran (" + spent + ")";
  } else if (last_spent || last_code == NLOPT_MAXEVAL_REACHED) {
    out.termination = "the last phase spent its share of the budget (" + spent + ")";
  } else if (last_code == NLOPT_XTOL_REACHED || last_code == NLOPT_FTOL_REACHED || last_code == NLOPT_SUCCESS ||
             last_code == NLOPT_STOPVAL_REACHED) {
    out.termination = std::string("converged: the last phase met its tolerance (NLopt ") +
                      nlopt_result_to_string(last_code) + ") after " + spent;
  } else {
    out.termination =
        std::string("the last phase ended with NLopt ") + nlopt_result_to_string(last_code) + " after " + spent;
  }
  return out;
}

}  // namespace auv::tuner
