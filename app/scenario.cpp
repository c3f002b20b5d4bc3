#include "app/scenario.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <system_error>

#include "base/input_error.h"
#include "base/input_file.h"

namespace biped::app {

namespace fs = std::filesystem;

namespace {

constexpr double kMaxDuration_s = 3600.0;
constexpr long long kMaxSeed = 4294967295LL;
constexpr double kMaxTileSize_m = 100.0;
constexpr double kMaxCornerHeight_m = 10.0;
constexpr int kMaxSteps = 10000;
constexpr double kMaxStepLength_m = 1.0;
constexpr double kMaxStepWidth_m = 1.0;
constexpr double kMaxPhase_s = 10.0;

const std::vector<std::string> kTopKeys = {"name",  "duration_s", "seed", "robot",
                                           "terrain", "walk",     "params"};
const std::vector<std::string> kRobotKeys = {"urdf", "upper_body"};
const std::vector<std::string> kTerrainKeys = {"tiles"};
const std::vector<std::string> kTileKeys = {"center_xy_m", "size_m", "corner_heights_m"};
const std::vector<std::string> kWalkKeys = {"start_s",          "steps",
                                            "step_lengths_m",   "step_width_m",
                                            "single_support_s", "double_support_s",
                                            "first_swing_foot"};

std::vector<std::string> split_key(const std::string& key) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = key.find('.', start);
    out.push_back(key.substr(start, dot == std::string::npos ? std::string::npos : dot - start));
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  return out;
}

bool parse_index(const std::string& s, std::size_t* out) {
  if (s.empty()) return false;
  for (char c : s) {
    if (c < '0' || c > '9') return false;
  }
  const auto res = std::from_chars(s.data(), s.data() + s.size(), *out);
  return res.ec == std::errc() && res.ptr == s.data() + s.size();
}

/// Display form of a key path: numeric components as indices ("terrain.tiles[0].size_m").
std::string display_key(const std::vector<std::string>& comps) {
  std::string out;
  for (const std::string& c : comps) {
    std::size_t idx = 0;
    if (!out.empty() && parse_index(c, &idx)) {
      out += "[" + c + "]";
    } else {
      out += (out.empty() ? "" : ".") + c;
    }
  }
  return out;
}

/// Parent of a display key ("a.b[2]" -> "a.b", "a.b" -> "a", "a" -> "").
std::string parent_key(const std::string& key) {
  if (!key.empty() && key.back() == ']') {
    const std::size_t open = key.rfind('[');
    if (open != std::string::npos) return key.substr(0, open);
  }
  const std::size_t dot = key.rfind('.');
  return dot == std::string::npos ? "" : key.substr(0, dot);
}

/// Where each key of a scenario was written, and its text, for messages.
struct Locator {
  std::string file;                                ///< the scenario's source name
  std::map<std::string, std::string> where;        ///< display key -> "FILE:LINE" or "--set ..."
  std::map<std::string, std::string> text;         ///< display key -> value as written

