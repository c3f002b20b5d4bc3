// Tests of app/scenario: loading, --set overrides, validation messages, path resolution and the
// terrain height function.
#include "app/scenario.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "base/input_error.h"

namespace biped::app {
namespace {

namespace fs = std::filesystem;

const std::string kSource = BIPED_SOURCE_DIR;
const std::string kFixtures = kSource + "/tests/app/data/scenarios";

/// Tests resolve paths relative to the project root, as ctest runs them.
class ScenarioTest : public ::testing::Test {
 protected:
  void SetUp() override {
    old_cwd_ = fs::current_path();
    fs::current_path(kSource);
    tmp_ = fs::path(::testing::TempDir()) /
           ("scenario_test_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(tmp_);
    fs::create_directories(tmp_);
  }
  void TearDown() override {
    fs::current_path(old_cwd_);
    fs::remove_all(tmp_);
  }

  /// Writes `text` to TMP/name and returns the path.
  std::string write(const std::string& name, const std::string& text) {
    const fs::path p = tmp_ / name;
    fs::create_directories(p.parent_path());
    std::ofstream(p) << text;
    return p.string();
  }

  fs::path old_cwd_;
  fs::path tmp_;
};

/// Runs `fn`, expects an InputError whose message contains every one of `parts`; returns it.
std::string expect_input_error(const std::function<void()>& fn,
                               const std::vector<std::string>& parts) {
  try {
    fn();
  } catch (const InputError& e) {
    const std::string msg = e.what();
    for (const std::string& p : parts) {
      EXPECT_NE(msg.find(p), std::string::npos) << "message: " << msg << "\nmissing: " << p;
    }
    return msg;
  }
  ADD_FAILURE() << "no InputError thrown";
  return "";
}

std::string default_urdf() {
  return fs::absolute(fs::path(project_data_dir()) / "hrp2" / "hrp2.urdf").lexically_normal().string();
}

TEST_F(ScenarioTest, StandYaml) {
  const Scenario s = load_scenario("data/scenarios/stand.yaml");
  EXPECT_EQ(s.name, "stand");
  EXPECT_EQ(s.duration_s, 10.0);
  EXPECT_EQ(s.seed, 1u);
  EXPECT_EQ(s.robot.upper_body, UpperBody::kLocked);
  EXPECT_EQ(s.robot.urdf_path, default_urdf());
  EXPECT_TRUE(fs::path(s.robot.urdf_path).is_absolute());
  EXPECT_TRUE(s.terrain.tiles.empty());
  EXPECT_FALSE(s.walk.has_value());
  EXPECT_TRUE(s.params.empty());
  EXPECT_EQ(s.source_path, "data/scenarios/stand.yaml");
  std::ifstream in("data/scenarios/stand.yaml");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(s.yaml_text, text);
}

TEST_F(ScenarioTest, FlatYaml) {
  const Scenario s = load_scenario("data/scenarios/flat.yaml");
  EXPECT_EQ(s.name, "flat");
  ASSERT_TRUE(s.walk.has_value());
  const WalkConfig& w = *s.walk;
  EXPECT_EQ(w.steps, 10);
  EXPECT_EQ(w.step_lengths_m, (std::vector<double>{0.25, 0.25, 0.30}));
  EXPECT_EQ(w.step_width_m, 0.19);
  EXPECT_EQ(w.single_support_s, 0.7);
  EXPECT_EQ(w.double_support_s, 0.2);
  EXPECT_EQ(w.first_swing_foot, kRight);
  EXPECT_EQ(w.start_s, 1.0);
  EXPECT_TRUE(s.terrain.tiles.empty());
  // Long enough to finish the steps and settle for at least 2 s.
  EXPECT_GE(s.duration_s, w.start_s + w.steps * (w.single_support_s + w.double_support_s) + 2.0);
  // The last step length repeats; distance of the plan = 0.25 + 0.25 + 8 * 0.30.
  double total = 0.0;
  for (int i = 0; i < w.steps; ++i) total += w.step_length_m(i);
  EXPECT_NEAR(total, 2.9, 1e-12);
  EXPECT_EQ(w.step_length_m(0), 0.25);
  EXPECT_EQ(w.step_length_m(9), 0.30);
}

TEST_F(ScenarioTest, EveryKeyLoads) {
  const std::string path = kFixtures + "/tiles.yaml";
  const Scenario s = load_scenario(path);
  EXPECT_EQ(s.name, "tiles fixture");
  EXPECT_EQ(s.duration_s, 6.5);
  EXPECT_EQ(s.seed, 7u);
  EXPECT_EQ(s.robot.upper_body, UpperBody::kFull);
  EXPECT_EQ(s.robot.urdf_path, fs::path(kFixtures + "/model.urdf").lexically_normal().string());
  ASSERT_EQ(s.terrain.tiles.size(), 2u);
  EXPECT_EQ(s.terrain.tiles[0].center_xy_m, (std::array<double, 2>{0.55, -0.095}));
  EXPECT_EQ(s.terrain.tiles[0].size_m, 0.30);
  EXPECT_EQ(s.terrain.tiles[0].corner_heights_m, (std::array<double, 4>{0.02, 0.02, 0.02, 0.02}));
  EXPECT_EQ(s.terrain.tiles[1].corner_heights_m, (std::array<double, 4>{0.0, 0.05, 0.05, 0.0}));
  ASSERT_TRUE(s.walk);
  EXPECT_EQ(s.walk->start_s, 0.5);
  EXPECT_EQ(s.walk->steps, 4);
  EXPECT_EQ(s.walk->step_lengths_m, (std::vector<double>{0.1, 0.2}));
  EXPECT_EQ(s.walk->step_width_m, 0.2);
  EXPECT_EQ(s.walk->single_support_s, 0.8);
  EXPECT_EQ(s.walk->double_support_s, 0.1);
  EXPECT_EQ(s.walk->first_swing_foot, kLeft);
  // Scenario params, flat and nested, in document order, with their lines.
  ASSERT_EQ(s.params.size(), 3u);
  EXPECT_EQ(s.params[0], (ParamEntry{"sim.sensor_noise", "true", path + ":25 (scenario params)"}));
  EXPECT_EQ(s.params[1], (ParamEntry{"controller.stabilizer.zmp_gains", "[1, 2, 3]",
                                     path + ":27 (scenario params)"}));
  EXPECT_EQ(s.params[2], (ParamEntry{"label", "\"yes\"", path + ":28 (scenario params)"}));
}

TEST_F(ScenarioTest, ScenarioParamsOverrideAParamSet) {
  const std::string path = kFixtures + "/tiles.yaml";
  ParamSet p = parse_param_text(
      "sim: {sensor_noise: false}\ncontroller: {stabilizer: {zmp_gains: [0, 0, 0]}}\n"
      "label: \"no\"\n",
      "defaults.yaml");
  const Scenario s =
      load_scenario(path, {parse_set_argument("sim.sensor_noise=false"),
                           parse_set_argument("walk.steps=2")});
  ASSERT_EQ(s.params.size(), 4u);
  EXPECT_EQ(s.params[3].source, "--set");
  p.apply(s.params);
  // The --set came last and wins over the scenario's params.
  EXPECT_FALSE(p.get_bool("sim.sensor_noise"));
  EXPECT_EQ(p.source("sim.sensor_noise"), "--set");
  EXPECT_EQ(p.get_doubles<3>("controller.stabilizer.zmp_gains"), (std::array<double, 3>{1, 2, 3}));
  EXPECT_EQ(p.source("controller.stabilizer.zmp_gains"), path + ":27 (scenario params)");
  EXPECT_EQ(p.get_string("label"), "yes");
  EXPECT_EQ(s.walk->steps, 2);

  // An unknown key in a scenario's params names the scenario file and line.
  const std::string bad = write("bad_params.yaml", "duration_s: 1\nparams:\n  sim.sensor_nosie: true\n");
  const Scenario sb = load_scenario(bad);
  expect_input_error([&] { p.apply(sb.params); },
                     {bad + ":3 (scenario params)", "sim.sensor_nosie", "sim.sensor_noise"});
}

TEST_F(ScenarioTest, SetOverridesScenarioKeys) {
  const std::string path = kFixtures + "/tiles.yaml";
  const Scenario s = load_scenario(
      path, {parse_set_argument("walk.steps=6"), parse_set_argument("duration_s=3"),
             parse_set_argument("robot.upper_body=locked"),
             parse_set_argument("terrain.tiles.1.size_m=0.4"),
             parse_set_argument("walk.step_lengths_m=[0.3]"),
             parse_set_argument("name=other name"), parse_set_argument("seed=9"),
             parse_set_argument("controller.x=1"), parse_set_argument("params.sim.y=2")});
  EXPECT_EQ(s.walk->steps, 6);
  EXPECT_EQ(s.duration_s, 3.0);
  EXPECT_EQ(s.robot.upper_body, UpperBody::kLocked);
  EXPECT_EQ(s.terrain.tiles[1].size_m, 0.4);
  EXPECT_EQ(s.terrain.tiles[0].size_m, 0.30);
  EXPECT_EQ(s.walk->step_lengths_m, (std::vector<double>{0.3}));
  EXPECT_EQ(s.name, "other name");
  EXPECT_EQ(s.seed, 9u);
  EXPECT_EQ(s.scenario_sets.size(), 7u);
  // Non-scenario keys become parameter overrides after the scenario's params, in order.
  ASSERT_EQ(s.params.size(), 5u);
  EXPECT_EQ(s.params[3], (ParamEntry{"controller.x", "1", "--set"}));
  EXPECT_EQ(s.params[4], (ParamEntry{"sim.y", "2", "--set"}));
  // The file's text is kept as it was; the effective YAML has the overrides.
  EXPECT_NE(s.yaml_text.find("steps: 4"), std::string::npos);
  const Scenario again = scenario_from_text(s.effective_yaml, path);
  EXPECT_EQ(again.walk->steps, 6);
  EXPECT_EQ(again.duration_s, 3.0);
  EXPECT_EQ(again.terrain, s.terrain);
  EXPECT_EQ(again.robot, s.robot);
  EXPECT_EQ(again.name, s.name);
}

TEST_F(ScenarioTest, SetCreatesAWalkSection) {
  const Scenario s = load_scenario("data/scenarios/stand.yaml", {parse_set_argument("walk.steps=4")});
  ASSERT_TRUE(s.walk.has_value());
  EXPECT_EQ(s.walk->steps, 4);
  const WalkConfig defaults;
  EXPECT_EQ(s.walk->step_lengths_m, defaults.step_lengths_m);
  EXPECT_EQ(s.walk->single_support_s, defaults.single_support_s);
  // And a terrain tile from the command line.
  const Scenario t = load_scenario(
      "data/scenarios/stand.yaml",
      {parse_set_argument(
          "terrain.tiles=[{center_xy_m: [0.5, 0], size_m: 0.3, corner_heights_m: [0, 0, 0.01, 0.01]}]")});
  ASSERT_EQ(t.terrain.tiles.size(), 1u);
  EXPECT_EQ(t.terrain.tiles[0].corner_heights_m[2], 0.01);
}

TEST_F(ScenarioTest, EffectiveYamlRebuildsTheScenario) {
  const std::string path = kFixtures + "/tiles.yaml";
  const Scenario s = load_scenario(path);
  const Scenario r = scenario_from_text(s.effective_yaml, path);
  EXPECT_EQ(r.name, s.name);
  EXPECT_EQ(r.duration_s, s.duration_s);
  EXPECT_EQ(r.seed, s.seed);
  EXPECT_EQ(r.robot, s.robot);
  EXPECT_EQ(r.terrain, s.terrain);
  EXPECT_EQ(r.walk, s.walk);
  ASSERT_EQ(r.params.size(), s.params.size());
  for (std::size_t i = 0; i < s.params.size(); ++i) {
    EXPECT_EQ(r.params[i].key, s.params[i].key);
    EXPECT_EQ(r.params[i].value_text, s.params[i].value_text);  // quoted "yes" stays a string
  }
  // From the original text too (a log's metadata), with the same sets.
  const std::vector<SetArg> sets = {parse_set_argument("walk.steps=1")};
  const Scenario a = load_scenario(path, sets);
  const Scenario b = scenario_from_text(a.yaml_text, path, a.scenario_sets);
  EXPECT_EQ(b.walk, a.walk);
  EXPECT_EQ(b.effective_yaml, a.effective_yaml);
}

TEST_F(ScenarioTest, NameDefaultsToTheFileStem) {
  const std::string path = write("my_walk.yaml", "duration_s: 2\n");
  EXPECT_EQ(load_scenario(path).name, "my_walk");
}

struct BadCase {
  std::string what;
  std::string yaml;
  std::vector<std::string> parts;  ///< besides the file name
};

TEST_F(ScenarioTest, BadInputNamesFileKeyAndValue) {
  const std::string tile = "terrain:\n  tiles:\n    - center_xy_m: [0.5, 0]\n";
  const std::vector<BadCase> cases = {
      {"negative duration", "duration_s: -1\n", {":1", "duration_s = -1", "(0, 3600]"}},
      {"zero duration", "duration_s: 0\n", {"duration_s = 0", "(0, 3600]"}},
      {"text duration", "duration_s: abc\n", {"duration_s = abc", "a finite number"}},
      {"missing duration", "seed: 1\n", {"duration_s", "missing"}},
      {"typo", "duraton_s: 14.0\n", {":1", "duraton_s", "14.0", "did you mean 'duration_s'"}},
      {"parameter at the top", "duration_s: 1\nsim:\n  sensor_noise: true\n",
       {":2", "'sim'", "{sensor_noise: true}", "params:"}},
      {"nested typo", "duration_s: 1\nwalk:\n  stepz: 4\n",
       {":3", "walk.stepz", "4", "did you mean 'walk.steps'"}},
      {"duplicate", "duration_s: 1\nduration_s: 2\n", {":2", "duration_s", "twice"}},
      {"tile size zero", "duration_s: 1\n" + tile + "      size_m: 0\n      corner_heights_m: [0, 0, 0, 0]\n",
       {":5", "terrain.tiles[0].size_m = 0", "(0, 100]"}},
      {"tile size negative", "duration_s: 1\n" + tile + "      size_m: -0.3\n      corner_heights_m: [0, 0, 0, 0]\n",
       {"terrain.tiles[0].size_m = -0.3"}},
      {"three corners", "duration_s: 1\n" + tile + "      size_m: 0.3\n      corner_heights_m: [0, 0, 0]\n",
       {":6", "terrain.tiles[0].corner_heights_m = [0, 0, 0]", "exactly 4"}},
      {"five corners", "duration_s: 1\n" + tile + "      size_m: 0.3\n      corner_heights_m: [0, 0, 0, 0, 0]\n",
       {"corner_heights_m = [0, 0, 0, 0, 0]", "exactly 4"}},
      {"negative corner", "duration_s: 1\n" + tile + "      size_m: 0.3\n      corner_heights_m: [0, 0, -0.01, 0]\n",
       {":6", "terrain.tiles[0].corner_heights_m[2] = -0.01", "[0, 10]"}},
      {"tile without size", "duration_s: 1\n" + tile + "      corner_heights_m: [0, 0, 0, 0]\n",
       {"terrain.tiles[0].size_m", "missing"}},
      {"tile typo", "duration_s: 1\n" + tile + "      size: 0.3\n",
       {"terrain.tiles[0].size", "0.3", "did you mean"}},
      {"tiles not a list", "duration_s: 1\nterrain:\n  tiles: 3\n", {"terrain.tiles = 3", "a list"}},
      {"robot not a map", "duration_s: 1\nrobot: 5\n", {":2", "robot = 5", "mapping"}},
      {"upper body", "duration_s: 1\nrobot:\n  upper_body: half\n",
       {":3", "robot.upper_body = half", "locked | full"}},
      {"negative steps", "duration_s: 1\nwalk:\n  steps: -1\n", {":3", "walk.steps = -1", "[0, 10000]"}},
      {"fractional steps", "duration_s: 1\nwalk:\n  steps: 2.5\n", {"walk.steps = 2.5", "integer"}},
      {"zero width", "duration_s: 1\nwalk:\n  step_width_m: 0\n", {"walk.step_width_m = 0", "(0, 1]"}},
      {"zero single support", "duration_s: 1\nwalk:\n  single_support_s: 0.0\n",
       {"walk.single_support_s = 0.0", "(0, 10]"}},
      {"negative double support", "duration_s: 1\nwalk:\n  double_support_s: -0.1\n",
       {"walk.double_support_s = -0.1", "[0, 10]"}},
      {"empty lengths", "duration_s: 1\nwalk:\n  step_lengths_m: []\n", {"walk.step_lengths_m = []", "non-empty"}},
      {"bad length", "duration_s: 1\nwalk:\n  step_lengths_m: [0.2, x]\n",
       {"walk.step_lengths_m[1] = x", "a finite number"}},
      {"huge length", "duration_s: 1\nwalk:\n  step_lengths_m: [0.2, 25]\n",
       {"walk.step_lengths_m[1] = 25", "[-1, 1]"}},
      {"swing foot", "duration_s: 1\nwalk:\n  first_swing_foot: middle\n",
       {"walk.first_swing_foot = middle", "right | left"}},
      {"negative seed", "duration_s: 1\nseed: -3\n", {"seed = -3", "[0, 4294967295]"}},
      {"missing urdf", "duration_s: 1\nrobot:\n  urdf: no/such/model.urdf\n",
       {":3", "robot.urdf = no/such/model.urdf", "not found", "data/no/such/model.urdf"}},
      {"unparsable", "duration_s: 1\nwalk: [1, 2\nseed: 3\n", {"invalid YAML", ":"}},
      {"not a mapping", "- 1\n- 2\n", {":1", "mapping"}},
      {"empty", "# nothing\n", {"empty"}},
      {"params not a map", "duration_s: 1\nparams: [1]\n", {"params = [1]", "mapping"}},
      {"param nested list", "duration_s: 1\nparams:\n  a: [[1]]\n", {":3", "a[0]"}},
  };
  for (const BadCase& c : cases) {
    SCOPED_TRACE(c.what);
    const std::string path = write("bad.yaml", c.yaml);
    std::vector<std::string> parts = c.parts;
    parts.push_back(path);
    const std::string msg = expect_input_error([&] { load_scenario(path); }, parts);
    EXPECT_EQ(msg.find(path), 0u) << msg;  // the file comes first
    // The same text without a file: the source name is in the message.
    parts.back() = "log-metadata";
    expect_input_error([&] { scenario_from_text(c.yaml, "log-metadata"); }, parts);
  }
}

TEST_F(ScenarioTest, BadSetNamesSetKeyAndValue) {
  const std::string path = kFixtures + "/tiles.yaml";
  const auto load_with = [&](const std::string& arg) {
    return [&, arg] { load_scenario(path, {parse_set_argument(arg)}); };
  };
  expect_input_error(load_with("duration_s=-2"), {"--set", path, "duration_s = -2", "(0, 3600]"});
  expect_input_error(load_with("walk.steps=-1"), {"--set", path, "walk.steps = -1"});
  expect_input_error(load_with("walk.stepz=3"), {"--set", path, "walk.stepz", "did you mean 'walk.steps'"});
  expect_input_error(load_with("terrain.tiles.5.size_m=1"),
                     {"--set", "terrain.tiles.5.size_m = 1", "list of 2 items"});
  expect_input_error(load_with("terrain.tiles.0.size_m=0"),
                     {"--set", path, "terrain.tiles[0].size_m = 0"});
  expect_input_error(load_with("terrain.tiles.0.corner_heights_m=[0, 0]"),
                     {"--set", "terrain.tiles[0].corner_heights_m = [0, 0]", "exactly 4"});
  expect_input_error(load_with("duration_s.x=2"), {"--set", "duration_s.x = 2", "not a section"});
  expect_input_error(load_with("walk.steps=[1"), {"--set", "walk.steps = [1", "YAML"});
  expect_input_error(load_with("params=1"), {"--set", "params"});
  expect_input_error([&] { load_scenario(kFixtures + "/no_such.yaml"); },
                     {kFixtures + "/no_such.yaml", "not found"});
}

TEST_F(ScenarioTest, ValidateChecksScenariosBuiltInCode) {
  Scenario s;
  s.name = "code";
  s.duration_s = 5.0;
  EXPECT_NO_THROW(s.validate());
  s.terrain.tiles.push_back({{0.5, 0.0}, -0.2, {0, 0, 0, 0}});
  expect_input_error([&] { s.validate(); }, {"scenario 'code'", "terrain.tiles[0].size_m = -0.2"});
  s.terrain.tiles[0].size_m = 0.2;
  s.walk = WalkConfig{};
  s.walk->steps = -2;
  s.source_path = "made.yaml";
  expect_input_error([&] { s.validate(); }, {"made.yaml", "walk.steps = -2"});
  s.walk->steps = 2;
  EXPECT_NO_THROW(s.validate());
}

TEST_F(ScenarioTest, PathResolutionOrder) {
  const std::string base = (tmp_ / "scn").string();
  fs::create_directories(base);
  // 1. Only in the project data folder ("scenarios/flat.yaml" exists under data/).
  EXPECT_EQ(resolve_path("scenarios/flat.yaml", base),
            fs::absolute(fs::path(project_data_dir()) / "scenarios/flat.yaml").lexically_normal().string());
  // 2. In the current directory (the project root) and the data folder: the current directory.
  EXPECT_EQ(resolve_path("data/scenarios/flat.yaml", base), kSource + "/data/scenarios/flat.yaml");
  // 3. Also next to the scenario: the scenario's folder wins.
  write("scn/data/scenarios/flat.yaml", "x");
  EXPECT_EQ(resolve_path("data/scenarios/flat.yaml", base), base + "/data/scenarios/flat.yaml");
  // 4. Nowhere.
  EXPECT_FALSE(resolve_path("data/nothing.urdf", base).has_value());
  const std::vector<std::string> c = path_candidates("x/y.urdf", base);
  ASSERT_EQ(c.size(), 3u);
  EXPECT_EQ(c[0], base + "/x/y.urdf");
  EXPECT_EQ(c[1], kSource + "/x/y.urdf");
  EXPECT_EQ(c[2], fs::absolute(fs::path(project_data_dir()) / "x/y.urdf").lexically_normal().string());
  // An absolute path is used as is.
  EXPECT_EQ(path_candidates("/abs/m.urdf", base), std::vector<std::string>{"/abs/m.urdf"});

  // Through a scenario: the URDF next to the scenario file beats the one in the current folder.
  write("scn/robot.urdf", "<robot/>");
  write("robot.urdf", "<robot/>");
  const std::string scn = write("scn/s.yaml", "duration_s: 1\nrobot: {urdf: robot.urdf}\n");
  fs::current_path(tmp_);
  EXPECT_EQ(load_scenario(scn).robot.urdf_path, base + "/robot.urdf");
  fs::remove(tmp_ / "scn/robot.urdf");
  EXPECT_EQ(load_scenario(scn).robot.urdf_path, (tmp_ / "robot.urdf").string());
}

TEST(Terrain, FlatGroundAndFlatTile) {
  Terrain t;
  EXPECT_EQ(terrain_height_at(t, 0.3, -2.0), 0.0);
  t.tiles.push_back({{0.55, -0.095}, 0.30, {0.02, 0.02, 0.02, 0.02}});
  EXPECT_DOUBLE_EQ(terrain_height_at(t, 0.55, -0.095), 0.02);
  EXPECT_DOUBLE_EQ(terrain_height_at(t, 0.41, -0.23), 0.02);  // near a corner, inside
  EXPECT_DOUBLE_EQ(terrain_height_at(t, 0.70, 0.055), 0.02);  // on the edge, included
  EXPECT_EQ(terrain_height_at(t, 0.7001, -0.095), 0.0);       // just outside in x
  EXPECT_EQ(terrain_height_at(t, 0.55, 0.0551), 0.0);         // just outside in y
}

TEST(Terrain, StepsTakeTheHighestTile) {
  Terrain t;
  t.tiles.push_back({{0.0, 0.0}, 1.0, {0.01, 0.01, 0.01, 0.01}});
  t.tiles.push_back({{1.0, 0.0}, 1.0, {0.03, 0.03, 0.03, 0.03}});
  t.tiles.push_back({{0.25, 0.0}, 0.5, {0.02, 0.02, 0.02, 0.02}});  // overlaps the first
  EXPECT_DOUBLE_EQ(terrain_height_at(t, -0.2, 0.0), 0.01);
  EXPECT_DOUBLE_EQ(terrain_height_at(t, 0.2, 0.0), 0.02);
  EXPECT_DOUBLE_EQ(terrain_height_at(t, 0.5, 0.0), 0.03);  // shared edge: the higher one
  EXPECT_DOUBLE_EQ(terrain_height_at(t, 1.2, 0.3), 0.03);
  EXPECT_EQ(terrain_height_at(t, 1.6, 0.0), 0.0);
}

/// Height of the plane through three points at (x, y), from their normal (independent of the
/// interpolation used by terrain_height_at).
double plane_height(const std::array<double, 3>& a, const std::array<double, 3>& b,
                    const std::array<double, 3>& c, double x, double y) {
  const double ux = b[0] - a[0], uy = b[1] - a[1], uz = b[2] - a[2];
  const double vx = c[0] - a[0], vy = c[1] - a[1], vz = c[2] - a[2];
  const double nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
  return a[2] - (nx * (x - a[0]) + ny * (y - a[1])) / nz;
}

TEST(Terrain, SlopedTileFollowsBothTriangles) {
  // A twisted top, so the two triangles differ: only (+x,-y) is raised.
  const TerrainTile tile{{1.0, 0.5}, 0.4, {0.0, 0.04, 0.0, 0.0}};
  const Terrain t{{tile}};
  // Corners (-,-), (+,-), (+,+), (-,+) in world coordinates.
  const std::array<double, 3> c0{0.8, 0.3, 0.0}, c1{1.2, 0.3, 0.04}, c2{1.2, 0.7, 0.0},
      c3{0.8, 0.7, 0.0};
  // Triangle (-,-) (+,-) (+,+), below the diagonal: at 3/4 along x and 1/4 along y, 0.02.
  EXPECT_NEAR(terrain_height_at(t, 1.1, 0.4), 0.02, 1e-15);
  // Triangle (-,-) (+,+) (-,+): flat at 0.
  EXPECT_NEAR(terrain_height_at(t, 0.9, 0.6), 0.0, 1e-15);
  // The corners.
  EXPECT_NEAR(terrain_height_at(t, 1.2, 0.3), 0.04, 1e-15);
  EXPECT_NEAR(terrain_height_at(t, 1.2, 0.7), 0.0, 1e-15);
  // Random points against the plane through each triangle's corners.
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const TerrainTile slope{{-0.5, 0.2}, 0.3, {0.01, 0.02, 0.06, 0.03}};
  const Terrain ts{{slope}};
  const std::array<double, 3> s0{-0.65, 0.05, 0.01}, s1{-0.35, 0.05, 0.02}, s2{-0.35, 0.35, 0.06},
      s3{-0.65, 0.35, 0.03};
  for (int i = 0; i < 500; ++i) {
    const double a = u(rng), b = u(rng);
    const double x = -0.65 + 0.3 * a, y = 0.05 + 0.3 * b;
    const double expected = a >= b ? plane_height(s0, s1, s2, x, y) : plane_height(s0, s2, s3, x, y);
    EXPECT_NEAR(terrain_height_at(ts, x, y), expected, 1e-14) << x << " " << y;
    const double x2 = 0.8 + 0.4 * a, y2 = 0.3 + 0.4 * b;
    const double e2 = a >= b ? plane_height(c0, c1, c2, x2, y2) : plane_height(c0, c2, c3, x2, y2);
    EXPECT_NEAR(terrain_height_at(t, x2, y2), e2, 1e-14);
  }
  // Continuous across the diagonal.
  for (double f = 0.05; f < 1.0; f += 0.1) {
    const double x = -0.65 + 0.3 * f, y = 0.05 + 0.3 * f;
    EXPECT_NEAR(terrain_height_at(ts, x + 1e-9, y), terrain_height_at(ts, x, y + 1e-9), 1e-9);
  }
}

}  // namespace
}  // namespace biped::app
