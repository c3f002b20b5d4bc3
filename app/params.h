// Binds the flat parameter set (data/params/*.yaml after overrides) and a scenario to the plain
// parameter structs of the simulator and the controller, through the structs' declarations
// (their visit, base/param_schema.h): the only place that knows both the dotted keys' values
// and the structs. The default parameter files are generated from the same declarations.
#pragma once

#include <string>
#include <vector>

#include "app/config.h"
#include "app/scenario.h"
#include "controller/walking_params.h"
#include "base/param_schema.h"
#include "sim/simulation.h"

namespace biped::app {

/// Simulator parameters from the `sim.*` keys, each read as its declaration says. Throws
/// InputError "SOURCE: KEY = VALUE: expected ..." for a missing key or a bad value.
sim::SimParams bind_sim_params(const ParamSet& p);

/// Controller parameters from the `controller.*` keys (an optional number may be `inherit`), each
/// read as its declaration says, then validated. Throws InputError naming the source and the key.
controller::ControllerParams bind_controller_params(const ParamSet& p);

/// The footstep plan of a scenario (disabled when it has no walk section).
controller::WalkPlanParams walk_plan(const Scenario& s);

/// The simulation setup of a scenario (terrain, upper body, seed, half-sitting start).
sim::SimSetup sim_setup(const Scenario& s, const sim::SimParams& params);

/// Loads data/params/*.yaml from the project's data folder and applies the scenario's
/// overrides (its `params:` and the non-scenario `--set`s); every key must be known.
ParamSet load_params_for(const Scenario& s);

/// Throws InputError when `p` has keys that no binder read (a parameter file typo).
void check_all_used(const ParamSet& p);

/// The sections of the parameter files, one file each: "controller" (data/params/controller.yaml)
/// and "sim" (data/params/sim.yaml).
const std::vector<std::string>& param_sections();

/// Every declared parameter with its default, in declaration order: the controller's, then
/// the simulator's (groups included, marked as such).
const std::vector<params::Description>& declared_params();

/// What a declared parameter accepts, short: "[0.5, 0.9]", "(0, 0.3]", "integer in [1, 12]",
/// "[1, 100000] or inherit (= KEY)", "one of world_step | quick_step".
std::string short_allowed(const params::Description& d);

/// The default parameter file of a section (see param_sections()) as `biped params --yaml
/// SECTION` prints it: a header saying how it is generated, then each key with its one-line doc,
/// unit and range as a comment above it. data/params/SECTION.yaml is this text (tested). Throws
/// InputError for an unknown section.
std::string param_file_yaml(const std::string& section);

}  // namespace biped::app