  std::string at(const std::string& key) const {
    for (std::string k = key; !k.empty(); k = parent_key(k)) {
      auto it = where.find(k);
      if (it != where.end()) return it->second;
    }
    return file;
  }
  std::string value(const std::string& key, const std::string& fallback) const {
    auto it = text.find(key);
    return it == text.end() ? fallback : it->second;
  }
};

[[noreturn]] void fail_range(const Locator& loc, const std::string& key, const std::string& value,
                             const std::string& expected) {
  throw InputError(loc.at(key) + ": " + key + " = " + loc.value(key, value) + ": expected " +
                   expected);
}

std::string interval(double lo, bool lo_open, double hi, bool hi_open) {
  return std::string(lo_open ? "(" : "[") + format_double(lo) + ", " + format_double(hi) +
         (hi_open ? ")" : "]");
}

void check_number(const Locator& loc, const std::string& key, double v, double lo, bool lo_open,
                  double hi, bool hi_open) {
  const bool ok = (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
  if (!ok) {
    fail_range(loc, key, format_double(v), "a number in " + interval(lo, lo_open, hi, hi_open));
  }
}

/// Range checks shared by load_scenario and Scenario::validate.
void check_ranges(const Scenario& s, const Locator& loc) {
  check_number(loc, "duration_s", s.duration_s, 0.0, true, kMaxDuration_s, false);
  if (s.seed > static_cast<std::uint64_t>(kMaxSeed)) {
    fail_range(loc, "seed", std::to_string(s.seed),
               "an integer in [0, " + std::to_string(kMaxSeed) + "]");
  }
  for (std::size_t i = 0; i < s.terrain.tiles.size(); ++i) {
    const TerrainTile& t = s.terrain.tiles[i];
    const std::string base = "terrain.tiles[" + std::to_string(i) + "]";
    check_number(loc, base + ".center_xy_m[0]", t.center_xy_m[0], -1e6, false, 1e6, false);
    check_number(loc, base + ".center_xy_m[1]", t.center_xy_m[1], -1e6, false, 1e6, false);
    check_number(loc, base + ".size_m", t.size_m, 0.0, true, kMaxTileSize_m, false);
    for (std::size_t c = 0; c < 4; ++c) {
      check_number(loc, base + ".corner_heights_m[" + std::to_string(c) + "]",
                   t.corner_heights_m[c], 0.0, false, kMaxCornerHeight_m, false);
    }
  }
  if (s.walk) {
    const WalkConfig& w = *s.walk;
    check_number(loc, "walk.start_s", w.start_s, 0.0, false, kMaxDuration_s, false);
    if (w.steps < 0 || w.steps > kMaxSteps) {
      fail_range(loc, "walk.steps", std::to_string(w.steps),
                 "an integer in [0, " + std::to_string(kMaxSteps) + "]");
    }
    if (w.step_lengths_m.empty()) {
      fail_range(loc, "walk.step_lengths_m", "[]", "a list of at least one length in m");
    }
    for (std::size_t i = 0; i < w.step_lengths_m.size(); ++i) {
      check_number(loc, "walk.step_lengths_m[" + std::to_string(i) + "]", w.step_lengths_m[i],
                   -kMaxStepLength_m, false, kMaxStepLength_m, false);
    }
    check_number(loc, "walk.step_width_m", w.step_width_m, 0.0, true, kMaxStepWidth_m, false);
    check_number(loc, "walk.single_support_s", w.single_support_s, 0.0, true, kMaxPhase_s,
                 false);
    check_number(loc, "walk.double_support_s", w.double_support_s, 0.0, false, kMaxPhase_s,
                 false);
  }
}

/// Reads the YAML tree of a scenario into a Scenario, checking types and keys, and filling the
/// locator as it goes.
class Reader {
 public:
  Reader(std::string file, std::vector<std::string> set_keys)
      : set_keys_(std::move(set_keys)) {
    loc_.file = std::move(file);
  }

  const Locator& locator() const { return loc_; }

  /// Checks that `node` is a mapping with known, unique keys; records where each key is.
  void check_map(const YAML::Node& node, const std::string& key,
                 const std::vector<std::string>& allowed) {
    if (!node.IsMap()) {
      fail(key, node, "a mapping with keys " + join(allowed));
    }
    std::map<std::string, int> seen;
    for (auto it = node.begin(); it != node.end(); ++it) {
      const std::string name = it->first.IsScalar() ? it->first.Scalar() : detail::node_text(it->first);
      const std::string full = key.empty() ? name : key + "." + name;
      const int line = it->first.Mark().is_null() ? 0 : detail::line_of(it->first);
      record(full, line, it->second);
      if (std::find(allowed.begin(), allowed.end(), name) == allowed.end()) {
        std::string msg = loc_.at(full) + ": unknown key '" + full + "' (= " +
                          detail::node_text(it->second) + ")";
        const std::string guess = closest_match(name, allowed);
        if (!guess.empty()) msg += "; did you mean '" + (key.empty() ? guess : key + "." + guess) + "'?";
        msg += "; known keys" + std::string(key.empty() ? "" : " of '" + key + "'") + ": " +
               join(allowed);
        if (key.empty() && guess.empty()) {
          msg += " (parameter overrides go under params:, e.g. params: {" + name +
                 ".some_key: value})";
        }
        throw InputError(msg);
      }
      auto dup = seen.find(name);
      if (dup != seen.end()) {
        throw InputError(loc_.at(full) + ": key '" + full + "' is given twice (also at line " +
                         std::to_string(dup->second) + ")");
      }
      seen.emplace(name, line);
    }
  }

  double number(const YAML::Node& node, const std::string& key) {
    double v = 0.0;
    if (!detail::scalar_number(node, &v)) fail(key, node, "a finite number");
    return v;
  }

  long long integer(const YAML::Node& node, const std::string& key, const std::string& expected) {
    long long v = 0;
    if (!detail::scalar_integer(node, &v)) fail(key, node, expected);
    return v;
  }

  std::string string(const YAML::Node& node, const std::string& key) {
    std::string v;
    if (!detail::scalar_string(node, &v)) fail(key, node, "a string");
    return v;
  }

  std::string choice(const YAML::Node& node, const std::string& key,
                     const std::vector<std::string>& allowed) {
    std::string v;
    if (!detail::scalar_string(node, &v) ||
        std::find(allowed.begin(), allowed.end(), v) == allowed.end()) {
      fail(key, node, "one of " + join(allowed, " | "));
    }
    return v;
  }

  /// A flow or block list of finite numbers; exactly `n` when n > 0, at least one otherwise.
  std::vector<double> numbers(const YAML::Node& node, const std::string& key, std::size_t n,
                              const std::string& expected) {
    if (!node.IsSequence() || (n > 0 && node.size() != n) || (n == 0 && node.size() == 0)) {
      fail(key, node, expected);
    }
    std::vector<double> out;
    std::size_t i = 0;
    for (const YAML::Node& item : node) {
      const std::string item_key = key + "[" + std::to_string(i) + "]";
      record(item_key, item.Mark().is_null() ? 0 : detail::line_of(item), item);
      double v = 0.0;
      if (!detail::scalar_number(item, &v)) fail(item_key, item, "a finite number");
      out.push_back(v);
      ++i;
    }
    return out;
  }

  [[noreturn]] void fail(const std::string& key, const YAML::Node& node,
                         const std::string& expected) const {
    if (!node.IsDefined() || node.IsNull()) {
      throw InputError(loc_.at(key) + ": " + key + ": missing value; expected " + expected);
    }
    throw InputError(loc_.at(key) + ": " + key + " = " + detail::node_text(node) +
                     ": expected " + expected);
  }

  /// Records the location and text of a key.
  void record(const std::string& key, int line, const YAML::Node& value) {
    if (from_set(key)) {
      loc_.where[key] = "--set (scenario " + loc_.file + ")";
    } else if (line > 0) {
      loc_.where[key] = loc_.file + ":" + std::to_string(line);
    }
    if (value.IsDefined() && value.IsScalar()) loc_.text[key] = detail::node_text(value);
  }

  static std::string join(const std::vector<std::string>& v, const char* sep = ", ") {
    std::string out;
    for (const std::string& s : v) out += (out.empty() ? "" : sep) + s;
    return out;
  }

 private:
  bool from_set(const std::string& key) const {
    for (const std::string& s : set_keys_) {
      if (key == s || (key.size() > s.size() && key.compare(0, s.size(), s) == 0 &&
                       (key[s.size()] == '.' || key[s.size()] == '['))) {
        return true;
      }
    }
    return false;
  }

  std::vector<std::string> set_keys_;
  Locator loc_;
};

/// Applies one `--set` on a scenario key to the YAML tree.
void apply_scenario_set(YAML::Node root, const SetArg& set, const std::string& file) {
  const std::string where = set.source + " (scenario " + file + ")";
  YAML::Node value;
  try {
    value = YAML::Load(set.value_text);
  } catch (const YAML::Exception& e) {
    throw InputError(where + ": " + set.key + " = " + set.value_text + ": not valid YAML (" +
                     e.msg + ")");
  }
  const std::vector<std::string> comps = split_key(set.key);
  YAML::Node cur = root;
  for (std::size_t i = 0; i < comps.size(); ++i) {
    const std::string& c = comps[i];
    const bool last = i + 1 == comps.size();
    const std::string so_far = display_key({comps.begin(), comps.begin() + static_cast<long>(i)});
    if (cur.IsSequence()) {
      std::size_t idx = 0;
      if (!parse_index(c, &idx) || idx >= cur.size()) {
        throw InputError(where + ": " + set.key + " = " + set.value_text + ": '" + so_far +
                         "' is a list of " + std::to_string(cur.size()) +
                         " items; expected an index in [0, " +
                         std::to_string(cur.size() == 0 ? 0 : cur.size() - 1) + "] after it");
      }
      if (last) {
        cur[idx] = value;
      } else {
        YAML::Node next = cur[idx];
        cur.reset(next);
      }
    } else if (cur.IsMap() || cur.IsNull()) {
      if (last) {
        cur[c] = value;
      } else {
        if (!cur[c] || cur[c].IsNull()) cur[c] = YAML::Node(YAML::NodeType::Map);
        YAML::Node next = cur[c];
        cur.reset(next);
      }
    } else {
      throw InputError(where + ": " + set.key + " = " + set.value_text + ": '" + so_far +
                       "' is a value (" + detail::node_text(cur) + "), not a section");
    }
  }
}

/// Emits a YAML tree keeping each scalar's text and quotedness (yaml-cpp's own emitter drops
/// the quotes of "true" or "5", which would change their type).
void emit(YAML::Emitter& e, const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Undefined:
    case YAML::NodeType::Null:
      e << YAML::Null;
      break;
    case YAML::NodeType::Scalar:
      if (n.Tag() == "!") {
        e << YAML::DoubleQuoted << n.Scalar();
      } else {
        e << n.Scalar();
      }
      break;
    case YAML::NodeType::Sequence: {
      bool flat = true;
      for (const YAML::Node& item : n) flat = flat && item.IsScalar();
      if (flat) e << YAML::Flow;
      e << YAML::BeginSeq;
      for (const YAML::Node& item : n) emit(e, item);
      e << YAML::EndSeq;
      break;
    }
    case YAML::NodeType::Map:
      e << YAML::BeginMap;
      for (auto it = n.begin(); it != n.end(); ++it) {
        e << YAML::Key;
        emit(e, it->first);
        e << YAML::Value;
        emit(e, it->second);
      }
      e << YAML::EndMap;
      break;
  }
}

std::string absolute_normal(const fs::path& p) {
  std::error_code ec;
  fs::path abs = fs::absolute(p, ec);
  if (ec) abs = p;
  return abs.lexically_normal().string();
}

Scenario parse_scenario(const std::string& yaml_text, const std::string& source_name,
                        const std::vector<SetArg>& sets) {
  YAML::Node root = detail::parse_yaml(yaml_text, source_name);
  if (!root.IsDefined() || root.IsNull()) {
    throw InputError(source_name + ": empty scenario; expected a mapping with at least duration_s");
  }
  if (!root.IsMap()) {
    throw InputError(source_name + ":" + std::to_string(detail::line_of(root)) +
                     ": expected a mapping of scenario keys (" + Reader::join(kTopKeys) +
                     "), found " + detail::node_text(root));
  }

  Scenario s;
  s.source_path = source_name;
  s.yaml_text = yaml_text;

  // Split the --set arguments: scenario keys change the tree, the rest are parameters.
  std::vector<std::string> set_keys;
  std::vector<ParamEntry> param_sets;
  for (const SetArg& set : sets) {
    const std::vector<std::string> comps = split_key(set.key);
    if (comps[0] == "params") {
      if (comps.size() == 1) {
        throw InputError(set.source + ": params = " + set.value_text +
                         ": set parameters one by one (--set KEY=VALUE)");
      }
      param_sets.push_back({set.key.substr(7), set.value_text, set.source});
    } else if (std::find(scenario_keys().begin(), scenario_keys().end(), comps[0]) !=
               scenario_keys().end()) {
      apply_scenario_set(root, set, source_name);
      s.scenario_sets.push_back(set);
      set_keys.push_back(display_key(comps));
    } else {
      param_sets.push_back(set);
    }
  }

  const YAML::Node& croot = root;  // const access: reading never inserts keys
  Reader r(source_name, set_keys);
  r.check_map(croot, "", kTopKeys);
  const Locator& loc = r.locator();

  // name
  if (const YAML::Node n = croot["name"]) {
    if (!n.IsScalar()) r.fail("name", n, "a text");
    s.name = n.Scalar();
  } else {
    s.name = fs::path(source_name).stem().string();
  }

  // duration_s (required)
  {
    const YAML::Node n = croot["duration_s"];
    if (!n) {
      throw InputError(source_name + ": duration_s: missing; expected a number in " +
                       interval(0.0, true, kMaxDuration_s, false));
    }
    s.duration_s = r.number(n, "duration_s");
  }

  // seed
  if (const YAML::Node n = croot["seed"]) {
    const std::string expected = "an integer in [0, " + std::to_string(kMaxSeed) + "]";
    const long long v = r.integer(n, "seed", expected);
    if (v < 0 || v > kMaxSeed) r.fail("seed", n, expected);
    s.seed = static_cast<std::uint64_t>(v);
  }

  // robot
  const fs::path base_dir = fs::path(source_name).parent_path();
  s.robot.urdf_path = absolute_normal(fs::path(project_data_dir()) / "hrp2" / "hrp2.urdf");
  if (const YAML::Node robot = croot["robot"]; robot && !robot.IsNull()) {
    r.check_map(robot, "robot", kRobotKeys);
    if (const YAML::Node n = robot["urdf"]) {
      const std::string path = r.string(n, "robot.urdf");
      if (path.empty()) r.fail("robot.urdf", n, "a file path");
      const std::optional<std::string> found =
          resolve_path(path, base_dir.empty() ? "." : base_dir.string());
      if (!found) {
        std::string tried;
        for (const std::string& c : path_candidates(path, base_dir.empty() ? "." : base_dir.string())) {
          tried += (tried.empty() ? "" : ", ") + c;
        }
        throw InputError(loc.at("robot.urdf") + ": robot.urdf = " + path +
                         ": file not found (looked for " + tried + ")");
      }
      s.robot.urdf_path = *found;
    }
    if (const YAML::Node n = robot["upper_body"]) {
      s.robot.upper_body = r.choice(n, "robot.upper_body", {"locked", "full"}) == "full"
                               ? UpperBody::kFull
                               : UpperBody::kLocked;
    }
  }

  // terrain
  if (const YAML::Node terrain = croot["terrain"]; terrain && !terrain.IsNull()) {
    r.check_map(terrain, "terrain", kTerrainKeys);
    if (const YAML::Node tiles = terrain["tiles"]; tiles && !tiles.IsNull()) {
      if (!tiles.IsSequence()) r.fail("terrain.tiles", tiles, "a list of tiles");
      std::size_t i = 0;
      for (const YAML::Node& tile : tiles) {
        const std::string base = "terrain.tiles[" + std::to_string(i) + "]";
        r.record(base, tile.Mark().is_null() ? 0 : detail::line_of(tile), tile);
        r.check_map(tile, base, kTileKeys);
        TerrainTile t;
        for (const std::string& k : kTileKeys) {
          if (!tile[k]) {
            throw InputError(loc.at(base) + ": " + base + "." + k +
                             ": missing; a tile needs center_xy_m, size_m and corner_heights_m");
          }
        }
        const std::vector<double> c = r.numbers(tile["center_xy_m"], base + ".center_xy_m", 2,
                                                "a list of exactly 2 numbers [x, y] in m");
        t.center_xy_m = {c[0], c[1]};
        t.size_m = r.number(tile["size_m"], base + ".size_m");
        const std::vector<double> h =
            r.numbers(tile["corner_heights_m"], base + ".corner_heights_m", 4,
                      "a list of exactly 4 heights in m, at (-x,-y), (+x,-y), (+x,+y), (-x,+y)");
        t.corner_heights_m = {h[0], h[1], h[2], h[3]};
        s.terrain.tiles.push_back(t);
        ++i;
      }
    }
  }

  // walk
  if (const YAML::Node walk = croot["walk"]; walk && !walk.IsNull()) {
    r.check_map(walk, "walk", kWalkKeys);
    WalkConfig w;
    if (const YAML::Node n = walk["start_s"]) w.start_s = r.number(n, "walk.start_s");
    if (const YAML::Node n = walk["steps"]) {
      const std::string expected = "an integer in [0, " + std::to_string(kMaxSteps) + "]";
      const long long v = r.integer(n, "walk.steps", expected);
      if (v < 0 || v > kMaxSteps) r.fail("walk.steps", n, expected);
      w.steps = static_cast<int>(v);
    }
    if (const YAML::Node n = walk["step_lengths_m"]) {
      if (n.IsScalar()) {
        w.step_lengths_m = {r.number(n, "walk.step_lengths_m")};  // a single length is accepted
      } else {
        w.step_lengths_m =
            r.numbers(n, "walk.step_lengths_m", 0, "a non-empty list of step lengths in m");
      }
    }
    if (const YAML::Node n = walk["step_width_m"]) w.step_width_m = r.number(n, "walk.step_width_m");
    if (const YAML::Node n = walk["single_support_s"]) {
      w.single_support_s = r.number(n, "walk.single_support_s");
    }
    if (const YAML::Node n = walk["double_support_s"]) {
      w.double_support_s = r.number(n, "walk.double_support_s");
    }
    if (const YAML::Node n = walk["first_swing_foot"]) {
      w.first_swing_foot =
          r.choice(n, "walk.first_swing_foot", {"right", "left"}) == "left" ? kLeft : kRight;
    }
    s.walk = w;
  }

  check_ranges(s, loc);

  // params: the scenario's, then the --set ones.
  if (const YAML::Node params = croot["params"]; params && !params.IsNull()) {
    if (!params.IsMap()) r.fail("params", params, "a mapping of parameter keys to values");
    s.params = detail::flatten(params, "", source_name, " (scenario params)");
  }
  s.params.insert(s.params.end(), param_sets.begin(), param_sets.end());

  YAML::Emitter e;
  emit(e, root);
  s.effective_yaml = std::string(e.c_str()) + "\n";
  return s;
}

}  // namespace

