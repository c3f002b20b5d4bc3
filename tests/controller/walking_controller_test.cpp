// The walking controller fed by the real simulator: plan, phases, telemetry invariants, and no
// heap allocation inside a tick.
#include "controller/walking_controller.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>
#include <vector>

#include "robot/urdf_loader.h"
#include "sim/simulation.h"

#include "tests/support/alloc_counter.h"

namespace {
using biped::test::g_allocations;
using biped::test::g_counting;
}  // namespace


namespace biped::controller {
namespace {

const RobotModel& model() {
  static const RobotModel m = load_urdf_file("data/hrp2/hrp2.urdf");
  return m;
}

WalkPlanParams flat_walk(int steps) {
  WalkPlanParams w;
  w.enabled = true;
  w.steps = steps;
  w.step_lengths_m = {0.25, 0.25, 0.3};
  return w;
}

// Noise-free sensors: the plans below start from the measured stance and are compared exactly.
sim::SimSetup setup() {
  sim::SimSetup s;
  s.params.sensor_noise = false;
  s.initial_q_rad = half_sitting_posture();
  return s;
}

TEST(WalkingController, FootstepPlanFollowsTheWalkSectionAndEndsSideBySide) {
  sim::Simulation sim(model(), setup());
  WalkingController c(model(), ControllerParams{}, flat_walk(4));
  c.step(sim.sensors());
  const auto& fp = c.footprints();
  ASSERT_EQ(fp.size(), 2u + 4u + 1u);  // initial stance, 4 footprints, closing step
  EXPECT_EQ(fp[2].foot, kRight);
  EXPECT_EQ(fp[3].foot, kLeft);
  EXPECT_NEAR(fp[2].sole_m.x() - fp[0].sole_m.x(), 0.25, 1e-12);
  EXPECT_NEAR(fp[3].sole_m.x() - fp[2].sole_m.x(), 0.25, 1e-12);
  EXPECT_NEAR(fp[4].sole_m.x() - fp[3].sole_m.x(), 0.30, 1e-12);
  EXPECT_NEAR(fp[5].sole_m.x() - fp[4].sole_m.x(), 0.30, 1e-12);
  // The closing step puts the trailing foot beside the leading one.
  EXPECT_EQ(fp[6].foot, kRight);
  EXPECT_NEAR(fp[6].sole_m.x(), fp[5].sole_m.x(), 1e-12);
  // Width between the ankles as requested.
  EXPECT_NEAR(c.planned_distance_m(), 1.1, 1e-9);
  // Phases: stand, first shift, then single/double support per landing, final stand.
  const auto& ph = c.phases();
  ASSERT_EQ(ph.size(), 2u + 2u * 5u + 1u);
  EXPECT_EQ(ph[2].type, WalkPhase::kSingleSupport);
  EXPECT_EQ(ph[2].ticks, 140);
  EXPECT_EQ(ph[3].ticks, 40);
  EXPECT_EQ(ph.back().type, WalkPhase::kStand);
}

TEST(WalkingController, TelemetryIsConsistentWhileWalking) {
  sim::Simulation sim(model(), setup());
  WalkingController c(model(), ControllerParams{}, flat_walk(3));
  int singles = 0;
  for (int k = 0; k < 1400; ++k) {
    const ControllerOutput& out = c.step(sim.sensors());
    const Telemetry& t = out.telemetry;
    ASSERT_EQ(t.tick, static_cast<std::uint64_t>(k));
    // The reference ZMP is always inside the support polygon's bounding box.
    ASSERT_GE(t.ref_zmp_m[0], t.support_min_m[0] - 1e-9) << "tick " << k;
    ASSERT_LE(t.ref_zmp_m[0], t.support_max_m[0] + 1e-9) << "tick " << k;
    ASSERT_GE(t.ref_zmp_m[1], t.support_min_m[1] - 1e-9) << "tick " << k;
    ASSERT_LE(t.ref_zmp_m[1], t.support_max_m[1] + 1e-9) << "tick " << k;
    ASSERT_EQ(t.ik_converged, 1) << "tick " << k;
    ASSERT_LT(t.ik_com_residual_m, 1e-6);
    if (t.phase == static_cast<int>(WalkPhase::kSingleSupport)) {
      ++singles;
      // The swing foot is up, the stance foot carries the robot.
      ASSERT_TRUE(t.swing_foot == kRight || t.swing_foot == kLeft);
    }
    for (double q : out.command.q_des_rad) ASSERT_TRUE(std::isfinite(q));
    sim.step(out.command);
  }
  // Each single support lasts its planned 0.7 s, plus the tick or two until the landing is
  // felt (the foot reaches the ground exactly at the planned time; eq. (15) extends until then).
  EXPECT_GE(singles, 4 * 140);
  EXPECT_LE(singles, 4 * 143);
  EXPECT_TRUE(c.walk_finished());
  EXPECT_EQ(c.steps_completed(), 4);
}

// The mass below the ankle sensors in the contact force estimate: the URDF's sole link unless a
// calibration's fit is given (controller.reactive.sensor_foot_mass_kg, what `biped calib --out`
// writes). Fed the same sensor frames, a controller given 0.5 kg more sees the swinging foot
// pushed up by that weight: its vertical admittance moves while the foot comes down, and nothing
// differs before the first lift-off.
TEST(WalkingController, TheContactEstimateUsesTheCalibratedFootMassWhenGiven) {
  sim::Simulation sim(model(), setup());
  WalkingController urdf(model(), ControllerParams{}, flat_walk(2));
  ControllerParams p;
  p.reactive.sensor_foot_mass_kg = urdf.geometry().foot_mass_kg + 0.5;
  WalkingController fitted(model(), p, flat_walk(2));
  EXPECT_NEAR(urdf.geometry().foot_mass_kg, 1.639, 1e-3);
  EXPECT_EQ(fitted.geometry().foot_mass_kg, p.reactive.sensor_foot_mass_kg);
  bool lifted = false;
  double largest = 0.0;
  for (int k = 0; k < 1200; ++k) {
    const SensorFrame frame = sim.sensors();
    const ControllerOutput& a = urdf.step(frame);
    const Telemetry ta = a.telemetry;
    const Telemetry tb = fitted.step(frame).telemetry;
    lifted = lifted || ta.phase == static_cast<int>(WalkPhase::kSingleSupport);
    for (std::size_t i = 0; i < ta.admittance_m.size(); ++i) {
      if (!lifted) {
        ASSERT_EQ(ta.admittance_m[i], tb.admittance_m[i]) << "tick " << k;
      }
      largest = std::max(largest, std::fabs(ta.admittance_m[i] - tb.admittance_m[i]));
    }
    sim.step(a.command);
  }
  EXPECT_TRUE(lifted);
  EXPECT_GT(largest, 1e-4);
}

TEST(WalkingController, InwardOffsetMovesThePlannedSingleSupportZmpTowardTheOtherFoot) {
  // The planned (ideal) ZMP in the middle of each single support of a flat walk, with and
  // without zmp_inward_offset_m: it moves by the offset toward the swing foot's side (the
  // midline), and not forward.
  auto mid_single_support_zmp = [](double inward_m) {
    sim::Simulation sim(model(), setup());
    ControllerParams p;
    p.zmp_inward_offset_m = inward_m;
    WalkingController c(model(), p, flat_walk(2));
    std::vector<std::array<double, 3>> out;  // x, y, stance side (+1 left, -1 right)
    int in_single = 0;
    for (int k = 0; k < 1000; ++k) {
      const ControllerOutput& o = c.step(sim.sensors());
      const Telemetry& t = o.telemetry;
      in_single = t.phase == static_cast<int>(WalkPhase::kSingleSupport) ? in_single + 1 : 0;
      if (in_single == 70) out.push_back({t.ideal_zmp_m[0], t.ideal_zmp_m[1], t.swing_foot == kRight ? 1.0 : -1.0});
      sim.step(o.command);
    }
    return out;
  };
  const auto base = mid_single_support_zmp(0.0);
  const auto inward = mid_single_support_zmp(0.01);
  ASSERT_EQ(base.size(), 3u);  // two steps and the closing step
  ASSERT_EQ(inward.size(), base.size());
  for (std::size_t i = 0; i < base.size(); ++i) {
    // Toward the midline: down on the left stance foot, up on the right one (the landings on
    // flat ground put the feet within a millimetre of the same places).
    EXPECT_NEAR(inward[i][1] - base[i][1], -inward[i][2] * 0.01, 1e-3) << "single support " << i;
    EXPECT_NEAR(inward[i][0], base[i][0], 1e-3) << "single support " << i;
  }
}

TEST(WalkingController, NoHeapAllocationInsideATick) {
  sim::Simulation sim(model(), setup());
  WalkingController c(model(), ControllerParams{}, flat_walk(6));
  for (int k = 0; k < 10; ++k) sim.step(c.step(sim.sensors()).command);
  long during = 0;
  for (int k = 10; k < 1600; ++k) {  // through stand, shifts, swings, landings and replans
    const SensorFrame frame = sim.sensors();
    g_allocations = 0;
    g_counting = true;
    const ControllerOutput& out = c.step(frame);
    g_counting = false;
    during += g_allocations.load();
    sim.step(out.command);
  }
  EXPECT_EQ(during, 0);
  // The counter does count (the check can fail).
  g_allocations = 0;
  g_counting = true;
  auto* probe = new int(3);
  g_counting = false;
  delete probe;
  EXPECT_EQ(g_allocations.load(), 1);
}

TEST(WalkingController, SameSensorFramesGiveBitIdenticalCommands) {
  sim::Simulation sim(model(), setup());
  WalkingController a(model(), ControllerParams{}, flat_walk(2));
  WalkingController b(model(), ControllerParams{}, flat_walk(2));
  for (int k = 0; k < 800; ++k) {
    const SensorFrame f = sim.sensors();
    const ControllerOutput oa = a.step(f);
    const ControllerOutput& ob = b.step(f);
    ASSERT_EQ(0, std::memcmp(oa.command.q_des_rad.data(), ob.command.q_des_rad.data(), sizeof(double) * kNumJoints));
    sim.step(oa.command);
  }
}

}  // namespace
}  // namespace biped::controller
