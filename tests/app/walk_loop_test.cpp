// Closed loop in the real simulator: the walking controller drives the ODE robot through its
// servos, reads only its sensors, and the run is judged from ground truth.
#include "app/walk_loop.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <optional>

#include "app/params.h"
#include "controller/walking_controller.h"
#include "robot/urdf_loader.h"
#include "sim/simulation.h"

// Every heap allocation of the process goes through these (glibc lets a program interpose its
// allocator; operator new and Eigen's aligned allocations end in them): while armed they count.
namespace {
std::atomic<bool> g_count_allocations{false};
std::atomic<long> g_allocations{0};
void count_allocation() {
  if (g_count_allocations.load(std::memory_order_relaxed)) g_allocations.fetch_add(1, std::memory_order_relaxed);
}
}  // namespace
extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* __libc_memalign(std::size_t, std::size_t);
void* malloc(std::size_t n) {
  count_allocation();
  return __libc_malloc(n);
}
void* calloc(std::size_t n, std::size_t size) {
  count_allocation();
  return __libc_calloc(n, size);
}
void* realloc(void* p, std::size_t n) {
  count_allocation();
  return __libc_realloc(p, n);
}
void* memalign(std::size_t alignment, std::size_t n) {
  count_allocation();
  return __libc_memalign(alignment, n);
}
void* aligned_alloc(std::size_t alignment, std::size_t n) {
  count_allocation();
  return __libc_memalign(alignment, n);
}
int posix_memalign(void** out, std::size_t alignment, std::size_t n) {
  count_allocation();
  void* p = __libc_memalign(alignment, n);
  if (p == nullptr) return ENOMEM;
  *out = p;
  return 0;
}
}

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

// No fall, and every planned step taken.
void expect_every_step(const WalkSummary& s) {
  EXPECT_FALSE(s.fell) << "fell at " << s.fall_time_s << " s";
  EXPECT_TRUE(s.walk_completed);
  EXPECT_EQ(s.steps_completed, s.steps_planned);
}

// The sensors a walk had: the measured ZMP carries the ankle sensors' noise (0.2 N m on ~300 N is
// about 0.7 mm), so only a noise-free walk holds it to the polygon exactly; the true ZMP (the
// simulator's contact forces) is held to it in every walk.
enum class Sensors { kNoisy, kNoiseFree };

void expect_walked(const WalkSummary& s, double planned_m, Sensors sensors = Sensors::kNoisy) {
  expect_every_step(s);
  // The plan starts from the initial stance the controller measures and is replanned from each
  // measured landing (the encoders see the foot a fraction of a millimetre off its target), so
  // the planned distance equals the scenario's to 5 mm.
  EXPECT_NEAR(s.planned_distance_m, planned_m, 0.005);
  EXPECT_NEAR(s.distance_m, s.planned_distance_m, 0.1);
  // The ZMP stays inside the controller's support polygon outside phase transitions (50 ms on
  // either side of a change).
  EXPECT_LE(s.max_true_zmp_outside_m, 0.0) << "true ZMP left the support polygon by " << s.max_true_zmp_outside_m << " m";
  if (sensors == Sensors::kNoiseFree) {
    EXPECT_LE(s.max_zmp_outside_m, 0.0) << "measured ZMP left the support polygon by " << s.max_zmp_outside_m << " m";
  }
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
  for (const Sensors sensors : {Sensors::kNoisy, Sensors::kNoiseFree}) {
    const WalkRun r = walk("data/scenarios/flat.yaml",
                           {"walk.step_lengths_m=[0.0]", sensors == Sensors::kNoisy ? "sim.sensor_noise=true" : "sim.sensor_noise=false"});
    expect_walked(r.summary, 0.0, sensors);
  }
}

TEST(ClosedLoop, TwelveStepsOfFifteenCentimetres) {
  const WalkRun r = walk("data/scenarios/flat.yaml", {"walk.steps=12", "walk.step_lengths_m=[0.15]", "duration_s=16"});
  expect_walked(r.summary, 12 * 0.15);
}

// The controller's attitude is its own filter's (gyro and accelerometer; the sensor frame has no
// attitude): the flat walk is walked, without and with sensor noise, and the waist roll / pitch
// it estimates stays within 0.2 deg of the simulator's (measured 0.07 / 0.11 deg) without being
// the simulator's.
TEST(ClosedLoop, FlatWalkOnTheAttitudeFilter) {
  for (const char* noise : {"sim.sensor_noise=false", "sim.sensor_noise=true"}) {
    const WalkRun r = walk("data/scenarios/flat.yaml", {noise});
    expect_walked(r.summary, 2.9, std::string(noise) == "sim.sensor_noise=false" ? Sensors::kNoiseFree : Sensors::kNoisy);
    EXPECT_LT(r.summary.max_attitude_error_deg, 0.2) << noise;
    EXPECT_GT(r.summary.max_attitude_error_deg, 1e-6) << noise << ": the filter is not what the controller used";
  }
}

// The controller's tick allocates nothing on the heap after its first (issue 32): over whole
// walks, closed loop, the allocations made inside WalkingController::step are counted (flat; a
// collision, its release and the replans; a rough field).
class TickAllocations : public ::testing::TestWithParam<const char*> {};

