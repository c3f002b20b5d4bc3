#include "controller/walking_params.h"

#include <gtest/gtest.h>

#include <map>
#include <set>
#include <string>
#include <vector>

#include "base/input_error.h"

namespace biped::controller {
namespace {

template <class P>
std::string error_of(const P& p) {
  try {
    p.validate();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(WalkingParams, DefaultsAreValid) {
  EXPECT_EQ(error_of(ControllerParams{}), "");
  EXPECT_EQ(error_of(WalkPlanParams{}), "");
}

TEST(WalkingParams, BadValuesNameTheirKeyAndRange) {
  ControllerParams c;
  c.com_height_m = 1.5;
  EXPECT_NE(error_of(c).find("controller.com_height_m = 1.5"), std::string::npos) << error_of(c);
  c = ControllerParams{};
  c.stabilizer.damping_nms_rad = -3;
  EXPECT_NE(error_of(c).find("controller.stabilizer.damping_nms_rad"), std::string::npos);
  c = ControllerParams{};
  c.lookahead_steps = 0;
  EXPECT_NE(error_of(c).find("controller.lookahead_steps"), std::string::npos);
  c = ControllerParams{};
  c.off_plan.force_difference_damping_ns_m = 5.0;  // at least 10, or inherit
  EXPECT_NE(error_of(c).find("controller.off_plan.force_difference_damping_ns_m = 5"), std::string::npos)
      << error_of(c);
  c.off_plan.force_difference_damping_ns_m.reset();  // inherit: the stabilizer's
  EXPECT_EQ(error_of(c), "");
  c.off_plan.ground_follow_cop_fraction = 1.5;  // a fraction of the sole
  EXPECT_NE(error_of(c).find("controller.off_plan.ground_follow_cop_fraction = 1.5"), std::string::npos)
      << error_of(c);
  // 0 is no longer "the stabilizer's" (inherit says that): a fraction above 0.
  c.off_plan.ground_follow_cop_fraction = 0.0;
  EXPECT_NE(error_of(c).find("controller.off_plan.ground_follow_cop_fraction = 0: expected a number in (0, 1] "
                             "or inherit (= controller.ground_follow.cop_fraction)"),
            std::string::npos)
      << error_of(c);
  c.off_plan.ground_follow_cop_fraction.reset();
  EXPECT_EQ(error_of(c), "");
  c = ControllerParams{};
  c.reactive.horizontal_release_m = 0.02;  // above horizontal_detect_m: no hysteresis
  EXPECT_NE(error_of(c).find("controller.reactive.horizontal_release_m = 0.02: expected a number in [0, 0.012]"),
            std::string::npos)
      << error_of(c);
  c = ControllerParams{};
  c.swing.stop_time_s = 0.0;  // a nested group: named by its dotted key
  EXPECT_NE(error_of(c).find("controller.swing.stop_time_s = 0: expected a number in (0, 1]"), std::string::npos)
      << error_of(c);
  WalkPlanParams w;
  w.single_support_s = 0.0;
  EXPECT_NE(error_of(w).find("walk.single_support_s"), std::string::npos);
  w = WalkPlanParams{};
  w.step_lengths_m.clear();
  EXPECT_NE(error_of(w).find("walk.step_lengths_m"), std::string::npos);
}

// The declarations: every parameter once, with a doc, and the unit its name says.
TEST(WalkingParams, EveryParameterIsDeclaredOnceWithADoc) {
  const std::vector<params::Description> d = params::describe(ControllerParams{}, ControllerParams::kKeyPrefix);
  std::set<std::string> keys;
  std::size_t fields = 0;
  for (const params::Description& e : d) {
    EXPECT_TRUE(keys.insert(e.key).second) << e.key << " declared twice";
    EXPECT_FALSE(e.doc.empty()) << e.key;
    EXPECT_EQ(e.key.rfind("controller.", 0), 0u) << e.key;
    if (!e.group) ++fields;
  }
  EXPECT_EQ(fields, 110u);  // 99; since the additions became groups, `additions` and 5 `enabled`; the eq. (16) rules; observe_only; attitude.ideal gone; two additions removed (schema 4); the foot model (2); pattern.replan_from; clearance.slid_off_m (gone in schema 8); reactive.sensor_foot_mass_kg; release.retreat_on_held_contact
  EXPECT_TRUE(keys.count("controller.off_plan.damping_nms_rad"));
  EXPECT_TRUE(keys.count("controller.stabilizer"));
  // Not parameters (set by the code that builds the parts): not declared.
  EXPECT_FALSE(keys.count("controller.swing.dt_s"));
  EXPECT_FALSE(keys.count("controller.pattern.com_height_m"));
}

// The optional gains inherit what their declaration names.
TEST(WalkingParams, TheOffPlanGainsAreOptionalAndSayWhatTheyInherit) {
  std::map<std::string, std::string> inherits;
  for (const params::Description& e : params::describe(ControllerParams{}, ControllerParams::kKeyPrefix)) {
    if (e.kind == params::Kind::kOptionalNumber) inherits[e.key] = e.inherits;
  }
  const std::map<std::string, std::string> want = {
      {"controller.off_plan.damping_nms_rad", "controller.stabilizer.damping_nms_rad"},
      {"controller.off_plan.force_difference_damping_ns_m", "controller.stabilizer.force_difference_damping_ns_m"},
      {"controller.off_plan.ground_follow_cop_fraction", "controller.ground_follow.cop_fraction"},
      {"controller.off_plan.tilted_damping_nms_rad", "controller.off_plan.damping_nms_rad"}};
  EXPECT_EQ(inherits, want);
}

}  // namespace
}  // namespace biped::controller

namespace biped::controller {
namespace {

// `additions` selects which of the groups beyond the paper act: none is the paper's method, one
// name the paper's method plus that one; a group's own `enabled` switches it off in any case.
TEST(WalkingParams, AdditionsSelectTheGroupsBeyondThePaper) {
  auto enabled = [](const ControllerParams& c) {
    return std::vector<bool>{c.release.enabled, c.clearance.enabled, c.landing.enabled, c.off_plan.enabled,
                             c.ground_follow.enabled};
  };
  ControllerParams c;
  EXPECT_EQ(enabled(c.with_additions_applied()), std::vector<bool>({true, true, true, true, true}));
  c.additions = "none";
  EXPECT_EQ(enabled(c.with_additions_applied()), std::vector<bool>({false, false, false, false, false}));
  c.additions = "landing";
  EXPECT_EQ(enabled(c.with_additions_applied()), std::vector<bool>({false, false, true, false, false}));
  c.additions = "all";
  c.ground_follow.enabled = false;
  EXPECT_EQ(enabled(c.with_additions_applied()), std::vector<bool>({true, true, true, true, false}));
  // Only the switches change: the values stay for `biped params` and the log.
  EXPECT_EQ(c.with_additions_applied().ground_follow.gain_1_s, c.ground_follow.gain_1_s);
  c.additions = "everything";
  EXPECT_THROW(c.validate(), InputError);
}

}  // namespace
}  // namespace biped::controller

namespace biped::controller {
namespace {

// Eq. (16) as the text means it (the default) or as printed, after an early and a late contact.
TEST(WalkingParams, TheDoubleSupportRulesOfEq16AreOneKeyEach) {
  ReactiveParams r;
  EXPECT_EQ(r.timing(kControlPeriod_s).rule, NextDoubleSupportRule::kKeepRollingEnd);
  EXPECT_EQ(r.timing(kControlPeriod_s).late_rule, LateDoubleSupportRule::kShortenByTwiceTheDelay);
  r.early_double_support = "as_printed";
  r.late_double_support = "as_printed";
  EXPECT_EQ(r.timing(kControlPeriod_s).rule, NextDoubleSupportRule::kPaperEq16);
  EXPECT_EQ(r.timing(kControlPeriod_s).late_rule, LateDoubleSupportRule::kPaperEq16);
  // An early contact 0.2 s before a planned landing at 0.7 s with T_ds 0.2 s: as printed the next
  // double support is 2 (T_land - T_contact) = 0.4 s; the default keeps the rolling: 0.6 s.
  const SupportTiming t{0.7, 0.7, 0.2, 0.7};
  const double printed = update_support_timing(t, 0.5, 0.5, r.timing(kControlPeriod_s)).timing.next_double_support_s;
  const double kept = update_support_timing(t, 0.5, 0.5, ReactiveParams{}.timing(kControlPeriod_s)).timing.next_double_support_s;
  EXPECT_NEAR(printed, 0.4, 1e-12);
  EXPECT_NEAR(kept, 0.6, 1e-12);
  r.late_double_support = "twice";
  ControllerParams c;
  c.reactive = r;
  EXPECT_THROW(c.validate(), InputError);
}

}  // namespace
}  // namespace biped::controller
