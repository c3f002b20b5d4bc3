// Tests of app/params: filling the controller keys an older log lacks from the current
// parameter files (what replay and calib do before binding a log's parameters).
#include "app/params.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "app/config.h"

namespace biped::app {
namespace {

// The current parameter files without the given keys: a log written before they existed.
ParamSet without(const std::vector<std::string>& keys) {
  std::vector<ParamEntry> kept;
  for (const ParamEntry& e : load_param_files(project_data_dir() + "/params").entries()) {
    if (std::find(keys.begin(), keys.end(), e.key) == keys.end()) kept.push_back(e);
  }
  return from_entries(kept);
}

TEST(AddMissingControllerDefaults, AddsTheControllerKeysAnOlderLogLacks) {
  const ParamSet current = load_param_files(project_data_dir() + "/params");
  ParamSet old_log = without({"controller.attitude.ideal", "controller.reactive.landing_edge_pivot", "sim.sensor_noise"});
  const std::vector<std::string> warnings = add_missing_controller_defaults(old_log, "old.mcap");
  const std::vector<std::string> added = {"controller.attitude.ideal", "controller.reactive.landing_edge_pivot"};
  ASSERT_EQ(warnings.size(), added.size());
  for (std::size_t i = 0; i < added.size(); ++i) {
    const std::string& k = added[i];
    ASSERT_TRUE(old_log.has(k)) << k;
    EXPECT_EQ(old_log.value_text(k), current.value_text(k)) << k;
    EXPECT_NE(old_log.source(k).find("not in old.mcap"), std::string::npos) << old_log.source(k);
    // One warning per key, in key order, naming the log, the key and the value assumed.
    EXPECT_EQ(warnings[i], "old.mcap: parameter " + k + " is not in the log (an older build wrote it): the current default " +
                               current.value_text(k) + " is used");
  }
  EXPECT_EQ(old_log.size(), current.size() - 1);  // all but the simulator key
  // Only controller keys: the simulator's are not the controller's to assume.
  EXPECT_FALSE(old_log.has("sim.sensor_noise"));
  EXPECT_NO_THROW(bind_controller_params(old_log));
}

// A log written before the release capture existed walked without it: it gets gain 0 (so that
// replay reproduces its walk), and the warning says so and names the current default.
TEST(AddMissingControllerDefaults, AKeyThatChangedTheBehaviourGetsTheValueBeforeIt) {
  const ParamSet current = load_param_files(project_data_dir() + "/params");
  const std::string k = "controller.reactive.release_capture_gain";
  ASSERT_NE(current.value_text(k), "0");
  ParamSet old_log = without({k});
  const std::vector<std::string> warnings = add_missing_controller_defaults(old_log, "old.mcap");
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_EQ(old_log.value_text(k), "0");
  EXPECT_EQ(warnings[0], "old.mcap: parameter " + k + " is not in the log (an older build wrote it): 0, the behaviour before it "
                         "existed, is used (the current default is " + current.value_text(k) + ")");
  EXPECT_EQ(bind_controller_params(old_log).reactive.release_capture_gain, 0.0);
  // Every listed key is a controller key of the parameter files.
  for (const auto& kv : controller_keys_added_with_new_behaviour()) EXPECT_TRUE(current.has(kv.first)) << kv.first;
}

// A log written before ground following and the two landing changes were the default (they
// were added or turned on together) replays them off: every one of their keys gets the value
// that reproduces the older walk.
TEST(AddMissingControllerDefaults, ALogFromBeforeGroundFollowingGetsItOff) {
  const std::vector<std::string> keys = {"controller.stabilizer.ground_follow_gain_1_s",
                                         "controller.stabilizer.ground_follow_dead_band_rad",
                                         "controller.stabilizer.ground_follow_lead",
                                         "controller.reactive.landing_edge_reference_at_sole_only",
                                         "controller.reactive.landing_settle_in_landing_phase"};
  ParamSet old_log = without(keys);
  EXPECT_EQ(add_missing_controller_defaults(old_log, "old.mcap").size(), keys.size());
  const controller::ControllerParams c = bind_controller_params(old_log);
  EXPECT_EQ(c.stabilizer.ground_follow_gain_1_s, 0.0);
  EXPECT_EQ(c.stabilizer.ground_follow_dead_band_rad, 0.0);
  EXPECT_EQ(c.stabilizer.ground_follow_lead, 0.0);
  EXPECT_FALSE(c.reactive.landing_edge_reference_at_sole_only);
  EXPECT_FALSE(c.reactive.landing_settle_in_landing_phase);
  const controller::ControllerParams now = bind_controller_params(load_param_files(project_data_dir() + "/params"));
  EXPECT_GT(now.stabilizer.ground_follow_gain_1_s, 0.0);
  EXPECT_TRUE(now.reactive.landing_settle_in_landing_phase);
}

// The parameters a log without `keys` replays with (each key gets its value from before it
// existed, one warning each) and those of the current parameter files.
struct ThenAndNow {
  controller::ControllerParams then, now;
};
ThenAndNow replayed_without(const std::vector<std::string>& keys) {
  ParamSet old_log = without(keys);
  EXPECT_EQ(add_missing_controller_defaults(old_log, "old.mcap").size(), keys.size());
  return {bind_controller_params(old_log), bind_controller_params(load_param_files(project_data_dir() + "/params"))};
}

// A log from before the softer damping of a foot that landed off the plan replays without it.
TEST(AddMissingControllerDefaults, ALogFromBeforeTheOffPlanDampingGetsTheStanceValue) {
  const ThenAndNow c = replayed_without({"controller.reactive.off_plan_damping_nms_rad"});
  EXPECT_EQ(c.then.reactive.off_plan_damping_nms_rad, 0.0);
  EXPECT_GT(c.now.reactive.off_plan_damping_nms_rad, 0.0);
}

// A log from before the softer force difference control off the plan replays with the
// stabilizer's value in every double support.
TEST(AddMissingControllerDefaults, ALogFromBeforeTheOffPlanForceDifferenceDampingGetsTheStabilizersValue) {
  const ThenAndNow c = replayed_without({"controller.reactive.off_plan_force_difference_damping_ns_m"});
  EXPECT_EQ(c.then.reactive.off_plan_force_difference_damping_ns_m, 0.0);
  EXPECT_GT(c.now.reactive.off_plan_force_difference_damping_ns_m, 0.0);
}

// A log from before the wider ground following off the plan replays with the stabilizer's
// fraction for every foot.
TEST(AddMissingControllerDefaults, ALogFromBeforeTheOffPlanGroundFollowingFractionGetsTheStabilizersFraction) {
  const ThenAndNow c = replayed_without({"controller.reactive.off_plan_ground_follow_cop_fraction"});
  EXPECT_EQ(c.then.reactive.off_plan_ground_follow_cop_fraction, 0.0);
  EXPECT_GT(c.now.reactive.off_plan_ground_follow_cop_fraction, 0.0);
}

// A log from before the lead at the rim off the plan replays with the lead only where the ground
// following engages.
TEST(AddMissingControllerDefaults, ALogFromBeforeTheLeadAtTheRimLeadsOnlyWhereTheGroundFollowingEngages) {
  const ThenAndNow c = replayed_without({"controller.reactive.off_plan_lead_at_rim"});
  EXPECT_FALSE(c.then.reactive.off_plan_lead_at_rim);
  EXPECT_TRUE(c.now.reactive.off_plan_lead_at_rim);
}

// A log from before the retreat at the release deadline replays with the held foot waiting.
TEST(AddMissingControllerDefaults, ALogFromBeforeTheRetreatAtTheReleaseDeadlineWaits) {
  const ThenAndNow c = replayed_without({"controller.reactive.retreat_at_release_deadline"});
  EXPECT_FALSE(c.then.reactive.retreat_at_release_deadline);
  EXPECT_TRUE(c.now.reactive.retreat_at_release_deadline);
}

// A log from before the landing height from the feet and the tilted sole's softer damping
// replays with the plan's landing height and without the tilt test.
TEST(AddMissingControllerDefaults, ALogFromBeforeTheFeetHeightAndTheTiltTestGetsNeither) {
  const ThenAndNow c = replayed_without({"controller.reactive.landing_height_from_feet", "controller.reactive.off_plan_tilt_rad",
                                         "controller.reactive.off_plan_tilt_window_s", "controller.reactive.tilted_damping_nms_rad"});
  EXPECT_FALSE(c.then.reactive.landing_height_from_feet);
  EXPECT_EQ(c.then.reactive.off_plan_tilt_rad, 0.0);
  EXPECT_TRUE(c.now.reactive.landing_height_from_feet);
  EXPECT_GT(c.now.reactive.off_plan_tilt_rad, 0.0);
}

// A log from before the rise to the stance foot's height replays with the foot moving forward
// from lift-off.
TEST(AddMissingControllerDefaults, ALogFromBeforeTheRiseToTheStanceHeightMovesForwardAtOnce) {
  const ThenAndNow c = replayed_without({"controller.reactive.rise_to_stance_height", "controller.reactive.rise_to_stance_margin_m"});
  EXPECT_FALSE(c.then.reactive.rise_to_stance_height);
  EXPECT_TRUE(c.now.reactive.rise_to_stance_height);
}

// A log from before the leg-stretch limit on that rise and the clamped inverse kinematics
// replays with neither.
TEST(AddMissingControllerDefaults, ALogFromBeforeTheStretchLimitAndTheClampedIkGetsNeither) {
  const ThenAndNow c = replayed_without({"controller.reactive.rise_wait_max_extension", "controller.ik_clamp_to_limits"});
  EXPECT_EQ(c.then.reactive.rise_wait_max_extension, 1.0);
  EXPECT_FALSE(c.then.ik_clamp_to_limits);
  EXPECT_LT(c.now.reactive.rise_wait_max_extension, 1.0);
  EXPECT_TRUE(c.now.ik_clamp_to_limits);
}

TEST(AddMissingControllerDefaults, ACompleteLogIsLeftAsItIs) {
  ParamSet log = load_param_files(project_data_dir() + "/params");
  const ParamSet before = log;
  EXPECT_TRUE(add_missing_controller_defaults(log, "new.mcap").empty());
  EXPECT_EQ(log, before);
}

}  // namespace
}  // namespace biped::app
