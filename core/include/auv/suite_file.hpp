#pragma once
/// @file suite_file.hpp
/// The comparison-suite document as its file gives it (configs/suites/*.json), described by one
/// field table like every other config: read by the strict reader, documented by `auvtune
/// fields`. Loading (config_io.hpp) then resolves it into a Suite: the controllers found in the
/// registry, the gains and scenario files read, and every label a claim or a paper value names
/// checked against the suite's controllers.

#include <map>
#include <string>
#include <vector>

#include "auv/fields.hpp"
#include "auv/metrics.hpp"
#include "auv/scenario_file.hpp"

namespace auv {

/// One controller entry of a suite (`controllers/N`).
struct SuiteControllerFile {
  std::string name, label, gains;
  NominalModelFile nominal_model;

  void VisitFields(FieldVisitor& v) {
    v.Text("name", &name, "the controller (a name of the controller registry)", Presence::kRequired);
    v.Text("label",
           &label,
           "row name in the tables, [A-Za-z0-9_-]+, unique in the suite (default: the name); `dcarc_fitted` is shown "
           "as DCARC (fitted)");
    v.Text("gains", &gains, "gains file, relative to the suite (default: the controller's built-in gains)");
    v.Object("nominal_model",
             &nominal_model,
             "Nominal model (`nominal_model`)",
             "replaces the scenarios' nominal model for this entry only (e.g. the DCARC on a fitted vehicle)");
  }
};

/// The published values of one controller label in one table: the paper's five metrics.
struct PaperRowFile {
  std::map<std::string, double> values;

  void VisitFields(FieldVisitor& v) {
    for (const MetricInfo& m : MetricTable()) {
      if (m.paper) v.Field(m.name, &values[m.name], NonNegative(), m.unit, m.doc, Presence::kRequired);
    }
  }
};

/// A published relative improvement (`improvements/N`): (value(controller) - value(baseline)) / value(baseline).
struct ImprovementFile {
  std::string controller, baseline, metric;
  double paper_percent{0};

  void VisitFields(FieldVisitor& v) {
    v.Text("controller", &controller, "a controller label of this suite", Presence::kRequired);
    v.Text("baseline", &baseline, "a controller label of this suite", Presence::kRequired);
    v.Text("metric", &metric, "one of the paper's five metrics", Presence::kRequired);
    v.Field("paper_percent",
            &paper_percent,
            AnyFinite(),
            "%",
            "the improvement as printed in the paper",
            Presence::kRequired);
  }
};

/// A rank claim (`claims/N`): `controller` has the lowest (highest) `metric` among `among`.
struct ClaimFile {
  std::string text, controller, metric, rank;
  std::vector<std::string> among;

  void VisitFields(FieldVisitor& v) {
    v.Text("text", &text, "the claim in words", Presence::kRequired);
    v.Text("controller", &controller, "a controller label of this suite", Presence::kRequired);
    v.Text("metric", &metric, "one of the paper's five metrics", Presence::kRequired);
    v.Text("rank", &rank, "\"lowest\" or \"highest\"", Presence::kRequired);
    v.Texts("among", &among, "controller labels of this suite, the claim's own included", Presence::kRequired);
  }
};

/// One table of a suite (`scenarios/N`): a scenario, with the paper's values and claims about it.
struct SuiteScenarioFile {
  std::string table, title, scenario;
  std::map<std::string, PaperRowFile> paper;
  std::vector<ImprovementFile> improvements;
  std::vector<ClaimFile> claims;

  void VisitFields(FieldVisitor& v) {
    v.Text("table",
           &table,
           "output name, [A-Za-z0-9_-]+, unique in the suite (table1: table1.md, table1.json)",
           Presence::kRequired);
    v.Text("title", &title, "heading of the table (default: the table name)");
    v.Text("scenario", &scenario, "scenario file, relative to the suite", Presence::kRequired);
    v.ObjectMap("paper",
                &paper,
                "Published values (`scenarios/N/paper/LABEL`)",
                "controller label -> the paper's values of its five metrics");
    v.Objects("improvements", &improvements, "Improvement claim (`improvements/N`)", "published relative improvements");
    v.Objects("claims", &claims, "Rank claim (`claims/N`)", "published rank claims");
  }
};

/// A suite file.
struct SuiteFile {
  std::string name, description;
  std::vector<SuiteControllerFile> controllers;
  std::vector<SuiteScenarioFile> scenarios;

  void VisitFields(FieldVisitor& v) {
    v.Text("name", &name, "the suite's name", Presence::kRequired);
    v.Text("description", &description, "free text");
    v.Objects("controllers",
              &controllers,
              "Suite controller (`controllers/N`)",
              "the rows of every table, in order (at least one)",
              Presence::kRequired);
    v.Objects("scenarios",
              &scenarios,
              "Suite table (`scenarios/N`)",
              "the tables, each one scenario (at least one)",
              Presence::kRequired);
  }
};

}  // namespace auv
