#pragma once
/// @file scenario_file.hpp
/// The scenario and vehicle documents as their files give them, each described by one field
/// table: the scenario reader, its rule checks and `auvtune fields` (configs/README.md) walk these,
/// as for every other config. Loading (config_io.hpp) reads a ScenarioFile, then applies the rules
/// that join its parts (a waypoint mission replaces the paper's segments, the nominal model's
/// factor or vehicle, the metric windows inside the run) and yields a Scenario.

#include <string>

#include "auv/actuators.hpp"
#include "auv/current.hpp"
#include "auv/fields.hpp"
#include "auv/metrics.hpp"
#include "auv/sensors.hpp"
#include "auv/simulator.hpp"
#include "auv/trajectory.hpp"
#include "auv/vehicle_params.hpp"

namespace auv {

/// A vehicle file, or an inline vehicle object: every field of the vehicle table (the paper's
/// required, a real torpedo's terms optional), plus an optional name and description.
struct VehicleFile {
  std::string name, description;
  VehicleParams params;

  void Validate() const { params.Validate(); }
  void VisitFields(FieldVisitor& v) {
    v.Text("name", &name, "the vehicle's name (optional)", Presence::kExtension);
    v.Text("description", &description, "free text (optional)", Presence::kExtension);
    params.VisitFields(v);
  }
};

/// What model-based controllers believe (`nominal_model`): the plant times `factor`, or a vehicle.
struct NominalModelFile {
  double factor{1.2};
  VehicleFile vehicle;

  void VisitFields(FieldVisitor& v) {
    v.Field("factor",
            &factor,
            Positive(),
            "-",
            "the plant's masses, drag coefficients, W and B times this factor (SPEC D: 1.2); not with vehicle");
    v.ObjectOrFile("vehicle",
                   &vehicle,
                   "Vehicle (`vehicle`, files in `configs/vehicles/`)",
                   "vehicle",
                   "an explicit model (e.g. one fitted by `auvtune fit`); not with factor",
                   Presence::kOptional,
                   true);
  }
};

/// A scenario file (configs/scenarios/*.json).
struct ScenarioFile {
  std::string name, description;
  VehicleFile vehicle;  // default: the paper vehicle
  NominalModelFile nominal_model;
  CurrentParams current;
  TrajectoryParams trajectory{TrajectoryParams::Paper()};
  InitialState initial_state;
  SimConfig sim;
  MetricsConfig metrics;
  ActuatorParams actuators;
  SensorParams sensors;

  void VisitFields(FieldVisitor& v) {
    v.Text("name", &name, "identifier of the scenario (non-empty), e.g. table1", Presence::kRequired);
    v.Text("description", &description, "free text");
    v.ObjectOrFile("vehicle",
                   &vehicle,
                   "Vehicle (`vehicle`, files in `configs/vehicles/`)",
                   "vehicle",
                   "the plant (default: the paper vehicle)",
                   Presence::kOptional,
                   true);
    v.Object("nominal_model",
             &nominal_model,
             "Nominal model (`nominal_model`)",
             "what model-based controllers (the DCARC, the optional LOS-PID feed-forward) believe");
    v.Object("current", &current, "Current (`current`)", "the current model");
    v.Object("trajectory",
             &trajectory,
             "Trajectory (`trajectory`)",
             "the reference (default: the paper's; waypoints or a survey replace its segments)");
    v.Object("initial_state", &initial_state, "Initial state (`initial_state`)", "the state at t = 0");
    v.Object("sim",
             &sim,
             "Run settings (`sim`)",
             "duration, control period, integrator, divergence bounds",
             Presence::kRequired);
    v.Object("metrics", &metrics, "Metric windows (`metrics`)", "windows of the metrics (inside the run)");
    v.Object("actuators",
             &actuators,
             "Actuators (`actuators`)",
             "thruster and fins between controller and plant (off unless enabled)");
    v.Object("sensors", &sensors, "Sensors (`sensors`)", "the sensor model (off unless enabled)");
  }
};

}  // namespace auv
