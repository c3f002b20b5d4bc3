// Tests of controller/foot_rolling (eqs. (6)-(7)) driven by a walk schedule the way the
// controller drives it (phase change, lift-off / touch-down, then update): flat feet without
// rolling pitches; the rear foot up on its toe to the toe-off pitch at lift-off; the heel-strike
// pitch at the planned landing, moving with a delayed landing; after a touch-down the foot turns
// flat about its heel by the middle of the double support; no toe-off from side-by-side feet.
#include "controller/foot_rolling.h"

#include <gtest/gtest.h>

#include "controller/walking_params.h"
#include "robot/sensor_frame.h"

namespace biped::controller {
namespace {

constexpr double kDt = kControlPeriod_s;
constexpr double kHalfLength = 0.1086;  // HRP-2's sole (foot_geometry_test)
const Eigen::Vector3d kToe(kHalfLength, 0.0, 0.0);
const Eigen::Vector3d kHeel(-kHalfLength, 0.0, 0.0);

RollingParams rolling(double toe_off, double heel_strike) {
  RollingParams p;
  p.toe_off_pitch_rad = toe_off;
  p.heel_strike_pitch_rad = heel_strike;
  return p;
}

// Two steps of 0.25 m from side-by-side feet: stand (200 ticks), first shift (120), right swings
// (phase 2, 140 ticks), double support (phase 3, 40), left swings (phase 4), double support,
// closing step (phase 6), final shift (phase 7, 160), stand.
class Walker {
 public:
  explicit Walker(const RollingParams& p, double right_x_m = 0.0) : roll(p, kHalfLength) {
    WalkPlanParams w;
    w.enabled = true;
    w.steps = 2;
    w.step_lengths_m = {0.25};
    const std::array<Eigen::Vector3d, 2> feet{Eigen::Vector3d(right_x_m, -0.105, 0.0),
                                              Eigen::Vector3d(0.0, 0.105, 0.0)};
    const std::array<Eigen::Vector3d, 2> ankle{Eigen::Vector3d(-0.0153, 0.01, 0.105),
                                               Eigen::Vector3d(-0.0153, -0.01, 0.105)};
    schedule.build(w, 0.6, 0.8, feet, ankle);
    sole_x = {right_x_m, 0.0};
  }

  double t() const { return static_cast<double>(tick) * kDt; }
  RollingInput input(double t_s) const { return {t_s, &schedule, touched, last_landed, sole_x}; }

  /// One controller tick: a phase that is over ends (a single support without a detected
  /// contact lands its foot now), the next begins, then the rolling of the tick.
  void step() {
    if (schedule.phase_over()) {
      const WalkPhaseSpec& prev = schedule.current();
      if (prev.type == WalkPhase::kSingleSupport && !touched) land(prev.swing_foot);
      touched = false;
      schedule.enter_next(tick);
      if (schedule.current().type == WalkPhase::kSingleSupport)
        roll.on_lift_off(schedule.current().swing_foot);
    }
    roll.update(input(t()));
    schedule.count_tick();
    ++tick;
  }
  /// A contact detected this tick (before its update, as in the controller).
  void contact() {
    land(schedule.swing_foot());
    touched = true;
    schedule.end_single_support(t(), ReactiveParams{}.timing(kDt));
  }
  /// Runs until the first tick of phase `index` has been done.
  void until_phase(std::size_t index) {
    while (schedule.index() < index) step();
  }

  FootRolling roll;
  WalkSchedule schedule;
  std::array<double, 2> sole_x{};
  int last_landed = -1;
  bool touched = false;
  std::uint64_t tick = 0;

