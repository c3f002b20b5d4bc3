#include "controller/walking_params.h"

#include <cmath>
#include <sstream>
#include <string>

#include "base/range_check.h"

namespace biped::controller {
namespace {

void check(bool ok, const std::string& key, double value, const std::string& expected) {
  check_input(ok, key, value, expected);
}

void range(const std::string& key, double v, double lo, double hi) { check_range(key, v, lo, hi); }

}  // namespace

void WalkPlanParams::validate() const {
  range("walk.start_s", start_s, 0.0, 100.0);
  check(steps >= 0 && steps <= 1000, "walk.steps", steps, "an integer in [0, 1000]");
  check(!step_lengths_m.empty(), "walk.step_lengths_m", 0, "at least one value");
  for (double l : step_lengths_m) range("walk.step_lengths_m", l, -0.5, 0.5);
  range("walk.step_width_m", step_width_m, 0.1, 0.5);
  range("walk.single_support_s", single_support_s, 0.2, 5.0);
  range("walk.double_support_s", double_support_s, 0.0, 5.0);
  check(first_swing_foot == 0 || first_swing_foot == 1, "walk.first_swing_foot", first_swing_foot,
        "right or left");
}

void StabilizerParams::validate() const { params::check(*this, "controller.stabilizer"); }

void ReactiveParams::validate() const {
  const std::string p = "controller.reactive.";
  params::check(*this, "controller.reactive");
  range(p + "horizontal_release_m", horizontal_release_m, 0.0, horizontal_detect_m);
  range(p + "vertical_release_n", vertical_release_n, 0.0, vertical_detect_n);
  swing_gains().validate();
  detector().validate();
}

FootAdmittanceGains ReactiveParams::swing_gains() const {
  FootAdmittanceGains g;
  for (int i = 0; i < 2; ++i) {
    g.axis[static_cast<std::size_t>(i)] = {swing_mass_kg, swing_damping_ns_m, swing_stiffness_n_m, swing_force_gain};
  }
  g.axis[2] = {swing_mass_kg, swing_damping_ns_m, swing_stiffness_n_m, 0.0};
  return g;
}

FootAdmittanceGains ReactiveParams::descent_gains() const {
  FootAdmittanceGains g = swing_gains();
  g.axis[2].force_gain = landing_vertical_force_gain;
  return g;
}

FootAdmittanceGains ReactiveParams::stance_gains() const {
  FootAdmittanceGains g;
  for (auto& a : g.axis) a = {swing_mass_kg, swing_damping_ns_m, swing_stiffness_n_m, 0.0};
  return g;
}

ContactDetectorParams ReactiveParams::detector() const {
  ContactDetectorParams d;
  d.horizontal_detect_m = horizontal_detect_m;
  d.horizontal_release_m = horizontal_release_m;
  d.horizontal_release_ticks = horizontal_release_ticks;
  d.vertical_detect_n = vertical_detect_n;
  d.vertical_release_n = vertical_release_n;
  d.min_hold_ticks = min_hold_ticks;
  return d;
}

SupportTimingParams ReactiveParams::timing(double control_period_s) const {
  SupportTimingParams t;
  t.dt_s = control_period_s;
  // Eq. (16) as the text means it (the rolling time kept) and its mirror for a late contact, or
  // as printed.
  t.rule = early_double_support == "as_printed" ? NextDoubleSupportRule::kPaperEq16 : NextDoubleSupportRule::kKeepRollingEnd;
  t.min_next_double_support_s = min_next_double_support_s;
  t.late_rule = late_double_support == "as_printed" ? LateDoubleSupportRule::kPaperEq16
                                                    : LateDoubleSupportRule::kShortenByTwiceTheDelay;
  t.min_late_double_support_s = min_late_double_support_s;
  // A contact one tick early is early. A late one counts from landing_time_tolerance_s on, as
  // for the landing phase: a landing a few ticks late (a held foot, a small retreat) keeps the
  // planned double support (docs/experiments.md).
  t.early_tolerance_s = 0.5 * control_period_s;
  t.late_tolerance_s = landing_time_tolerance_s;
  return t;
}

void ControllerParams::validate() const {
  params::check(*this, kKeyPrefix);
  // What involves several fields, and what the parts check of their own.
  pattern.validate();
  swing.validate();
  rolling.validate();
  attitude.validate();
  stabilizer.validate();
  reactive.validate();
}

ControllerParams ControllerParams::with_additions_applied() const {
  ControllerParams p = *this;
  auto keep = [&](const char* name, bool& enabled) { enabled = enabled && (additions == "all" || additions == name); };
  keep("release", p.release.enabled);
  keep("clearance", p.clearance.enabled);
  keep("landing", p.landing.enabled);
  keep("off_plan", p.off_plan.enabled);
  keep("ground_follow", p.ground_follow.enabled);
  return p;
}

}  // namespace biped::controller
