// Suites: expansion into cases with stable ids, the complete scenario of a case, the phase map's
// block placement, and bad input named by file, line, key and value.
#include "sweep/suite.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "app/params.h"
#include "app/scenario.h"
#include "base/input_error.h"

namespace biped::sweep {
namespace {

namespace fs = std::filesystem;

std::string write_suite(const std::string& name, const std::string& text) {
  const std::string dir = ::testing::TempDir() + "sweep_suite_test";
  fs::create_directories(dir);
  const std::string path = dir + "/" + name + ".yaml";
  std::ofstream(path) << text;
  return path;
}

const std::string kScenario = std::string(BIPED_SOURCE_DIR) + "/data/scenarios/paper_2cm.yaml";

std::string suite_text() {
  return "name: t\n"
         "seeds:\n  tuning: [3, 4]\n  fresh: [11, 12]\n"
         "variants:\n  - name: method\n  - name: no_gains\n    set: {controller.reactive.phase_gains: false}\n"
         "cases:\n"
         "  - generator: scenarios\n    name: paper\n    files: [" + kScenario + "]\n    noise_seeds: fresh\n"
         "  - generator: random_tiles\n    name: fields\n    seeds: tuning\n    layout: height_map\n"
         "  - generator: phase_map\n    foot: both\n    heights_m: [0.02, 0.03]\n    phases: [0.2, 0.5]\n    noise_seeds: [7, 7]\n";
}

// The error message of loading a suite with this text.
std::string error_of(const std::string& text) {
  try {
    (void)load_suite(write_suite("bad", text));
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Suite, ExpandsEveryGeneratorTimesEveryVariantWithStableIds) {
  const Suite s = load_suite(write_suite("t", suite_text()));
  // 2 noise seeds + 2 fields + 2 feet x 2 heights x 2 phases x (clean + 1 noise) = 20, x 2 variants.
  ASSERT_EQ(s.cases.size(), 40u);
  EXPECT_EQ(s.cases[0].id, "paper/paper_2cm/noise11/method");
  EXPECT_EQ(s.cases[1].id, "paper/paper_2cm/noise11/no_gains");
  EXPECT_EQ(s.cases[1].group, "paper/paper_2cm/noise11");
  EXPECT_EQ(s.cases[0].seed_set, "fresh");
  EXPECT_EQ(s.cases[4].id, "fields/3/method");
  EXPECT_EQ(s.cases[4].seed_set, "tuning");
  EXPECT_EQ(s.cases[8].id, "phase_map/right/h0.02/p0.2/clean/method");
  EXPECT_EQ(s.cases[10].id, "phase_map/right/h0.02/p0.2/noise7/method");
  EXPECT_TRUE(s.cases[10].phase_map.noise);
  EXPECT_EQ(s.cases.back().id, "phase_map/left/h0.03/p0.5/noise7/no_gains");
  for (std::size_t i = 0; i < s.cases.size(); ++i) EXPECT_EQ(s.cases[i].index, i);
  // Loading again gives the same cases, and the fingerprint changes with any override.
  const Suite again = load_suite(write_suite("t", suite_text()));
  EXPECT_EQ(again.fingerprint, s.fingerprint);
  const Suite other = load_suite(write_suite("t", suite_text()), {app::parse_set_argument("controller.stabilizer.damping_nms_rad=900")});
  EXPECT_NE(other.fingerprint, s.fingerprint);
  EXPECT_EQ(find_case(s, "fields/4/no_gains").index, 7u);
}

TEST(Suite, ACaseIsACompleteScenarioWithEveryOverride) {
  const Suite s = load_suite(write_suite("t", suite_text()));
  const Case& c = find_case(s, "paper/paper_2cm/noise12/no_gains");
  const app::Scenario sc = app::scenario_from_text(c.scenario_yaml, "case");
  EXPECT_EQ(sc.name, c.id);
  EXPECT_EQ(sc.seed, 12u);
  const app::ParamSet p = app::load_params_for(sc);
  EXPECT_EQ(p.value_text("sim.sensor_noise"), "true");
  EXPECT_EQ(p.value_text("controller.reactive.phase_gains"), "false");
  // The same terrain and walk as the file.
  const app::Scenario file = app::load_scenario(kScenario);
  EXPECT_EQ(sc.terrain, file.terrain);
  EXPECT_EQ(sc.walk, file.walk);
  EXPECT_EQ(sc.duration_s, file.duration_s);
  // A scenario key in a variant changes the scenario itself.
  const Suite v = load_suite(write_suite("v", "cases:\n  - generator: scenarios\n    files: [" + kScenario +
                                                   "]\nvariants:\n  - name: short\n    set: {walk.steps: 3, duration_s: 5}\n"));
  const app::Scenario short_sc = app::scenario_from_text(v.cases[0].scenario_yaml, "case");
  EXPECT_EQ(short_sc.walk->steps, 3);
  EXPECT_EQ(short_sc.duration_s, 5.0);
  EXPECT_EQ(v.cases[0].id, "scenarios/paper_2cm/short");
}

// A command that walks a suite its own way chooses the variants from the suite's: every case is
// walked with each chosen variant, whose keys are checked as the suite's own are.
TEST(Suite, AVariantChoiceReplacesTheVariantsAndIsChecked) {
  const std::string file = write_suite("c", "cases:\n  - generator: scenarios\n    files: [" + kScenario +
                                                "]\nvariants:\n  - name: short\n    set: {walk.steps: 3}\n  - name: other\n");
  const Suite s = load_suite(file, {}, [](const std::vector<Variant>& vs) {
    EXPECT_EQ(vs.size(), 2u);
    Variant tuned{"tuned", vs.front().sets};
    tuned.sets.push_back(app::parse_set_argument("duration_s=5"));
    return std::vector<Variant>{vs.front(), tuned};
  });
  ASSERT_EQ(s.cases.size(), 2u);
  EXPECT_EQ(s.cases[0].id, "scenarios/paper_2cm/short");
  EXPECT_EQ(s.cases[1].id, "scenarios/paper_2cm/tuned");
  const app::Scenario tuned = app::scenario_from_text(s.cases[1].scenario_yaml, "case");
  EXPECT_EQ(tuned.walk->steps, 3);
  EXPECT_EQ(tuned.duration_s, 5.0);
  EXPECT_THROW(load_suite(file, {},
                          [](const std::vector<Variant>&) {
                            return std::vector<Variant>{{"bad", {app::parse_set_argument("controller.no_such_key=1")}}};
                          }),
               InputError);
}

TEST(Suite, PhaseMapBlocksMoveForwardWithThePhaseAndCoverOnlyTheSwingFootsLane) {
  const Suite s = load_suite(write_suite("p", "cases:\n  - generator: phase_map\n    foot: both\n    heights_m: [0.02]\n"
                                             "    phases: [0.1, 0.3, 0.5, 0.7, 0.9]\n"));
  ASSERT_EQ(s.cases.size(), 10u);
  for (int foot = 0; foot < 2; ++foot) {
    double last_x = -1.0, last_z = -1.0;
    for (int k = 0; k < 5; ++k) {
      const Case& c = s.cases[static_cast<std::size_t>(5 * foot + k)];
      EXPECT_EQ(c.phase_map.foot, foot);
      const app::Scenario sc = app::scenario_from_text(c.scenario_yaml, "case");
      ASSERT_EQ(sc.terrain.tiles.size(), 1u);
      const TerrainTile& b = sc.terrain.tiles[0];
      EXPECT_EQ(b.corner_heights_m[0], 0.02);
      const double rear = b.center_xy_m[0] - 0.5 * b.size_m;
      EXPECT_GT(rear, last_x);  // later phases meet the block further forward
      last_x = rear;
      // The block's inner edge stays 5 mm from the walking line: the stance foot's lane is flat.
      const double inner = std::fabs(b.center_xy_m[1]) - 0.5 * b.size_m;
      EXPECT_NEAR(inner, 0.005, 1e-9);
      EXPECT_EQ(b.center_xy_m[1] < 0, foot == 0);
      if (k < 2) {
        EXPECT_GT(c.phase_map.sole_height_m, last_z);  // the sole rises early in the swing
      }
      last_z = c.phase_map.sole_height_m;
    }
    // Early in single support the toe is still near where it started: the right foot's second
    // swing starts from its first footprint (x about 0.25 m), its toe about 0.11 m in front.
    const app::Scenario first = app::scenario_from_text(s.cases[static_cast<std::size_t>(5 * foot)].scenario_yaml, "c");
    const double rear0 = first.terrain.tiles[0].center_xy_m[0] - 0.125;
    EXPECT_NEAR(rear0, foot == 0 ? 0.37 : 0.62, 0.04);
  }
}

TEST(Suite, TileAndSlopeGenerators) {
  const Suite s = load_suite(write_suite("ts", "cases:\n  - generator: tile\n    name: fold\n    shapes: [valley, ridge]\n"
                                              "    rises_m: [0.01]\n    positions: {left: [0.525, 0.105], right: [0.775, -0.105]}\n"
                                              "    duration_s: 9\n  - generator: slope\n    kinds: [hill]\n    rises_m: [0.005]\n"));
  ASSERT_EQ(s.cases.size(), 5u);
  EXPECT_EQ(s.cases[0].id, "fold/valley/r0.01/left/default");
  EXPECT_EQ(s.cases[3].id, "fold/ridge/r0.01/right/default");
  EXPECT_EQ(s.cases[4].id, "slope/hill/r0.005/default");
  const app::Scenario fold = app::scenario_from_text(s.cases[3].scenario_yaml, "case");
  ASSERT_EQ(fold.terrain.tiles.size(), 1u);
  EXPECT_EQ(fold.terrain.tiles[0].center_xy_m, (std::array<double, 2>{0.775, -0.105}));
  EXPECT_EQ(fold.terrain.tiles[0].size_m, 0.26);
  EXPECT_EQ(fold.duration_s, 9.0);
  EXPECT_EQ(fold.walk->steps, 5);
  EXPECT_EQ(app::scenario_from_text(s.cases[4].scenario_yaml, "case").terrain.tiles.size(), 24u);
  EXPECT_NE(error_of("cases:\n  - generator: tile\n    shapes: [bowl]\n    rises_m: [0.01]\n    positions: {a: [0, 0]}\n")
                .find(":3: cases[0].shapes[0] = bowl: expected one of rising_forward"),
            std::string::npos);
}

TEST(Suite, BadInputNamesFileLineKeyAndValue) {
  const std::string gen = error_of("cases:\n  - generator: random_tile\n    seeds: [1, 2]\n");
  EXPECT_NE(gen.find("bad.yaml:2: cases[0].generator = random_tile: expected one of scenarios, random_tiles, phase_map, tile, slope (did you mean 'random_tiles'?)"), std::string::npos) << gen;
  const std::string range = error_of("cases:\n  - generator: random_tiles\n    seeds: [5, 2]\n");
  EXPECT_NE(range.find(":3: cases[0].seeds = [5, 2]: expected a seed range [first, last] with first <= last"), std::string::npos) << range;
  const std::string named = error_of("seeds:\n  tuning: [1, 2]\ncases:\n  - generator: random_tiles\n    seeds: fresh\n");
  EXPECT_NE(named.find("cases[0].seeds = fresh: expected a seed range [first, last] or one of the suite's named ranges (tuning)"), std::string::npos) << named;
  const std::string neg = error_of("cases:\n  - generator: random_tiles\n    seeds: [-1, 2]\n");
  EXPECT_NE(neg.find("cases[0].seeds[0] = -1: expected an integer in [0, 4294967295]"), std::string::npos) << neg;
  const std::string key = error_of("variants:\n  - name: x\n    set: {controller.reactive.phase_gain: false}\n"
                                   "cases:\n  - generator: random_tiles\n    seeds: [1, 1]\n");
  EXPECT_NE(key.find("bad.yaml:3 (variant x)"), std::string::npos) << key;
  EXPECT_NE(key.find("controller.reactive.phase_gain"), std::string::npos) << key;
  const std::string type = error_of("variants:\n  - name: x\n    set: {controller.reactive.phase_gains: 3}\n"
                                    "cases:\n  - generator: random_tiles\n    seeds: [1, 1]\n");
  EXPECT_NE(type.find("(variant x)"), std::string::npos) << type;
  const std::string unknown = error_of("cases:\n  - generator: random_tiles\n    seeds: [1, 1]\n    stesp: 3\n");
  EXPECT_NE(unknown.find(":4: cases[0].stesp: unknown key (did you mean 'steps'?)"), std::string::npos) << unknown;
  const std::string top = error_of("case:\n  - generator: random_tiles\n");
  EXPECT_NE(top.find("case: unknown key (did you mean 'cases'?)"), std::string::npos) << top;
  const std::string file = error_of("cases:\n  - generator: scenarios\n    files: [nope.yaml]\n");
  EXPECT_NE(file.find(":3: cases[0].files[0] = nope.yaml: expected an existing scenario file"), std::string::npos) << file;
  const std::string dup = error_of("variants:\n  - name: a\n  - name: a\ncases:\n  - generator: random_tiles\n    seeds: [1, 1]\n");
  EXPECT_NE(dup.find(":3: variants[1].name = a: expected a name no other variant has"), std::string::npos) << dup;
  const std::string swing = error_of("cases:\n  - generator: phase_map\n    swing: 9\n    heights_m: [0.02]\n    phases: [0.5]\n");
  EXPECT_NE(swing.find("expected a swing the walk has"), std::string::npos) << swing;
  const std::string phase = error_of("cases:\n  - generator: phase_map\n    heights_m: [0.02]\n    phases: [1.5]\n");
  EXPECT_NE(phase.find(":4: cases[0].phases[0] = 1.5: expected fractions of single support in [0.01, 0.99]"), std::string::npos) << phase;
  EXPECT_NE(error_of("cases: []\n").find("cases = []: expected a non-empty list"), std::string::npos);
  EXPECT_NE(error_of("name: x\n").find("cases: missing"), std::string::npos);
  EXPECT_NE(error_of("cases: [\n").find("invalid YAML"), std::string::npos);
  try {
    (void)load_suite("/nonexistent/suite.yaml");
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/suite.yaml: no such suite file"), std::string::npos);
  }
  const Suite s = load_suite(write_suite("t", suite_text()));
  try {
    (void)find_case(s, "fields/3/methd");
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("did you mean 'fields/3/method'"), std::string::npos) << e.what();
  }
}

TEST(Suite, TheSuitesOfTheRepositoryLoad) {
  for (const auto& e : fs::directory_iterator(std::string(BIPED_SOURCE_DIR) + "/data/suites")) {
    SCOPED_TRACE(e.path().string());
    const Suite s = load_suite(e.path().string());
    EXPECT_FALSE(s.cases.empty());
  }
}

}  // namespace
}  // namespace biped::sweep
