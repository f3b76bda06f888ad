#pragma once
/// @file check.hpp
/// `auvtune check`: a report against a committed baseline, metric by metric.
///
/// Both reports must validate against the report schema, be of the same kind and of a known
/// schema version. Every comparable quantity is "lower is better" (tracking errors, input norms,
/// settling time, fit residuals, the tuner's best objective). A quantity regresses when
///   value - baseline > absolute + relative * |baseline|
/// with the tolerances of its metric (or the defaults), when a run's outcome goes from
/// "completed" to a divergence, when a finite value becomes null, or when a baseline quantity is
/// missing from the report. Wall times are never compared.
///
/// Quantities are keyed "SCENARIO/CONTROLLER/METRIC" (run), "TABLE/RUN/METRIC" (compare; RUN is the
/// run's "label" if it has one, else its controller, with "#2", "#3" for repeats), "best_objective"
/// and "training|validation/SCENARIO/METRIC" (tune), "residual_rms/CHANNEL" and
/// "validation/prediction_error_rms/CHANNEL" (fit); ".../outcome" for every run.

#include <string>
#include <vector>

namespace auv {

/// Tolerances of one metric (see the file comment for the rule).
struct Tolerance {
  double relative{1e-6};  // fraction of |baseline|
  double absolute{1e-9};  // in the metric's unit
};

enum class CheckStatus { kSame, kBetter, kWorseWithinTolerance, kRegression, kNew };

/// One compared quantity.
struct CheckRow {
  std::string key;       // "table1/gappc/e_l", "training/table1/E_2", "residual_rms/u"
  std::string baseline;  // printed value in the baseline ("-" if absent)
  std::string value;     // printed value in the report ("-" if absent)
  double relative_change{0};  // (value - baseline) / |baseline|, NaN if not computable
  CheckStatus status{CheckStatus::kSame};
  std::string note;      // e.g. "outcome changed", "missing from the report"
};

struct CheckResult {
  std::string kind;                 // report kind
  std::vector<CheckRow> rows;       // in baseline order, then quantities new in the report
  std::vector<std::string> notes;   // e.g. configuration hash differs
  int regressions{0};
  int improvements{0};
};

/// Compares `report` with `baseline` (JSON texts; names used in error messages). `tolerance_text`
/// may be empty (defaults: relative 1e-6, absolute 1e-9). Tolerance file:
///   {"schema_version": 1, "default": {"relative": r, "absolute": a},
///    "metrics": {"settling_time": {"relative": r, "absolute": a}, ...}}
/// Throws ConfigError (file, JSON path, value, rule) on a malformed or non-conforming report,
/// baseline or tolerance file, an unknown schema version, or reports of different kinds.
CheckResult CheckReport(const std::string& report,
                        const std::string& report_name,
                        const std::string& baseline,
                        const std::string& baseline_name,
                        const std::string& tolerance_text,
                        const std::string& tolerance_name);

/// Human-readable table of the rows that changed (better, worse, regression, new) and a summary line.
std::string CheckTable(const CheckResult& result, bool all_rows);

}  // namespace auv
