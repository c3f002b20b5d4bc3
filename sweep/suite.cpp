#include "sweep/suite.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <sstream>

#include "app/params.h"
#include "app/scenario.h"
#include "controller/swing_trajectory.h"
#include "controller/walking_controller.h"
#include "base/input_error.h"
#include "robot/urdf_loader.h"
#include "sim/simulation.h"
#include "sweep/terrain_gen.h"

namespace biped::sweep {
namespace {

namespace fs = std::filesystem;
using app::detail::line_of;
using app::detail::node_text;

const std::vector<std::string> kTopKeys = {"name", "description", "seeds", "variants", "cases"};
const std::vector<std::string> kVariantKeys = {"name", "set"};
const std::vector<std::string> kGenerators = {"scenarios", "random_tiles", "phase_map", "tile", "slope"};
const std::vector<std::string> kScenariosKeys = {"generator", "name", "files", "noise_seeds"};
const std::vector<std::string> kTilesKeys = {"generator", "name", "seeds", "layout", "height_range_m",
                                             "tile_size_m", "steps", "sensor_noise"};
const std::vector<std::string> kTileKeys = {"generator", "name", "shapes", "rises_m", "positions", "size_m", "steps",
                                            "duration_s"};
const std::vector<std::string> kSlopeKeys = {"generator", "name", "kinds", "rises_m", "steps", "duration_s"};
const std::vector<std::string> kPhaseKeys = {"generator", "name", "foot", "swing", "heights_m", "phases",
                                             "block_size_m", "steps", "noise_free", "noise_seeds"};

// The walk of generated cases: the paper's (steps 0.25, 0.25, then 0.3 m; 0.7 s + 0.2 s).
const std::vector<double> kStepLengths_m = {0.25, 0.25, 0.30};
constexpr double kStart_s = 1.0;
constexpr double kCycle_s = 0.9;
constexpr double kSettle_s = 4.0;  // simulated time after the last planned step
// The phase map's block leaves this gap to the walking line (the other foot's lane stays flat).
constexpr double kBlockInnerEdge_m = 0.005;

// Where a suite key sits, for messages "SUITE:LINE: KEY = VALUE: expected ...".
struct Reader {
  std::string file;

  [[noreturn]] void fail(const YAML::Node& n, const std::string& key, const std::string& expected) const {
    throw InputError(file + ":" + std::to_string(line_of(n)) + ": " + key + " = " + node_text(n) +
                     ": expected " + expected);
  }
  [[noreturn]] void fail_at(const YAML::Node& n, const std::string& message) const {
    throw InputError(file + ":" + std::to_string(line_of(n)) + ": " + message);
  }

  void check_map(const YAML::Node& n, const std::string& what, const std::vector<std::string>& keys) const {
    if (!n.IsMap()) fail(n, what, "a mapping");
    for (const auto& kv : n) {
      const std::string k = kv.first.as<std::string>();
      if (std::find(keys.begin(), keys.end(), k) == keys.end()) {
        const std::string near = app::closest_match(k, keys);
        std::string all;
        for (const std::string& x : keys) all += (all.empty() ? "" : ", ") + x;
        fail_at(kv.first, (what.empty() ? "" : what + ".") + k + ": unknown key" +
                              (near.empty() ? "" : " (did you mean '" + near + "'?)") + "; expected one of " + all);
      }
    }
  }