 private:
  void land(int foot) {
    roll.on_touch_down(foot, t());
    sole_x[static_cast<std::size_t>(foot)] = schedule.landing_footprint().sole_m.x();
    last_landed = foot;
  }
};

TEST(FootRolling, WithZeroPitchesTheFeetStayFlatAboutTheirCentres) {
  Walker w(rolling(0.0, 0.0));
  while (!w.schedule.finished()) {
    w.step();
    for (int f = 0; f < 2; ++f) {
      ASSERT_EQ(w.roll.pitch_rad(f), 0.0) << w.tick;
      ASSERT_EQ(w.roll.pivot_m(f), Eigen::Vector3d::Zero()) << w.tick;
    }
  }
}

TEST(FootRolling, TheRearFootRisesOnItsToeToTheToeOffPitchAtLiftOff) {
  Walker w(rolling(0.2, -0.15));
  w.until_phase(3);  // the right foot has landed 0.25 m ahead; the left swings next
  const double t0 = w.schedule.phase_start_s();
  double previous = 0.0;
  for (int k = 0; k < 40; ++k) {
    w.roll.update(w.input(t0 + k * kDt));
    const double pitch = w.roll.pitch_rad(kLeft);
    EXPECT_EQ(w.roll.pivot_m(kLeft), kToe) << k;
    if (k < 20) {
      EXPECT_EQ(pitch, 0.0) << k;  // flat until the middle of the double support
    } else if (k > 20) {
      EXPECT_GT(pitch, previous) << k;
    }
    previous = w.roll.pitch_rad(kLeft);
  }
  // At the double support's end, the lift-off:
  w.roll.update(w.input(w.schedule.phase_end_s()));
  EXPECT_NEAR(w.roll.pitch_rad(kLeft), 0.2, 1e-12);
  EXPECT_EQ(w.roll.pivot_m(kLeft), kToe);
  // Walked tick by tick, the swing starts from the pitch the foot had at its lift-off and turns
  // toward the heel strike: no jump.
  while (w.schedule.index() < 4) {
    previous = w.roll.pitch_rad(kLeft);
    w.step();
  }
  EXPECT_NEAR(w.roll.pitch_rad(kLeft), previous, 1e-12);
  EXPECT_GT(previous, 0.19);
  EXPECT_EQ(w.roll.pivot_m(kLeft), kToe);
}

TEST(FootRolling, TheSwingFootReachesTheHeelStrikePitchAtThePlannedLanding) {
  Walker w(rolling(0.2, -0.15));
  w.until_phase(2);  // the right foot lifts off from beside the left one: flat, no toe-off
  const double t0 = w.schedule.phase_start_s();
  EXPECT_EQ(w.roll.pitch_rad(kRight), 0.0);
  EXPECT_EQ(w.roll.pivot_m(kRight), kToe);
  EXPECT_EQ(w.roll.pitch_rad(kLeft), 0.0);  // the stance foot
  EXPECT_EQ(w.roll.pivot_m(kLeft), Eigen::Vector3d::Zero());
  w.roll.update(w.input(t0 + 70 * kDt));
  EXPECT_LT(w.roll.pivot_m(kRight).x(), kHalfLength);  // on its way from the toe to the heel
  EXPECT_GT(w.roll.pivot_m(kRight).x(), -kHalfLength);
  const double t_land = w.schedule.planned_landing_s();
  EXPECT_NEAR(t_land - t0, 0.7, 1e-12);
  w.roll.update(w.input(t_land));
  EXPECT_NEAR(w.roll.pitch_rad(kRight), -0.15, 1e-12);
  EXPECT_EQ(w.roll.pivot_m(kRight), kHeel);
  // A release delays the landing by 10 ticks: the heel strike moves with it.
  w.schedule.delay_landing(10);
  w.roll.update(w.input(t_land));
  EXPECT_GT(w.roll.pitch_rad(kRight), -0.15 + 1e-4);
  w.roll.update(w.input(w.schedule.planned_landing_s()));
  EXPECT_NEAR(w.roll.pitch_rad(kRight), -0.15, 1e-12);
  EXPECT_EQ(w.roll.pivot_m(kRight), kHeel);
}

TEST(FootRolling, AfterTouchDownTheFootTurnsFlatAboutItsHeelByTheMiddleOfTheDoubleSupport) {
  Walker w(rolling(0.2, -0.15));
  w.until_phase(2);
  while (w.schedule.tick_in_phase() < 120) w.step();
  // The contact 0.1 s early: the pitch the foot has stays while the single support ends.
  const double touch_pitch = w.roll.pitch_rad(kRight);
  ASSERT_LT(touch_pitch, -0.01);
  w.contact();
  w.step();
  EXPECT_EQ(w.roll.pitch_rad(kRight), touch_pitch);
  EXPECT_EQ(w.roll.pivot_m(kRight), kHeel);
  // The double support (0.2 + 2 x 0.1 s by eq. (16)): flat about the heel by its middle.
  w.step();
  ASSERT_EQ(w.schedule.index(), 3u);
  ASSERT_EQ(w.schedule.current().ticks, 80);
  const double mid = w.schedule.phase_start_s() + 40 * kDt;
  double previous = touch_pitch;
  for (int k = 0; k < 40; ++k) {  // the ticks before the middle; the first one is done
    EXPECT_EQ(w.roll.pivot_m(kRight), kHeel) << k;
    EXPECT_GT(w.roll.pitch_rad(kRight), previous) << k;
    EXPECT_LT(w.roll.pitch_rad(kRight), 0.0) << k;
    previous = w.roll.pitch_rad(kRight);
    w.step();
  }
  EXPECT_NEAR(w.t() - kDt, mid, 1e-12);  // the tick just done
  EXPECT_EQ(w.roll.pitch_rad(kRight), 0.0);
  EXPECT_EQ(w.roll.pivot_m(kRight), Eigen::Vector3d::Zero());
}

TEST(FootRolling, NoToeOffFromBesideOrJustBehindTheOtherFoot) {
  for (double right_x : {0.0, -0.04}) {
    Walker w(rolling(0.2, -0.15), right_x);
    w.until_phase(2);  // through the first shift, whose next swing is the right foot's
    EXPECT_EQ(w.roll.pitch_rad(kRight), 0.0) << right_x;
  }
  Walker behind(rolling(0.2, -0.15), -0.06);  // more than 5 cm behind: up on its toe
  behind.until_phase(2);
  EXPECT_GT(behind.roll.pitch_rad(kRight), 0.19);
}

}  // namespace
}  // namespace biped::controller