TEST_P(TickAllocations, TheControllerTickAllocatesNothingAfterTheFirst) {
  const Scenario sc = load_scenario(GetParam());
  const ParamSet params = load_params_for(sc);
  const RobotModel model = load_urdf_file(sc.robot.urdf_path);
  controller::WalkingController ctrl(model, bind_controller_params(params), walk_plan(sc));
  sim::Simulation sim(model, sim_setup(sc, bind_sim_params(params)));
  const SensorFrame* sensors = &sim.sensors();
  long first = 0, later = 0, ticks_allocating = 0;
  const int ticks = static_cast<int>(sc.duration_s / kControlPeriod_s);
  for (int k = 0; k < ticks; ++k) {
    const long before = g_allocations.load();
    g_count_allocations = true;
    const controller::ControllerOutput& out = ctrl.step(*sensors);
    g_count_allocations = false;
    const long n = g_allocations.load() - before;
    if (k == 0) {
      first = n;
    } else {
      later += n;
      ticks_allocating += n > 0 ? 1 : 0;
    }
    sensors = &sim.step(out.command);
  }
  EXPECT_GT(first, 0);  // the counter counts: the first tick sets up the plan
  EXPECT_EQ(later, 0) << ticks_allocating << " of " << ticks - 1 << " later ticks allocated";
  std::printf("%s: first tick %ld allocations, later %ld\n", GetParam(), first, later);
}

INSTANTIATE_TEST_SUITE_P(Walks, TickAllocations,
                         ::testing::Values("data/scenarios/flat.yaml", "data/scenarios/paper_2cm.yaml",
                                           "data/scenarios/rough.yaml"));

TEST(ClosedLoop, FlatWalkWithSensorNoise) {
  const WalkRun r = walk("data/scenarios/flat.yaml", {"sim.sensor_noise=true"});
  expect_walked(r.summary, 2.9);
}

// Foot rolling (eqs. (6)-(7)), off by default: the rear foot goes up on its toe before it
// lifts off and the foot lands on its heel, toe up, then turns flat. Checked on the robot's real
// soles (simulator truth) at the moment each foot leaves the ground and touches it again.
TEST(ClosedLoop, FootRollingToeOffAndHeelStrike) {
  const double toe = 0.15, heel = -0.1;
  const WalkRun r = walk("data/scenarios/flat.yaml", {"controller.rolling.toe_off_pitch_rad=" + std::to_string(toe),
                                                      "controller.rolling.heel_strike_pitch_rad=" + std::to_string(heel)});
  expect_every_step(r.summary);
  EXPECT_LE(r.summary.max_zmp_outside_m, 0.0);
  EXPECT_EQ(r.summary.ik_failures, 0u);
  EXPECT_LT(r.summary.max_tilt_deg, 5.0);
  // Each heel strike is measured (encoders, through the heel) about 0.5 mm behind its target,
  // and the next steps are planned from there: 6 mm over the walk (flat feet: 1 mm).
  EXPECT_NEAR(r.summary.planned_distance_m, 2.9, 0.01);
  EXPECT_NEAR(r.summary.distance_m, r.summary.planned_distance_m, 0.1);
  ASSERT_EQ(r.summary.landings.size(), 11u);
  const double deg = 180.0 / M_PI;
  for (std::size_t i = 0; i < r.summary.landings.size(); ++i) {
    const WalkSummary::Landing& l = r.summary.landings[i];
    // The first swing starts from side-by-side feet: no toe-off there.
    EXPECT_NEAR(l.leave_sole_pitch_deg, i == 0 ? 0.0 : toe * deg, 1.0) << "landing " << i;
    EXPECT_NEAR(l.touch_sole_pitch_deg, heel * deg, 1.0) << "landing " << i;
    EXPECT_EQ(std::lround((l.detected_t_s - l.touch_t_s) / 0.005), 0) << "landing " << i;
  }
  // Without rolling the soles stay flat.
  const WalkRun flat = walk("data/scenarios/flat.yaml", {"walk.steps=4", "duration_s=7"});
  for (const WalkSummary::Landing& l : flat.summary.landings) {
    EXPECT_NEAR(l.leave_sole_pitch_deg, 0.0, 0.5);
    EXPECT_NEAR(l.touch_sole_pitch_deg, 0.0, 0.5);
  }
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
                          "\"realtime_factor\"", "\"t_s\"", "\"foot\"", "\"kind\"", "\"max_swing_horizontal_force_n\"",
                          "\"swing_horizontal_impulse_ns\"", "\"landings\"", "\"detection_delay_ticks\""}) {
    EXPECT_NE(j.find(key), std::string::npos) << key;
  }
  EXPECT_NE(j.find("\"landing\""), std::string::npos);
  EXPECT_NE(j.find("\"fall\": null"), std::string::npos) << "a walk that did not fall has no fall record";
}

TEST(Summary, FallDirectionIsTheLargerOfRollAndPitch) {
  EXPECT_STREQ(fall_direction(0.1, 0.3), "forward");
  EXPECT_STREQ(fall_direction(0.1, -0.3), "backward");
  EXPECT_STREQ(fall_direction(0.3, -0.1), "right");
  EXPECT_STREQ(fall_direction(-0.3, 0.29), "left");
}

}  // namespace
}  // namespace biped::app