const char* upper_body_name(UpperBody mode) {
  return mode == UpperBody::kFull ? "full" : "locked";
}

double WalkConfig::step_length_m(int i) const {
  if (step_lengths_m.empty()) return 0.0;
  const std::size_t idx = std::min<std::size_t>(static_cast<std::size_t>(std::max(i, 0)),
                                                step_lengths_m.size() - 1);
  return step_lengths_m[idx];
}

double terrain_height_at(const Terrain& terrain, double x_m, double y_m) {
  return biped::terrain_height_at(terrain.tiles, x_m, y_m);
}

void Scenario::validate() const {
  Locator loc;
  loc.file = source_path.empty() ? "scenario '" + name + "'" : source_path;
  check_ranges(*this, loc);
}

const std::vector<std::string>& scenario_keys() {
  static const std::vector<std::string> keys = {"name",    "duration_s", "seed",
                                                "robot",   "terrain",    "walk"};
  return keys;
}

std::vector<std::string> path_candidates(const std::string& path, const std::string& base_dir) {
  const fs::path p(path);
  if (p.is_absolute()) return {p.lexically_normal().string()};
  return {absolute_normal(fs::path(base_dir.empty() ? "." : base_dir) / p), absolute_normal(p),
          absolute_normal(fs::path(project_data_dir()) / p)};
}

std::optional<std::string> resolve_path(const std::string& path, const std::string& base_dir) {
  for (const std::string& c : path_candidates(path, base_dir)) {
    std::error_code ec;
    if (fs::is_regular_file(c, ec)) return c;
  }
  return std::nullopt;
}

Scenario load_scenario(const std::string& path, const std::vector<SetArg>& sets) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) {
    const std::string kind = non_regular_kind(path);
    throw InputError(path + (kind.empty() ? ": scenario file not found"
                                          : ": not a scenario file: it is " + kind + ", expected a regular file"));
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot read the scenario file");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_scenario(text.str(), path, sets);
}

Scenario scenario_from_text(const std::string& yaml_text, const std::string& source_name,
                            const std::vector<SetArg>& sets) {
  return parse_scenario(yaml_text, source_name, sets);
}

}  // namespace biped::app
