// Tests of app/config: parameter files, overrides, typed getters, round trips through entries.
#include "app/config.h"

#include <gtest/gtest.h>

#include <cstring>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "base/input_error.h"

namespace biped::app {
namespace {

const std::string kFixtures = std::string(BIPED_SOURCE_DIR) + "/tests/app/data";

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

ParamSet sample() {
  return parse_param_text(
      "controller:\n"
      "  stabilizer:\n"
      "    k: 5\n"
      "    damping_nms_rad: -3\n"
      "    zmp_gains: [-1.41, -0.40, -0.18]\n"
      "    enabled: true\n"
      "    mode: online\n"
      "    label: \"true\"\n",
      "controller.yaml");
}

TEST(ParseParamText, FlattensNestedMappingsWithLineSources) {
  const ParamSet p = sample();
  EXPECT_EQ(p.size(), 6u);
  EXPECT_EQ(p.value_text("controller.stabilizer.k"), "5");
  EXPECT_EQ(p.source("controller.stabilizer.k"), "controller.yaml:3");
  EXPECT_EQ(p.value_text("controller.stabilizer.zmp_gains"), "[-1.41, -0.40, -0.18]");
  EXPECT_EQ(p.source("controller.stabilizer.zmp_gains"), "controller.yaml:5");
  EXPECT_EQ(p.kind("controller.stabilizer.zmp_gains"), ParamKind::kList);
  EXPECT_EQ(p.kind("controller.stabilizer.enabled"), ParamKind::kBool);
  EXPECT_EQ(p.kind("controller.stabilizer.mode"), ParamKind::kString);
  // A quoted "true" is a string, and keeps its quotes in the canonical text.
  EXPECT_EQ(p.kind("controller.stabilizer.label"), ParamKind::kString);
  EXPECT_EQ(p.value_text("controller.stabilizer.label"), "\"true\"");
  EXPECT_EQ(p.get_string("controller.stabilizer.label"), "true");
}

TEST(ParseParamText, RejectsDuplicatesAndBadShapes) {
  expect_input_error([] { parse_param_text("a:\n  b: 1\na.b: 2\n", "f.yaml"); },
                     {"f.yaml:3", "a.b", "f.yaml:2"});
  expect_input_error([] { parse_param_text("a: 1\na: 2\n", "f.yaml"); }, {"f.yaml:2", "'a'"});
  expect_input_error([] { parse_param_text("a:\n", "f.yaml"); }, {"f.yaml:1", "a", "missing"});
  expect_input_error([] { parse_param_text("a: [1, [2, 3]]\n", "f.yaml"); }, {"f.yaml:1", "a[1]"});
  expect_input_error([] { parse_param_text("a: [1, 2\nb: 3\n", "f.yaml"); },
                     {"f.yaml:", "invalid YAML"});
  expect_input_error([] { parse_param_text("- 1\n- 2\n", "f.yaml"); }, {"f.yaml:1", "mapping"});
  expect_input_error([] { parse_param_text("a: yes\n", "f.yaml"); }, {"f.yaml:1", "a = yes"});
  expect_input_error([] { parse_param_text("bad key: 1\n", "f.yaml"); }, {"f.yaml:1", "bad key"});
  // A key cannot be both a value and a section.
  expect_input_error([] { parse_param_text("a: 1\na.b: 2\n", "f.yaml"); }, {"a.b", "f.yaml:1"});
  expect_input_error([] { parse_param_text("a.b: 2\na: 1\n", "f.yaml"); }, {"'a'", "a.b"});
  // An empty document defines nothing.
  EXPECT_EQ(parse_param_text("# nothing\n", "f.yaml").size(), 0u);
}

TEST(LoadParamFiles, LoadsYamlFilesInNameOrder) {
  const std::string dir = kFixtures + "/params_ok";
  const ParamSet p = load_param_files(dir);
  EXPECT_EQ(p.size(), 13u);  // README.txt is not a parameter file
  EXPECT_EQ(p.source("sim.physics_step_s"), dir + "/a_sim.yaml:2");
  EXPECT_EQ(p.source("controller.stabilizer.k"), dir + "/b_controller.yaml:4");
  EXPECT_EQ(p.source("sim.contact.friction_mu"), dir + "/a_sim.yaml:7");
  EXPECT_DOUBLE_EQ(p.get_double("sim.contact.stiffness_n_m"), 1.0e6);
  EXPECT_EQ(p.get_double("sim.tiny"), 1e-9);
  EXPECT_EQ(p.get_int("sim.quick_step_iterations", 1, 1000), 50);
  EXPECT_FALSE(p.get_bool("sim.sensor_noise"));
  EXPECT_EQ(p.get_enum("sim.stepper", {"world_step", "quick_step"}), "world_step");
  const std::array<double, 3> g = p.get_doubles<3>("controller.stabilizer.zmp_gains");
  EXPECT_EQ(g[0], -1.41);
  EXPECT_EQ(g[1], -0.40);
  EXPECT_EQ(g[2], -0.18);
}

TEST(LoadParamFiles, ErrorsNameTheFiles) {
  const std::string dup = kFixtures + "/params_dup";
  // Files load in name order: the second definition (b.yaml) is the one reported.
  const std::string msg = expect_input_error(
      [&] { load_param_files(dup); }, {dup + "/a.yaml:2", dup + "/b.yaml:2", "sim.gravity_m_s2"});
  EXPECT_EQ(msg.find(dup + "/b.yaml:2"), 0u) << msg;
  const std::string bad = kFixtures + "/params_bad";
  expect_input_error([&] { load_param_files(bad); }, {bad + "/broken.yaml:", "invalid YAML"});
  expect_input_error([&] { load_param_files(kFixtures + "/params_empty"); },
                     {"params_empty", "no *.yaml"});
  expect_input_error([&] { load_param_files(kFixtures + "/no_such_dir"); },
                     {"no_such_dir", "not found"});
}

TEST(Override, ChangesValueAndSource) {
  ParamSet p = sample();
  p.override("controller.stabilizer.k", "7.5", "--set");
  EXPECT_EQ(p.get_double("controller.stabilizer.k"), 7.5);
  EXPECT_EQ(p.source("controller.stabilizer.k"), "--set");
  p.override("controller.stabilizer.zmp_gains", "[1, 2, 3e-1]", "--set");
  const std::vector<double> g = p.get_doubles("controller.stabilizer.zmp_gains", 3);
  EXPECT_EQ(g, (std::vector<double>{1.0, 2.0, 0.3}));
  p.override("controller.stabilizer.enabled", "false", "s.yaml:4 (scenario params)");
  EXPECT_FALSE(p.get_bool("controller.stabilizer.enabled"));
  p.override("controller.stabilizer.mode", "'offline'", "--set");
  EXPECT_EQ(p.value_text("controller.stabilizer.mode"), "offline");
  p.apply({{"controller.stabilizer.k", "8", "--set"}, {"controller.stabilizer.k", "9", "--set"}});
  EXPECT_EQ(p.get_int("controller.stabilizer.k"), 9);
}

TEST(Override, UnknownKeySuggestsClosest) {
  ParamSet p = sample();
  const std::string msg = expect_input_error(
      [&] { p.override("controller.stabilizer.kk", "1", "--set"); },
      {"--set", "unknown key 'controller.stabilizer.kk'", "did you mean 'controller.stabilizer.k'"});
  EXPECT_EQ(msg.find("--set"), 0u);
  // Far from every key: no suggestion, but the keys of the known section.
  expect_input_error([&] { p.override("controller.stabilizer.completely_other", "1", "--set"); },
                     {"unknown key", "keys under 'controller.stabilizer'", "damping_nms_rad"});
  expect_input_error([&] { p.override("nothing_like_it_at_all", "1", "--set"); },
                     {"unknown key 'nothing_like_it_at_all'"});
}

TEST(Override, TypeMustMatchDefault) {
  ParamSet p = sample();
  expect_input_error([&] { p.override("controller.stabilizer.k", "abc", "--set"); },
                     {"--set", "controller.stabilizer.k = abc", "a number", "controller.yaml:3"});
  expect_input_error([&] { p.override("controller.stabilizer.k", "true", "--set"); },
                     {"controller.stabilizer.k = true", "a number"});
  expect_input_error([&] { p.override("controller.stabilizer.enabled", "1", "--set"); },
                     {"controller.stabilizer.enabled = 1", "true or false"});
  expect_input_error([&] { p.override("controller.stabilizer.mode", "3", "--set"); },
                     {"controller.stabilizer.mode = 3", "a string"});
  expect_input_error([&] { p.override("controller.stabilizer.label", "true", "--set"); },
                     {"controller.stabilizer.label = true", "a string"});
  expect_input_error([&] { p.override("controller.stabilizer.zmp_gains", "[1, 2]", "--set"); },
                     {"zmp_gains = [1, 2]", "a list of 3 numbers"});
  expect_input_error([&] { p.override("controller.stabilizer.zmp_gains", "[1, 2, x]", "--set"); },
                     {"zmp_gains = [1, 2, x]", "a list of 3 numbers"});
  expect_input_error([&] { p.override("controller.stabilizer.zmp_gains", "1", "--set"); },
                     {"zmp_gains = 1", "a list of 3 numbers"});
  expect_input_error([&] { p.override("controller.stabilizer.k", "[1", "--set"); },
                     {"controller.stabilizer.k = [1", "YAML"});
  expect_input_error([&] { p.override("controller.stabilizer.k", "{a: 1}", "--set"); },
                     {"controller.stabilizer.k", "mapping"});
  // The failed overrides left the value alone.
  EXPECT_EQ(p.value_text("controller.stabilizer.k"), "5");
  EXPECT_EQ(p.source("controller.stabilizer.k"), "controller.yaml:3");
}

TEST(Getters, ErrorsNameSourceKeyValueAndRange) {
  const ParamSet p = sample();
  expect_input_error([&] { p.get_double("controller.stabilizer.damping_nms_rad", 1, 10000); },
                     {"controller.yaml:4: controller.stabilizer.damping_nms_rad = -3: expected a "
                      "number in [1, 10000]"});
  expect_input_error([&] { p.get_double("controller.stabilizer.damping_nms_rad", 0.5); },
                     {">= 0.5"});
  expect_input_error([&] { p.get_int("controller.stabilizer.k", 6, 9); },
                     {"controller.yaml:3", "controller.stabilizer.k = 5", "an integer in [6, 9]"});
  expect_input_error([&] { p.get_double("controller.stabilizer.mode"); },
                     {"controller.stabilizer.mode = online", "number"});
  expect_input_error([&] { p.get_bool("controller.stabilizer.k"); }, {"true or false"});
  expect_input_error([&] { p.get_string("controller.stabilizer.k"); }, {"a string"});
  expect_input_error([&] { p.get_enum("controller.stabilizer.mode", {"a", "b"}); },
                     {"controller.stabilizer.mode = online", "one of a | b"});
  expect_input_error([&] { p.get_doubles("controller.stabilizer.zmp_gains", 2); },
                     {"zmp_gains = [-1.41, -0.40, -0.18]", "a list of 2"});
  expect_input_error([&] { p.get_doubles<3>("controller.stabilizer.zmp_gains", -1.0, 0.0); },
                     {"a list of 3 numbers in [-1, 0]"});
  expect_input_error([&] { p.get_double("controller.stabilizer.kkk"); },
                     {"'controller.stabilizer.kkk'", "not defined", "controller.stabilizer.k"});

  ParamSet q = sample();
  q.override("controller.stabilizer.k", "2.5", "--set");
  expect_input_error([&] { q.get_int("controller.stabilizer.k"); },
                     {"--set: controller.stabilizer.k = 2.5: expected an integer"});
  q.override("controller.stabilizer.k", ".nan", "--set");
  expect_input_error([&] { q.get_double("controller.stabilizer.k"); }, {".nan", "finite"});
  q.override("controller.stabilizer.k", "1e999", "--set");
  expect_input_error([&] { q.get_double("controller.stabilizer.k"); }, {"1e999", "finite"});
}

TEST(Getters, TrackUnusedKeys) {
  const ParamSet p = sample();
  EXPECT_EQ(p.unused_keys().size(), p.size());
  p.get_int("controller.stabilizer.k");
  p.get_bool("controller.stabilizer.enabled");
  const std::vector<std::string> unused = p.unused_keys();
  EXPECT_EQ(unused.size(), p.size() - 2);
  for (const std::string& k : unused) {
    EXPECT_NE(k, "controller.stabilizer.k");
    EXPECT_NE(k, "controller.stabilizer.enabled");
  }
}

TEST(Entries, RoundTripExactly) {
  ParamSet p = load_param_files(kFixtures + "/params_ok");
  p.override("controller.stabilizer.damping_nms_rad", "0.1000000000000000055511151231257827",
             "--set");
  p.override("sim.stepper", "\"quick step\"", "--set");
  p.override("controller.pattern.label", "'it''s'", "--set");
  const std::vector<ParamEntry> entries = p.entries();
  ASSERT_EQ(entries.size(), p.size());
  for (std::size_t i = 1; i < entries.size(); ++i) EXPECT_LT(entries[i - 1].key, entries[i].key);
  const ParamSet q = from_entries(entries);
  EXPECT_TRUE(q == p);
  EXPECT_EQ(q.entries(), entries);
  // The original texts are kept: doubles read back bit for bit, strings unchanged.
  EXPECT_EQ(q.value_text("controller.stabilizer.damping_nms_rad"),
            "0.1000000000000000055511151231257827");
  EXPECT_EQ(q.get_double("controller.stabilizer.damping_nms_rad"), 0.1);
  EXPECT_EQ(q.value_text("controller.stabilizer.zmp_gains"), "[-1.41, -0.40, -0.18]");
  EXPECT_EQ(q.get_string("sim.stepper"), "quick step");
  EXPECT_EQ(q.get_string("controller.pattern.label"), "it's");
  EXPECT_EQ(q.kind("controller.pattern.label"), ParamKind::kString);
  // Changing any one value breaks equality.
  ParamSet r = q;
  r.override("sim.tiny", "1.0e-9", "--set");  // same number, other text and source
  EXPECT_FALSE(r == q);
}

TEST(Entries, ToYamlParsesBackToTheSameValues) {
  ParamSet p = load_param_files(kFixtures + "/params_ok");
  p.override("sim.stepper", "\"a: b # c\"", "--set");
  const std::string yaml = p.to_yaml();
  EXPECT_NE(yaml.find("sim.stepper: \"a: b # c\"  # --set\n"), std::string::npos) << yaml;
  const ParamSet q = parse_param_text(yaml, "log");
  const std::vector<ParamEntry> a = p.entries();
  const std::vector<ParamEntry> b = q.entries();
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].key, b[i].key);
    EXPECT_EQ(a[i].value_text, b[i].value_text);
    EXPECT_EQ(q.source(a[i].key), "log:" + std::to_string(i + 1));
  }
}

