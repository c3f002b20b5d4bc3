// Tests of app/params: binding the parameter files to the structs through their declarations,
// the messages for bad values, `inherit`, and the default parameter files, which must be what
// the declarations generate.
#include "app/params.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "app/config.h"
#include "base/input_error.h"

namespace biped::app {
namespace {

namespace fs = std::filesystem;

ParamSet defaults() { return load_param_files(project_data_dir() + "/params"); }

std::string file_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// Every declared field of two structs as text (the values, in declaration order).
template <class P>
std::vector<std::string> values(const P& p, const char* prefix) {
  std::vector<std::string> out;
  for (const params::Description& d : params::describe(p, prefix)) {
    if (!d.group) out.push_back(d.key + " = " + d.value_text);
  }
  return out;
}

TEST(ParamFiles, AreWhatTheDeclarationsGenerate) {
  // `biped params --yaml SECTION > data/params/SECTION.yaml` regenerates them.
  for (const std::string& section : param_sections()) {
    const std::string path = project_data_dir() + "/params/" + section + ".yaml";
    EXPECT_EQ(file_text(path), param_file_yaml(section)) << path << " is not what the declarations give: run\n  biped params --yaml "
                                                         << section << " > data/params/" << section << ".yaml";
  }
  // And there are no other parameter files.
  std::size_t files = 0;
  for (const fs::directory_entry& e : fs::directory_iterator(project_data_dir() + "/params")) {
    files += e.path().extension() == ".yaml" ? 1 : 0;
  }
  EXPECT_EQ(files, param_sections().size());
  EXPECT_NE(error_of([] { (void)param_file_yaml("walk"); }).find("expected one of controller, sim"), std::string::npos);
}

TEST(Binding, TheParameterFilesGiveTheDeclaredDefaultsAndEveryKeyIsRead) {
  const ParamSet p = defaults();
  const controller::ControllerParams c = bind_controller_params(p);
  const sim::SimParams s = bind_sim_params(p);
  EXPECT_NO_THROW(check_all_used(p));
  EXPECT_EQ(values(c, "controller"), values(controller::ControllerParams{}, "controller"));
  EXPECT_EQ(values(s, "sim"), values(sim::SimParams{}, "sim"));
  // Not declared, set by the binding: the pattern generator's COG height is the controller's.
  EXPECT_EQ(c.pattern.com_height_m, c.com_height_m);
  // Every declared key is in the files and nothing else is.
  std::size_t declared = 0;
  for (const params::Description& d : declared_params()) {
    if (d.group) continue;
    ++declared;
    EXPECT_TRUE(p.has(d.key)) << d.key;
  }
  EXPECT_EQ(declared, p.size());
}

TEST(Binding, BadValuesNameTheSourceTheKeyTheValueAndWhatTheDeclarationAccepts) {
  auto bound_with = [](const std::string& key, const std::string& value) {
    ParamSet p = defaults();
    p.override(key, value, "--set");
    return error_of([&] {
      (void)bind_controller_params(p);
      (void)bind_sim_params(p);
    });
  };
  EXPECT_EQ(bound_with("controller.com_height_m", "1.5"), "--set: controller.com_height_m = 1.5: expected a number in [0.5, 0.9]");
  EXPECT_EQ(bound_with("controller.swing.swing_height_m", "0"),
            "--set: controller.swing.swing_height_m = 0: expected a number in (0, 0.3]");
  EXPECT_EQ(bound_with("controller.reactive.horizontal_release_ticks", "2.5"),
            "--set: controller.reactive.horizontal_release_ticks = 2.5: expected an integer in [1, 200]");
  EXPECT_EQ(bound_with("controller.lookahead_steps", "13"), "--set: controller.lookahead_steps = 13: expected an integer in [1, 12]");
  EXPECT_EQ(bound_with("sim.stepper", "euler"), "--set: sim.stepper = euler: expected one of world_step | tree_step | quick_step");
  EXPECT_EQ(bound_with("sim.noise.force_n", "-1"), "--set: sim.noise.force_n = -1: expected a number in [0, 1000]");
  EXPECT_EQ(bound_with("controller.stabilizer.damping_nms_rad", "1e6"),
            "--set: controller.stabilizer.damping_nms_rad = 1e6: expected a number in [1, 100000]");
  // What involves two keys: named by the one that is off.
  EXPECT_NE(bound_with("controller.reactive.vertical_release_n", "70").find("controller.reactive.vertical_release_n = 70"),
            std::string::npos);

  // A bad value in a parameter file: the message names the file and line.
  const std::string dir = (fs::temp_directory_path() / "biped_params_test_files").string();
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::string text = file_text(project_data_dir() + "/params/controller.yaml");
  const std::string line = "  com_height_m: 0.79\n";
  const std::size_t at = text.find(line);
  ASSERT_NE(at, std::string::npos);
  text.replace(at, line.size(), "  com_height_m: 1.5\n");
  std::ofstream(dir + "/controller.yaml") << text;
  const int line_no = 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
  EXPECT_EQ(error_of([&] { (void)bind_controller_params(load_param_files(dir)); }),
            dir + "/controller.yaml:" + std::to_string(line_no) + ": controller.com_height_m = 1.5: expected a number in [0.5, 0.9]");

  // A key the files lack.
  std::vector<ParamEntry> kept;
  for (const ParamEntry& e : defaults().entries()) {
    if (e.key != "controller.release.retreat_m") kept.push_back(e);
  }
  EXPECT_NE(error_of([&] { (void)bind_controller_params(from_entries(kept)); })
                .find("parameter 'controller.release.retreat_m' is not defined by the parameter files"),
            std::string::npos);
}

TEST(Binding, InheritIsTheOptionalGainsNoValueOfTheirOwn) {
  ParamSet p = defaults();
  const std::string k = "controller.off_plan.damping_nms_rad";
  EXPECT_EQ(*bind_controller_params(p).off_plan.damping_nms_rad, 400.0);
  p.override(k, "inherit", "--set");
  EXPECT_FALSE(bind_controller_params(p).off_plan.damping_nms_rad.has_value());
  p.override(k, "300", "--set");  // and back to a number
  EXPECT_EQ(*bind_controller_params(p).off_plan.damping_nms_rad, 300.0);
  // 0 was "the stance value" once: now out of range, and the message says what to write.
  p.override(k, "0", "--set");
  EXPECT_EQ(error_of([&] { (void)bind_controller_params(p); }),
            "--set: " + k + " = 0: expected a number in [1, 100000] or inherit (= controller.stabilizer.damping_nms_rad)");
  // A key that is not optional does not take it.
  ParamSet q = defaults();
  q.override("controller.com_height_m", "inherit", "--set");
  EXPECT_EQ(error_of([&] { (void)bind_controller_params(q); }),
            "--set: controller.com_height_m = inherit: expected a number in [0.5, 0.9]");
  // Another word or a bool is still a type error at once.
  EXPECT_NE(error_of([&] { q.override(k, "true", "--set"); }).find("expected a number"), std::string::npos);
  EXPECT_NE(error_of([&] { q.override(k, "stance", "--set"); }).find("expected a number"), std::string::npos);
}

TEST(Declarations, CoverBothSectionsOnceWithTheirDocs) {
  std::set<std::string> keys;
  for (const params::Description& d : declared_params()) {
    EXPECT_TRUE(keys.insert(d.key).second) << d.key;
    EXPECT_FALSE(d.doc.empty()) << d.key;
    EXPECT_TRUE(d.key.rfind("controller.", 0) == 0 || d.key.rfind("sim.", 0) == 0) << d.key;
  }
  EXPECT_TRUE(keys.count("sim.contact.stiffness_n_m"));
  EXPECT_TRUE(keys.count("controller.off_plan.tilted_damping_nms_rad"));
  EXPECT_FALSE(keys.count("sim.servo.always_bounded"));  // a cross-check switch for tests, not a parameter
}

}  // namespace
}  // namespace biped::app
