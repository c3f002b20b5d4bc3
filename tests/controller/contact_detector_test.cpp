// Tests of controller/contact_detector: the hysteresis switch, eqs. (22)-(23) on noisy
// recorded-like traces (seeded Gaussian noise, a few real contacts) where the state changes
// exactly once per real contact while the bare threshold chatters, events and their values,
// validation, and no heap allocation per tick.
#include "controller/contact_detector.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>
#include <random>
#include <string>
#include <vector>

#include "controller/foot_admittance.h"
#include "base/input_error.h"

#include "tests/support/alloc_counter.h"

namespace {
using biped::test::g_allocations;
}  // namespace


namespace biped::controller {
namespace {

constexpr double kDt = 0.005;

double ramp(double t, double t0, double t1) { return t <= t0 ? 0.0 : (t >= t1 ? 1.0 : (t - t0) / (t1 - t0)); }

// A vertical force trace like a recorded walk: swing (no load), heel strike with an impact
// overshoot, stance with sway, a slow unloading through the thresholds. Noise-free signal and
// the noisy one, 200 Hz.
struct VerticalTrace {
  std::vector<double> clean, noisy;
  std::vector<double> contact_start_s;  // true touch-down instants
};

VerticalTrace make_vertical_trace(unsigned seed) {
  VerticalTrace tr;
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, 8.0);
  tr.contact_start_s = {0.7, 2.3, 3.9, 5.5};
  const int n = static_cast<int>(7.5 / kDt);
  for (int k = 0; k < n; ++k) {
    const double t = k * kDt;
    double f = 0.0;
    for (double t0 : tr.contact_start_s) {
      const double load = 600.0 * ramp(t, t0, t0 + 0.03) + 150.0 * std::exp(-(t - t0 - 0.04) * (t - t0 - 0.04) / 2e-4) +
                          80.0 * std::sin(6.0 * (t - t0)) * ramp(t, t0, t0 + 0.2);
      // 0.5 s to unload, slowing down toward lift-off (the toe leaves last).
      const double unload = std::pow(1.0 - ramp(t, t0 + 0.5, t0 + 1.0), 3);
      if (t > t0 && t < t0 + 1.0) f += load * unload;
    }
    tr.clean.push_back(f);
    tr.noisy.push_back(f + noise(rng));
  }
  return tr;
}

TEST(ContactDetector, VerticalNoisyTraceChangesStateExactlyOncePerContact) {
  const ContactDetectorParams params;
  for (unsigned seed : {1u, 7u, 12345u}) {
    const VerticalTrace tr = make_vertical_trace(seed);
    ContactDetector det(params);
    std::vector<int> detected_ticks, released_ticks;
    std::vector<double> detected_values, released_values;
    int raw_changes = 0;
    bool raw = false;
    for (size_t k = 0; k < tr.noisy.size(); ++k) {
      const ContactEvents ev = det.step(Eigen::Vector2d::Zero(), tr.noisy[k]);
      for (int i = 0; i < ev.count; ++i) {
        ASSERT_EQ(ev.event[i].axis, ContactAxis::kZ);
        if (ev.event[i].kind == ContactEventKind::kDetected) {
          detected_ticks.push_back(static_cast<int>(k));
          detected_values.push_back(ev.event[i].value);
        } else {
          released_ticks.push_back(static_cast<int>(k));
          released_values.push_back(ev.event[i].value);
        }
      }
      // The bare eq. (23) without hysteresis, for comparison.
      const bool now = tr.noisy[k] >= params.vertical_detect_n;
      if (now != raw) ++raw_changes;
      raw = now;
    }
    const size_t n = tr.contact_start_s.size();
    ASSERT_EQ(detected_ticks.size(), n) << "seed " << seed;
    ASSERT_EQ(released_ticks.size(), n) << "seed " << seed;
    EXPECT_GT(raw_changes, static_cast<int>(2 * n)) << "the bare threshold should chatter on this trace";
    for (size_t c = 0; c < n; ++c) {
      const int touch = static_cast<int>(std::lround(tr.contact_start_s[c] / kDt));
      // Detected within the impact ramp (50 N of a 600 N ramp over 30 ms is reached in ~1 tick).
      EXPECT_GE(detected_ticks[c], touch) << c;
      EXPECT_LE(detected_ticks[c], touch + 3) << c;
      EXPECT_GE(detected_values[c], params.vertical_detect_n);
      // Released on the unloading, after the clean signal fell below the release threshold.
      EXPECT_GT(released_ticks[c], detected_ticks[c]);
      EXPECT_LT(released_values[c], params.vertical_release_n);
      EXPECT_LT(tr.clean[released_ticks[c] - params.vertical_release_ticks], params.vertical_release_n + 20.0);
      EXPECT_GT(released_ticks[c], touch + static_cast<int>(0.8 / kDt)) << c;
      EXPECT_LT(released_ticks[c], touch + static_cast<int>(1.05 / kDt)) << c;
    }
  }
}

// Horizontal: noisy force on a swing foot through the admittance (eq. (17)); collisions are
// short pushes against an obstacle, one of them slow and hovering near the threshold.
TEST(ContactDetector, HorizontalCollisionsThroughTheAdmittanceDetectedOncePerCollision) {
  std::mt19937 rng(2024);
  std::normal_distribution<double> noise(0.0, 3.0);
  FootAdmittanceGains swing;
  swing.axis[0] = {1.0, 60.0, 1000.0, 1.0};  // zeta 0.95, natural frequency 31.6 rad/s
  swing.axis[1] = {1.0, 60.0, 1000.0, 1.0};
  swing.axis[2] = {1.0, 60.0, 1000.0, 0.0};
  FootAdmittance adm(FootAdmittanceParams(), swing);
  const ContactDetectorParams params;  // detect 0.015 m, release 0.008 m
  ContactDetector det(params);
  // (start, duration, peak force, axis)
  struct Collision {
    double t0, duration, force, ramp_s;
    int axis;
  };
  const Collision collisions[] = {{0.5, 0.15, 60.0, 0.02, 0},
                                  {1.5, 0.10, -45.0, 0.02, 1},
                                  {2.5, 0.8, 15.2, 0.35, 0},  // slow: |x_c| hovers around 0.015 m
                                  {4.0, 0.2, 80.0, 0.01, 0}};
  std::array<int, 2> detections{0, 0}, releases{0, 0}, raw_changes{0, 0};
  std::array<bool, 2> raw{false, false};
  std::array<int, 2> expected{0, 0};
  for (const Collision& c : collisions) ++expected[c.axis];
  std::vector<int> x_detect_ticks;
  const int n = static_cast<int>(5.5 / kDt);
  for (int k = 0; k < n; ++k) {
    const double t = k * kDt;
    Eigen::Vector3d f_meas(noise(rng), noise(rng), 0.0);
    for (const Collision& c : collisions) {
      const double shape = ramp(t, c.t0, c.t0 + c.ramp_s) * (1.0 - ramp(t, c.t0 + c.duration, c.t0 + c.duration + c.ramp_s));
      f_meas[c.axis] += c.force * shape;
    }
    // During the slow collision the leg sways: the push oscillates by +-3 N at 4 Hz, so |x_c|
    // crosses 0.015 m back and forth while staying far above the release threshold.
    if (t > 2.85 && t < 3.3) f_meas[0] += 3.0 * std::sin(2.0 * M_PI * 4.0 * (t - 2.85));
    const Eigen::Vector3d xc = adm.step(Eigen::Vector3d::Zero(), f_meas);
    const ContactEvents ev = det.step(xc.head<2>(), 0.0);
    for (int i = 0; i < ev.count; ++i) {
      const int axis = static_cast<int>(ev.event[i].axis);
      ASSERT_LT(axis, 2);
      if (ev.event[i].kind == ContactEventKind::kDetected) {
        ++detections[axis];
        EXPECT_GE(std::abs(ev.event[i].value), params.horizontal_detect_m);
        EXPECT_EQ(ev.event[i].value, xc[axis]);  // the signed displacement at the change
        if (axis == 0) x_detect_ticks.push_back(k);
      } else {
        ++releases[axis];
        EXPECT_LT(std::abs(ev.event[i].value), params.horizontal_release_m);
      }
    }
    for (int a = 0; a < 2; ++a) {
      const bool now = std::abs(xc[a]) >= params.horizontal_detect_m;
      if (now != raw[a]) ++raw_changes[a];
      raw[a] = now;
    }
  }
  EXPECT_EQ(detections[0], expected[0]);
  EXPECT_EQ(releases[0], expected[0]);
  EXPECT_EQ(detections[1], expected[1]);
  EXPECT_EQ(releases[1], expected[1]);
  EXPECT_GT(raw_changes[0], 2 * expected[0]) << "the slow collision should make the bare eq. (22) chatter";
  ASSERT_EQ(x_detect_ticks.size(), 3u);
  // The fast collisions are detected within 50 ms of their onset (the foot yields first).
  EXPECT_LT(x_detect_ticks[0] * kDt - 0.5, 0.05);
  EXPECT_LT(x_detect_ticks[2] * kDt - 4.0, 0.05);
  EXPECT_FALSE(det.horizontal_contact(0));
  EXPECT_FALSE(det.horizontal_contact(1));
}

TEST(HysteresisSwitch, ConfirmTicksMinimumHoldAndNaN) {
  HysteresisSwitch sw(HysteresisParams{10.0, 5.0, 2, 3, 4});
  EXPECT_EQ(sw.step(12.0), SwitchChange::kNone);  // 1 of 2 confirming ticks
  EXPECT_EQ(sw.step(std::nan("")), SwitchChange::kNone);  // NaN breaks the run
  EXPECT_EQ(sw.step(12.0), SwitchChange::kNone);
  EXPECT_EQ(sw.step(10.0), SwitchChange::kDetected);  // >= detect on 2 consecutive ticks
  EXPECT_TRUE(sw.active());
  // Below the release threshold at once, but the hold keeps it on for 4 ticks after the change.
  EXPECT_EQ(sw.step(0.0), SwitchChange::kNone);
  EXPECT_EQ(sw.step(0.0), SwitchChange::kNone);
  EXPECT_EQ(sw.step(0.0), SwitchChange::kNone);   // 3 confirming ticks, hold 3 < 4
  EXPECT_EQ(sw.step(0.0), SwitchChange::kReleased);
  EXPECT_FALSE(sw.active());
  // Values between release and detect change nothing in either state.
  for (int i = 0; i < 20; ++i) EXPECT_EQ(sw.step(7.0), SwitchChange::kNone);
  sw.reset(true);
  for (int i = 0; i < 20; ++i) EXPECT_EQ(sw.step(7.0), SwitchChange::kNone);
  EXPECT_TRUE(sw.active());
  EXPECT_EQ(sw.step(4.0), SwitchChange::kNone);
  EXPECT_EQ(sw.step(4.0), SwitchChange::kNone);
  EXPECT_EQ(sw.step(4.0), SwitchChange::kReleased);  // no hold after a reset
}

TEST(ContactDetector, ResetSetsTheSupportStateWithoutEvents) {
  ContactDetector det;
  det.reset(true);
  EXPECT_TRUE(det.vertical_contact());
  int releases = 0;
  for (int k = 0; k < 20; ++k) {
    const ContactEvents ev = det.step(Eigen::Vector2d(0.0, 0.0), k < 5 ? 400.0 : 0.0);
    for (int i = 0; i < ev.count; ++i) releases += ev.event[i].kind == ContactEventKind::kReleased;
  }
  EXPECT_EQ(releases, 1);
  EXPECT_FALSE(det.vertical_contact());
}

TEST(ContactDetector, EventsOfOneTickComeInAxisOrder) {
  ContactDetector det;
  const ContactEvents ev = det.step(Eigen::Vector2d(-0.02, 0.03), 80.0);
  ASSERT_EQ(ev.count, 3);
  EXPECT_EQ(ev.event[0].axis, ContactAxis::kX);
  EXPECT_EQ(ev.event[0].value, -0.02);
  EXPECT_EQ(ev.event[1].axis, ContactAxis::kY);
  EXPECT_EQ(ev.event[2].axis, ContactAxis::kZ);
  EXPECT_EQ(ev.event[2].value, 80.0);
  EXPECT_TRUE(det.horizontal_contact(0) && det.horizontal_contact(1) && det.vertical_contact());
}

TEST(ContactDetector, ValidationNamesTheField) {
  ContactDetectorParams p;
  p.horizontal_release_m = 0.02;  // above the 0.015 m detection threshold
  try {
    ContactDetector det(p);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("horizontal_release_m"), std::string::npos) << e.what();
  }
  p = ContactDetectorParams();
  p.vertical_release_ticks = 0;
  EXPECT_THROW(p.validate(), InputError);
  p = ContactDetectorParams();
  p.vertical_detect_n = std::nan("");
  EXPECT_THROW(p.validate(), InputError);
  EXPECT_NO_THROW(ContactDetectorParams().validate());
}

TEST(NoHeap, StepDoesNotAllocate) {
  ContactDetector det;
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, 20.0);
  int events = 0;
  const long before = g_allocations.load();
  for (int k = 0; k < 2000; ++k) {
    const double f = (k / 100) % 2 ? 500.0 : 0.0;
    events += det.step(Eigen::Vector2d(0.01 * std::sin(k * 0.05), 0.0), f + noise(rng)).count;
  }
  EXPECT_EQ(g_allocations.load() - before, 0);
  EXPECT_GT(events, 0);
  const long b2 = g_allocations.load();
  auto* v = new std::vector<int>(4);
  delete v;
  EXPECT_GE(g_allocations.load() - b2, 2);
}

}  // namespace
}  // namespace biped::controller
