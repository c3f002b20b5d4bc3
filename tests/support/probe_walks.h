// Shared by the tuning tests: a scratch folder per test, the message of the InputError a call
// throws, and a short walk recorded as `biped tune record` records it (truth every tick, the
// detection observing only unless acting).
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "app/params.h"
#include "app/scenario.h"
#include "app/walk_loop.h"
#include "base/input_error.h"
#include "robot/urdf_loader.h"

namespace biped::test_support {

/// An empty folder TempDir()/test/name (made anew).
inline std::string scratch_dir(const std::string& test, const std::string& name) {
  const std::string dir = ::testing::TempDir() + "/" + test + "/" + name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

/// What the InputError thrown by f() says, or "(no InputError)".
template <class F>
std::string input_error_of(F f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no InputError)";
}

/// A walk of data/scenarios/`scenario` with `sets`, logged into dir/walk.mcap with /truth every
/// tick and the detection observing only unless `acting`. Returns the log's path.
inline std::string record_probe(const std::string& dir, const std::string& scenario, std::vector<std::string> sets,
                                bool acting = false, app::WalkSummary* summary = nullptr) {
  if (!acting) sets.push_back("controller.reactive.observe_only=true");
  std::vector<app::SetArg> s;
  for (const std::string& x : sets) s.push_back(app::parse_set_argument(x));
  const app::Scenario sc = app::load_scenario(std::string(BIPED_SOURCE_DIR) + "/data/scenarios/" + scenario, s);
  const app::ParamSet params = app::load_params_for(sc);
  const RobotModel model = load_urdf_file(sc.robot.urdf_path);
  app::WalkOptions o;
  o.log_path = dir + "/walk.mcap";
  o.truth_period_ticks = 1;
  const app::WalkSummary walk = app::run_walk(sc, params, model, o);
  if (summary != nullptr) *summary = walk;
  return o.log_path;
}

}  // namespace biped::test_support
