// `biped params` (cli/cmd_params.cpp) run as a user would: every key listed with its default,
// unit, allowed values and doc, one key in detail, a group, the default parameter files it
// generates, and a bad key with exit 2.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "tests/support/run_biped.h"

namespace {

using Result = biped::test_support::CommandResult;

Result run(const std::string& args) { return biped::test_support::run_biped(args); }

std::string file_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::size_t lines(const std::string& s) {
  std::size_t n = 0;
  for (char c : s) n += c == '\n' ? 1 : 0;
  return n;
}

void expect_has(const std::string& text, std::initializer_list<const char*> needles) {
  for (const char* n : needles)
    EXPECT_NE(text.find(n), std::string::npos) << "missing '" << n << "' in:\n" << text;
}

TEST(ParamsCommand, ListsEveryKeyWithItsDefaultUnitAllowedValuesAndDoc) {
  const Result r = run("params");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(lines(r.output), 1u + 110u + 27u);  // a header, the controller's keys, the simulator's
  expect_has(r.output, {"controller.com_height_m", "0.79", "[0.5, 0.9]",
                        "COG height above the stance soles while walking",
                        "controller.off_plan.damping_nms_rad", "N m s/rad",
                        "or inherit (= controller.stabilizer.damping_nms_rad)", "sim.stepper",
                        "one of world_step | tree_step | quick_step"});
  EXPECT_EQ(run("params --list").output, r.output);
}

TEST(ParamsCommand, OneKeyInDetailAGroupAsAList) {
  const Result k = run("params controller.off_plan.tilted_damping_nms_rad");
  ASSERT_EQ(k.code, 0) << k.output;
  expect_has(k.output, {"controller.off_plan.tilted_damping_nms_rad\n", "default  200.0",
                        "unit     N m s/rad", "allowed  a number in [1, 100000] or inherit",
                        "inherit: the value of controller.off_plan.damping_nms_rad"});
  const Result one = run("params --list controller.com_height_m");
  ASSERT_EQ(one.code, 0) << one.output;
  EXPECT_EQ(lines(one.output), 2u) << one.output;
  const Result g = run("params controller.swing");
  ASSERT_EQ(g.code, 0) << g.output;
  EXPECT_EQ(lines(g.output), 1u + 1u + 8u) << g.output;  // the group's doc, a header, its keys
  expect_has(g.output, {"controller.swing: ", "controller.swing.stop_time_s", "(0, 1]"});
  const Result sim = run("params sim");
  ASSERT_EQ(sim.code, 0) << sim.output;
  EXPECT_EQ(lines(sim.output), 1u + 27u);
}

TEST(ParamsCommand, YamlIsTheDefaultParameterFiles) {
  for (const char* section : {"controller", "sim"}) {
    const Result r = run(std::string("params --yaml ") + section);
    ASSERT_EQ(r.code, 0) << r.output;
    EXPECT_EQ(r.output, file_text(std::string("data/params/") + section + ".yaml")) << section;
  }
  const Result both = run("params --yaml");
  ASSERT_EQ(both.code, 0);
  EXPECT_EQ(both.output, file_text("data/params/controller.yaml") + file_text("data/params/sim.yaml"));
}

TEST(ParamsCommand, ABadKeyIsNamedWithTheClosestOneAndExits2) {
  const Result r = run("params controller.reactive.tilted_damping_nm_rad");
  EXPECT_EQ(r.code, 2) << r.output;
  expect_has(r.output, {"unknown parameter 'controller.reactive.tilted_damping_nm_rad'",
                        "did you mean 'controller.off_plan.tilted_damping_nms_rad'"});
  const Result far = run("params walk.steps");
  EXPECT_EQ(far.code, 2) << far.output;
  expect_has(far.output, {"unknown parameter 'walk.steps'", "biped params"});
  const Result yaml = run("params --yaml controller.reactive");
  EXPECT_EQ(yaml.code, 2) << yaml.output;
  expect_has(yaml.output, {"controller.reactive", "expected one of controller, sim"});
  EXPECT_EQ(run("params --yaml --list").code, 2);
}

}  // namespace
