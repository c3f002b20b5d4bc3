// Binds the flat parameter set (data/params/*.yaml after overrides) and a scenario to the plain
// parameter structs of the simulator and the controller. The only place that knows both the
// dotted keys and the structs.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "app/config.h"
#include "app/scenario.h"
#include "controller/walking_params.h"
#include "sim/simulation.h"

namespace biped::app {

/// Simulator parameters from the `sim.*` keys. Throws InputError naming the key.
sim::SimParams bind_sim_params(const ParamSet& p);

/// Controller parameters from the `controller.*` keys. Throws InputError naming the key.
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

/// A log's parameters (rebuilt with from_entries()) lack the `controller.*` keys added after the
/// build that wrote it: adds each such key with the current parameter files' value (source
/// "current default from FILE:LINE, not in LOG_PATH") and returns one warning per added key, in
/// key order ("LOG_PATH: parameter KEY is not in the log (...): the current default VALUE is
/// used"), so that replay and calibration can still read an older log and say what they assumed.
/// A key whose default changed the controller's behaviour when it was added (listed by
/// controller_keys_added_with_new_behaviour()) gets the value that reproduces the older walk
/// instead, and its warning says so and names the current default.
std::vector<std::string> add_missing_controller_defaults(ParamSet& from_log, const std::string& log_path);

/// The `controller.*` keys whose default changes what the controller did before they existed,
/// each with the value that reproduces that behaviour (e.g. release_capture_gain 0).
const std::vector<std::pair<std::string, std::string>>& controller_keys_added_with_new_behaviour();

}  // namespace biped::app
