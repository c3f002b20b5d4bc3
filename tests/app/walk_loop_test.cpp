// Closed loop in the real simulator: the walking controller drives the ODE robot through its
// servos, reads only its sensors, and the run is judged from ground truth.
#include "app/walk_loop.h"

#include <gtest/gtest.h>

#include "app/params.h"
#include "robot/urdf_loader.h"

namespace biped::app {
namespace {

struct WalkRun {
  Scenario scenario;
  WalkSummary summary;
};

WalkRun walk(const std::string& scenario_file, const std::vector<std::string>& sets) {
  std::vector<SetArg> args;
  for (const std::string& s : sets) args.push_back(parse_set_argument(s));
  WalkRun r{load_scenario(scenario_file, args), {}};
  const ParamSet params = load_params_for(r.scenario);
  const RobotModel model = load_urdf_file(r.scenario.robot.urdf_path);
  r.summary = run_walk(r.scenario, params, model, WalkOptions{});
  return r;
}

void expect_walked(const WalkSummary& s, double planned_m) {
  EXPECT_FALSE(s.fell) << "fell at " << s.fall_time_s << " s";
  EXPECT_TRUE(s.walk_completed);
  EXPECT_EQ(s.steps_completed, s.steps_planned);
  // The plan starts from the initial stance the controller measures and is replanned from each
  // measured landing (the encoders see the foot a fraction of a millimetre off its target), so
  // the planned distance equals the scenario's to 5 mm.
  EXPECT_NEAR(s.planned_distance_m, planned_m, 0.005);
  EXPECT_NEAR(s.distance_m, s.planned_distance_m, 0.1);
  // The measured ZMP (ankle sensors) stays inside the controller's support polygon outside phase
  // transitions (50 ms on either side of a change).
  EXPECT_LE(s.max_zmp_outside_m, 0.0) << "measured ZMP left the support polygon by " << s.max_zmp_outside_m << " m";
  EXPECT_EQ(s.ik_failures, 0u);
  EXPECT_LT(s.max_tilt_deg, 5.0);
}

TEST(ClosedLoop, FlatWalkUpperBodyLocked) {
  const WalkRun r = walk("data/scenarios/flat.yaml", {});
  expect_walked(r.summary, 0.25 + 0.25 + 8 * 0.30);
  EXPECT_EQ(r.summary.steps_planned, 11);  // 10 footprints and the closing step
}

TEST(ClosedLoop, FlatWalkAllThirtyJoints) {
  const WalkRun r = walk("data/scenarios/flat.yaml", {"robot.upper_body=full"});
  expect_walked(r.summary, 2.9);
}

TEST(ClosedLoop, WalkInPlace) {
  const WalkRun r = walk("data/scenarios/flat.yaml", {"walk.step_lengths_m=[0.0]"});
  expect_walked(r.summary, 0.0);
}

TEST(ClosedLoop, TwelveStepsOfFifteenCentimetres) {
  const WalkRun r = walk("data/scenarios/flat.yaml", {"walk.steps=12", "walk.step_lengths_m=[0.15]", "duration_s=16"});
  expect_walked(r.summary, 12 * 0.15);
}

TEST(ClosedLoop, FlatWalkWithSensorNoise) {
  const WalkRun r = walk("data/scenarios/flat.yaml", {"sim.sensor_noise=true"});
  expect_walked(r.summary, 2.9);
}

TEST(ClosedLoop, LeftFootFirst) {
  const WalkRun r = walk("data/scenarios/flat.yaml", {"walk.first_swing_foot=left", "walk.steps=4", "duration_s=8"});
  expect_walked(r.summary, 0.25 + 0.25 + 0.3 + 0.3);
  ASSERT_FALSE(r.summary.events.empty());
  EXPECT_EQ(r.summary.events.front().foot, kLeft);
}

TEST(ClosedLoop, TwoRunsGiveIdenticalSummariesAndCommandStreams) {
  const WalkRun a = walk("data/scenarios/flat.yaml", {"walk.steps=4", "duration_s=7", "sim.sensor_noise=true"});
  const WalkRun b = walk("data/scenarios/flat.yaml", {"walk.steps=4", "duration_s=7", "sim.sensor_noise=true"});
  EXPECT_EQ(a.summary.command_hash, b.summary.command_hash);
  WalkSummary sa = a.summary, sb = b.summary;
  sa.wall_time_s = sb.wall_time_s = 0;
  sa.realtime_factor = sb.realtime_factor = 0;
  EXPECT_EQ(summary_json(sa), summary_json(sb));
  // A different seed gives a different noise stream, hence different commands.
  const WalkRun c = walk("data/scenarios/flat.yaml", {"walk.steps=4", "duration_s=7", "sim.sensor_noise=true", "seed=2"});
  EXPECT_NE(a.summary.command_hash, c.summary.command_hash);
}

TEST(ClosedLoop, StandingScenarioStands) {
  const WalkRun r = walk("data/scenarios/stand.yaml", {"duration_s=3"});
  EXPECT_FALSE(r.summary.fell);
  EXPECT_TRUE(r.summary.walk_completed);
  EXPECT_NEAR(r.summary.distance_m, 0.0, 0.01);
  EXPECT_LT(r.summary.max_tilt_deg, 1.0);
}

TEST(Summary, JsonHasTheDocumentedKeys) {
  const WalkRun r = walk("data/scenarios/flat.yaml", {"walk.steps=1", "duration_s=4"});
  const std::string j = summary_json(r.summary);
  for (const char* key : {"\"scenario\"", "\"fell\"", "\"sim_time_s\"", "\"distance_m\"", "\"steps_completed\"",
                          "\"max_tilt_deg\"", "\"min_waist_height_m\"", "\"events\"", "\"wall_time_s\"",
                          "\"realtime_factor\"", "\"t_s\"", "\"foot\"", "\"kind\""}) {
    EXPECT_NE(j.find(key), std::string::npos) << key;
  }
  EXPECT_NE(j.find("\"landing\""), std::string::npos);
}

}  // namespace
}  // namespace biped::app
