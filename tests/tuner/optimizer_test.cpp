// The NLopt search on cheap analytic problems: known optima, bounds and log scale, constraint
// boundaries, seeded determinism, and checkpoint replay.

#include "auv/tuner/optimizer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <map>
#include <vector>

#include "auv/tuner/tune_job.hpp"

namespace auv::tuner {
namespace {

// a shifted quadratic bowl in parameter space, with parameter 1 on a log scale
struct Bowl {
  TuneParameter p0{"a", "a", -1, -2.0, 3.0, false, 0.0};
  TuneParameter p1{"b", "b", -1, 1e-4, 1.0, true, 0.5};
  double a_opt{1.25}, b_opt{3e-3};
  mutable int calls{0};
  PointValue operator()(const std::vector<double>& x) const {
    ++calls;
    const double a = p0.ToValue(x[0]), b = p1.ToValue(x[1]);
    const double lb = std::log10(b) - std::log10(b_opt);
    return {(a - a_opt) * (a - a_opt) + lb * lb, {}};
  }
};

OptimizationProblem Problem(const Bowl& bowl) {
  OptimizationProblem p;
  p.dimension = 2;
  p.start = {bowl.p0.ToUnit(bowl.p0.start), bowl.p1.ToUnit(bowl.p1.start)};
  p.evaluate = [&bowl](const std::vector<double>& x) { return bowl(x); };
  return p;
}

TEST(TuneParameterTest, LogScaleMapsTheUnitIntervalGeometrically) {
  const TuneParameter p{"g", "g", -1, 1e-3, 10.0, true, 1.0};
  EXPECT_DOUBLE_EQ(p.ToValue(0.0), 1e-3);
  EXPECT_NEAR(p.ToValue(1.0), 10.0, 1e-12);
  EXPECT_NEAR(p.ToValue(0.5), 0.1, 1e-12);  // geometric mean of the bounds
  EXPECT_NEAR(p.ToUnit(p.ToValue(0.3)), 0.3, 1e-12);
  EXPECT_DOUBLE_EQ(p.ToUnit(1e-9), 0.0);  // clamped
  EXPECT_DOUBLE_EQ(p.ToValue(2.0), p.ToValue(1.0));
  const TuneParameter lin{"h", "h", -1, -1.0, 3.0, false, 0.0};
  EXPECT_DOUBLE_EQ(lin.ToValue(0.25), 0.0);
}

// the search's start point is the starting gains to the bit (a log round trip is not: for many
// values exp(log(lo) + t (log(hi) - log(lo))) differs from the value in the last place)
TEST(TuneParameterTest, TheStartsCoordinateMapsBackToTheStartExactly) {
  int inexact_round_trips = 0;
  for (double start : {131.48372093023255, 0.104125, 3.2845351193281287, 0.0341122, 1.0, 29.2}) {
    TuneParameter p;
    p.lower = 0.01;
    p.upper = 600.0;
    p.log = true;
    p.start = start;
    EXPECT_EQ(p.ToValue(p.ToUnit(p.start)), start);
    const double t = p.ToUnit(start);
    inexact_round_trips += std::exp(std::log(p.lower) + t * (std::log(p.upper) - std::log(p.lower))) != start;
  }
  EXPECT_GT(inexact_round_trips, 0);  // what the exact start guards against
}

TEST(OptimizerTest, GlobalThenLocalFindsTheKnownOptimumOfABowl) {
  const Bowl bowl;
  SearchOptions o;
  o.global = "GN_CRS2_LM";
  o.local = "LN_BOBYQA";
  o.starts = 1;
  o.max_evaluations = 400;
  o.local_xtol = 1e-10;
  const OptimizeResult r = Optimize(Problem(bowl), o, {});
  ASSERT_GE(r.best_index, 0);
  EXPECT_NEAR(bowl.p0.ToValue(r.best_x[0]), bowl.a_opt, 1e-4);
  EXPECT_NEAR(std::log10(bowl.p1.ToValue(r.best_x[1])), std::log10(bowl.b_opt), 1e-4);
  EXPECT_LE(r.evaluations, o.max_evaluations);
  EXPECT_EQ(r.evaluations, bowl.calls);
  EXPECT_EQ(r.phases.size(), 3u);  // the screen, the global start, the polish
}

TEST(OptimizerTest, EveryEvaluatedPointLiesInsideTheBounds) {
  Bowl bowl;
  bowl.a_opt = 10.0;  // outside [-2, 3]: the best value lies on the upper bound
  SearchOptions o;
  o.global = "GN_DIRECT_L";
  o.local = "LN_SBPLX";
  o.max_evaluations = 300;
  const OptimizeResult r = Optimize(Problem(bowl), o, {});
  for (const EvaluationRecord& e : r.history) {
    for (const double x : e.x) {
      EXPECT_GE(x, 0.0);
      EXPECT_LE(x, 1.0);
    }
  }
  EXPECT_NEAR(bowl.p0.ToValue(r.best_x[0]), 3.0, 1e-3);
  EXPECT_GT(bowl.p1.ToValue(r.best_x[1]), 0.0);  // log scale never yields a non-positive value
}

TEST(OptimizerTest, EvaluationBudgetIsNeverExceeded) {
  const Bowl bowl;
  SearchOptions o;
  o.starts = 3;
  o.max_evaluations = 37;
  const OptimizeResult r = Optimize(Problem(bowl), o, {});
  EXPECT_EQ(r.evaluations, 37);
  EXPECT_EQ(bowl.calls, 37);
  EXPECT_NE(r.termination.find("budget"), std::string::npos) << r.termination;
}

// minimise x + y on [-2, 2]^2 subject to x^2 + y^2 <= 1: the optimum is on the circle at -(1, 1)/sqrt(2)
OptimizationProblem Disc() {
  OptimizationProblem p;
  p.dimension = 2;
  p.constraint_count = 1;
  p.start = {0.75, 0.75};  // (1, 1): infeasible
  p.evaluate = [](const std::vector<double>& u) {
    const double x = -2 + 4 * u[0], y = -2 + 4 * u[1];
    return PointValue{x + y, {x * x + y * y - 1.0}};
  };
  return p;
}

void ExpectOnTheCircle(const OptimizeResult& r, double tol) {
  ASSERT_TRUE(r.feasible) << r.termination;
  const double x = -2 + 4 * r.best_x[0], y = -2 + 4 * r.best_x[1];
  EXPECT_NEAR(x * x + y * y, 1.0, tol);  // on the boundary: the constraint is active
  EXPECT_NEAR(x, -std::sqrt(0.5), 10 * tol);
  EXPECT_NEAR(y, -std::sqrt(0.5), 10 * tol);
}

TEST(OptimizerTest, ConstrainedToyLandsOnTheConstraintBoundaryWithCobyla) {
  SearchOptions o;
  o.global = "";
  o.local = "LN_COBYLA";
  o.max_evaluations = 400;
  o.local_xtol = 1e-10;
  const OptimizeResult r = Optimize(Disc(), o, {});
  ExpectOnTheCircle(r, 1e-4);
  EXPECT_NE(r.phases[1].find("native"), std::string::npos) << r.phases[1];  // phase 0: the screen
}

TEST(OptimizerTest, ConstrainedToyLandsOnTheBoundaryThroughAuglagForBobyqa) {
  SearchOptions o;
  o.global = "GN_ISRES";  // native constraints
  o.local = "LN_BOBYQA";  // no constraints of its own: wrapped in AUGLAG
  o.max_evaluations = 3000;
  o.global_share = 0.5;
  o.local_xtol = 1e-10;
  const OptimizeResult r = Optimize(Disc(), o, {});
  ExpectOnTheCircle(r, 1e-3);
  EXPECT_NE(r.phases.back().find("AUGLAG"), std::string::npos) << r.phases.back();
}

TEST(OptimizerTest, SameSeedGivesTheSameSearchAndOtherSeedsAnother) {
  const Bowl b1, b2, b3;
  SearchOptions o;
  o.global = "GN_ISRES";
  o.max_evaluations = 120;
  o.starts = 2;
  const OptimizeResult r1 = Optimize(Problem(b1), o, {});
  const OptimizeResult r2 = Optimize(Problem(b2), o, {});
  ASSERT_EQ(r1.history.size(), r2.history.size());
  for (std::size_t i = 0; i < r1.history.size(); ++i) EXPECT_EQ(r1.history[i].x, r2.history[i].x);
  o.seed = 99;
  const OptimizeResult r3 = Optimize(Problem(b3), o, {});
  EXPECT_NE(r1.history[5].x, r3.history[5].x);
}

TEST(OptimizerTest, ReplayOfAnInterruptedSearchGivesTheUninterruptedResult) {
  SearchOptions o;
  o.global = "GN_CRS2_LM";
  o.local = "LN_BOBYQA";
  o.max_evaluations = 150;
  o.starts = 2;
  const Bowl full_bowl;
  const OptimizeResult full = Optimize(Problem(full_bowl), o, {});

  // stop after 40 evaluations, as on SIGINT
  const Bowl first_bowl;
  SearchHooks stop;
  int seen = 0;
  stop.on_evaluation = [&](const EvaluationRecord&, const OptimizeResult&) { ++seen; };
  stop.stop_requested = [&] { return seen >= 40; };
  const OptimizeResult part = Optimize(Problem(first_bowl), o, stop);
  ASSERT_EQ(part.evaluations, 40);
  EXPECT_NE(part.termination.find("stopped"), std::string::npos);

  // resume: the 40 recorded evaluations are replayed, not recomputed
  const Bowl resumed_bowl;
  SearchHooks resume;
  resume.replay = &part.history;
  const OptimizeResult rest = Optimize(Problem(resumed_bowl), o, resume);
  EXPECT_EQ(rest.replayed, 40);
  EXPECT_EQ(resumed_bowl.calls, full.evaluations - 40);
  EXPECT_EQ(rest.evaluations, full.evaluations);
  EXPECT_EQ(rest.best_x, full.best_x);
  EXPECT_EQ(rest.best.objective, full.best.objective);
}

// every point is evaluated once: a start answers its own repeated points, the polish every point
// evaluated before it (its first point, the best so far, among them), and a known point is never
// evaluated; the budget is spent on new points only
TEST(OptimizerTest, TheCacheNeverEvaluatesAPointTwiceAndTheBudgetCountsOnlyNewPoints) {
  for (const char* local : {"LN_BOBYQA", "LN_COBYLA", "LN_SBPLX"}) {
    const Bowl bowl;
    OptimizationProblem p = Problem(bowl);
    std::map<std::vector<double>, int> seen;
    p.evaluate = [&](const std::vector<double>& x) {
      ++seen[x];
      return bowl(x);
    };
    p.known.emplace_back(p.start, bowl(p.start));
    SearchOptions o;
    o.global = "GN_ISRES";
    o.local = local;
    o.starts = 3;
    o.max_evaluations = 200;
    o.polish_from = 2;
    const OptimizeResult r = Optimize(p, o, {});
    for (const auto& [x, n] : seen) EXPECT_EQ(n, 1) << local << ": a point was evaluated " << n << " times";
    EXPECT_EQ(seen.count(p.start), 0u) << local << ": the known start was evaluated";
    EXPECT_EQ(r.evaluations, static_cast<int>(seen.size())) << local;
    EXPECT_LE(r.evaluations, o.max_evaluations) << local << ": " << r.termination;
    EXPECT_GT(r.cache_hits, 0) << local << ": the polishes begin at evaluated points";
    EXPECT_EQ(r.phases.size(), 6u) << local;  // the screen, three starts, two polishes
  }
}

// a known point (the start gains) that no evaluation beats is the result, and the polish begins
// there; it is never evaluated
TEST(OptimizerTest, AKnownStartThatNothingBeatsIsTheResult) {
  Bowl bowl;
  OptimizationProblem p = Problem(bowl);
  p.start = {bowl.p0.ToUnit(bowl.a_opt), bowl.p1.ToUnit(bowl.b_opt)};  // the optimum itself
  const PointValue at_start = bowl(p.start);
  p.known.emplace_back(p.start, at_start);
  bowl.calls = 0;
  SearchOptions o;
  o.max_evaluations = 40;
  const OptimizeResult r = Optimize(p, o, {});
  EXPECT_EQ(r.best_index, -1);
  EXPECT_EQ(r.best_x, p.start);
  EXPECT_EQ(r.best.objective, at_start.objective);
  EXPECT_TRUE(r.feasible);
  for (const EvaluationRecord& e : r.history) EXPECT_NE(e.x, p.start);
  EXPECT_EQ(bowl.calls, r.evaluations);
}

// the starts are independent: run in any order (as on groups of processes) they give the search
// of one process, to the bit
TEST(OptimizerTest, StartsRunInAnyOrderGiveTheSameSearch) {
  for (const std::string points : {"random", "lds", "lds+screen"}) {
    SearchOptions o;
    o.global = "GN_CRS2_LM";
    o.local = "LN_BOBYQA";
    o.starts = 4;
    o.start_points = points.substr(0, 3) == "lds" ? "lds" : "random";
    o.screen = points == "lds+screen" ? 10 : 0;
    o.max_evaluations = 160;
    const Bowl b1, b2;
    const OptimizeResult in_order = Optimize(Problem(b1), o, {});
    SearchHooks reversed;
    reversed.run_starts = [](int count, const std::function<StartResult(int)>& run) {
      std::vector<StartResult> out(static_cast<std::size_t>(count));
      for (int s = count - 1; s >= 0; --s) {
        out[static_cast<std::size_t>(s)] = run(s);
        out[static_cast<std::size_t>(s)].group = s % 2;
      }
      return out;
    };
    const OptimizeResult any_order = Optimize(Problem(b2), o, reversed);
    ASSERT_EQ(any_order.history.size(), in_order.history.size()) << points;
    for (std::size_t i = 0; i < in_order.history.size(); ++i) {
      EXPECT_EQ(any_order.history[i].x, in_order.history[i].x) << points << " evaluation " << i;
      EXPECT_EQ(any_order.history[i].phase, in_order.history[i].phase) << points;
    }
    EXPECT_EQ(any_order.best_x, in_order.best_x) << points;
    EXPECT_EQ(any_order.phases, in_order.phases) << points;
    EXPECT_EQ(any_order.start_groups, 2) << points;
    EXPECT_EQ(in_order.start_groups, 1) << points;
  }
}

// the spread starts lie in the cube and differ from one another and from the random ones
TEST(OptimizerTest, LowDiscrepancyStartsAreSpreadOverTheCube) {
  SearchOptions o;
  o.global = "GN_CRS2_LM";
  o.local = "";
  o.starts = 16;
  o.max_evaluations = 16;  // one evaluation per start: its start point
  o.start_points = "lds";
  const Bowl bowl;
  const OptimizeResult r = Optimize(Problem(bowl), o, {});
  ASSERT_EQ(r.history.size(), 16u);
  // 16 points of a 2-D Halton sequence: every quarter of the first axis holds 4 of them
  int quarter[4] = {0, 0, 0, 0};
  for (std::size_t s = 1; s < r.history.size(); ++s) {
    const double x = r.history[s].x[0];
    ASSERT_GE(x, 0.0);
    ASSERT_LT(x, 1.0);
    ++quarter[static_cast<int>(x * 4)];
  }
  for (int q : quarter) EXPECT_GE(q, 3);  // 15 spread points (start 0 is the given one): 3 or 4 each
}

// a synthetic tuning landscape with a known optimum: 8 parameters, a weighted bowl whose centre
// breaks a linear constraint (so the optimum lies on it, as a gain search meets its effort
// limit), and a "diverging" slab x0 < slab where every point fails with the divergence penalty
struct SyntheticTuning {
  static constexpr int kN = 8;
  double w[kN] = {1, 3, 0.5, 2, 1, 4, 0.8, 1.5};
  double c[kN] = {0.62, 0.35, 0.71, 0.48, 0.55, 0.3, 0.66, 0.44};
  double a[kN] = {1, 1, 0.5, 1, 0.8, 1.2, 0.6, 1};
  double b{3.0};
  double slab{0.15};
  // x* = c - lambda W^-1 a on the active constraint a . x = (1 - margin) b (the search asked to keep
  // the normalised constraint (a . x - b) / b a margin inside its bound)
  std::vector<double> Optimum(double margin = 0) const {
    double ac = 0, awa = 0;
    for (int i = 0; i < kN; ++i) {
      ac += a[i] * c[i];
      awa += a[i] * a[i] / w[i];
    }
    const double lambda = (ac - (1 - margin) * b) / awa;
    std::vector<double> x(kN);
    for (int i = 0; i < kN; ++i) x[i] = c[i] - lambda * a[i] / w[i];
    return x;
  }
  double F(const std::vector<double>& x) const {
    double f = 0;
    for (int i = 0; i < kN; ++i) f += w[i] * (x[i] - c[i]) * (x[i] - c[i]);
    return f;
  }
  PointValue operator()(const std::vector<double>& x) const {
    if (x[0] < slab) return {1000.0, {1000.0}, 1};
    double g = -b;
    for (int i = 0; i < kN; ++i) g += a[i] * x[i];
    return {F(x), {g / b}};
  }
  OptimizationProblem Problem() const {
    OptimizationProblem p;
    p.dimension = kN;
    p.constraint_count = 1;
    p.start = std::vector<double>(kN, 0.5);  // infeasible: a . x = 3.55 > 3
    p.evaluate = [this](const std::vector<double>& x) { return (*this)(x); };
    return p;
  }
};

// the default search, at the budget of a shipped job and with its constraint margin applied as
// `tune` applies it, lands within 1 % of the optimal objective of the problem it is asked to solve
// (the bound tightened by the margin; within 0.05 of its optimum in the unit cube) for every seed,
// and feasible on the bound itself. With the diverging slab moved up to 0.01 from the optimum, it
// still finds it: the screen starts no start in the slab, and without a screen the starts that
// begin in it are abandoned (feasibility first) while the region next to them is not
TEST(OptimizerTest, TheDefaultSearchFindsTheKnownOptimumOfASyntheticTuningBesideADivergingRegion) {
  for (const double slab : {0.15, 0.505}) {
    for (const int screen : {-1, 0}) {
      SyntheticTuning t;
      t.slab = slab;
      SearchOptions o;  // the default search
      o.screen = screen;
      o.max_evaluations = 300;
      const std::vector<double> opt = t.Optimum(o.constraint_margin);
      ASSERT_GT(opt[0], slab);
      for (const double xi : opt) ASSERT_TRUE(xi > 0 && xi < 1);
      int abandoned = 0;
      for (int seed : {1, 2, 3, 4, 5}) {
        o.seed = seed;
        OptimizationProblem p = t.Problem();
        p.constraint_margins = {o.constraint_margin};
        const OptimizeResult r = Optimize(p, o, {});
        ASSERT_TRUE(r.feasible) << seed << ": " << r.termination;
        EXPECT_LE(r.best.objective, 1.01 * t.F(opt)) << "slab " << slab << " seed " << seed;
        double d = 0;
        for (int i = 0; i < SyntheticTuning::kN; ++i) d = std::max(d, std::abs(r.best_x[i] - opt[i]));
        EXPECT_LT(d, 0.05) << "slab " << slab << " screen " << screen << " seed " << seed;
        EXPECT_LE(r.evaluations, 300);
        for (const std::string& ph : r.phases) abandoned += ph.find("abandoned") != std::string::npos;
      }
      if (slab > 0.5 && screen == 0) {
        EXPECT_GT(abandoned, 0) << "no start began in the slab: the rule was not exercised";
      }
    }
  }
}

// two effort bounds active at the optimum, as a gain search meets the effort limit on two of its
// training runs: the bowl of SyntheticTuning under a1 . x <= b1 and a2 . x <= b2, stated as one
// bound on the worst, max_k (a_k . x - b_k) / b_k <= 0, or as the two bounds themselves
struct TwoBounds {
  static constexpr int kN = SyntheticTuning::kN;
  SyntheticTuning bowl;
  double a[2][kN] = {{1, 1, 0.5, 1, 0.8, 1.2, 0.6, 1}, {0.3, 1.2, 1, 0.4, 1.1, 0.6, 1, 0.7}};
  double b[2] = {3.0, 2.75};
  // x* = c - W^-1 (l1 a1 + l2 a2) with both bounds active at (1 - margin) b_k; both l_k > 0
  std::vector<double> Optimum(double margin, double* lambda) const {
    double m[2][2] = {{0, 0}, {0, 0}}, r[2] = {0, 0};
    for (int k = 0; k < 2; ++k) {
      for (int i = 0; i < kN; ++i) r[k] += a[k][i] * bowl.c[i];
      r[k] -= (1 - margin) * b[k];
      for (int j = 0; j < 2; ++j) {
        for (int i = 0; i < kN; ++i) m[k][j] += a[k][i] * a[j][i] / bowl.w[i];
      }
    }
    const double det = m[0][0] * m[1][1] - m[0][1] * m[1][0];
    lambda[0] = (r[0] * m[1][1] - m[0][1] * r[1]) / det;
    lambda[1] = (m[0][0] * r[1] - m[1][0] * r[0]) / det;
    std::vector<double> x(kN);
    for (int i = 0; i < kN; ++i) x[i] = bowl.c[i] - (lambda[0] * a[0][i] + lambda[1] * a[1][i]) / bowl.w[i];
    return x;
  }
  OptimizationProblem Problem(bool each, double margin) const {
    OptimizationProblem p;
    p.dimension = kN;
    p.constraint_count = each ? 2 : 1;
    p.constraint_margins.assign(p.constraint_count, margin);
    p.start = std::vector<double>(kN, 0.5);
    p.evaluate = [this, each](const std::vector<double>& x) {
      double g[2];
      for (int k = 0; k < 2; ++k) {
        g[k] = -b[k];
        for (int i = 0; i < kN; ++i) g[k] += a[k][i] * x[i];
        g[k] /= b[k];
      }
      return each ? PointValue{bowl.F(x), {g[0], g[1]}} : PointValue{bowl.F(x), {std::max(g[0], g[1])}};
    };
    return p;
  }
};

// the same feasible set, stated two ways: the default search (at a shipped job's budget, 160)
// given one bound per run lands between the optimum on the bounds and 1 % above the optimum on the
// bounds tightened by its margin, for every seed, and never higher than given the max of the
// bounds, whose kink where the two meet its linear models cannot follow (worst_constraints "each"
// gives tune's search one bound per run; on the shipped jobs it is not better: see the README)
TEST(OptimizerTest, TwoActiveBoundsGivenSeparatelyReachTheOptimumTheirMaxHides) {
  const TwoBounds t;
  SearchOptions o;
  o.max_evaluations = 160;
  double lambda[2];
  const std::vector<double> opt = t.Optimum(o.constraint_margin, lambda);
  ASSERT_GT(lambda[0], 0.0);  // both bounds active
  ASSERT_GT(lambda[1], 0.0);
  for (const double xi : opt) ASSERT_TRUE(xi > 0 && xi < 1);
  const double f_margin = t.bowl.F(opt);
  const double f_bound = t.bowl.F(t.Optimum(0.0, lambda));  // the lowest feasible objective
  double max_over_each = 0;
  for (int seed : {1, 2, 3, 4, 5}) {
    o.seed = seed;
    const OptimizeResult each = Optimize(t.Problem(true, o.constraint_margin), o, {});
    const OptimizeResult max = Optimize(t.Problem(false, o.constraint_margin), o, {});
    ASSERT_TRUE(each.feasible) << seed;
    ASSERT_TRUE(max.feasible) << seed;
    EXPECT_GE(each.best.objective, f_bound * (1 - 1e-6)) << "seed " << seed;
    EXPECT_LE(each.best.objective, 1.01 * f_margin) << "seed " << seed;
    EXPECT_LE(each.best.objective, max.best.objective) << "seed " << seed;
    max_over_each = std::max(max_over_each, max.best.objective / each.best.objective);
  }
  EXPECT_GT(max_over_each, 1.02) << "the max form did as well on every seed: the test shows nothing";
}

// constraint_groups: the starts see the two bounds as their max, exactly as if the problem stated
// only the max (the same points, in the same order), and the polish sees both bounds; groups that
// do not number the constraints in order are refused
TEST(OptimizerTest, GroupedBoundsAreTheirMaxInTheStartsAndSeparateInThePolish) {
  const TwoBounds t;
  SearchOptions o;
  o.max_evaluations = 160;
  double lambda[2];
  const double f_bound = t.bowl.F(t.Optimum(0.0, lambda));
  for (int seed : {1, 2, 3}) {
    o.seed = seed;
    OptimizationProblem grouped = t.Problem(true, o.constraint_margin);
    grouped.constraint_groups = {0, 0};
    const OptimizeResult g = Optimize(grouped, o, {});
    const OptimizeResult max = Optimize(t.Problem(false, o.constraint_margin), o, {});
    const int starts_end = o.starts;  // phase 0 is the screen, 1..starts the starts
    std::size_t n = 0;
    for (; n < max.history.size() && max.history[n].phase <= starts_end; ++n) {
      ASSERT_LT(n, g.history.size());
      EXPECT_EQ(g.history[n].x, max.history[n].x) << "seed " << seed << " evaluation " << n;
      EXPECT_EQ(g.history[n].phase, max.history[n].phase);
    }
    ASSERT_GT(n, 0u);
    ASSERT_LT(n, g.history.size()) << "no polish ran";
    EXPECT_GT(g.history[n].phase, starts_end);
    // the polish saw both bounds: it asked for other points than the max form's polish
    bool differs = g.history.size() != max.history.size();
    for (std::size_t k = n; k < std::min(g.history.size(), max.history.size()); ++k) {
      differs = differs || g.history[k].x != max.history[k].x;
    }
    EXPECT_TRUE(differs) << "seed " << seed;
    ASSERT_TRUE(g.feasible);
    EXPECT_EQ(g.best.constraints.size(), 2u);
    EXPECT_GE(g.best.objective, f_bound * (1 - 1e-6));  // feasible on both bounds
  }
  OptimizationProblem bad = t.Problem(true, o.constraint_margin);
  for (const std::vector<int>& groups : std::vector<std::vector<int>>{{0}, {1, 1}, {0, 2}}) {
    bad.constraint_groups = groups;
    EXPECT_THROW(Optimize(bad, o, {}), std::invalid_argument);
  }
}

// the screen evaluates its spread points first (phase 0, each once, out of the budget); the starts
// after the first begin at its best points, which they know without evaluating them again
TEST(OptimizerTest, TheScreenEvaluatesSpreadPointsFirstAndTheStartsBeginAtItsBest) {
  SyntheticTuning t;
  OptimizationProblem p = t.Problem();
  std::map<std::vector<double>, int> seen;
  p.evaluate = [&](const std::vector<double>& x) {
    ++seen[x];
    return t(x);
  };
  SearchOptions o;
  o.starts = 3;
  o.screen = 12;
  o.max_evaluations = 200;
  const OptimizeResult r = Optimize(p, o, {});
  ASSERT_GE(r.history.size(), 12u);
  EXPECT_EQ(r.phases[0], "screen: 12 of 12 spread points evaluated");
  for (std::size_t i = 0; i < r.history.size(); ++i) EXPECT_EQ(r.history[i].phase == 0, i < 12) << i;
  for (const auto& [x, n] : seen) EXPECT_EQ(n, 1) << "a point was evaluated " << n << " times";
  EXPECT_EQ(r.evaluations, static_cast<int>(seen.size()));
  EXPECT_LE(r.evaluations, o.max_evaluations);
  // start 0 begins at the given start (not screened); starts 1 and 2 at screened points
  EXPECT_EQ(r.phases[1].find("repeated points answered"), std::string::npos) << r.phases[1];
  for (int s : {2, 3}) EXPECT_NE(r.phases[s].find("repeated points answered"), std::string::npos) << r.phases[s];
  // the screen's points spread over the cube: no two closer than 0.05 (max norm)
  for (std::size_t i = 0; i < 12; ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      double d = 0;
      for (int k = 0; k < SyntheticTuning::kN; ++k) d = std::max(d, std::abs(r.history[i].x[k] - r.history[j].x[k]));
      EXPECT_GT(d, 0.05) << i << " " << j;
    }
  }
}

// a local search that follows an active bound from outside spends most evaluations on infeasible
// points; asked to keep a margin inside it, it steps on the feasible side, and the result is
// judged on the bound itself (feasible, and no further inside than the margin and the tolerance)
TEST(OptimizerTest, AConstraintMarginKeepsTheSearchOnTheFeasibleSideOfAnActiveBound) {
  SyntheticTuning t;
  t.slab = -1;  // nothing diverges
  SearchOptions o;
  o.starts = 1;
  o.max_evaluations = 300;
  int infeasible[2] = {0, 0};
  for (int k : {0, 1}) {
    o.constraint_margin = k == 0 ? 0.0 : 0.01;
    OptimizationProblem p = t.Problem();
    p.constraint_margins = {o.constraint_margin};
    const OptimizeResult r = Optimize(p, o, {});
    for (const EvaluationRecord& e : r.history) infeasible[k] += e.value.Violation() > 0 ? 1 : 0;
    ASSERT_TRUE(r.feasible) << o.constraint_margin;
    EXPECT_LE(r.best.constraints[0], 0.0);
    EXPECT_GE(r.best.constraints[0], -o.constraint_margin - 1e-3) << o.constraint_margin;
  }
  EXPECT_LT(infeasible[1], infeasible[0] / 2) << infeasible[0] << " infeasible without the margin";
}

// local starts that would spend the whole budget are held to (1 - polish_share) of it, and the
// polish of the best point gets the rest
TEST(OptimizerTest, APolishShareKeepsItsFractionOfTheBudgetFromTheStartsForThePolish) {
  SyntheticTuning t;
  SearchOptions o;
  o.starts = 2;
  o.screen = 0;
  o.max_evaluations = 200;
  o.local_xtol = 1e-14;  // the starts do not converge before their budget
  std::map<int, int> per_phase[2];
  for (int k : {0, 1}) {
    o.polish_share = k == 0 ? 0.0 : 0.4;
    const OptimizeResult r = Optimize(t.Problem(), o, {});
    for (const EvaluationRecord& e : r.history) ++per_phase[k][e.phase];
    EXPECT_LE(r.evaluations, o.max_evaluations);
    EXPECT_TRUE(r.feasible);
  }
  // without a share the two starts take it all; with one they take at most 60 % of it, and the
  // polish (phase 2) spends the rest
  EXPECT_GT(per_phase[0][0] + per_phase[0][1], 120);
  EXPECT_LE(per_phase[1][0] + per_phase[1][1], 120);
  EXPECT_GT(per_phase[1][2], 0);
  EXPECT_EQ(per_phase[1][0] + per_phase[1][1] + per_phase[1][2], 200);
}

TEST(OptimizerTest, AnExceptionInAnEvaluationEndsTheSearchThroughItsCallerNotThroughNlopt) {
  // the evaluation throws on its 5th call, inside NLopt's C callback: Optimize rethrows it after
  // NLopt has returned (no exception crosses the C frames, no optimizer handle is left behind)
  for (const char* local : {"LN_BOBYQA", "LN_COBYLA"}) {
    Bowl bowl;
    OptimizationProblem p = Problem(bowl);
    int calls = 0;
    p.evaluate = [&](const std::vector<double>& x) {
      if (++calls == 5) throw std::runtime_error("evaluation failed");
      return bowl(x);
    };
    SearchOptions o;
    o.global = "";
    o.local = local;
    o.max_evaluations = 50;
    EXPECT_THROW(Optimize(p, o, {}), std::runtime_error) << local;
    EXPECT_EQ(calls, 5) << local << ": the search went on after the exception";
  }
}

TEST(OptimizerTest, BetterPrefersFeasibleThenLowerObjective) {
  const PointValue feasible{5.0, {-1.0}}, infeasible{1.0, {0.5}}, more_infeasible{0.0, {2.0}}, lower{4.0, {0.0}};
  EXPECT_TRUE(Better(feasible, infeasible, 1e-9));
  EXPECT_FALSE(Better(infeasible, feasible, 1e-9));
  EXPECT_TRUE(Better(infeasible, more_infeasible, 1e-9));
  EXPECT_TRUE(Better(lower, feasible, 1e-9));
}

TEST(OptimizerTest, RejectsUnknownAlgorithms) {
  const Bowl bowl;
  SearchOptions o;
  o.global = "GN_NOPE";
  EXPECT_THROW(Optimize(Problem(bowl), o, {}), std::invalid_argument);
  o.global = "LN_BOBYQA";  // a local one in the global slot
  EXPECT_THROW(Optimize(Problem(bowl), o, {}), std::invalid_argument);
  EXPECT_TRUE(SupportsConstraints("LN_COBYLA"));
  EXPECT_FALSE(SupportsConstraints("LN_BOBYQA"));
}

}  // namespace
}  // namespace auv::tuner
