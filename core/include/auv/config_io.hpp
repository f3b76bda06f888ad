#pragma once
/// @file config_io.hpp
/// JSON configuration files: scenarios, vehicles and controller gains, on disk or embedded.
///
/// Every reader is strict: malformed JSON, a wrong type, a missing required field, an unknown
/// field, or a number outside its rule throws ConfigError naming the file, the JSON path, the
/// value and the rule. Relative references inside a file ("vehicle": "../vehicles/paper.json")
/// resolve against that file's folder, in the same store (disk, or the embedded copy of configs/).

#include <memory>
#include <string>
#include <vector>

#include "auv/controller.hpp"
#include "auv/scenario.hpp"
#include "auv/suite.hpp"
#include "auv/vehicle_params.hpp"

namespace auv {

/// Loads a scenario from a file path or, when no such file exists, from the embedded configs/
/// ("table1" -> embedded configs/scenarios/table1.json).
Scenario LoadScenario(const std::string& name_or_path);
/// Parses a scenario from JSON text; `display_name` is used in messages and `base_dir` resolves references.
Scenario ParseScenario(const std::string& text, const std::string& display_name, const std::string& base_dir);
/// Loads a vehicle file (every parameter is required).
VehicleParams LoadVehicle(const std::string& path);

/// Loads a comparison suite from a file or the embedded configs/ ("paper" -> suites/paper.json).
/// Its scenarios and gains files are resolved and validated; every controller name must exist.
Suite LoadSuite(const std::string& name_or_path);

/// Names of the embedded scenarios (configs/scenarios/*.json), e.g. {"table1", "table2"}.
std::vector<std::string> EmbeddedScenarioNames();
/// Text of an embedded config by its path under configs/ ("scenarios/table1.json"); empty if absent.
std::string EmbeddedConfig(const std::string& relative_path);

/// Checks that `text` is well-formed JSON with no duplicate keys and no number that overflows a
/// double; throws ConfigError naming `display_name` and the JSON path otherwise. (For readers of
/// other config files, e.g. the tuner's jobs.)
void CheckJsonText(const std::string& text, const std::string& display_name);

/// A controller with the gains it was built from.
struct ControllerInstance {
  std::unique_ptr<Controller> controller;
  std::string name;        // canonical controller name
  std::string gains_json;  // the effective gains, as a JSON object text
  std::string gains_source;  // file the gains came from, or "defaults"
};

/// Names accepted by MakeController.
std::vector<std::string> ControllerNames();

/// Builds controller `name` for `scenario` (period = scenario.sim.control_period, nominal model from
/// the scenario). `gains_path` empty: the controller's default gains; otherwise a gains file
/// {"controller": name, ...fields} whose omitted fields keep their defaults.
ControllerInstance MakeController(const std::string& name, const std::string& gains_path, const Scenario& scenario);
/// As MakeController, from the text of a gains object (e.g. one the tuner edited); `display_name`
/// is used in messages. The same strict rules apply.
ControllerInstance MakeControllerFromText(const std::string& name, const std::string& gains_text,
                                          const std::string& display_name, const Scenario& scenario);

/// JSON text of a scenario with every field resolved (for reports).
std::string ScenarioToJson(const Scenario& scenario);
/// JSON text of metrics (NaN as null).
std::string MetricsToJson(const Metrics& metrics);
/// Markdown tables documenting every configuration field (generated from the field tables).
std::string FieldReferenceMarkdown();

}  // namespace auv
