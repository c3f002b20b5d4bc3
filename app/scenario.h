// Scenario files (data/scenarios/*.yaml): what to run (robot, terrain, walk, duration, seed) and
// which parameters to override. The format is shared by every command:
//
//   name: paper_2cm            # free text (default: the file's stem)
//   duration_s: 14.0           # simulated time (required)
//   seed: 1                    # for sensor noise and any other randomness (default 1)
//   robot:
//     urdf: data/hrp2/hrp2.urdf  # optional; default the built-in HRP-2-like model
//     upper_body: locked       # locked | full (default locked)
//   terrain:
//     tiles:                   # square tiles on the floor (z = 0), world frame, x forward, z up
//       - center_xy_m: [0.55, -0.095]
//         size_m: 0.30         # side length
//         corner_heights_m: [0.02, 0.02, 0.02, 0.02]  # at (-x,-y), (+x,-y), (+x,+y), (-x,+y)
//   walk:                      # absent: stand still; present: every key optional (defaults below)
//     start_s: 1.0
//     steps: 10
//     step_lengths_m: [0.25, 0.25, 0.30]   # the last value repeats (a single number also works)
//     step_width_m: 0.19
//     single_support_s: 0.7
//     double_support_s: 0.2
//     first_swing_foot: right  # right | left
//   params:                    # overrides of the parameter files, by dotted key (flat or nested)
//     sim.sensor_noise: true
//
// Errors are biped::InputError with a message "FILE:LINE: KEY = VALUE: expected ...".
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "app/config.h"
#include "robot/terrain.h"
#include "robot/robot_model.h"

namespace biped::app {

/// How the simulator treats the upper body (chest, head, arms).
enum class UpperBody {
  kLocked,  ///< fused into the waist at its initial posture
  kFull,    ///< all 30 joints simulated
};

/// "locked" | "full".
const char* upper_body_name(UpperBody mode);

/// The robot of a scenario.
struct RobotConfig {
  /// Absolute, normalised path of the URDF (resolved at load; default
  /// project_data_dir()/hrp2/hrp2.urdf, not checked for existence: the URDF loader reports it).
  std::string urdf_path;
  UpperBody upper_body = UpperBody::kLocked;

  bool operator==(const RobotConfig& o) const {
    return urdf_path == o.urdf_path && upper_body == o.upper_body;
  }
};

/// A terrain tile (robot/terrain.h: the same type the simulator builds its geometry from).
using TerrainTile = biped::TerrainTile;

/// Static terrain on top of the floor plane.
struct Terrain {
  std::vector<TerrainTile> tiles;

  bool operator==(const Terrain& o) const { return tiles == o.tiles; }
};

/// Height of the terrain's top surface at world (x_m, y_m), m: the highest tile covering the
/// point (edges included), 0 outside every tile. For terrain building tests and plots, never
/// for the controller.
double terrain_height_at(const Terrain& terrain, double x_m, double y_m);

/// The walk of a scenario. Defaults are those of data/scenarios/flat.yaml.
struct WalkConfig {
  double start_s = 1.0;   ///< standing time before the first step, s, >= 0
  int steps = 10;         ///< number of steps, >= 0 (0: stand in the walking controller)
  /// Forward distance between consecutive footprints, m; step i uses entry min(i, size-1).
  std::vector<double> step_lengths_m{0.25, 0.25, 0.30};
  double step_width_m = 0.19;      ///< lateral distance between the feet, m, > 0
  double single_support_s = 0.7;   ///< duration of each single support phase, s, > 0
  double double_support_s = 0.2;   ///< duration of each double support phase, s, >= 0
  Foot first_swing_foot = kRight;  ///< the foot that makes the first step

  /// Length of step i (0-based), m: the last list value repeats.
  double step_length_m(int i) const;

  bool operator==(const WalkConfig& o) const {
    return start_s == o.start_s && steps == o.steps && step_lengths_m == o.step_lengths_m &&
           step_width_m == o.step_width_m && single_support_s == o.single_support_s &&
           double_support_s == o.double_support_s && first_swing_foot == o.first_swing_foot;
  }
};

/// A loaded, validated scenario.
struct Scenario {
  std::string name;          ///< free text
  double duration_s = 10.0;  ///< simulated time, s, in (0, 3600]
  std::uint64_t seed = 1;    ///< in [0, 2^32 - 1]
  RobotConfig robot;
  Terrain terrain;
  std::optional<WalkConfig> walk;  ///< absent: stand still
  /// Parameter overrides, in the order to apply them (ParamSet::apply): the scenario's `params:`
  /// (source "FILE:LINE (scenario params)"), then the `--set` arguments that are not scenario
  /// keys (source "--set").
  std::vector<ParamEntry> params;

  std::string source_path;  ///< the scenario file as given (or the source name of the text)
  std::string yaml_text;    ///< the file's text, unchanged
  /// `--set` arguments applied to scenario keys (name, duration_s, seed, robot, terrain, walk).
  std::vector<ParamEntry> scenario_sets;
  /// The scenario after those `--set`s as YAML (values as written, comments dropped):
  /// scenario_from_text(effective_yaml, ...) rebuilds this scenario without the sets.
  std::string effective_yaml;

  /// Checks every range (as load_scenario does); throws InputError naming source_path, the key,
  /// the value and the allowed range. For scenarios built in code.
  void validate() const;
};

/// Top-level keys of the scenario format; a `--set` whose first component is one of these
/// changes the scenario, any other `--set` is a parameter override.
const std::vector<std::string>& scenario_keys();

/// Loads, overrides and validates a scenario file. `sets` are `--set` arguments: those on
/// scenario keys change the YAML before validation (`walk.steps=4`, `duration_s=3`,
/// `terrain.tiles.0.size_m=0.4`; a missing `walk` section is created with the defaults); a
/// `params.` prefix is stripped; the others are appended to Scenario::params. Throws InputError
/// for a missing file, unparsable YAML, unknown keys, wrong types and out-of-range values.
Scenario load_scenario(const std::string& path, const std::vector<SetArg>& sets = {});

/// The same from text (e.g. a log's metadata). `source_name` names it in messages, gives the
/// default name (its stem) and the folder against which a relative URDF path is resolved first.
Scenario scenario_from_text(const std::string& yaml_text, const std::string& source_name,
                            const std::vector<SetArg>& sets = {});

/// The places a relative `path` is looked for, in order: `base_dir`/path, the current
/// directory's path, project_data_dir()/path. An absolute path is its only candidate.
std::vector<std::string> path_candidates(const std::string& path, const std::string& base_dir);

/// The first existing candidate of path_candidates(), absolute and normalised; nullopt if none.
std::optional<std::string> resolve_path(const std::string& path, const std::string& base_dir);

}  // namespace biped::app
