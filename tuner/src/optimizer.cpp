#include "auv/tuner/optimizer.hpp"

#include <nlopt.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <exception>
#include <random>
#include <stdexcept>
#include <utility>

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

bool SameBits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

// the state shared by the NLopt callbacks of every phase
class Search {
 public:
  Search(const OptimizationProblem& p, const SearchOptions& o, const SearchHooks& h)
      : problem_(p), options_(o), hooks_(h), t0_(std::chrono::steady_clock::now()) {}

  OptimizeResult& result() { return result_; }

  // runs one phase from x (in place); returns NLopt's code
  nlopt_result RunPhase(const AlgorithmInfo& alg, int budget, bool local, std::vector<double>* x) {
    const unsigned n = static_cast<unsigned>(problem_.dimension);
    const bool constrained = problem_.constraint_count > 0;
    const bool auglag = constrained && !alg.constraints;
    const std::string what = std::string(local ? "local " : "global ") + alg.name;
    const std::string how =
        constrained ? auglag ? "; constraints by augmented Lagrangian (AUGLAG)" : "; constraints native" : "";
    result_.phases.push_back(what + ", " + std::to_string(budget) + " evaluations budgeted" + how);
    phase_ = static_cast<int>(result_.phases.size()) - 1;
    const int before = result_.evaluations;

    const NloptHandle main(nlopt_create(auglag ? NLOPT_AUGLAG : alg.id, n));
    const std::vector<double> lo(n, 0.0), hi(n, 1.0);
    nlopt_set_lower_bounds(main.get(), lo.data());
    nlopt_set_upper_bounds(main.get(), hi.data());
    nlopt_set_min_objective(main.get(), &Search::Objective, this);
    if (constrained) {
      const std::vector<double> tol(problem_.constraint_count, options_.constraint_tolerance);
      nlopt_add_inequality_mconstraint(
          main.get(), static_cast<unsigned>(problem_.constraint_count), &Search::Constraints, this, tol.data());
    }
    nlopt_set_maxeval(main.get(), budget);
    if (local) {
      nlopt_set_initial_step1(main.get(), options_.local_initial_step);
      nlopt_set_xtol_rel(main.get(), options_.local_xtol);
    }
    if (auglag) {
      const NloptHandle sub(nlopt_create(alg.id, n));
      if (local) nlopt_set_initial_step1(sub.get(), options_.local_initial_step);
      nlopt_set_xtol_rel(sub.get(), options_.local_xtol);
      nlopt_set_lower_bounds(sub.get(), lo.data());
      nlopt_set_upper_bounds(sub.get(), hi.data());
      nlopt_set_maxeval(sub.get(), budget);
      nlopt_set_local_optimizer(main.get(), sub.get());  // copies sub
    }
    current_ = main.get();
    double f = 0;
    const nlopt_result code = nlopt_optimize(main.get(), x->data(), &f);
    current_ = nullptr;
    // an exception thrown in a callback stopped the search: it continues here, not through NLopt's C frames
    if (error_) std::rethrow_exception(std::exchange(error_, nullptr));
    // what the phase spent, and how it ended
    result_.phases[static_cast<std::size_t>(phase_)] = what + ": " + std::to_string(result_.evaluations - before) +
                                                       " of " + std::to_string(budget) + " evaluations" + how +
                                                       "; NLopt " + nlopt_result_to_string(code);
    return code;
  }

  bool BudgetLeft() const { return result_.evaluations < options_.max_evaluations && !stopped_; }
  const std::string& stop_reason() const { return stop_reason_; }

