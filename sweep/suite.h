// Sweep suites (data/suites/*.yaml): a list of case generators and a list of variants, expanded
// into closed-loop walks. The format:
//
//   name: results                  # free text (default: the file's stem)
//   description: ...               # optional free text
//   seeds:                         # named seed ranges [first, last], both included
//     tuning: [101, 300]           # defaults are chosen on these
//     fresh: [1501, 1700]          # and reported on these (once looked at, they become tuning seeds)
//   variants:                      # absent: one variant named "default" with no overrides
//     - name: method
//     - name: no_phase_gains
//       set: {controller.reactive.phase_gains: false}   # dotted keys, as `--set`
//   cases:                         # generators, each expanded into cases, then x every variant
//     - generator: scenarios       # scenario files as written
//       name: paper                # optional: the entry's name in case ids (default: the generator)
//       files: [../scenarios/paper_2cm.yaml]  # relative to the suite's folder, the current folder or data/
//       noise_seeds: fresh         # optional: each file over these seeds with sensor noise (absent: the
//                                  # file's own seed and parameters)
//     - generator: random_tiles    # seeded random tile fields along a straight walk
//       seeds: fresh               # a named range or [first, last]
//       layout: independent        # independent | height_map | flat_steps (default independent)
//       height_range_m: [0.0, 0.03]
//       tile_size_m: 0.3
//       steps: 12
//       sensor_noise: false        # optional: false walks noise-free sensors (default: the parameters', noise
//                                  # on, seeded by the field's seed)
//     - generator: phase_map       # one block on one foot's path, met at given phases
//       foot: right                # right | left | both
//       swing: 2                   # that foot's n-th swing meets the block (default 2)
//       heights_m: [0.015, 0.025, 0.035]
//       phases: [0.1, 0.5, 0.9]    # fractions of single support, in (0, 1)
//       block_size_m: 0.25
//       steps: 6
//       noise_free: true           # one case with noise-free sensors per (foot, height, phase)
//       noise_seeds: [1, 4]        # optional: one case with noise per seed
//     - generator: tile            # one tile of a given shape at given places, the floor flat elsewhere
//       shapes: [rising_forward, valley]   # rising_forward | falling_forward | rising_left | rising_right | valley | ridge
//       rises_m: [0.01, 0.02]      # height of its high corners
//       positions: {left: [0.525, 0.105]}  # name: tile centre [x, y] (e.g. under a landing)
//       size_m: 0.26
//       steps: 5
//       duration_s: 9              # optional (tile and slope; default: the walk and 4 s more)
//     - generator: slope           # a sustained slope under the whole walk, tiles sharing vertices
//       kinds: [sideways, hill]    # sideways: falling to the right; hill: up six rows, then down
//       rises_m: [0.005, 0.01]     # per 0.3 m tile
//       steps: 12
//
// Every case has a stable id, "ENTRY/WHAT/VARIANT" (e.g. "fields/1501/method",
// "paper/paper_2cm/noise7/method", "phase_map/right/h0.025/p0.3/clean/method"), and a complete
// scenario YAML (terrain, walk, seed and every override) that `biped walk` walks alone to the same
// result. Errors are biped::InputError naming the suite file, its line, the key and the value.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "app/config.h"

namespace biped::sweep {

/// A seed range [first, last]; `name` is its suite name ("tuning", "fresh", ...), "" when the
/// generator wrote the range out.
struct SeedRange {
  std::string name;
  std::uint64_t first = 0;
  std::uint64_t last = 0;
};

/// A named set of parameter or scenario overrides.
struct Variant {
  std::string name;
  std::vector<app::SetArg> sets;  ///< as `--set`, source "SUITE:LINE (variant NAME)"
};

/// What a phase-map case is (for the report's height x phase map).
struct PhaseMapInfo {
  int foot = 0;                  ///< biped::Foot of the swing that meets the block
  double block_height_m = 0.0;
  double phase = 0.0;            ///< fraction of single support at which the toe reaches the block
  /// Planned sole height at that phase, m: below block_height_m the toe meets the block's face,
  /// above it the sole comes down on the block's top.
  double sole_height_m = 0.0;
  bool noise = false;
};

/// One closed-loop walk of a sweep.
struct Case {
  std::size_t index = 0;      ///< position in the suite's case list (the order of results)
  std::string id;             ///< stable id: ENTRY/WHAT/VARIANT
  std::string group;          ///< the id without the variant: the same terrain and seed
  std::string entry;          ///< the generator entry's name
  std::string generator;      ///< scenarios | random_tiles | phase_map | tile | slope
  std::string variant;
  std::string seed_set;       ///< name of the seed range the case's seed comes from ("" none or listed)
  std::int64_t seed = -1;     ///< the field or noise seed; -1: the scenario's own
  std::string scenario_yaml;  ///< the complete scenario (every override in its params)
  double duration_s = 0.0;    ///< its simulated duration, s
  bool is_phase_map = false;
  PhaseMapInfo phase_map;
};

/// A loaded suite with every case expanded.
struct Suite {
  std::string name;
  std::string path;   ///< absolute path of the suite file
  std::string text;   ///< its text
  std::vector<SeedRange> seed_ranges;
  std::vector<Variant> variants;
  std::vector<Case> cases;
  /// Hex FNV-1a of every case's id and scenario: two suites with the same fingerprint walk the
  /// same cases (a results folder records it).
  std::string fingerprint;
};

/// Loads and expands a suite. `sets` (`--set` of the command) apply to every case, before each
/// variant's own. Every case is checked as a walk would check it (scenario, parameter keys, types
/// and ranges). Throws InputError for bad input.
Suite load_suite(const std::string& path, const std::vector<app::SetArg>& sets = {});

/// Which variants to walk, from the suite's own (for a command that walks a suite its own way,
/// e.g. `biped tune validate`: the first variant with and without tuned values).
using VariantChoice = std::function<std::vector<Variant>(const std::vector<Variant>& suite_variants)>;

/// load_suite() walking the variants `choose` makes of the suite's (every one checked as the
/// suite's are: a bad key or value throws InputError naming it).
Suite load_suite(const std::string& path, const std::vector<app::SetArg>& sets, const VariantChoice& choose);

/// The case with this id; throws InputError naming the suite and the closest id.
const Case& find_case(const Suite& suite, const std::string& id);

}  // namespace biped::sweep