  std::string string(const YAML::Node& n, const std::string& key) const {
    std::string s;
    if (!app::detail::scalar_string(n, &s) || s.empty()) fail(n, key, "a non-empty string");
    return s;
  }
  std::string name(const YAML::Node& n, const std::string& key) const {
    const std::string s = string(n, key);
    for (char c : s) {
      if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.')) {
        fail(n, key, "a name of letters, digits, '_', '-' and '.'");
      }
    }
    return s;
  }
  double number(const YAML::Node& n, const std::string& key, double lo, double hi, const std::string& what) const {
    double v = 0;
    if (!app::detail::scalar_number(n, &v) || !(v >= lo && v <= hi)) fail(n, key, what);
    return v;
  }
  long long integer(const YAML::Node& n, const std::string& key, long long lo, long long hi) const {
    long long v = 0;
    if (!app::detail::scalar_integer(n, &v) || v < lo || v > hi) {
      fail(n, key, "an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    }
    return v;
  }
  bool boolean(const YAML::Node& n, const std::string& key) const {
    if (n.IsScalar() && (n.Scalar() == "true" || n.Scalar() == "false") && n.Tag() != "!") return n.Scalar() == "true";
    fail(n, key, "true or false");
  }
  std::vector<double> numbers(const YAML::Node& n, const std::string& key, double lo, double hi,
                              const std::string& what) const {
    if (!n.IsSequence() || n.size() == 0) fail(n, key, "a non-empty list of " + what);
    std::vector<double> v;
    for (std::size_t i = 0; i < n.size(); ++i) v.push_back(number(n[i], key + "[" + std::to_string(i) + "]", lo, hi, what));
    return v;
  }
};

constexpr long long kMaxSeed = 4294967295LL;  // the scenario's seed range

// A seed range: a name of the suite's `seeds`, or [first, last].
SeedRange seed_range(const Reader& r, const YAML::Node& n, const std::string& key, const std::vector<SeedRange>& named) {
  if (n.IsScalar()) {
    const std::string s = n.Scalar();
    for (const SeedRange& sr : named) {
      if (sr.name == s) return sr;
    }
    std::vector<std::string> names;
    for (const SeedRange& sr : named) names.push_back(sr.name);
    const std::string near = app::closest_match(s, names);
    std::string all;
    for (const std::string& x : names) all += (all.empty() ? "" : ", ") + x;
    r.fail(n, key, "a seed range [first, last] or one of the suite's named ranges (" +
                       (all.empty() ? std::string("none defined under seeds:") : all) + ")" +
                       (near.empty() ? "" : "; did you mean '" + near + "'?"));
  }
  if (!n.IsSequence() || n.size() != 2) r.fail(n, key, "a seed range [first, last] or a named range");
  SeedRange sr;
  sr.first = static_cast<std::uint64_t>(r.integer(n[0], key + "[0]", 0, kMaxSeed));
  sr.last = static_cast<std::uint64_t>(r.integer(n[1], key + "[1]", 0, kMaxSeed));
  if (sr.first > sr.last) r.fail(n, key, "a seed range [first, last] with first <= last");
  return sr;
}

std::string fnv_hex(const std::string& text, std::uint64_t h = 1469598103934665603ull) {
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

// "0.025" for ids and YAML: the shortest fixed-point text that reads back as the value (no
// exponent, so that every YAML reader takes it for a number).
std::string num(double v) {
  char buf[64];
  for (int digits = 0; digits <= 17; ++digits) {
    std::snprintf(buf, sizeof buf, "%.*f", digits, v);
    if (std::strtod(buf, nullptr) == v) return buf;
  }
  return app::format_double(v);
}

std::string walk_yaml(int steps) {
  std::string s = "walk:\n  steps: " + std::to_string(steps) + "\n  step_lengths_m: [";
  for (std::size_t i = 0; i < kStepLengths_m.size(); ++i) s += (i ? ", " : "") + num(kStepLengths_m[i]);
  return s + "]\n";
}

double walk_duration_s(int steps) { return std::ceil(kStart_s + steps * kCycle_s + kSettle_s); }

std::string tiles_yaml(const std::vector<TerrainTile>& tiles) {
  std::string s = "terrain:\n  tiles:\n";
  for (const TerrainTile& t : tiles) {
    s += "    - center_xy_m: [" + num(t.center_xy_m[0]) + ", " + num(t.center_xy_m[1]) + "]\n";
    s += "      size_m: " + num(t.size_m) + "\n      corner_heights_m: [";
    for (std::size_t i = 0; i < 4; ++i) s += (i ? ", " : "") + num(t.corner_heights_m[i]);
    s += "]\n";
  }
  return s;
}

// One case before the variants: its terrain and seed.
struct BaseCase {
  std::string group;
  std::string entry;
  std::string generator;
  std::string seed_set;
  std::int64_t seed = -1;
  std::string yaml;         // scenario text
  std::string source_name;  // for scenario_from_text: relative paths resolve beside it
  std::vector<app::SetArg> sets;  // noise settings
  bool is_phase_map = false;
  PhaseMapInfo phase_map;
};

app::SetArg noise_set(bool on, const std::string& where) { return {"sim.sensor_noise", on ? "true" : "false", where}; }
app::SetArg seed_set(std::uint64_t seed, const std::string& where) { return {"seed", std::to_string(seed), where}; }

// The planned swing of `foot`'s n-th swing on flat ground with the default parameters: the toe's x
// and the sole's height at each phase, and the lane's y.
struct PlannedSwing {
  std::vector<double> toe_x_m;
  std::vector<double> sole_z_m;
  double lane_y_m = 0.0;
};

class SwingPlanner {
 public:
  PlannedSwing plan(int foot, int swing, int steps, const std::vector<double>& phases, const Reader& r,
                    const YAML::Node& where) {
    if (!model_) {
      app::Scenario sc = app::scenario_from_text("name: phase_map\nduration_s: 10\n", "phase_map");
      model_ = std::make_unique<RobotModel>(load_urdf_file(sc.robot.urdf_path));
      const app::ParamSet p = app::load_param_files(app::project_data_dir() + "/params");
      params_ = app::bind_controller_params(p);
    }
    // The plan as the controller makes it at its first tick, in the world frame: the robot stands
    // in the simulator's initial posture on flat ground (the controller plans from its feet).
    const app::Scenario sc = app::scenario_from_text("name: phase_map_plan\nduration_s: 10\n" + walk_yaml(steps), "phase_map");
    const app::ParamSet p = app::load_params_for(sc);
    sim::Simulation sim(*model_, app::sim_setup(sc, app::bind_sim_params(p)));
    controller::WalkingController ctrl(*model_, params_, app::walk_plan(sc));
    (void)ctrl.step(sim.sensors());
    const auto& phases_plan = ctrl.phases();
    const auto& prints = ctrl.footprints();
    // The controller's frame is its estimate of the world from the encoders: put its footprints
    // on the simulator's soles.
    const Eigen::Vector3d offset = sim.truth().X_W_sole[kRight].translation() - prints[0].sole_m;
    int seen = 0;
    for (const controller::WalkPhaseSpec& ph : phases_plan) {
      if (ph.type != controller::WalkPhase::kSingleSupport || ph.swing_foot != foot) continue;
      if (++seen < swing) continue;
      // The sole this foot stands on before the swing: its latest footprint before this one.
      Eigen::Vector3d start = Eigen::Vector3d::Zero();
      for (int i = ph.footprint - 1; i >= 0; --i) {
        if (prints[static_cast<std::size_t>(i)].foot == foot) {
          start = prints[static_cast<std::size_t>(i)].sole_m + offset;
          break;
        }
      }
      const Eigen::Vector3d target = prints[static_cast<std::size_t>(ph.footprint)].sole_m + offset;
      const double dt = params_.swing.dt_s;
      const double t_ss = ph.ticks * dt;
      controller::SwingFootGenerator gen(params_.swing);
      controller::SwingStep step;
      step.start_m = start;
      step.target_m = target;
      step.lift_off_s = 0.0;
      step.landing_s = t_ss;
      gen.start(step);
      PlannedSwing out;
      out.lane_y_m = target.y();
      const double toe = toe_offset_m(foot);
      for (double phase : phases) {
        const int ticks = static_cast<int>(std::lround(phase * t_ss / dt));
        controller::SwingFootGenerator g = gen;
        controller::SoleState s = g.state();
        for (int k = 1; k <= ticks; ++k) s = g.advance(k * dt);
        out.toe_x_m.push_back(s.position_m.x() + toe);
        out.sole_z_m.push_back(s.position_m.z());
      }
      return out;
    }
    r.fail(where, "swing", "a swing the walk has (the " + std::string(foot_name(foot)) + " foot swings " +
                               std::to_string(seen) + " times in " + std::to_string(steps) + " steps)");
  }

 private:
  // From the sole frame (centre of the sole) to the front edge of the sole's collision box, m.
  double toe_offset_m(int foot) const {
    const Frame& f = model_->frame(foot == kRight ? FrameNames::kRightSole : FrameNames::kLeftSole);
    double front = 0.0;
    for (const Geometry& g : model_->links[static_cast<std::size_t>(f.link)].collisions) {
      if (g.type == Geometry::Type::kBox) front = std::max(front, g.X_LG.translation().x() + 0.5 * g.box_size_m.x());
    }
    return front - f.X_LF.translation().x();
  }

  std::unique_ptr<RobotModel> model_;
  controller::ControllerParams params_;
};

class Expander {
 public:
  Expander(const std::string& path, const std::string& text) : r_{path}, dir_(fs::path(path).parent_path().string()) {
    root_ = app::detail::parse_yaml(text, path);
  }

  Suite run(const std::vector<app::SetArg>& sets, const VariantChoice& choose) {
    Suite suite;
    if (!root_.IsMap()) throw InputError(r_.file + ": a suite is a mapping with name, seeds, variants and cases");
    r_.check_map(root_, "", kTopKeys);
    suite.name = root_["name"] ? r_.string(root_["name"], "name") : fs::path(r_.file).stem().string();
    if (const YAML::Node s = root_["seeds"]) {
      if (!s.IsMap()) r_.fail(s, "seeds", "a mapping of range names to [first, last]");
      for (const auto& kv : s) {
        SeedRange sr = seed_range(r_, kv.second, "seeds." + kv.first.as<std::string>(), {});
        sr.name = r_.name(kv.first, "seeds");
        suite.seed_ranges.push_back(sr);
      }
    }
    read_variants(suite);
    if (choose) suite.variants = choose(suite.variants);
    const YAML::Node cases = root_["cases"];
    if (!cases || !cases.IsSequence() || cases.size() == 0) {
      if (!cases) throw InputError(r_.file + ": cases: missing; a suite needs a list of case generators");
      r_.fail(cases, "cases", "a non-empty list of case generators");
    }
    std::vector<BaseCase> bases;
    std::set<std::string> entries;
    for (std::size_t i = 0; i < cases.size(); ++i) {
      const YAML::Node g = cases[i];
      const std::string where = "cases[" + std::to_string(i) + "]";
      if (!g.IsMap()) r_.fail(g, where, "a mapping with a generator key");
      if (!g["generator"]) r_.fail_at(g, where + ".generator: missing; one of scenarios, random_tiles, phase_map, tile, slope");
      const std::string gen = r_.string(g["generator"], where + ".generator");
      if (std::find(kGenerators.begin(), kGenerators.end(), gen) == kGenerators.end()) {
        const std::string near = app::closest_match(gen, kGenerators);
        r_.fail(g["generator"], where + ".generator",
                "one of scenarios, random_tiles, phase_map, tile, slope" + (near.empty() ? "" : " (did you mean '" + near + "'?)"));
      }
      const std::string entry = g["name"] ? r_.name(g["name"], where + ".name") : gen;
      if (!entries.insert(entry).second) {
        r_.fail(g["name"] ? g["name"] : g["generator"], where + ".name",
                "a name no other entry has (two entries named '" + entry + "': give each a name:)");
      }
      if (gen == "scenarios") scenarios(g, where, entry, suite, bases);
      if (gen == "random_tiles") random_tiles(g, where, entry, suite, bases);
      if (gen == "phase_map") phase_map(g, where, entry, suite, bases);
      if (gen == "tile") tile(g, where, entry, bases);
      if (gen == "slope") slope(g, where, entry, bases);
    }
    expand(suite, bases, sets);
    return suite;
  }

 private:
  void read_variants(Suite& suite) {
    const YAML::Node v = root_["variants"];
    if (!v || v.IsNull()) {
      suite.variants.push_back({"default", {}});
      return;
    }
    if (!v.IsSequence() || v.size() == 0) r_.fail(v, "variants", "a non-empty list of {name, set}");
    std::set<std::string> names;
    for (std::size_t i = 0; i < v.size(); ++i) {
      const std::string where = "variants[" + std::to_string(i) + "]";
      r_.check_map(v[i], where, kVariantKeys);
      if (!v[i]["name"]) r_.fail_at(v[i], where + ".name: missing");
      Variant var;
      var.name = r_.name(v[i]["name"], where + ".name");
      if (!names.insert(var.name).second) r_.fail(v[i]["name"], where + ".name", "a name no other variant has");
      if (const YAML::Node s = v[i]["set"]; s && !s.IsNull()) {
        if (!s.IsMap()) r_.fail(s, where + ".set", "a mapping of dotted keys to values");
        var.sets = app::detail::flatten(s, "", r_.file, " (variant " + var.name + ")");
      }
      suite.variants.push_back(var);
    }
  }

  void scenarios(const YAML::Node& g, const std::string& where, const std::string& entry, const Suite& suite,
                 std::vector<BaseCase>& bases) {
    r_.check_map(g, where, kScenariosKeys);
    const YAML::Node files = g["files"];
    if (!files || !files.IsSequence() || files.size() == 0) {
      if (!files) r_.fail_at(g, where + ".files: missing; a list of scenario files");
      r_.fail(files, where + ".files", "a non-empty list of scenario files");
    }
    std::optional<SeedRange> noise;
    if (g["noise_seeds"]) noise = seed_range(r_, g["noise_seeds"], where + ".noise_seeds", suite.seed_ranges);
    std::set<std::string> stems;
    for (std::size_t i = 0; i < files.size(); ++i) {
      const std::string key = where + ".files[" + std::to_string(i) + "]";
      const std::string f = r_.string(files[i], key);
      const std::optional<std::string> path = app::resolve_path(f, dir_);
      if (!path) {
        std::string tried;
        for (const std::string& c : app::path_candidates(f, dir_)) tried += (tried.empty() ? "" : ", ") + c;
        r_.fail(files[i], key, "an existing scenario file (tried " + tried + ")");
      }
      std::ifstream in(*path);
      std::stringstream ss;
      ss << in.rdbuf();
      if (!in) r_.fail(files[i], key, "a readable scenario file");
      const std::string stem = fs::path(*path).stem().string();
      if (!stems.insert(stem).second) r_.fail(files[i], key, "a file whose name no other file of the entry has");
      (void)app::scenario_from_text(ss.str(), *path);  // checks the file itself first
      BaseCase b;
      b.entry = entry;
      b.generator = "scenarios";
      b.yaml = ss.str();
      b.source_name = *path;
      if (!noise) {
        b.group = entry + "/" + stem;
        bases.push_back(b);
        continue;
      }
      for (std::uint64_t s = noise->first; s <= noise->last; ++s) {
        BaseCase n = b;
        n.group = entry + "/" + stem + "/noise" + std::to_string(s);
        n.seed_set = noise->name;
        n.seed = static_cast<std::int64_t>(s);
        n.sets = {noise_set(true, r_.file + " (" + where + ".noise_seeds)"), seed_set(s, r_.file + " (" + where + ".noise_seeds)")};
        bases.push_back(n);
      }
    }
  }

  void random_tiles(const YAML::Node& g, const std::string& where, const std::string& entry, const Suite& suite,
                    std::vector<BaseCase>& bases) {
    r_.check_map(g, where, kTilesKeys);
    if (!g["seeds"]) r_.fail_at(g, where + ".seeds: missing; a named seed range or [first, last]");
    const SeedRange seeds = seed_range(r_, g["seeds"], where + ".seeds", suite.seed_ranges);
    FieldParams p;
    if (const YAML::Node n = g["layout"]) {
      const std::string l = r_.string(n, where + ".layout");
      if (l == "independent") p.layout = FieldLayout::kIndependent;
      else if (l == "height_map") p.layout = FieldLayout::kHeightMap;
      else if (l == "flat_steps") p.layout = FieldLayout::kFlatSteps;
      else r_.fail(n, where + ".layout", "independent, height_map or flat_steps");
    }
    if (const YAML::Node n = g["height_range_m"]) {
      const std::vector<double> h = r_.numbers(n, where + ".height_range_m", 0.0, 0.2, "heights in [0, 0.2] m");
      if (h.size() != 2 || h[0] > h[1]) r_.fail(n, where + ".height_range_m", "[min, max] with 0 <= min <= max <= 0.2 m");
      p.min_height_m = h[0];
      p.max_height_m = h[1];
    }
    if (const YAML::Node n = g["tile_size_m"]) p.tile_size_m = r_.number(n, where + ".tile_size_m", 0.05, 2.0, "a side length in [0.05, 2] m");
    int steps = 12;
    if (const YAML::Node n = g["steps"]) steps = static_cast<int>(r_.integer(n, where + ".steps", 1, 200));
    std::optional<bool> noise;  // absent: the parameters' default (noise on)
    if (g["sensor_noise"]) noise = r_.boolean(g["sensor_noise"], where + ".sensor_noise");
    double last_x = 0.0;
    for (int i = 0; i < steps; ++i) last_x += kStepLengths_m[std::min<std::size_t>(static_cast<std::size_t>(i), kStepLengths_m.size() - 1)];
    p.rows = rows_to_cover(p.first_row_x_m, p.tile_size_m, last_x);
    for (std::uint64_t s = seeds.first; s <= seeds.last; ++s) {
      BaseCase b;
      b.entry = entry;
      b.generator = "random_tiles";
      b.group = entry + "/" + std::to_string(s);
      b.seed_set = seeds.name;
      b.seed = static_cast<std::int64_t>(s);
      b.source_name = r_.file;
      b.yaml = "name: " + b.group + "\nduration_s: " + num(walk_duration_s(steps)) + "\nseed: " + std::to_string(s) +
               "\n" + tiles_yaml(random_field(p, s)) + walk_yaml(steps);
      if (noise) b.sets = {noise_set(*noise, r_.file + " (" + where + ".sensor_noise)")};
      bases.push_back(b);
    }
  }

  // Names from a closed list, in the order written.
  template <class E>
  std::vector<E> choices(const YAML::Node& n, const std::string& key, const std::vector<std::pair<std::string, E>>& names) {
    std::string all;
    for (const auto& [k, v] : names) all += (all.empty() ? "" : ", ") + k;
    if (!n || !n.IsSequence() || n.size() == 0) {
      if (!n) throw InputError(r_.file + ": " + key + ": missing; a list of " + all);
      r_.fail(n, key, "a non-empty list of " + all);
    }
    std::vector<E> out;
    for (std::size_t i = 0; i < n.size(); ++i) {
      const std::string k = r_.string(n[i], key + "[" + std::to_string(i) + "]");
      bool found = false;
      for (const auto& [name, v] : names) {
        if (name == k) {
          out.push_back(v);
          found = true;
        }
      }
      if (!found) r_.fail(n[i], key + "[" + std::to_string(i) + "]", "one of " + all);
    }
    return out;
  }

  int steps_of(const YAML::Node& g, const std::string& where, int fallback) {
    return g["steps"] ? static_cast<int>(r_.integer(g["steps"], where + ".steps", 1, 200)) : fallback;
  }
  double duration_of(const YAML::Node& g, const std::string& where, int steps) {
    return g["duration_s"] ? r_.number(g["duration_s"], where + ".duration_s", 0.1, 3600, "a duration in (0, 3600] s")
                           : walk_duration_s(steps);
  }

  BaseCase generated(const std::string& entry, const std::string& generator, const std::string& group, double duration_s,
                     const std::vector<TerrainTile>& tiles, int steps) {
    BaseCase b;
    b.entry = entry;
    b.generator = generator;
    b.group = group;
    b.source_name = r_.file;
    b.yaml = "name: " + group + "\nduration_s: " + num(duration_s) + "\nseed: 1\n" + tiles_yaml(tiles) + walk_yaml(steps);
    return b;
  }

  void tile(const YAML::Node& g, const std::string& where, const std::string& entry, std::vector<BaseCase>& bases) {
    r_.check_map(g, where, kTileKeys);
    const std::vector<TileShape> shapes = choices<TileShape>(
        g["shapes"], where + ".shapes",
        {{"rising_forward", TileShape::kRisingForward}, {"falling_forward", TileShape::kFallingForward},
         {"rising_left", TileShape::kRisingLeft}, {"rising_right", TileShape::kRisingRight},
         {"valley", TileShape::kValley}, {"ridge", TileShape::kRidge}});
    if (!g["rises_m"]) r_.fail_at(g, where + ".rises_m: missing; a list of heights in m");
    const std::vector<double> rises = r_.numbers(g["rises_m"], where + ".rises_m", 0.0, 0.2, "heights in [0, 0.2] m");
    const YAML::Node pos = g["positions"];
    if (!pos || !pos.IsMap() || pos.size() == 0) {
      if (!pos) r_.fail_at(g, where + ".positions: missing; a mapping of names to tile centres [x, y] in m");
      r_.fail(pos, where + ".positions", "a mapping of names to tile centres [x, y] in m");
    }
    std::vector<std::pair<std::string, std::vector<double>>> at;
    for (const auto& kv : pos) {
      const std::string name = r_.name(kv.first, where + ".positions");
      const std::vector<double> xy = r_.numbers(kv.second, where + ".positions." + name, -100, 100, "coordinates in m");
      if (xy.size() != 2) r_.fail(kv.second, where + ".positions." + name, "a tile centre [x, y] in m");
      at.push_back({name, xy});
    }
    const double size = g["size_m"] ? r_.number(g["size_m"], where + ".size_m", 0.02, 2.0, "a side length in [0.02, 2] m") : 0.26;
    const int steps = steps_of(g, where, 5);
    const double duration = duration_of(g, where, steps);
    for (const TileShape shape : shapes) {
      for (double rise : rises) {
        for (const auto& [name, xy] : at) {
          TerrainTile t;
          t.center_xy_m = {xy[0], xy[1]};
          t.size_m = size;
          t.corner_heights_m = tile_shape_corners(shape, rise);
          bases.push_back(generated(entry, "tile", entry + "/" + tile_shape_name(shape) + "/r" + num(rise) + "/" + name, duration,
                                    {t}, steps));
        }
      }
    }
  }

  void slope(const YAML::Node& g, const std::string& where, const std::string& entry, std::vector<BaseCase>& bases) {
    r_.check_map(g, where, kSlopeKeys);
    const std::vector<SlopeKind> kinds =
        choices<SlopeKind>(g["kinds"], where + ".kinds", {{"sideways", SlopeKind::kSideways}, {"hill", SlopeKind::kHill}});
    if (!g["rises_m"]) r_.fail_at(g, where + ".rises_m: missing; a list of rises per 0.3 m tile in m");
    const std::vector<double> rises = r_.numbers(g["rises_m"], where + ".rises_m", 0.0, 0.1, "rises per tile in [0, 0.1] m");
    const int steps = steps_of(g, where, 12);
    const double duration = duration_of(g, where, steps);
    for (const SlopeKind k : kinds) {
      for (double rise : rises) {
        bases.push_back(generated(entry, "slope", entry + "/" + (k == SlopeKind::kSideways ? "sideways" : "hill") + "/r" + num(rise),
                                  duration, sustained_slope(k, rise), steps));
      }
    }
  }

  void phase_map(const YAML::Node& g, const std::string& where, const std::string& entry, const Suite& suite,
                 std::vector<BaseCase>& bases) {
    r_.check_map(g, where, kPhaseKeys);
    std::vector<int> feet = {kRight};
    if (const YAML::Node n = g["foot"]) {
      const std::string f = r_.string(n, where + ".foot");
      if (f == "right") feet = {kRight};
      else if (f == "left") feet = {kLeft};
      else if (f == "both") feet = {kRight, kLeft};
      else r_.fail(n, where + ".foot", "right, left or both");
    }
    const int swing = g["swing"] ? static_cast<int>(r_.integer(g["swing"], where + ".swing", 1, 100)) : 2;
    if (!g["heights_m"]) r_.fail_at(g, where + ".heights_m: missing; a list of block heights in m");
    if (!g["phases"]) r_.fail_at(g, where + ".phases: missing; a list of fractions of single support");
    const std::vector<double> heights = r_.numbers(g["heights_m"], where + ".heights_m", 0.001, 0.2, "block heights in [0.001, 0.2] m");
    const std::vector<double> phases = r_.numbers(g["phases"], where + ".phases", 0.01, 0.99, "fractions of single support in [0.01, 0.99]");
    const double size = g["block_size_m"] ? r_.number(g["block_size_m"], where + ".block_size_m", 0.02, 1.0, "a side length in [0.02, 1] m") : 0.25;
    const int steps = g["steps"] ? static_cast<int>(r_.integer(g["steps"], where + ".steps", 1, 200)) : 6;
    const bool clean = g["noise_free"] ? r_.boolean(g["noise_free"], where + ".noise_free") : true;
    std::optional<SeedRange> noise;
    if (g["noise_seeds"]) noise = seed_range(r_, g["noise_seeds"], where + ".noise_seeds", suite.seed_ranges);
    if (!clean && !noise) r_.fail_at(g, where + ": noise_free is false and no noise_seeds: no case to walk");
    for (int foot : feet) {
      const PlannedSwing ps = planner_.plan(foot, swing, steps, phases, r_, g);
      const double sign = ps.lane_y_m < 0 ? -1.0 : 1.0;
      for (double h : heights) {
        for (std::size_t k = 0; k < phases.size(); ++k) {
          TerrainTile block;
          block.size_m = size;
          block.center_xy_m = {round_decimals(ps.toe_x_m[k] + 0.5 * size, 4), round_decimals(sign * (kBlockInnerEdge_m + 0.5 * size), 4)};
          block.corner_heights_m = {h, h, h, h};
          BaseCase b;
          b.entry = entry;
          b.generator = "phase_map";
          b.source_name = r_.file;
          b.is_phase_map = true;
          b.phase_map.foot = foot;
          b.phase_map.block_height_m = h;
          b.phase_map.phase = phases[k];
          b.phase_map.sole_height_m = ps.sole_z_m[k];
          const std::string base = entry + "/" + foot_name(foot) + "/h" + num(h) + "/p" + num(phases[k]);
          auto text = [&](std::uint64_t seed) {
            return "name: " + base + "\nduration_s: " + num(walk_duration_s(steps)) + "\nseed: " + std::to_string(seed) +
                   "\n" + tiles_yaml({block}) + walk_yaml(steps);
          };
          if (clean) {
            b.group = base + "/clean";
            b.yaml = text(1);
            b.sets = {noise_set(false, r_.file + " (" + where + ".noise_free)")};
            bases.push_back(b);
          }
          if (noise) {
            for (std::uint64_t s = noise->first; s <= noise->last; ++s) {
              BaseCase n = b;
              n.group = base + "/noise" + std::to_string(s);
              n.seed_set = noise->name;
              n.seed = static_cast<std::int64_t>(s);
              n.phase_map.noise = true;
              n.yaml = text(s);
              n.sets = {noise_set(true, r_.file + " (" + where + ".noise_seeds)")};
              bases.push_back(n);
            }
          }
        }
      }
    }
  }

  void expand(Suite& suite, const std::vector<BaseCase>& bases, const std::vector<app::SetArg>& sets) {
    const app::ParamSet defaults = app::load_param_files(app::project_data_dir() + "/params");
    std::set<std::string> ids;
    std::string all;
    for (const BaseCase& b : bases) {
      for (const Variant& v : suite.variants) {
        Case c;
        c.index = suite.cases.size();
        c.group = b.group;
        c.id = b.group + "/" + v.name;
        c.entry = b.entry;
        c.generator = b.generator;
        c.variant = v.name;
        c.seed_set = b.seed_set;
        c.seed = b.seed;
        c.is_phase_map = b.is_phase_map;
        c.phase_map = b.phase_map;
        if (!ids.insert(c.id).second) throw InputError(r_.file + ": two cases have the id " + c.id);
        std::vector<app::SetArg> all_sets = b.sets;
        all_sets.insert(all_sets.end(), sets.begin(), sets.end());
        all_sets.insert(all_sets.end(), v.sets.begin(), v.sets.end());
        c.scenario_yaml = standalone(b, all_sets, c.id, defaults, &c.duration_s);
        all += c.id + "\n" + c.scenario_yaml + "\n";
        suite.cases.push_back(std::move(c));
      }
    }
    suite.fingerprint = fnv_hex(all);
  }

  // The complete scenario of one case, checked as `biped walk` checks it.
  std::string standalone(const BaseCase& b, const std::vector<app::SetArg>& sets, const std::string& id,
                         const app::ParamSet& defaults, double* duration_s) {
    const app::Scenario sc = app::scenario_from_text(b.yaml, b.source_name, sets);
    *duration_s = sc.duration_s;
    app::ParamSet p = defaults;
    p.apply(sc.params);
    (void)app::bind_sim_params(p);
    (void)app::bind_controller_params(p);
    (void)app::walk_plan(sc);
    app::check_all_used(p);
    YAML::Node root = YAML::Load(sc.effective_yaml);
    root.remove("params");
    root["name"] = id;
    if (root["robot"] && root["robot"]["urdf"]) root["robot"]["urdf"] = sc.robot.urdf_path;
    YAML::Emitter e;
    e << root;
    std::string text = std::string(e.c_str()) + "\n";
    // Every override, the last value of a key winning as ParamSet::apply gives it.
    std::vector<std::string> order;
    std::map<std::string, std::string> value;
    for (const app::ParamEntry& pe : sc.params) {
      if (!value.count(pe.key)) order.push_back(pe.key);
      value[pe.key] = pe.value_text;
    }
    if (!order.empty()) {
      text += "params:\n";
      for (const std::string& k : order) text += "  " + k + ": " + value[k] + "\n";
    }
    return text;
  }

  Reader r_;
  std::string dir_;
  YAML::Node root_;
  SwingPlanner planner_;
};

}  // namespace

Suite load_suite(const std::string& path, const std::vector<app::SetArg>& sets) {
  return load_suite(path, sets, VariantChoice{});
}

Suite load_suite(const std::string& path, const std::vector<app::SetArg>& sets, const VariantChoice& choose) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) {
    throw InputError(path + ": " + (fs::exists(path, ec) ? "not a regular file" : "no such suite file"));
  }
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  if (!in) throw InputError(path + ": cannot read the suite file");
  const std::string abs = fs::absolute(path).lexically_normal().string();
  Expander x(path, ss.str());
  Suite s = x.run(sets, choose);
  s.path = abs;
  s.text = ss.str();
  return s;
}

const Case& find_case(const Suite& suite, const std::string& id) {
  std::vector<std::string> ids;
  for (const Case& c : suite.cases) {
    if (c.id == id) return c;
    ids.push_back(c.id);
  }
  const std::string near = app::closest_match(id, ids);
  throw InputError(suite.path + ": no case '" + id + "'" + (near.empty() ? "" : " (did you mean '" + near + "'?)") +
                   "; `biped sweep expand SUITE` lists the " + std::to_string(ids.size()) + " case ids");
}

}  // namespace biped::sweep
