// Tests of app/param_migrations: bringing an older log's parameters to this build's schema (what
// replay and calib do before binding a log's parameters): the keys an older log lacks, the values
// that reproduce the older behaviour, the 0s that meant another key's value, and the refusal of
// a newer schema.
#include "app/param_migrations.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "app/config.h"
#include "app/params.h"
#include "base/input_error.h"

namespace biped::app {
namespace {

ParamSet current() { return load_param_files(project_data_dir() + "/params"); }

// The name `key` of an older schema has now (after every later rename).
std::string current_name(std::string key) {
  for (const ParamMigration& step : param_migrations()) {
    for (const KeyRenamed& r : step.renamed) {
      if (r.from == key) key = r.to;
    }
  }
  return key;
}

// The value this build behaves as for a key (named as now) a later version removed; "" for one no
// version removed.
std::string removed_as(const std::string& key) {
  for (const ParamMigration& step : param_migrations()) {
    for (const KeyRemoved& r : step.removed) {
      if (r.key == key) return r.same_as;
    }
  }
  return "";
}

// The name a key of now had in parameter schema version 0 and 1 (before the renames of step 1).
std::string version_0_name(const std::string& key) {
  for (const KeyRenamed& r : param_migrations()[1].renamed) {
    if (r.to == key) return r.from;
  }
  return key;
}

// The current parameter files without the given keys (named as now or as then), under the
// names of parameter schema `version` (version 0 and 1: before the renames of step 1): a log of
// that version written before they existed.
ParamSet without(const std::vector<std::string>& keys, int version = 0) {
  std::vector<ParamEntry> kept;
  for (ParamEntry e : current().entries()) {
    bool dropped = false;
    for (const std::string& k : keys) dropped = dropped || current_name(k) == e.key;
    if (dropped) continue;
    if (version <= 1) e.key = version_0_name(e.key);
    kept.push_back(e);
  }
  return from_entries(kept);
}

TEST(ParamMigrations, AreConsecutiveStepsUpToThisBuildsVersionOnDeclaredKeys) {
  const std::vector<ParamMigration>& steps = param_migrations();
  ASSERT_EQ(static_cast<int>(steps.size()), kParamSchemaVersion);
  std::vector<std::string> declared;
  for (const params::Description& d : declared_params()) {
    if (!d.group) declared.push_back(d.key);
  }
  auto is_declared = [&](const std::string& k) {
    return std::find(declared.begin(), declared.end(), k) != declared.end();
  };
  for (std::size_t i = 0; i < steps.size(); ++i) {
    EXPECT_EQ(steps[i].from, static_cast<int>(i));
    EXPECT_FALSE(steps[i].summary.empty());
    for (const KeyAdded& a : steps[i].added) {
      if (!removed_as(current_name(a.key)).empty()) {
        // Added, then removed by a later version with the value it was added with: a log lacking
        // it is read without it and without a note.
        EXPECT_FALSE(is_declared(current_name(a.key))) << a.key;
        EXPECT_EQ(removed_as(current_name(a.key)), a.value) << a.key;
        ParamSet old_log = without({}, steps[i].from);
        const std::vector<std::string> notes = migrate_params(old_log, steps[i].from, "old.mcap");
        EXPECT_TRUE(notes.empty()) << a.key << ": " << (notes.empty() ? "" : notes.front());
        EXPECT_FALSE(old_log.has(current_name(a.key))) << a.key;
        continue;
      }
      EXPECT_TRUE(is_declared(current_name(a.key))) << a.key;
      // The value it gives binds: an older log lacking only this key is read without error.
      ParamSet old_log = without({a.key}, steps[i].from);
      EXPECT_EQ(migrate_params(old_log, steps[i].from, "old.mcap").size(), 1u) << a.key;
      EXPECT_EQ(old_log.value_text(current_name(a.key)), a.value);
      EXPECT_NO_THROW(bind_controller_params(old_log)) << a.key;
    }
    for (const ValueRewritten& r : steps[i].rewritten) {
      EXPECT_TRUE(is_declared(current_name(r.key)) || !removed_as(current_name(r.key)).empty()) << r.key;
    }
    for (const KeyRenamed& r : steps[i].renamed) {
      EXPECT_TRUE(is_declared(r.to) || !removed_as(r.to).empty()) << r.to;
      EXPECT_FALSE(is_declared(r.from)) << r.from;
    }
    for (const KeyRemoved& r : steps[i].removed) EXPECT_FALSE(is_declared(r.key)) << r.key;
  }
}

// A log of schema version 2 has controller.attitude.ideal (the sensor frame's attitude, the
// simulator's truth, or the filter): the key is dropped; a log that walked on the truth gets a
// note saying the filter runs now, one that walked on the filter none (nothing changes).
TEST(MigrateParams, AVersion2LogsIdealAttitudeKeyIsDroppedWithANoteWhenItWasTheTruth) {
  for (const char* value : {"true", "false"}) {
    ParamSet log = current();
    log.add("controller.attitude.ideal", value, "v2.mcap (params metadata)");
    const std::vector<std::string> notes = migrate_params(log, 2, "v2.mcap");
    EXPECT_FALSE(log.has("controller.attitude.ideal"));
    EXPECT_EQ(log.size(), current().size());
    EXPECT_NO_THROW(bind_controller_params(log));
    if (std::string(value) == "true") {
      ASSERT_EQ(notes.size(), 1u);
      EXPECT_EQ(notes[0].rfind("v2.mcap: parameter controller.attitude.ideal = true was removed in parameter schema "
                               "version 3: the controller runs its attitude filter", 0), 0u) << notes[0];
    } else {
      EXPECT_TRUE(notes.empty());
    }
  }
}

// A log of schema version 1 names the additions as they were then (controller.reactive.*,
// controller.stabilizer.ground_follow_*): read under today's names, with the same values, and
// walked with the same parameters.
TEST(MigrateParams, AVersion1LogsKeysAreReadUnderTheirNewNames) {
  ParamSet old_log = without({});
  ASSERT_TRUE(old_log.has("controller.reactive.off_plan_damping_nms_rad"));
  EXPECT_TRUE(migrate_params(old_log, 1, "v1.mcap").empty());
  EXPECT_FALSE(old_log.has("controller.reactive.off_plan_damping_nms_rad"));
  EXPECT_EQ(old_log.value_text("controller.off_plan.damping_nms_rad"), current().value_text("controller.off_plan.damping_nms_rad"));
  EXPECT_EQ(old_log.value_text("controller.ground_follow.gain_1_s"), current().value_text("controller.ground_follow.gain_1_s"));
  EXPECT_EQ(old_log.entries().size(), current().entries().size());
  EXPECT_EQ(bind_controller_params(old_log).off_plan.damping_nms_rad, bind_controller_params(current()).off_plan.damping_nms_rad);
}

TEST(MigrateParams, AddsTheControllerKeysAnOlderLogLacks) {
  const ParamSet now = current();
  ParamSet old_log =
      without({"controller.attitude.accel_gate_m_s2", "controller.landing.edge_pivot", "sim.sensor_noise"});
  const std::vector<std::string> notes = migrate_params(old_log, 0, "old.mcap");
  const std::vector<std::string> added = {"controller.attitude.accel_gate_m_s2",
                                          "controller.landing.edge_pivot"};
  ASSERT_EQ(notes.size(), added.size());
  for (std::size_t i = 0; i < added.size(); ++i) {
    const std::string& k = added[i];
    ASSERT_TRUE(old_log.has(k)) << k;
    EXPECT_EQ(old_log.value_text(k), now.value_text(k)) << k;
    EXPECT_NE(old_log.source(k).find("not in old.mcap"), std::string::npos) << old_log.source(k);
    // One note per key, in declaration order, naming the log, the key and the value assumed.
    EXPECT_EQ(notes[i], "old.mcap: parameter " + k +
                            " is not in the log (an older build wrote it): the current default " +
                            now.value_text(k) + " is used");
  }
  EXPECT_EQ(old_log.size(), now.size() - 1);  // all but the simulator key
  // Only controller keys: the simulator's are not the controller's to assume.
  EXPECT_FALSE(old_log.has("sim.sensor_noise"));
  EXPECT_NO_THROW(bind_controller_params(old_log));
}

// A log written before the release capture existed walked without it: it gets gain 0 (so that
// replay reproduces its walk), and the note says so and names the current default.
TEST(MigrateParams, AKeyThatChangedTheBehaviourGetsTheValueBeforeIt) {
  const ParamSet now = current();
  const std::string k = "controller.release.capture_gain";
  ASSERT_NE(now.value_text(k), "0");
  ParamSet old_log = without({k});
  const std::vector<std::string> notes = migrate_params(old_log, 0, "old.mcap");
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_EQ(old_log.value_text(k), "0");
  EXPECT_EQ(notes[0], "old.mcap: parameter " + version_0_name(k) +
                          " is not in the log (an older build wrote it): 0, the behaviour before it "
                          "existed, is used (the current default is " +
                          now.value_text(k) + ")");
  EXPECT_EQ(bind_controller_params(old_log).release.capture_gain, 0.0);
}

// A log written before ground following and the two landing changes were the default (they
// were added or turned on together) replays them off: every one of their keys gets the value
// that reproduces the older walk.
TEST(MigrateParams, ALogFromBeforeGroundFollowingGetsItOff) {
  const std::vector<std::string> keys = {
      "controller.ground_follow.gain_1_s", "controller.ground_follow.dead_band_rad",
      "controller.ground_follow.lead", "controller.landing.edge_reference_at_sole_only",
      "controller.landing.settle_in_landing_phase"};
  ParamSet old_log = without(keys);
  EXPECT_EQ(migrate_params(old_log, 0, "old.mcap").size(), keys.size());
  const controller::ControllerParams c = bind_controller_params(old_log);
  EXPECT_EQ(c.ground_follow.gain_1_s, 0.0);
  EXPECT_EQ(c.ground_follow.dead_band_rad, 0.0);
  EXPECT_EQ(c.ground_follow.lead, 0.0);
  EXPECT_FALSE(c.landing.edge_reference_at_sole_only);
  EXPECT_FALSE(c.landing.settle_in_landing_phase);
  const controller::ControllerParams now = bind_controller_params(current());
  EXPECT_GT(now.ground_follow.gain_1_s, 0.0);
  EXPECT_TRUE(now.landing.settle_in_landing_phase);
}

// The parameters a log (of no version) without `keys` replays with (each key gets its value from
// before it existed, one note each) and those of the current parameter files.
struct ThenAndNow {
  controller::ControllerParams then, now;
};
ThenAndNow replayed_without(const std::vector<std::string>& keys) {
  ParamSet old_log = without(keys);
  EXPECT_EQ(migrate_params(old_log, 0, "old.mcap").size(), keys.size());
  return {bind_controller_params(old_log), bind_controller_params(current())};
}

// A log from before the softer damping of a foot that landed off the plan replays without it:
// the stance value (inherit) for every foot.
TEST(MigrateParams, ALogFromBeforeTheOffPlanDampingGetsTheStanceValue) {
  const ThenAndNow c = replayed_without({"controller.off_plan.damping_nms_rad"});
  EXPECT_FALSE(c.then.off_plan.damping_nms_rad.has_value());
  EXPECT_GT(*c.now.off_plan.damping_nms_rad, 0.0);
}

// A log from before the retreat at the release deadline replays with the held foot waiting.
TEST(MigrateParams, ALogFromBeforeTheRetreatAtTheReleaseDeadlineWaits) {
  const ThenAndNow c = replayed_without({"controller.release.retreat_at_deadline"});
  EXPECT_FALSE(c.then.release.retreat_at_deadline);
  EXPECT_TRUE(c.now.release.retreat_at_deadline);
}

// A log from before the retreat on a held foot's vertical contact replays with the foot landing
// where that contact came.
TEST(MigrateParams, ALogFromBeforeTheRetreatOnAHeldContactLandsThere) {
  const ThenAndNow c = replayed_without({"controller.release.retreat_on_held_contact"});
  EXPECT_FALSE(c.then.release.retreat_on_held_contact);
  EXPECT_TRUE(c.now.release.retreat_on_held_contact);
}

// A log from before the landing height from the feet and the tilted sole's softer damping
// replays with the plan's landing height and without the tilt test.
TEST(MigrateParams, ALogFromBeforeTheFeetHeightAndTheTiltTestGetsNeither) {
  const ThenAndNow c = replayed_without(
      {"controller.clearance.landing_height_from_feet", "controller.off_plan.tilt_rad",
       "controller.off_plan.tilt_window_s", "controller.off_plan.tilted_damping_nms_rad"});
  EXPECT_FALSE(c.then.clearance.landing_height_from_feet);
  EXPECT_EQ(c.then.off_plan.tilt_rad, 0.0);
  EXPECT_TRUE(c.now.clearance.landing_height_from_feet);
  EXPECT_GT(c.now.off_plan.tilt_rad, 0.0);
}

// A log from before the rise to the stance foot's height replays with the foot moving forward
// from lift-off.
TEST(MigrateParams, ALogFromBeforeTheRiseToTheStanceHeightMovesForwardAtOnce) {
  const ThenAndNow c = replayed_without(
      {"controller.clearance.rise_to_stance_height", "controller.clearance.rise_to_stance_margin_m"});
  EXPECT_FALSE(c.then.clearance.rise_to_stance_height);
  EXPECT_TRUE(c.now.clearance.rise_to_stance_height);
}

// A log from before the softer force difference control off the plan replays with the
// stabilizer's value in every double support.
TEST(MigrateParams, ALogFromBeforeTheOffPlanForceDifferenceDampingGetsTheStabilizersValue) {
  const ThenAndNow c = replayed_without({"controller.off_plan.force_difference_damping_ns_m"});
  EXPECT_FALSE(c.then.off_plan.force_difference_damping_ns_m.has_value());
  EXPECT_GT(*c.now.off_plan.force_difference_damping_ns_m, 0.0);
}

// A log from before the wider ground following off the plan replays with the stabilizer's
// fraction for every foot.
TEST(MigrateParams, ALogFromBeforeTheOffPlanGroundFollowingFractionGetsTheStabilizersFraction) {
  const ThenAndNow c = replayed_without({"controller.off_plan.ground_follow_cop_fraction"});
  EXPECT_FALSE(c.then.off_plan.ground_follow_cop_fraction.has_value());
  EXPECT_GT(*c.now.off_plan.ground_follow_cop_fraction, 0.0);
}

// The slid-off rise came in version 7 (off by default) and went in version 8: a log that walked
// with it off replays without a note about it, one that walked with it on gets a note; either way
// the contact estimate takes the URDF's foot mass, as those builds did.
TEST(MigrateParams, AVersion7LogsSlidOffRiseIsDroppedAndItsFootMassIsTheUrdfs) {
  for (const char* value : {"0", "0.005"}) {
    ParamSet v7 = without({"controller.reactive.sensor_foot_mass_kg"}, 7);
    v7.add("controller.clearance.slid_off_m", value, "v7.mcap (params metadata)");
    const std::vector<std::string> notes = migrate_params(v7, 7, "v7.mcap");
    EXPECT_FALSE(v7.has("controller.clearance.slid_off_m"));
    EXPECT_EQ(bind_controller_params(v7).reactive.sensor_foot_mass_kg, 0.0);
    std::size_t about_slid_off = 0;
    for (const std::string& n : notes) about_slid_off += n.find("slid_off_m") != std::string::npos;
    EXPECT_EQ(about_slid_off, std::string(value) == "0" ? 0u : 1u) << value;
  }
}

// The lead at the rim off the plan: version 5 removed it, version 6 brought it back. A version-5
// log (its build walked without it) replays without it, with a note; a version-4 log keeps the
// value it has, without a note.
TEST(MigrateParams, AVersion5LogReplaysWithoutTheLeadAtTheRimAVersion4LogKeepsIt) {
  const std::string key = "controller.off_plan.lead_at_rim";
  ParamSet v5 = without({key}, 5);
  const std::vector<std::string> notes = migrate_params(v5, 5, "v5.mcap");
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_NE(notes[0].find(key), std::string::npos) << notes[0];
  EXPECT_FALSE(bind_controller_params(v5).off_plan.lead_at_rim);
  EXPECT_TRUE(bind_controller_params(current()).off_plan.lead_at_rim);
  for (const char* value : {"true", "false"}) {
    ParamSet v4 = without({key}, 4);
    v4.add(key, value, "v4.mcap (params metadata)");
    const ParamSet before = v4;
    EXPECT_TRUE(migrate_params(v4, 4, "v4.mcap").empty()) << value;
    EXPECT_EQ(v4, before) << value;
  }
}

// A log of schema version 3 has the two additions that version 4 removed: dropped, with a note
// for each that was on (it walked with it; this build cannot) and none for each that was off.
TEST(MigrateParams, AVersion3LogsRemovedAdditionsAreDroppedWithANoteWhenTheyWereOn) {
  const std::vector<std::pair<std::string, std::string>> on = {
      {"controller.clearance.rise_wait_max_extension", "0.95"},
      {"controller.ik_clamp_to_limits", "true"}};
  ParamSet log = current();
  for (const auto& [k, v] : on) log.add(k, v, "v3.mcap (params metadata)");
  const std::vector<std::string> notes = migrate_params(log, 3, "v3.mcap");
  ASSERT_EQ(notes.size(), on.size());
  for (std::size_t i = 0; i < on.size(); ++i) {
    EXPECT_FALSE(log.has(on[i].first)) << on[i].first;
    EXPECT_EQ(notes[i].rfind("v3.mcap: parameter " + on[i].first + " = " + on[i].second +
                                 " was removed in parameter schema version 4: ", 0),
              0u)
        << notes[i];
  }
  EXPECT_EQ(log.size(), current().size());
  EXPECT_NO_THROW(bind_controller_params(log));
  ParamSet off = current();
  for (const auto& [k, v] : on) off.add(k, removed_as(k), "v3.mcap (params metadata)");
  EXPECT_TRUE(migrate_params(off, 3, "v3.mcap").empty());
  EXPECT_EQ(off, current());
}

// The replan at detection was added off and turned on later: a log from before it replays off.
TEST(MigrateParams, ALogFromBeforeTheReplanOnContactReplansAtReleaseOrLanding) {
  const ThenAndNow c = replayed_without({"controller.reactive.replan_on_contact"});
  EXPECT_FALSE(c.then.reactive.replan_on_contact);
  EXPECT_TRUE(c.now.reactive.replan_on_contact);
}

// Before version 1 an off-plan gain of 0 meant another key's value: it is read as `inherit`,
// which means the same, whatever the number's spelling; other values stay.
TEST(MigrateParams, AZeroThatMeantAnotherKeysValueIsReadAsInherit) {
  const std::vector<std::string> keys = {"controller.off_plan.damping_nms_rad",
                                         "controller.off_plan.force_difference_damping_ns_m",
                                         "controller.off_plan.ground_follow_cop_fraction",
                                         "controller.off_plan.tilted_damping_nms_rad"};
  ParamSet old_log = without({});
  old_log.override(version_0_name(keys[0]), "0", "old.mcap (params metadata)");
  old_log.override(version_0_name(keys[1]), "0.0", "old.mcap (params metadata)");
  old_log.override(version_0_name(keys[2]), "0", "old.mcap (params metadata)");
  old_log.override(version_0_name(keys[3]), "0e0", "old.mcap (params metadata)");
  const std::vector<std::string> notes = migrate_params(old_log, 0, "old.mcap");
  ASSERT_EQ(notes.size(), keys.size());
  EXPECT_EQ(
      notes[0],
      "old.mcap: parameter " + version_0_name(keys[0]) +
          " = 0 meant the stabilizer's damping_nms_rad before parameter schema version 1: read as inherit");
  for (const std::string& k : keys) {
    EXPECT_EQ(old_log.value_text(k), "inherit") << k;
    EXPECT_NE(old_log.source(k).find("old.mcap (params metadata)"), std::string::npos) << old_log.source(k);
  }
  const controller::ControllerParams c = bind_controller_params(old_log);
  EXPECT_FALSE(c.off_plan.damping_nms_rad.has_value());
  EXPECT_FALSE(c.off_plan.force_difference_damping_ns_m.has_value());
  EXPECT_FALSE(c.off_plan.ground_follow_cop_fraction.has_value());
  EXPECT_FALSE(c.off_plan.tilted_damping_nms_rad.has_value());

  ParamSet kept = without({});
  kept.override(version_0_name(keys[0]), "300", "old.mcap (params metadata)");
  EXPECT_TRUE(migrate_params(kept, 0, "old.mcap").empty());
  EXPECT_EQ(kept.value_text(keys[0]), "300");
}

TEST(MigrateParams, ALogOfThisVersionIsLeftAsItIs) {
  ParamSet log = current();
  const ParamSet before = log;
  EXPECT_TRUE(migrate_params(log, kParamSchemaVersion, "new.mcap").empty());
  EXPECT_EQ(log, before);
  // Its values mean what they say: a 0 of this version is not rewritten (and is out of range).
  log.override("controller.off_plan.damping_nms_rad", "0", "new.mcap (params metadata)");
  EXPECT_TRUE(migrate_params(log, kParamSchemaVersion, "new.mcap").empty());
  EXPECT_EQ(log.value_text("controller.off_plan.damping_nms_rad"), "0");
  EXPECT_THROW(bind_controller_params(log), InputError);
  // A key this version's log lacks still gets its default (one added since, keeping the behaviour).
  ParamSet short_log = current();
  short_log = [&] {
    std::vector<ParamEntry> kept;
    for (const ParamEntry& e : short_log.entries()) {
      if (e.key != "controller.release.retreat_m") kept.push_back(e);
    }
    return from_entries(kept);
  }();
  EXPECT_EQ(migrate_params(short_log, kParamSchemaVersion, "new.mcap").size(), 1u);
  EXPECT_TRUE(short_log.has("controller.release.retreat_m"));
}

TEST(MigrateParams, ANewerVersionIsRefusedNamingTheLog) {
  ParamSet log = current();
  try {
    migrate_params(log, kParamSchemaVersion + 1, "future.mcap");
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("future.mcap: parameter schema version " + std::to_string(kParamSchemaVersion + 1) +
                     " is newer"),
              std::string::npos)
        << m;
  }
  EXPECT_THROW(migrate_params(log, -1, "bad.mcap"), InputError);
}

}  // namespace
}  // namespace biped::app