// Every argument in order, each as parse_set_argument reads it; the first bad one throws.
TEST(SetArgument, ListsParseInOrder) {
  const std::vector<SetArg> sets = parse_set_arguments({"walk.steps=4", " duration_s = 3"});
  ASSERT_EQ(sets.size(), 2u);
  EXPECT_EQ(sets[0].key, "walk.steps");
  EXPECT_EQ(sets[0].value_text, "4");
  EXPECT_EQ(sets[1].key, "duration_s");
  EXPECT_EQ(sets[1].value_text, "3");
  EXPECT_TRUE(parse_set_arguments({}).empty());
  EXPECT_THROW(parse_set_arguments({"walk.steps=4", "nokey"}), InputError);
}

TEST(SetArgument, ParsesAndRejects) {
  const SetArg a = parse_set_argument("walk.steps=4");
  EXPECT_EQ(a.key, "walk.steps");
  EXPECT_EQ(a.value_text, "4");
  EXPECT_EQ(a.source, "--set");
  const SetArg b = parse_set_argument(" sim.name = a=b ");
  EXPECT_EQ(b.key, "sim.name");
  EXPECT_EQ(b.value_text, "a=b");
  expect_input_error([] { parse_set_argument("walk.steps"); }, {"--set", "walk.steps", "key=value"});
  expect_input_error([] { parse_set_argument("=4"); }, {"--set '=4'", "empty key"});
  expect_input_error([] { parse_set_argument("walk.steps="); }, {"walk.steps", "empty value"});
  expect_input_error([] { parse_set_argument("walk..steps=1"); }, {"walk..steps"});
  expect_input_error([] { parse_set_argument("walk steps=1"); }, {"walk steps"});
}

TEST(Helpers, EditDistanceAndClosestMatch) {
  EXPECT_EQ(edit_distance("", ""), 0u);
  EXPECT_EQ(edit_distance("abc", ""), 3u);
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);
  EXPECT_EQ(edit_distance("duraton_s", "duration_s"), 1u);
  EXPECT_EQ(edit_distance("ab", "ba"), 2u);
  EXPECT_EQ(closest_match("duraton_s", {"name", "duration_s", "seed"}), "duration_s");
  EXPECT_EQ(closest_match("xyzzy", {"name", "duration_s", "seed"}), "");
}

TEST(Helpers, FormatDoubleRoundTrips) {
  std::mt19937_64 rng(42);
  for (int i = 0; i < 2000; ++i) {
    const std::uint64_t bits = rng();
    double x = 0.0;
    std::memcpy(&x, &bits, sizeof(x));
    if (!std::isfinite(x)) continue;
    ParamSet p;
    p.add("x", format_double(x), "test");
    EXPECT_EQ(p.get_double("x"), x) << format_double(x);
  }
  EXPECT_EQ(format_double(0.1), "0.1");
  EXPECT_EQ(format_double(3.0), "3");
}

}  // namespace
}  // namespace biped::app