 private:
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
    for (unsigned k = 0; k < m; ++k) c[k] = v ? v->constraints[k] : HUGE_VAL;
  }

  const PointValue* SafeValue(unsigned n, const double* x) noexcept {
    if (error_) return nullptr;
    try {
      return Value(n, x);
    } catch (...) {
      error_ = std::current_exception();
      nlopt_force_stop(current_);
      return nullptr;
    }
  }

  // the value at x: NLopt asks for the objective and the constraints of one point separately, so
  // the last point is kept; nullptr once the budget is spent (the search is then stopped)
  const PointValue* Value(unsigned n, const double* x) {
    std::vector<double> xv(x, x + n);
    if (!result_.history.empty() && SameBits(result_.history.back().x, xv)) return &result_.history.back().value;
    if (!Admit()) {
      nlopt_force_stop(current_);
      return nullptr;
    }
    EvaluationRecord rec;
    rec.index = result_.evaluations;
    rec.phase = phase_;
    rec.x = std::move(xv);
    const std::vector<EvaluationRecord>* replay = hooks_.replay;
    if (replay && replaying_ && rec.index < static_cast<int>(replay->size()) &&
        SameBits((*replay)[rec.index].x, rec.x)) {
      rec.value = (*replay)[rec.index].value;
      ++result_.replayed;
    } else {
      if (replay && replaying_ && rec.index < static_cast<int>(replay->size())) result_.replay_mismatch_at = rec.index;
      replaying_ = false;
      rec.value = problem_.evaluate(rec.x);
      if (static_cast<int>(rec.value.constraints.size()) != problem_.constraint_count) {
        throw std::logic_error("evaluate returned the wrong number of constraints");
      }
    }
    ++result_.evaluations;
    if (result_.best_index < 0 || Better(rec.value, result_.best, options_.constraint_tolerance)) {
      result_.best = rec.value;
      result_.best_x = rec.x;
      result_.best_index = rec.index;
      result_.feasible = rec.value.Violation() <= options_.constraint_tolerance;
    }
    result_.history.push_back(std::move(rec));
    if (hooks_.on_evaluation) hooks_.on_evaluation(result_.history.back(), result_);
    return &result_.history.back().value;
  }

  // may another evaluation run? records why not
  bool Admit() {
    if (stopped_) return false;
    if (result_.evaluations >= options_.max_evaluations) return false;  // phase budgets end phases
    const bool replaying = hooks_.replay && replaying_ && result_.evaluations < static_cast<int>(hooks_.replay->size());
    if (replaying) return true;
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
  nlopt_opt current_{nullptr};
  std::exception_ptr error_;  // thrown by an evaluation or a hook, rethrown after nlopt_optimize
  int phase_{0};
  bool replaying_{true};
  bool stopped_{false};
  std::string stop_reason_;
};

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
}

OptimizeResult Optimize(const OptimizationProblem& problem, const SearchOptions& o, const SearchHooks& hooks) {
  const int n = problem.dimension;
  if (n < 1) throw std::invalid_argument("the search needs at least one parameter");
  if (static_cast<int>(problem.start.size()) != n) throw std::invalid_argument("start has the wrong dimension");
  const AlgorithmInfo* global = o.global.empty() ? nullptr : Find(o.global);
  const AlgorithmInfo* local = o.local.empty() ? nullptr : Find(o.local);
  if (!o.global.empty() && !(global && global->global))
    throw std::invalid_argument("unknown global algorithm " + o.global);
  if (!o.local.empty() && !(local && !local->global)) throw std::invalid_argument("unknown local algorithm " + o.local);
  if (!global && !local) throw std::invalid_argument("no algorithm: give a global or a local one");
  if (o.starts < 1 || o.max_evaluations < 1) throw std::invalid_argument("starts and max_evaluations must be >= 1");

  Search search(problem, o, hooks);
  std::mt19937_64 rng(o.seed);
  nlopt_result last_code = NLOPT_SUCCESS;
  bool ran = false;
  // start s begins at the given point (s = 0) or at a seeded random point
  auto start_point = [&](int s) {
    std::vector<double> x(problem.start);
    for (double& xi : x) xi = std::clamp(xi, 0.0, 1.0);
    if (s > 0) {
      for (double& xi : x) xi = Uniform01(&rng);
    }
    return x;
  };
  // global phases, one per start, each with an equal share of the global budget; without a global
  // algorithm the starts are local ones (multi-start local search)
  // (without a local polish the global phases get the whole budget)
  const double share = local ? o.global_share : 1.0;
  const int global_budget = global ? std::max(1, static_cast<int>(share * o.max_evaluations)) : 0;
  for (int s = 0; s < o.starts && search.BudgetLeft(); ++s) {
    std::vector<double> x = start_point(s);
    const int done = search.result().evaluations;
    int budget = 0;
    if (global) {
      budget = (global_budget * (s + 1)) / o.starts - done;
    } else if (local) {
      budget = (o.max_evaluations * (s + 1)) / o.starts - done;
    }
    if (budget < 1) continue;
    nlopt_srand(o.seed * 7919ULL + static_cast<unsigned long>(s));  // NLopt's own RNG (CRS2, ISRES, ESCH)
    last_code = search.RunPhase(global ? *global : *local, budget, !global, &x);
    ran = true;
  }
  // local polish from the best point so far, with what is left of the budget
  if (global && local && search.BudgetLeft() && search.result().best_index >= 0) {
    std::vector<double> x = search.result().best_x;
    const int budget = o.max_evaluations - search.result().evaluations;
    last_code = search.RunPhase(*local, budget, true, &x);
    ran = true;
  }
  OptimizeResult out = std::move(search.result());
  const std::string spent =
      std::to_string(out.evaluations) + " of " + std::to_string(o.max_evaluations) + " evaluations";
  if (!search.stop_reason().empty()) {
    out.termination = search.stop_reason() + " after " + spent;
  } else if (out.evaluations >= o.max_evaluations) {
    out.termination = "evaluation budget reached (" + spent + ")";
  } else if (!ran) {
    out.termination = "no phase ran (" + spent + ")";
  } else if (last_code == NLOPT_MAXEVAL_REACHED) {
    out.termination = "every phase spent its share of the budget (" + spent + ")";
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