namespace biped::app {
namespace {

using controller::EventKind;

std::vector<controller::Event> events_of(const WalkSummary& s, int foot, EventKind kind) {
  std::vector<controller::Event> out;
  for (const controller::Event& e : s.events) {
    if (e.foot == foot && e.kind == static_cast<int>(kind)) out.push_back(e);
  }
  return out;
}

// The first landing of `foot` after t_s, if any.
std::optional<controller::Event> landing_after(const WalkSummary& s, int foot, double t_s) {
  for (const controller::Event& e : events_of(s, foot, EventKind::kLanding)) {
    if (e.t_s > t_s) return e;
  }
  return std::nullopt;
}

// Walked over an unseen slope under the left foot's second landing: every step, the body kept
// within max_tilt_deg, and the left foot's landing came early, at least min_height_m up (on the
// slope, which the controller was never told about).
void expect_walked_onto_a_slope(const WalkSummary& s, double max_tilt_deg, double min_height_m) {
  expect_every_step(s);
  EXPECT_LT(s.max_tilt_deg, max_tilt_deg);
  const auto early = events_of(s, kLeft, EventKind::kEarlyLanding);
  ASSERT_FALSE(early.empty());
  EXPECT_GT(early.front().position_m[2], min_height_m);
}

// paper_2cm's tests walk it with sensor noise, seed 5001: on paper_2cm the release comes
// 0.05 s or so before the release deadline (controller.release.min_time_to_landing_s), which
// some walks miss: 2 of 40 noise seeds (5007, 5037) and the noise-free walk are held to the
// deadline and retreat instead (data/suites/paper_results.yaml, docs/experiments.md).
const std::vector<std::string> kPaper2cmNoise = {"sim.sensor_noise=true", "seed=5001"};
// Noise-free sensors (sensor noise is on by default), for the walks the tests pin without noise.
const std::vector<std::string> kNoiseFree = {"sim.sensor_noise=false"};

std::vector<std::string> with_paper_2cm_noise(std::vector<std::string> sets) {
  sets.insert(sets.begin(), kPaper2cmNoise.begin(), kPaper2cmNoise.end());
  return sets;
}

// The paper's Section V, first terrain 2 cm: the right foot's second swing hits the block's
// edge early in single support, the admittance absorbs it, the collision is detected, the foot
// stops, rises, is released and lands close to its original target.
TEST(Reactive, PaperTwoCentimetreBlockIsHitReleasedAndTheFootLandsNearThePlan) {
  const WalkRun r = walk("data/scenarios/paper_2cm.yaml", kPaper2cmNoise);
  EXPECT_FALSE(r.summary.fell);
  EXPECT_TRUE(r.summary.walk_completed);
  const auto contacts = events_of(r.summary, kRight, EventKind::kHorizontalContact);
  const auto releases = events_of(r.summary, kRight, EventKind::kHorizontalRelease);
  ASSERT_FALSE(contacts.empty());
  ASSERT_FALSE(releases.empty());
  const auto lift_offs = events_of(r.summary, kRight, EventKind::kLiftOff);
  ASSERT_GE(lift_offs.size(), 2u);
  const controller::Event& second = lift_offs[1];
  // Early in the second right single support (0.7 s long).
  EXPECT_GT(contacts.front().t_s, second.t_s);
  EXPECT_LT(contacts.front().t_s - second.t_s, 0.25);
  EXPECT_EQ(contacts.front().axis, 0);
  EXPECT_GT(releases.front().t_s, contacts.front().t_s);
  // The landing of that swing, within 5 cm of the target planned at lift-off.
  const std::optional<controller::Event> land = landing_after(r.summary, kRight, releases.front().t_s);
  ASSERT_TRUE(land.has_value()) << "no landing after the release";
  const double err = std::hypot(land->position_m[0] - second.target_m[0], land->position_m[1] - second.target_m[1]);
  EXPECT_LT(err, 0.05) << "landed " << err << " m from the plan";
}

// The release on paper_2cm delays the landing by the time the foot was held (0.1 s), which leaves
// the robot that much longer on its left foot while its COG runs right: the release moves the
// landing target outward (to the right) by 0.3 of the extra lateral DCM drift, and the foot lands
// there; the steps after it keep their planned width. With release_capture_gain 0 the target
// keeps its planned width.
TEST(Reactive, ADelayedReleaseMovesTheLandingOutward) {
  // The landing target of the last release before the landing that follows the first release
  // (a foot that touches on both axes is released on each).
  auto release_and_landing_y = [](const WalkRun& r, double& release_y, double& landing_y) {
    const auto releases = events_of(r.summary, kRight, EventKind::kHorizontalRelease);
    ASSERT_FALSE(releases.empty());
    const std::optional<controller::Event> land = landing_after(r.summary, kRight, releases.front().t_s);
    ASSERT_TRUE(land.has_value()) << "no landing after the release";
    for (const auto& rel : releases) {
      if (rel.t_s < land->t_s) release_y = rel.target_m[1];
    }
    landing_y = land->position_m[1];
  };
  const WalkRun capture = walk("data/scenarios/paper_2cm.yaml", kPaper2cmNoise);
  const WalkRun plain = walk("data/scenarios/paper_2cm.yaml", with_paper_2cm_noise({"controller.release.capture_gain=0"}));
  const double planned_y = events_of(plain.summary, kRight, EventKind::kLiftOff)[1].target_m[1];
  double y_capture = 0.0, land_capture = 0.0, y_plain = 0.0, land_plain = 0.0;
  release_and_landing_y(capture, y_capture, land_capture);
  release_and_landing_y(plain, y_plain, land_plain);
  EXPECT_NEAR(y_plain, planned_y, 0.002);
  EXPECT_LT(y_capture, planned_y - 0.01);   // outward: the right foot goes further right ...
  EXPECT_GE(y_capture, planned_y - 0.04);   // ... by at most release_capture_max_m
  EXPECT_NEAR(land_capture, y_capture, 0.005);
  // The next right footprint is back on its planned line (within what the landing moved it).
  const auto lifts = events_of(capture.summary, kRight, EventKind::kLiftOff);
  const auto lifts_plain = events_of(plain.summary, kRight, EventKind::kLiftOff);
  ASSERT_GE(lifts.size(), 3u);
  ASSERT_GE(lifts_plain.size(), 3u);
  EXPECT_NEAR(lifts[2].target_m[1], lifts_plain[2].target_m[1] + (land_capture - y_capture) - (land_plain - y_plain), 0.005);
  EXPECT_FALSE(capture.summary.fell);
  EXPECT_FALSE(plain.summary.fell);
}

// The landing of `foot` detected at t_s, as the summary pairs it with the simulator's touch-down.
const WalkSummary::Landing* landing_at(const WalkSummary& s, int foot, double t_s) {
  for (const WalkSummary::Landing& l : s.landings) {
    if (l.foot == foot && std::abs(l.detected_t_s - t_s) < 1e-9) return &l;
  }
  return nullptr;
}

// Detected within one control tick of the simulator's touch-down (the sensor frame of the tick
// after the physics step in which the foot touched).
void expect_detected_within_a_tick(const WalkSummary& s, int foot, double t_s) {
  const WalkSummary::Landing* l = landing_at(s, foot, t_s);
  ASSERT_NE(l, nullptr);
  ASSERT_GE(l->touch_t_s, 0.0);
  EXPECT_GE(l->detected_t_s - l->touch_t_s, -1e-9);
  EXPECT_LE(l->detected_t_s - l->touch_t_s, kControlPeriod_s + 1e-9);
}

// A raised landing spot: the landing is felt about 0.1 s early and the single support ends
// there (0.7 -> about 0.6 s).
TEST(Reactive, EarlyContactShortensTheSingleSupport) {
  const WalkRun r = walk("data/scenarios/early_contact.yaml", {});
  EXPECT_FALSE(r.summary.fell);
  const auto early = events_of(r.summary, kRight, EventKind::kEarlyLanding);
  ASSERT_EQ(early.size(), 1u);
  const auto lift_offs = events_of(r.summary, kRight, EventKind::kLiftOff);
  double lift = -1;
  for (const auto& e : lift_offs) {
    if (e.t_s < early.front().t_s) lift = e.t_s;
  }
  ASSERT_GE(lift, 0.0);
  EXPECT_NEAR(early.front().t_s - lift, 0.6, 0.03);
  expect_detected_within_a_tick(r.summary, kRight, early.front().t_s);
  // The foot stopped on the tile, 2.3 cm up, which the controller was never told about.
  EXPECT_NEAR(early.front().position_m[2], 0.023, 0.004);
}

// A lowered landing spot: no contact comes at the planned time, the single support is extended
// tick by tick while the foot keeps descending, and it ends when the foot touches the floor of
// the hole, about 0.1 s late (0.7 -> about 0.8 s), 2.5 cm below the plan. The weight then goes
// to the late foot at once (the double support shrinks by twice the delay, to its floor), and
// the walk goes on. With the double support left at its planned 0.2 s (eq. (16) as printed
// keeps it for a late contact) the robot falls.
TEST(Reactive, LateContactExtendsTheSingleSupportAndTheWalkGoesOn) {
  const WalkRun r = walk("data/scenarios/late_contact.yaml", {});
  expect_every_step(r.summary);
  const auto late = events_of(r.summary, kRight, EventKind::kLateLanding);
  ASSERT_FALSE(late.empty());
  double lift = -1;
  for (const auto& e : events_of(r.summary, kRight, EventKind::kLiftOff)) {
    if (e.t_s < late.front().t_s) lift = e.t_s;
  }
  ASSERT_GE(lift, 0.0);
  EXPECT_NEAR(late.front().t_s - lift, 0.8, 0.03);
  expect_detected_within_a_tick(r.summary, kRight, late.front().t_s);
  EXPECT_NEAR(late.front().position_m[2], -0.025, 0.004);
  // The next double support: from the late landing to the other foot's lift-off.
  double next_lift = -1;
  for (const auto& e : events_of(r.summary, kLeft, EventKind::kLiftOff)) {
    if (e.t_s > late.front().t_s && next_lift < 0) next_lift = e.t_s;
  }
  ASSERT_GT(next_lift, 0.0);
  EXPECT_LT(next_lift - late.front().t_s, 0.05);

  const WalkRun full_ds = walk("data/scenarios/late_contact.yaml", {"controller.reactive.min_late_double_support_s=0.2"});
  EXPECT_TRUE(full_ds.summary.fell);
}

// Out of the hole with sensor noise (seeds 25 and 29): the right foot's next swing starts 2.5 cm
// below the stance foot and first rises to its height (rise_to_stance_height) while the body walks
// on. Every step is taken, without a failed leg solve.
TEST(Reactive, AFootLeavingAHoleRisesToTheStanceHeightAndWalksOn) {
  auto now = [](int seed) {
    return walk("data/scenarios/late_contact.yaml", {"sim.sensor_noise=true", "seed=" + std::to_string(seed)});
  };
  const WalkRun seed25 = now(25);
  expect_every_step(seed25.summary);
  EXPECT_EQ(seed25.summary.ik_failures, 0);
  expect_every_step(now(29).summary);
}

// An unseen 2.2 deg slope under one landing: in the landing phase the sole turns flat on the
// ramp (edge damping) and keeps that angle, so the body stays upright. Without phase-dependent
// gains there is no landing phase: the stiff sole tips the robot by the slope and it falls.
TEST(Reactive, LandingOnAnUnseenSlopeTurnsTheSoleNotTheBody) {
  const WalkRun method = walk("data/scenarios/slope_landing.yaml", {});
  expect_walked_onto_a_slope(method.summary, 2.0, 0.002);
  EXPECT_LT(method.summary.first_large_tilt.t_s, 0.0) << "the waist tilted past 3 deg";
  const WalkRun no_gains = walk("data/scenarios/slope_landing.yaml", {"controller.reactive.phase_gains=false"});
  EXPECT_TRUE(no_gains.summary.fell);
  // Where that fall starts: in the next single support on the left foot, whose sole rests on its
  // edge (a strip, not the 300 cm^2 of a flat sole), rolled by more than the 2.2 deg slope.
  const WalkSummary::LargeTilt& lt = no_gains.summary.first_large_tilt;
  ASSERT_GT(lt.t_s, 0.0);
  EXPECT_LT(lt.t_s, no_gains.summary.fall_time_s - 0.5);
  EXPECT_EQ(lt.swing_foot, kRight);
  EXPECT_GT(lt.contact_points[kLeft], 0);
  EXPECT_LT(lt.contact_area_cm2[kLeft], 150.0);
  EXPECT_GT(lt.sole_roll_deg[kLeft], 2.2);
  // It leans right from the start (over the left sole's inner edge, toward the swinging foot)
  // and goes over that way, one step after the right foot's last landing, with steps left.
  EXPECT_GT(lt.waist_roll_deg, 2.0);
  const WalkSummary::Fall& fall = no_gains.summary.fall;
  EXPECT_GE(fall.start.t_s, lt.t_s);
  EXPECT_LT(fall.start.t_s, no_gains.summary.fall_time_s);
  EXPECT_GT(fall.start.waist_roll_deg, 2.0);
  EXPECT_STREQ(fall.direction, "right");
  EXPECT_GT(fall.waist_roll_deg, std::abs(fall.waist_pitch_deg));
  EXPECT_EQ(fall.steps_completed, no_gains.summary.steps_completed);
  EXPECT_FALSE(fall.after_last_step);
  const auto right_landings = events_of(no_gains.summary, kRight, EventKind::kLanding);
  ASSERT_FALSE(right_landings.empty());
  EXPECT_EQ(fall.last_landing_foot, kRight);
  EXPECT_NEAR(fall.since_last_landing_s, no_gains.summary.fall_time_s - right_landings.back().t_s, 1e-9);
  EXPECT_GT(right_landings.back().t_s, events_of(no_gains.summary, kLeft, EventKind::kLanding).back().t_s);
}

// A sustained 1.9 deg sideways slope under the whole walk (side_slope.yaml): each sole lands
// within the landing tolerances, so no landing phase turns it; the ground following turns the
// loaded stance sole's ankle to its angle (IMU and encoders) instead of the body. Every step is
// taken with the waist within 3 deg.
TEST(Reactive, GroundFollowingKeepsTheBodyUprightOnASustainedSidewaysSlope) {
  // (Without ground following, and with the settings it was first measured with, this walk's
  // contrast is data/suites/terrain_adaptation.yaml's no_ground_following on side_slope.)
  const WalkRun method = walk("data/scenarios/side_slope.yaml", {});
  expect_every_step(method.summary);
  EXPECT_LT(method.summary.max_tilt_deg, 3.0);
}

// On the same slope the downhill (right) foot lands flat on its inner edge, on the plan. Its
// sole's tilt while it is loaded marks it as landed off the plan, with a softer foot damping, so
// the ankle turns instead of the body: every step is taken without and with sensor noise.
TEST(Reactive, ASoleThatTiltsAfterAnOnPlanLandingTurnsOntoTheSlopeAndTheBodyStaysUpright) {
  // (Without the tilt test, off_plan_tilt_rad 0: data/suites/terrain_adaptation.yaml.)
  const std::string slope = "data/scenarios/side_slope.yaml";
  for (const std::string seed : {"", "21", "24"}) {
    std::vector<std::string> sets;
    if (!seed.empty()) sets = {"sim.sensor_noise=true", "seed=" + seed};
    expect_every_step(walk(slope, sets).summary);
  }
}

// A folded tile under one landing (folded_tile.yaml, a 2 cm valley): the flat sole rests on two
// opposite corners and tips on that line as the body moves over it. Ground following turns the
// ankle with the tipping sole so it comes down onto the tile: every step is taken with the waist
// within 4 deg, without and with sensor noise.
TEST(Reactive, GroundFollowingPutsASoleTippingOnAFoldDownOntoTheTile) {
  // (Without ground following, with the stiff force difference control of then:
  // data/suites/terrain_adaptation.yaml.)
  const std::string fold = "data/scenarios/folded_tile.yaml";
  for (const std::vector<std::string>& sets : {std::vector<std::string>{}, std::vector<std::string>{"sim.sensor_noise=true", "seed=22"}}) {
    const WalkRun now = walk(fold, sets);
    expect_every_step(now.summary);
    EXPECT_LT(now.summary.max_tilt_deg, 4.0);
  }
}

// An unseen 4.4 deg ramp rising forward under one landing: the sole comes down on its toe and,
// in the landing phase, turns flat on the ramp about its toe. Walked without and with sensor
// noise, and with the stance damping for every foot.
TEST(Reactive, LandingOnAFourDegreeRampTurnsTheSoleAboutWhereItRests) {
  const WalkRun method = walk("data/scenarios/ramp_landing.yaml", {});
  expect_walked_onto_a_slope(method.summary, 3.0, 0.01);  // the toe came down 1 cm up the ramp
  const WalkRun noisy = walk("data/scenarios/ramp_landing.yaml", {"sim.sensor_noise=true"});
  EXPECT_FALSE(noisy.summary.fell) << "fell at " << noisy.summary.fall_time_s << " s";
  const WalkRun stiff = walk("data/scenarios/ramp_landing.yaml", {"controller.off_plan.damping_nms_rad=inherit"});
  expect_walked_onto_a_slope(stiff.summary, 3.0, 0.01);
  // (Turned about the sole's centre, landing_edge_pivot false: data/suites/terrain_adaptation.yaml.)
}

// `inherit` is the value its declaration names: off-plan gains that inherit give the command
// stream of the same values written out, on walks whose landings are off the plan (where the
// gains change the walk: the defaults give another stream).
TEST(Reactive, AnInheritingOffPlanGainIsTheValueItNames) {
  const std::string ramp = "data/scenarios/ramp_landing.yaml";
  const std::uint64_t inherit = walk(ramp, {"controller.off_plan.damping_nms_rad=inherit",
                                            "controller.off_plan.tilted_damping_nms_rad=inherit"}).summary.command_hash;
  EXPECT_EQ(inherit, walk(ramp, {"controller.off_plan.damping_nms_rad=1000",
                                 "controller.off_plan.tilted_damping_nms_rad=1000"}).summary.command_hash);
  EXPECT_NE(inherit, walk(ramp, {}).summary.command_hash);
  const std::string rims = "data/scenarios/tile_rims.yaml";
  const std::uint64_t stabilizers = walk(rims, {"controller.off_plan.force_difference_damping_ns_m=inherit",
                                                "controller.off_plan.ground_follow_cop_fraction=inherit"}).summary.command_hash;
  EXPECT_EQ(stabilizers, walk(rims, {"controller.off_plan.force_difference_damping_ns_m=200000",
                                     "controller.off_plan.ground_follow_cop_fraction=0.6"}).summary.command_hash);
  EXPECT_NE(stabilizers, walk(rims, {}).summary.command_hash);
}

// outward_tiles.yaml: a random tile field (tuning seed 293) whose stance soles rest on tiles
// falling away outward, the centre of pressure beyond 0.6 of the sole, where the ground
// following of a foot that landed off the plan still engages (0.7): every step is taken.
TEST(Reactive, OutwardTilesAreWalkedWithTheWiderGroundFollowingOffThePlan) {
  expect_every_step(walk("data/scenarios/outward_tiles.yaml", {}).summary);
  // (With 0.6 for every foot and the settings of then: data/suites/terrain_adaptation.yaml.)
}

// tile_rims.yaml: a random tile field (tuning seed 250) where every landing is off the plan and
// the feet's heights follow the load sharing through the softer force difference control after
// an off-plan landing: every step is taken.
TEST(Reactive, TileRimsAreWalkedWithTheSofterForceDifferenceControlOffThePlan) {
  expect_every_step(walk("data/scenarios/tile_rims.yaml", {}).summary);
  // (With the stiff force difference control and the settings of then:
  // data/suites/terrain_adaptation.yaml.)
}

// random_tiles.yaml: a random tile field (tuning seed 135) whose soles land on tilted and warped
// tiles off the plan and turn onto them with the softer foot damping of an off-plan landing:
// every step is taken with the waist within 3 deg, also without the rise to the stance foot's
// height.
TEST(Reactive, RandomTileFieldIsWalkedWithTheSofterDampingOffThePlan) {
  const WalkRun method = walk("data/scenarios/random_tiles.yaml", {});
  expect_every_step(method.summary);
  EXPECT_LT(method.summary.max_tilt_deg, 3.0);
  const WalkRun no_rise = walk("data/scenarios/random_tiles.yaml", {"controller.clearance.rise_to_stance_height=false"});
  expect_every_step(no_rise.summary);
  // (With the stance damping for every foot: data/suites/tuning_fields.yaml and
  // terrain_adaptation.yaml measure it on many fields.)
}

// rim_pivot.yaml: a random tile field (fresh seed 1028). The right sole lands on a warped tile
// and in its single support rests on its outer rim while the stabilizer asks for its centre of
// pressure further in: the sole pivots there, touching two of the tile's triangles at their
// shared edge, the worst case of duplicated contact points found (an "LCP internal error" at
// 12.7 s while each was a contact of its own). Every step is taken, the body stays upright and
// the solver never complains.
TEST(Reactive, ASolePivotingOnItsRimIsWalkedAndTheSolverNeverComplains) {
  const WalkRun method = walk("data/scenarios/rim_pivot.yaml", {});
  expect_every_step(method.summary);
  EXPECT_LT(method.summary.max_tilt_deg, 3.0);
  EXPECT_EQ(method.summary.solver_messages, 0u);
}

// landing_height_from_feet (on by default): each swing comes down to the mean height of the
// two feet at its lift-off instead of the plan's floor. On random_tiles.yaml every landing then
// comes nearer its planned time (the plan's floor lies 0-3 cm under the tiles: with it 12 of 13
// landings are early, by 42 ms on average; measured with the option 7 early, 2 late, 28 ms).
TEST(Reactive, SwingsAimedAtTheFeetsHeightLandNearerThePlannedTime) {
  auto mean_landing_offset_s = [](const WalkSummary& s, int* early) {
    double sum = 0.0;
    int n = 0;
    for (const auto& lift : s.events) {
      if (lift.kind != static_cast<int>(EventKind::kLiftOff)) continue;
      const std::optional<controller::Event> land = landing_after(s, lift.foot, lift.t_s);
      if (!land) continue;
      sum += std::abs(land->t_s - (lift.t_s + 0.7));  // single support 0.7 s in the plan
      ++n;
    }
    *early = static_cast<int>(events_of(s, kRight, EventKind::kEarlyLanding).size() + events_of(s, kLeft, EventKind::kEarlyLanding).size());
    return n > 0 ? sum / n : 0.0;
  };
  // Measured with the swing's rise to the stance foot's height off, as this was built (with it
  // the plan's height falls on this field, 12.4 s, so its landings cannot all be counted).
  const WalkRun plan = walk("data/scenarios/random_tiles.yaml", {"controller.clearance.landing_height_from_feet=false",
                                                                 "controller.clearance.rise_to_stance_height=false"});
  const WalkRun feet = walk("data/scenarios/random_tiles.yaml", {"controller.clearance.rise_to_stance_height=false"});
  expect_every_step(feet.summary);
  int early_plan = 0, early_feet = 0;
  const double off_plan = mean_landing_offset_s(plan.summary, &early_plan);
  const double off_feet = mean_landing_offset_s(feet.summary, &early_feet);
  EXPECT_LT(off_feet, 0.75 * off_plan) << off_feet << " s against " << off_plan << " s";
  EXPECT_LT(early_feet, early_plan);
}

// step_up.yaml: a 2 cm platform under both feet from x = 0.4 m on. The left foot steps onto it
// late in its first swing; the right foot's next swing starts on the floor and would cross the
// platform's edge early, still low, as the paper's tile. Standing 2 cm below the stance foot, it
// first rises to that height (rise_to_stance_height) and does not touch the edge (measured: no
// horizontal contact, swing impulse 5.5 N s); moving forward at once it hits the edge, is stopped
// and released (21.1 N s).
TEST(Reactive, AFootBelowTheStanceFootRisesToItsHeightBeforeItMovesForward) {
  const WalkRun rise = walk("data/scenarios/step_up.yaml", {});
  expect_every_step(rise.summary);
  EXPECT_TRUE(events_of(rise.summary, kRight, EventKind::kHorizontalContact).empty());
  const WalkRun at_once = walk("data/scenarios/step_up.yaml", {"controller.clearance.rise_to_stance_height=false"});
  EXPECT_FALSE(events_of(at_once.summary, kRight, EventKind::kHorizontalContact).empty());
  EXPECT_GT(at_once.summary.swing_horizontal_impulse_ns, 2.0 * rise.summary.swing_horizontal_impulse_ns);
}

// rough.yaml: 12 steps over a Fig. 8-like field of tiles (corner heights 0-2.5 cm) whose first
// tile the right foot hits early in single support, walked without a fall.
TEST(Reactive, RoughFieldIsWalked) {
  const WalkRun r = walk("data/scenarios/rough.yaml", {});
  expect_every_step(r.summary);
  EXPECT_EQ(r.summary.solver_messages, 0u);
  EXPECT_FALSE(events_of(r.summary, kRight, EventKind::kHorizontalContact).empty());
}

// paper_3cm: the collision is detected and the stop position goes to the pattern generator at
// once (key component 2); the foot is not released, lands near where it was stopped, well short
// of its plan, and the following steps are replanned from there. The foot remembers what
// stopped it: its next swing rises over the block before moving forward, and the walk goes on.
// Noise-free sensors (kNoiseFree); with noise the block is released in some seeds (how often:
// data/suites/paper_results.yaml).
TEST(Reactive, PaperThreeCentimetresIsNotReleasedAndTheFootLandsWhereItStopped) {
  const WalkRun r = walk("data/scenarios/paper_3cm.yaml", kNoiseFree);
  EXPECT_FALSE(r.summary.fell) << "fell at " << r.summary.fall_time_s << " s";
  EXPECT_EQ(r.summary.steps_completed, r.summary.steps_planned);
  const auto hits = events_of(r.summary, kRight, EventKind::kHorizontalContact);
  ASSERT_FALSE(hits.empty());
  const double t_hit = hits.front().t_s;
  const auto lifts = events_of(r.summary, kRight, EventKind::kLiftOff);
  const auto lands = events_of(r.summary, kRight, EventKind::kLanding);
  double planned_x = 0.0, landed_x = -1.0, t_land = 0.0;
  for (const auto& e : lifts) {
    if (e.t_s < t_hit) planned_x = e.target_m[0];
  }
  for (const auto& e : lands) {
    if (e.t_s > t_hit) {
      landed_x = e.position_m[0];
      t_land = e.t_s;
      break;
    }
  }
  ASSERT_GT(t_land, t_hit);
  for (const auto& e : events_of(r.summary, kRight, EventKind::kHorizontalRelease)) {
    if (e.axis == hits.front().axis) {
      EXPECT_FALSE(e.t_s > t_hit && e.t_s < t_land) << "released at " << e.t_s;
    }
  }
  EXPECT_NEAR(landed_x, hits.front().position_m[0], 0.05);  // near where it was stopped
  EXPECT_LT(landed_x, planned_x - 0.3);                     // well short of the plan
  // The next right step is planned from where the foot landed: the missed 0.3 m plus its own.
  const controller::Event* next = nullptr;
  for (const auto& e : lifts) {
    if (e.t_s > t_land) {
      next = &e;
      break;
    }
  }
  ASSERT_NE(next, nullptr);
  EXPECT_NEAR(next->position_m[0], landed_x, 0.005);
  EXPECT_NEAR(next->target_m[0], landed_x + 0.6, 0.01);
  // ... and it clears the block it was stopped by.
  for (const auto& e : hits) {
    EXPECT_FALSE(e.t_s > next->t_s && e.t_s < next->t_s + 0.7) << "hit again at " << e.t_s;
  }
}

// paper_3cm with sensor noise (seed 26): the toe of the held foot scrapes along the block's top
// edge and the block never lets go of it. From release_min_time_to_landing_s before the planned
// landing the foot retreats at once (retreat_at_release_deadline) and lands on the floor in front
// of the block. (Waiting for the release instead, the foot may come down on the block's edge:
// how often each lands there and falls over 20 noise seeds is data/suites/paper_noise.yaml's
// no_retreat_at_deadline variant.)
TEST(Reactive, AHeldFootRetreatsAtTheReleaseDeadlineAndLandsInFrontOfTheBlock) {
  const std::vector<std::string> noise = {"sim.sensor_noise=true", "seed=26"};
  auto second_right_landing_z = [](const WalkSummary& s) {
    const auto lands = events_of(s, kRight, EventKind::kLanding);
    return lands.size() > 1 ? lands[1].position_m[2] : -1.0;
  };
  const WalkRun retreat = walk("data/scenarios/paper_3cm.yaml", noise);
  expect_every_step(retreat.summary);
  EXPECT_LT(second_right_landing_z(retreat.summary), 0.01);
  EXPECT_FALSE(events_of(retreat.summary, kRight, EventKind::kHorizontalContact).empty());
}

// Ablations on paper_3cm, measured: without swing replanning the stopped foot pushes on along
// its plan (three times the horizontal impulse), without phase-dependent gains it is stiff and
// nothing is detected (four times), and without clearance over the remembered block
// (obstacle_clearance_m 0) a later step fails: each falls. Without the timing update the robot walks it (the foot is
// held until the planned landing time, then lands where it stopped). Without the replan at
// detection the noise-free walk's held foot rises onto the block's top and is released there
// (3.9 cm up) and takes its whole step: that walk survives, tilted 3.6 deg against the method's
// 1.3; with sensor noise the foot is not released, the COG runs past the foot that lands short
// and the robot falls 18 times in 20 (seeds 21-40) against once for the method, measured at the
// time (data/suites/paper_noise.yaml measures it now).
// Noise-free sensors (kNoiseFree), as the paper's walk.
TEST(Reactive, AblationsOnPaperThreeCentimetres) {
  const WalkRun method = walk("data/scenarios/paper_3cm.yaml", kNoiseFree);
  EXPECT_FALSE(method.summary.fell);
  const WalkRun late_replan = walk("data/scenarios/paper_3cm.yaml", {"sim.sensor_noise=false", "controller.reactive.replan_on_contact=false"});
  EXPECT_TRUE(late_replan.summary.fell || late_replan.summary.max_tilt_deg > 2.0 * method.summary.max_tilt_deg)
      << "no replan at detection: tilt " << late_replan.summary.max_tilt_deg << " deg, method " << method.summary.max_tilt_deg;
  // (With sensor noise the method and this ablation: data/suites/paper_noise.yaml.)
  struct Ablation {
    const char* set;
    bool keeps_pushing;  // the foot pushes on against the block: more than twice the impulse
  };
  for (const Ablation& a : {Ablation{"controller.reactive.swing_replan=false", true},
                            Ablation{"controller.reactive.phase_gains=false", true},
                            Ablation{"controller.clearance.obstacle_clearance_m=0", false}}) {
    const WalkRun r = walk("data/scenarios/paper_3cm.yaml", {"sim.sensor_noise=false", a.set});
    EXPECT_TRUE(r.summary.fell) << a.set;
    if (a.keeps_pushing) {
      EXPECT_GT(r.summary.swing_horizontal_impulse_ns, 2.0 * method.summary.swing_horizontal_impulse_ns) << a.set;
    }
  }
}

// Ablations on paper_2cm (noise seed 5001, see kPaper2cmNoise): without phase-dependent gains
// the swing foot is as stiff as the stance foot, nothing is absorbed or detected and the foot
// keeps pushing (more horizontal impulse on the block than the method's, and it falls or tilts
// at least twice as much; the paper's robot falls). Without the swing replanning the foot pushes
// on along its plan (more impulse). Without the timing update the foot is not released before
// its planned landing time and lands there, short, at least 0.1 s before the method's foot,
// whose release delays its landing. How often each falls with noise:
// data/suites/paper_noise.yaml and data/suites/paper_results.yaml.
TEST(Reactive, AblationsOnPaperTwoCentimetresDifferFromTheMethod) {
  const WalkRun method = walk("data/scenarios/paper_2cm.yaml", kPaper2cmNoise);
  const WalkRun no_gains = walk("data/scenarios/paper_2cm.yaml", with_paper_2cm_noise({"controller.reactive.phase_gains=false"}));
  const WalkRun no_replan = walk("data/scenarios/paper_2cm.yaml", with_paper_2cm_noise({"controller.reactive.swing_replan=false"}));
  const WalkRun no_timing = walk("data/scenarios/paper_2cm.yaml", with_paper_2cm_noise({"controller.reactive.update_timing=false"}));
  EXPECT_FALSE(method.summary.fell);
  const double j = method.summary.swing_horizontal_impulse_ns;
  EXPECT_GT(j, 0.0);
  EXPECT_TRUE(events_of(no_gains.summary, kRight, EventKind::kHorizontalContact).empty());
  EXPECT_TRUE(no_gains.summary.fell || no_gains.summary.max_tilt_deg > 2.0 * method.summary.max_tilt_deg)
      << "no phase_gains: tilt " << no_gains.summary.max_tilt_deg << " deg, method " << method.summary.max_tilt_deg;
  EXPECT_GT(no_gains.summary.swing_horizontal_impulse_ns, 1.5 * j);
  EXPECT_GT(no_replan.summary.swing_horizontal_impulse_ns, 1.5 * j)
      << "no swing_replan: " << no_replan.summary.swing_horizontal_impulse_ns << " N s, method " << j;
  EXPECT_TRUE(events_of(no_timing.summary, kRight, EventKind::kLateLanding).empty());
  auto landing_after_the_block = [](const WalkSummary& s) {
    const auto hits = events_of(s, kRight, EventKind::kHorizontalContact);
    if (hits.empty()) return -1.0;
    const std::optional<controller::Event> land = landing_after(s, kRight, hits.front().t_s);
    return land ? land->t_s : -1.0;
  };
  ASSERT_GT(landing_after_the_block(no_timing.summary), 0.0);
  EXPECT_GT(landing_after_the_block(method.summary), landing_after_the_block(no_timing.summary) + 0.1);
  // (With sensor noise the method and this ablation: data/suites/paper_noise.yaml.)
}

}  // namespace
}  // namespace biped::app
