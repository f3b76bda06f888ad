// `auvtune check`: a report against a committed baseline; exit 1 on a regression beyond tolerance.

#include <iostream>
#include <memory>
#include <string>

#include "auv/fields.hpp"
#include "auv/io/files.hpp"
#include "auv/report/check.hpp"
#include "commands/command.hpp"

namespace auv::app {
namespace {

struct CheckArgs {
  std::string report;
  std::string baseline;
  std::string tolerance;
  bool all{false};
};

int Check(const CheckArgs& a) {
  const std::string report = io::ReadTextFile(a.report, "the report");
  const std::string baseline = io::ReadTextFile(a.baseline, "the baseline");
  const std::string tolerance =
      a.tolerance.empty() ? std::string() : io::ReadTextFile(a.tolerance, "the tolerance file");
  const report::CheckResult res = report::CheckReport(report, a.report, baseline, a.baseline, tolerance, a.tolerance);
  std::cout << "check " << a.report << " against " << a.baseline << "\n" << report::CheckTable(res, a.all);
  return res.regressions > 0 ? kExitFailure : 0;
}

}  // namespace

Command AddCheckCommand(CLI::App& app) {
  auto a = std::make_shared<CheckArgs>();
  Arguments args = AddSubcommand(app,
                                 "check",
                                 "Compare a JSON report with a baseline metric by metric; exit 1 on a regression "
                                 "beyond tolerance, 2 on bad input");
  args.Positional("report", &a->report, "JSON report (run, compare, tune or fit)", true)
      .Option(
          "--baseline,-b", &a->baseline, "Baseline report of the same kind (e.g. results/baselines/table1.json)", true)
      .Option("--tolerance,-t",
              &a->tolerance,
              "Tolerance JSON file (default: relative 1e-6, absolute 1e-9 for every metric)")
      .Flag("--all", &a->all, "Also list the unchanged quantities");
  return {args.app(), [a] { return Check(*a); }};
}

}  // namespace auv::app
