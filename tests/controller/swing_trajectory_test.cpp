// Tests of controller/swing_trajectory: eq. (11) against an independent Ritz solution of the
// optimal control problem and its Euler-Lagrange equation, tick-by-tick regeneration, the stop
// trajectory (13), eq. (14), eqs. (15)-(16), the vertical profile, rolling (6)-(7), and the
// absence of heap allocation in the per-tick calls.
#include "controller/swing_trajectory.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>
#include <vector>

#include "base/input_error.h"

#include "tests/support/alloc_counter.h"

namespace {
using biped::test::g_allocations;
}  // namespace


namespace biped::controller {
namespace {

constexpr double kDt = 0.005;

// ----- Independent solution of min int (x'^2 + x''^2) by the Ritz method ---------------------
// x = cubic Hermite (meets the four boundary values) + sum_k c_k s^(k+2) (1-s)^2, s = tau / T;
// the quadratic cost is integrated with composite Simpson and minimised by its normal equations.
struct RitzSolution {
  double x0, v0, x1, v1, T;
  Eigen::VectorXd c;
  // value, first and second derivative with respect to tau
  void eval(double tau, double* x, double* dx, double* ddx) const {
    const double s = tau / T;
    const double h00 = 2 * s * s * s - 3 * s * s + 1, h10 = s * s * s - 2 * s * s + s;
    const double h01 = -2 * s * s * s + 3 * s * s, h11 = s * s * s - s * s;
    const double d00 = 6 * s * s - 6 * s, d10 = 3 * s * s - 4 * s + 1, d01 = -6 * s * s + 6 * s, d11 = 3 * s * s - 2 * s;
    const double e00 = 12 * s - 6, e10 = 6 * s - 4, e01 = -12 * s + 6, e11 = 6 * s - 2;
    *x = h00 * x0 + h10 * T * v0 + h01 * x1 + h11 * T * v1;
    *dx = (d00 * x0 + d10 * T * v0 + d01 * x1 + d11 * T * v1) / T;
    *ddx = (e00 * x0 + e10 * T * v0 + e01 * x1 + e11 * T * v1) / (T * T);
    for (int k = 0; k < c.size(); ++k) {
      double p, dp, ddp;
      basis(k, s, &p, &dp, &ddp);
      *x += c[k] * p;
      *dx += c[k] * dp / T;
      *ddx += c[k] * ddp / (T * T);
    }
  }
  static void basis(int k, double s, double* p, double* dp, double* ddp) {
    const double a = k + 2.0;
    *p = std::pow(s, a) - 2 * std::pow(s, a + 1) + std::pow(s, a + 2);
    *dp = a * std::pow(s, a - 1) - 2 * (a + 1) * std::pow(s, a) + (a + 2) * std::pow(s, a + 1);
    *ddp = a * (a - 1) * std::pow(s, a - 2) - 2 * (a + 1) * a * std::pow(s, a - 1) + (a + 2) * (a + 1) * std::pow(s, a);
  }
};

RitzSolution ritz_solve(double x0, double v0, double x1, double v1, double T, int n_basis = 8) {
  RitzSolution sol{x0, v0, x1, v1, T, Eigen::VectorXd::Zero(n_basis)};
  Eigen::MatrixXd G = Eigen::MatrixXd::Zero(n_basis, n_basis);
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(n_basis);
  const int n = 2000;  // Simpson intervals
  for (int i = 0; i <= n; ++i) {
    const double w = (i == 0 || i == n) ? 1.0 : (i % 2 == 1 ? 4.0 : 2.0);
    const double tau = T * i / n;
    double hx, hdx, hddx;
    sol.eval(tau, &hx, &hdx, &hddx);  // c = 0: the Hermite part only
    std::vector<double> dp(n_basis), ddp(n_basis);
    for (int k = 0; k < n_basis; ++k) {
      double p;
      RitzSolution::basis(k, tau / T, &p, &dp[k], &ddp[k]);
      dp[k] /= T;
      ddp[k] /= T * T;
    }
    for (int k = 0; k < n_basis; ++k) {
      rhs[k] -= w * (hdx * dp[k] + hddx * ddp[k]);
      for (int l = 0; l < n_basis; ++l) G(k, l) += w * (dp[k] * dp[l] + ddp[k] * ddp[l]);
    }
  }
  sol.c = G.fullPivLu().solve(rhs);
  return sol;
}

TEST(MinVelocityTrajectory, BoundaryValuesAtStartAndEnd) {
  const double cases[][5] = {{0.0, 0.0, 0.3, 0.0, 0.7},  {0.1, 0.4, -0.2, 0.0, 0.35}, {-0.05, -0.3, 0.25, 0.1, 1.5},
                             {0.0, 0.2, 0.001, 0.0, 0.01}, {0.2, 0.0, 0.2, 0.0, 0.5},   {0.0, 1.0, 3.0, -0.5, 4.0}};
  for (const auto& c : cases) {
    const auto traj = MinVelocityTrajectory::solve(c[0], c[1], c[2], c[3], c[4]);
    const AxisSample s0 = traj.sample(0.0);
    const AxisSample s1 = traj.sample(c[4]);
    EXPECT_NEAR(s0.position_m, c[0], 1e-15);
    EXPECT_NEAR(s0.velocity_m_s, c[1], 1e-15);
    EXPECT_NEAR(s1.position_m, c[2], 1e-12) << "T = " << c[4];
    EXPECT_NEAR(s1.velocity_m_s, c[3], 1e-11) << "T = " << c[4];
    // Beyond the end the foot holds the target exactly.
    EXPECT_EQ(traj.sample(c[4] + 0.01).position_m, c[2]);
    EXPECT_EQ(traj.sample(c[4] + 0.01).velocity_m_s, c[3]);
  }
}

TEST(MinVelocityTrajectory, MatchesIndependentRitzSolutionOfTheOptimalControlProblem) {
  const double cases[][5] = {{0.0, 0.0, 0.3, 0.0, 0.65}, {0.1, 0.4, -0.2, 0.0, 0.35}, {-0.05, -0.3, 0.25, 0.0, 1.2}};
  for (const auto& c : cases) {
    const auto traj = MinVelocityTrajectory::solve(c[0], c[1], c[2], c[3], c[4]);
    const RitzSolution ritz = ritz_solve(c[0], c[1], c[2], c[3], c[4]);
    for (int i = 0; i <= 50; ++i) {
      const double tau = c[4] * i / 50.0;
      double x, dx, ddx;
      ritz.eval(tau, &x, &dx, &ddx);
      const AxisSample s = traj.sample(tau);
      EXPECT_NEAR(s.position_m, x, 1e-9) << "tau " << tau;
      EXPECT_NEAR(s.velocity_m_s, dx, 1e-8) << "tau " << tau;
      EXPECT_NEAR(s.acceleration_m_s2, ddx, 1e-6) << "tau " << tau;
    }
  }
}

TEST(MinVelocityTrajectory, RitzCheckCanFailForAWrongTrajectory) {
  // The cubic Hermite (minimum acceleration, not the paper's cost) differs measurably from the
  // Ritz optimum, so the comparison above has teeth.
  const RitzSolution ritz = ritz_solve(0.0, 0.0, 0.3, 0.0, 2.0);
  RitzSolution hermite = ritz;
  hermite.c.setZero();
  double x, dx, ddx, hx, hdx, hddx;
  ritz.eval(0.5, &x, &dx, &ddx);
  hermite.eval(0.5, &hx, &hdx, &hddx);
  EXPECT_GT(std::abs(x - hx), 1e-4);
}

TEST(MinVelocityTrajectory, SatisfiesEulerLagrangeByFiniteDifferences) {
  const auto traj = MinVelocityTrajectory::solve(0.05, 0.3, 0.4, 0.0, 1.1);
  const double h = 0.02;
  for (double tau = 0.1; tau < 1.0; tau += 0.1) {
    auto x = [&](double t) { return traj.sample(t).position_m; };
    const double d2 = (x(tau + h) - 2 * x(tau) + x(tau - h)) / (h * h);
    const double d4 = (x(tau + 2 * h) - 4 * x(tau + h) + 6 * x(tau) - 4 * x(tau - h) + x(tau - 2 * h)) / std::pow(h, 4);
    // O(h^2) truncation of both stencils; the second derivative itself is of order 1 m/s^2.
    EXPECT_NEAR(d4 - d2, 0.0, 2e-3) << "tau " << tau;
    // The analytic derivatives agree with central differences.
    const double dv = (x(tau + 1e-5) - x(tau - 1e-5)) / 2e-5;
    EXPECT_NEAR(traj.sample(tau).velocity_m_s, dv, 1e-8);
    EXPECT_NEAR(traj.sample(tau).acceleration_m_s2, d2, 1e-3);
    const double jerk_fd =
        (traj.sample(tau + 1e-5).acceleration_m_s2 - traj.sample(tau - 1e-5).acceleration_m_s2) / 2e-5;
    EXPECT_NEAR(traj.jerk(tau), jerk_fd, 1e-5);
  }
}

TEST(MinVelocityTrajectory, TinyDurationTendsToTheCubicHermiteWithoutBlowUp) {
  // For T -> 0 the exponentials reduce to a cubic; the solution must stay finite and match the
  // Hermite cubic x0 + v0 t + A t^2 + B t^3 to O(T^2) relative.
  for (double T : {1e-2, 1e-3, 1e-5, 1e-7}) {
    const double x0 = 0.1, v0 = 0.2, x1 = 0.1 + 0.15 * T, v1 = 0.0;
    const auto traj = MinVelocityTrajectory::solve(x0, v0, x1, v1, T);
    const double r1 = x1 - x0 - v0 * T, r2 = v1 - v0;
    const double A = (3 * r1 - r2 * T) / (T * T), B = (r2 * T - 2 * r1) / (T * T * T);
    const double shape = std::abs(r1) + std::abs(r2) * T;  // size of the non-linear part (m)
    for (double s : {0.0, 0.25, 0.5, 0.75, 1.0}) {
      const double t = s * T;
      const AxisSample got = traj.sample(t);
      ASSERT_TRUE(std::isfinite(got.position_m) && std::isfinite(got.acceleration_m_s2));
      EXPECT_NEAR(got.position_m - x0 - v0 * t, A * t * t + B * t * t * t, 1e-16 + T * T * shape) << T;
      EXPECT_NEAR(got.velocity_m_s - v0, 2 * A * t + 3 * B * t * t, 1e-15 + T * shape) << T;
      EXPECT_NEAR(got.acceleration_m_s2, 2 * A + 6 * B * t, 1e-8 * std::abs(2 * A + 6 * B * t) + shape) << T;
    }
  }
}

TEST(MinVelocityStep, TickByTickFromTheCurrentStateReachesTheTargetAndReproducesOneTrajectory) {
  const double t1 = 0.65;  // 130 ticks
  const auto reference = MinVelocityTrajectory::solve(0.0, 0.0, 0.3, 0.0, t1);
  double x = 0.0, v = 0.0, max_abs_acc = 0.0;
  const int ticks = 130;
  for (int k = 0; k < ticks; ++k) {
    const double now = k * kDt;
    const AxisSample s = min_velocity_step(x, v, 0.3, t1 - now, kDt);
    x = s.position_m;
    v = s.velocity_m_s;
    max_abs_acc = std::max(max_abs_acc, std::abs(s.acceleration_m_s2));
    if (k + 1 < ticks) {
      // Bellman consistency: the regenerated trajectory is the one solved at the start,
      // including the last ticks where the remaining time is a few milliseconds.
      const AxisSample r = reference.sample((k + 1) * kDt);
      EXPECT_NEAR(x, r.position_m, 1e-12) << "tick " << k;
      EXPECT_NEAR(v, r.velocity_m_s, 1e-10) << "tick " << k;
    }
  }
  EXPECT_EQ(x, 0.3);
  EXPECT_EQ(v, 0.0);
  double ref_max_acc = 0.0;
  for (int i = 0; i <= 1300; ++i) ref_max_acc = std::max(ref_max_acc, std::abs(reference.sample(i * 5e-4).acceleration_m_s2));
  EXPECT_LE(max_abs_acc, ref_max_acc * (1 + 1e-9));
  // After the end it holds.
  const AxisSample after = min_velocity_step(x, v, 0.3, -0.01, kDt);
  EXPECT_EQ(after.position_m, 0.3);
  EXPECT_EQ(after.velocity_m_s, 0.0);
}

TEST(MinVelocityStep, EndBetweenTicksAndLateTargetJumpsStayFinite) {
  // The end time falls between two ticks: the remaining time of the last regular step is
  // 7.3 ms, then 2.3 ms < dt, which snaps to the target.
  const double t1 = 0.6523;
  const auto reference = MinVelocityTrajectory::solve(0.0, 0.0, 0.3, 0.0, t1);
  double x = 0.0, v = 0.0;
  int k = 0;
  for (; k * kDt < t1; ++k) {
    const AxisSample s = min_velocity_step(x, v, 0.3, t1 - k * kDt, kDt);
    x = s.position_m;
    v = s.velocity_m_s;
    if ((k + 1) * kDt < t1) {
      EXPECT_NEAR(x, reference.sample((k + 1) * kDt).position_m, 1e-12);
    }
  }
  EXPECT_EQ(k, 131);
  EXPECT_EQ(x, 0.3);
  EXPECT_EQ(v, 0.0);
  // A target moved 1 cm with 6 ms left: large but finite, and the next tick is on the target.
  const AxisSample jump = min_velocity_step(0.3, 0.0, 0.31, 0.006, kDt);
  EXPECT_TRUE(std::isfinite(jump.position_m) && std::isfinite(jump.acceleration_m_s2));
  EXPECT_GT(jump.position_m, 0.3);
  EXPECT_LT(jump.position_m, 0.31);
  EXPECT_EQ(min_velocity_step(jump.position_m, jump.velocity_m_s, 0.31, 0.001, kDt).position_m, 0.31);
}

TEST(MinVelocityStep, FollowsAMovedTargetSmoothly) {
  double x = 0.0, v = 0.0;
  double prev_v = 0.0, max_dv = 0.0;
  for (int k = 0; k < 130; ++k) {
    const double target = k < 60 ? 0.3 : 0.2;
    const AxisSample s = min_velocity_step(x, v, target, 0.65 - k * kDt, kDt);
    x = s.position_m;
    v = s.velocity_m_s;
    max_dv = std::max(max_dv, std::abs(v - prev_v));
    prev_v = v;
  }
  EXPECT_EQ(x, 0.2);
  EXPECT_EQ(v, 0.0);
  EXPECT_LT(max_dv, 0.05);  // velocity stays continuous at the tick scale (no jump)
}

TEST(StopTrajectory, ZeroVelocityExactlyAtStopMonotonicAndContinuous) {
  const double ts = 0.05;
  for (double v0 : {0.6, -0.35}) {
    const double x0 = 0.12;
    EXPECT_EQ(stop_trajectory_sample(x0, v0, ts, ts).velocity_m_s, 0.0);
    const AxisSample start = stop_trajectory_sample(x0, v0, ts, 0.0);
    EXPECT_EQ(start.position_m, x0);
    EXPECT_NEAR(start.velocity_m_s, v0, 1e-15);
    const double x_end = stop_trajectory_sample(x0, v0, ts, ts).position_m;
    EXPECT_NEAR(stop_trajectory_sample(x0, v0, ts, ts - 1e-9).position_m, x_end, 1e-12);
    EXPECT_EQ(stop_trajectory_sample(x0, v0, ts, ts + 0.1).position_m, x_end);
    EXPECT_EQ(stop_trajectory_sample(x0, v0, ts, ts + 0.1).velocity_m_s, 0.0);
    // The stop distance of the closed form: v0 (ts e^ts - (e^ts - 1)) / (e^ts - 1) ~ v0 ts / 2.
    EXPECT_NEAR(x_end - x0, v0 * (ts * std::exp(ts) - std::expm1(ts)) / std::expm1(ts), 1e-15);
    EXPECT_NEAR((x_end - x0) / (v0 * ts), 0.5, 0.01);
    double prev_speed = std::abs(v0), prev_x = x0;
    for (int i = 1; i <= 500; ++i) {
      const AxisSample s = stop_trajectory_sample(x0, v0, ts, ts * i / 500.0);
      EXPECT_LE(std::abs(s.velocity_m_s), prev_speed);           // decelerates monotonically
      EXPECT_GE(s.velocity_m_s * v0, 0.0);                       // never reverses
      if (i < 500) {
        EXPECT_LT(s.acceleration_m_s2 * v0, 0.0);  // always braking until the stop
      }
      EXPECT_GE((s.position_m - prev_x) * v0, 0.0);              // moves forward only
      EXPECT_LT(std::abs(s.position_m - prev_x), std::abs(v0) * ts / 500.0 + 1e-15);  // continuous
      prev_speed = std::abs(s.velocity_m_s);
      prev_x = s.position_m;
    }
    // The family x = C1 e^t + C2 t + C3 satisfies x''' = x''.
    const double tau = 0.02, h = 1e-4;
    const double jerk_fd = (stop_trajectory_sample(x0, v0, ts, tau + h).acceleration_m_s2 -
                            stop_trajectory_sample(x0, v0, ts, tau - h).acceleration_m_s2) /
                           (2 * h);
    EXPECT_NEAR(jerk_fd, stop_trajectory_sample(x0, v0, ts, tau).acceleration_m_s2, 1e-6);
  }
}

TEST(StopTrajectory, TickByTickRegenerationReproducesTheSingleTrajectory) {
  const double ts = 0.05, x0 = 0.1, v0 = 0.5;
  double x = x0, v = v0;
  for (int k = 0; k < 14; ++k) {
    const AxisSample s = stop_step(x, v, ts - k * kDt, kDt);
    x = s.position_m;
    v = s.velocity_m_s;
    const AxisSample r = stop_trajectory_sample(x0, v0, ts, (k + 1) * kDt);
    EXPECT_NEAR(x, r.position_m, 1e-14);
    EXPECT_NEAR(v, r.velocity_m_s, 1e-13);
    if (k >= 9) {
      EXPECT_EQ(v, 0.0);
    }
  }
}

TEST(ReleaseTarget, Eq14Cases) {
  // Within the limit: the original landing position is kept.
  EXPECT_EQ(release_landing_target(0.30, 0.20, 1.0, 0.7, 0.5), 0.30);
  // Exactly at the limit: kept.
  EXPECT_EQ(release_landing_target(0.25, 0.0, 1.0, 0.5, 0.5), 0.25);
  // Too far: limited to v_lim (T_land - T_cur) toward the landing position, both directions.
  EXPECT_NEAR(release_landing_target(0.30, 0.05, 0.6, 0.4, 0.5), 0.05 + 0.5 * 0.2, 1e-15);
  EXPECT_NEAR(release_landing_target(-0.30, 0.05, 0.6, 0.4, 0.5), 0.05 - 0.5 * 0.2, 1e-15);
  // No time left: stay.
  EXPECT_EQ(release_landing_target(0.30, 0.05, 0.6, 0.6, 0.5), 0.05);
  EXPECT_EQ(release_landing_target(0.30, 0.05, 0.6, 0.7, 0.5), 0.05);
}

TEST(SupportTiming, EarlyContactShortensSingleSupport0p7To0p6) {
  const SupportTiming nominal{0.7, 0.7, 0.2};
  SupportTimingParams params;
  const auto up = update_support_timing(nominal, 0.6, 0.6, params);
  EXPECT_EQ(up.change, TimingChange::kEarlyContact);
  EXPECT_NEAR(up.timing.single_support_s, 0.6, 1e-12);
  EXPECT_NEAR(up.timing.landing_s, 0.6, 1e-12);
  EXPECT_NEAR(up.timing.next_double_support_s, 2 * (0.7 - 0.6), 1e-12);  // eq. (16) as printed
  params.rule = NextDoubleSupportRule::kKeepRollingEnd;
  const auto keep = update_support_timing(nominal, 0.6, 0.6, params);
  EXPECT_NEAR(keep.timing.next_double_support_s, 0.2 + 0.2, 1e-12);
  // The rolling then ends at the originally planned T_land + T_ds / 2.
  EXPECT_NEAR(keep.timing.landing_s + keep.timing.next_double_support_s / 2, 0.7 + 0.1, 1e-12);
  // A floor on the next double support.
  params.rule = NextDoubleSupportRule::kPaperEq16;
  params.min_next_double_support_s = 0.1;
  EXPECT_NEAR(update_support_timing(nominal, 0.68, 0.68, params).timing.next_double_support_s, 0.1, 1e-12);
}

TEST(SupportTiming, LateContactExtendsTickByTickTo0p8) {
  SupportTiming timing{0.7, 0.7, 0.2};
  const SupportTimingParams params;
  int extensions = 0;
  for (int k = 0; k <= 200; ++k) {
    const double now = k * kDt;
    std::optional<double> contact;
    if (k == 160) contact = now;  // contact at 0.8 s
    const auto up = update_support_timing(timing, now, contact, params);
    if (k < 140) {
      EXPECT_EQ(up.change, TimingChange::kNone) << k;
    }
    if (up.change == TimingChange::kExtended) ++extensions;
    timing = up.timing;
    if (contact) {
      EXPECT_EQ(up.change, TimingChange::kOnTimeContact);  // the extension had reached it
      break;
    }
  }
  EXPECT_EQ(extensions, 20);
  EXPECT_NEAR(timing.single_support_s, 0.8, 1e-9);
  EXPECT_NEAR(timing.landing_s, 0.8, 1e-9);
  EXPECT_EQ(timing.next_double_support_s, 0.2);  // eq. (16): unchanged when not early
}

// The late rule: the single support is extended tick by tick to the contact at 0.8 s (0.1 s
// after the plan), and the next double support shrinks by twice that, to its floor.
TEST(SupportTiming, LateContactShortensTheNextDoubleSupportByTwiceTheDelay) {
  SupportTimingParams params;
  params.late_rule = LateDoubleSupportRule::kShortenByTwiceTheDelay;
  params.min_late_double_support_s = 0.02;
  params.late_tolerance_s = 1.5 * kDt;
  SupportTiming timing{0.7, 0.7, 0.3, 0.7};
  for (int k = 0; k <= 160; ++k) {
    const double now = k * kDt;
    const auto up = update_support_timing(timing, now, k == 160 ? std::optional<double>(now) : std::nullopt, params);
    timing = up.timing;
  }
  EXPECT_NEAR(timing.single_support_s, 0.8, 1e-9);
  EXPECT_NEAR(timing.planned_landing_s, 0.7, 1e-12);
  EXPECT_NEAR(timing.next_double_support_s, 0.3 - 2 * 0.1, 1e-9);
  // Later still: the floor. Within the tolerance: unchanged.
  EXPECT_NEAR(update_support_timing({0.7, 0.85, 0.2, 0.7}, 0.85, 0.85, params).timing.next_double_support_s, 0.02, 1e-12);
  EXPECT_EQ(update_support_timing({0.7, 0.705, 0.2, 0.7}, 0.705, 0.705, params).timing.next_double_support_s, 0.2);
  // Eq. (16) as printed (the default) keeps it.
  params.late_rule = LateDoubleSupportRule::kPaperEq16;
  EXPECT_EQ(update_support_timing({0.7, 0.8, 0.2, 0.7}, 0.8, 0.8, params).timing.next_double_support_s, 0.2);
}

TEST(SupportTiming, OnTimeAndMissedExtension) {
  const SupportTimingParams params;
  const SupportTiming nominal{0.7, 0.7, 0.2};
  // Rounding noise between an extended landing time and the tick time is not an early contact.
  const auto on_time = update_support_timing(nominal, 0.7, 0.7 - 1e-13, params);
  EXPECT_EQ(on_time.change, TimingChange::kOnTimeContact);
  EXPECT_EQ(on_time.timing.next_double_support_s, 0.2);
  // A contact after T_land that was not extended: T_ss lengthened to it.
  const auto late = update_support_timing(nominal, 0.75, 0.75, params);
  EXPECT_EQ(late.change, TimingChange::kLateContact);
  EXPECT_NEAR(late.timing.single_support_s, 0.75, 1e-12);
}

// ----- Swing foot generator -------------------------------------------------------------------

SwingStep make_step() {
  SwingStep step;
  step.start_m = Eigen::Vector3d(0.0, -0.1, 0.0);
  step.target_m = Eigen::Vector3d(0.3, -0.08, 0.0);
  step.lift_off_s = 1.0;
  step.landing_s = 1.7;
  return step;
}

TEST(SwingFootGenerator, NominalSwingIsContinuousAndEndsOnTheTarget) {
  // A 5 cm apex: with lower apexes the descent quintic (which must meet the constant-speed
  // period with its velocity) rises a little above the apex, so max_z is checked where it is exact.
  SwingParams params;
  params.swing_height_m = 0.05;
  SwingFootGenerator gen(params);
  const SwingStep step = make_step();
  gen.start(step);
  SoleState prev = gen.state();
  double max_z = 0.0;
  const double t_const_start = step.landing_s - params.constant_descent_s;
  for (int k = 1; k <= 140; ++k) {
    const double t = step.lift_off_s + k * kDt;
    const SoleState s = gen.advance(t);
    for (int i = 0; i < 3; ++i) {
      // Velocity is continuous and consistent with the position (trapezoid rule, O(dt^3) jerk).
      EXPECT_NEAR(s.position_m[i] - prev.position_m[i], 0.5 * (s.velocity_m_s[i] + prev.velocity_m_s[i]) * kDt,
                  5e-6)
          << "tick " << k << " axis " << i;
      EXPECT_LT(std::abs(s.velocity_m_s[i] - prev.velocity_m_s[i]), 0.06) << "tick " << k << " axis " << i;
    }
    if (t > t_const_start + 1e-9) {
      EXPECT_NEAR(s.velocity_m_s.z(), -params.descent_speed_m_s, 1e-12) << t;
    }
    max_z = std::max(max_z, s.position_m.z());
    prev = s;
  }
  EXPECT_NEAR(max_z, params.swing_height_m, 1e-12);
  EXPECT_NEAR(gen.state().position_m.z(), step.target_m.z(), 1e-12);
  EXPECT_EQ(gen.state().position_m.x(), step.target_m.x());
  EXPECT_EQ(gen.state().position_m.y(), step.target_m.y());
  EXPECT_EQ(gen.state().velocity_m_s.x(), 0.0);
  EXPECT_EQ(gen.vertical_phase(), VerticalPhase::kConstant);
}

TEST(SwingFootGenerator, HorizontalReachesTargetAtTheHorizontalEndWithZeroVelocity) {
  SwingParams params;
  params.horizontal_end_before_landing_s = 0.05;
  SwingFootGenerator gen(params);
  gen.start(make_step());
  const int end_tick = static_cast<int>(std::lround((gen.horizontal_end_s() - 1.0) / kDt));
  for (int k = 1; k <= end_tick; ++k) gen.advance(1.0 + k * kDt);
  EXPECT_EQ(gen.state().position_m.x(), 0.3);
  EXPECT_EQ(gen.state().velocity_m_s.x(), 0.0);
  EXPECT_EQ(gen.state().position_m.y(), -0.08);
}

TEST(SwingFootGenerator, VerticalLiftMatchesTheSingleQuinticWhenRegeneratedEveryTick) {
  const SwingParams params;
  SwingFootGenerator gen(params);
  const SwingStep step = make_step();
  gen.start(step);
  const double apex_s = step.lift_off_s + params.lift_fraction * (step.landing_s - params.constant_descent_s - step.lift_off_s);
  const AxisSample from{0.0, 0.0, 0.0}, to{params.swing_height_m, 0.0, 0.0};
  for (int k = 1; 1.0 + k * kDt < apex_s - 1e-9; ++k) {
    const double t = 1.0 + k * kDt;
    gen.advance(t);
    const AxisSample ref = quintic_sample(from, to, apex_s - 1.0, t - 1.0);
    EXPECT_NEAR(gen.state().position_m.z(), ref.position_m, 1e-13);
    EXPECT_NEAR(gen.state().velocity_m_s.z(), ref.velocity_m_s, 1e-11);
  }
}

TEST(SwingFootGenerator, LateLandingContinuesAtConstantSpeedDownToTheFloor) {
  const SwingParams params;
  SwingFootGenerator gen(params);
  const SwingStep step = make_step();
  gen.start(step);
  int k = 1;
  for (; 1.0 + k * kDt <= step.landing_s + 1e-9; ++k) gen.advance(1.0 + k * kDt);
  EXPECT_NEAR(gen.state().position_m.z(), 0.0, 1e-12);
  double prev_z = gen.state().position_m.z();
  int extensions = 0;
  bool reached_floor = false;
  for (; k < 200; ++k) {
    gen.extend_one_tick();
    ++extensions;
    const SoleState& s = gen.advance(1.0 + k * kDt);
    if (!reached_floor && s.position_m.z() > gen.floor_height_m()) {
      EXPECT_NEAR(prev_z - s.position_m.z(), params.descent_speed_m_s * kDt, 1e-12);
      EXPECT_EQ(s.velocity_m_s.z(), -params.descent_speed_m_s);
    } else {
      reached_floor = true;
      EXPECT_EQ(s.position_m.z(), gen.floor_height_m());
      EXPECT_EQ(s.velocity_m_s.z(), 0.0);
    }
    EXPECT_EQ(s.position_m.x(), step.target_m.x());  // horizontal already at the target
    prev_z = s.position_m.z();
  }
  EXPECT_TRUE(reached_floor);
  EXPECT_NEAR(gen.floor_height_m(), -params.late_descent_limit_m, 1e-15);
  EXPECT_NEAR(gen.planned_landing_s(), step.landing_s + extensions * kDt, 1e-9);
  EXPECT_EQ(gen.original_landing_s(), step.landing_s);
}

TEST(SwingFootGenerator, CollisionStopsWithinStopTimeAndReleaseRetargetsPerEq14) {
  const SwingParams params;
  SwingFootGenerator gen(params);
  const SwingStep step = make_step();
  gen.start(step);
  int k = 1;
  for (; k <= 30; ++k) gen.advance(1.0 + k * kDt);  // t = 1.15, early in single support
  const double v_at_hit = gen.state().velocity_m_s.x();
  ASSERT_GT(v_at_hit, 0.1);
  ASSERT_TRUE(gen.on_horizontal_contact(0));
  EXPECT_FALSE(gen.on_horizontal_contact(0));  // already stopping
  EXPECT_EQ(gen.horizontal_mode(0), HorizontalMode::kStopping);
  const double x_hit = gen.state().position_m.x();
  for (int i = 0; i < 10; ++i, ++k) {
    const double v_before = gen.state().velocity_m_s.x();
    gen.advance(1.0 + k * kDt);
    EXPECT_LE(gen.state().velocity_m_s.x(), v_before);
  }
  // t_stop = 0.05 s = 10 ticks: stopped exactly.
  EXPECT_EQ(gen.state().velocity_m_s.x(), 0.0);
  EXPECT_EQ(gen.horizontal_mode(0), HorizontalMode::kStopped);
  const double x_stop = gen.state().position_m.x();
  EXPECT_NEAR(x_stop - x_hit, v_at_hit * 0.05 / 2, 0.002);
  for (int i = 0; i < 10; ++i, ++k) gen.advance(1.0 + k * kDt);
  EXPECT_EQ(gen.state().position_m.x(), x_stop);  // held until the release
  // y keeps tracking meanwhile.
  EXPECT_EQ(gen.horizontal_mode(1), HorizontalMode::kTracking);
  // Release at t = 1.25: 0.3 - x_stop over (1.65 - 1.25) s needs more than v_lim? compute.
  const double t_rel = 1.0 + (k - 1) * kDt;
  const double expected = release_landing_target(0.3, x_stop, gen.horizontal_end_s(), t_rel, params.release_speed_limit_m_s);
  const Eigen::Vector3d new_target = gen.on_horizontal_release(0, t_rel);
  EXPECT_EQ(new_target.x(), expected);
  EXPECT_EQ(gen.target_m().x(), expected);
  EXPECT_EQ(gen.horizontal_mode(0), HorizontalMode::kTracking);
  for (; 1.0 + k * kDt <= step.landing_s + 1e-9; ++k) gen.advance(1.0 + k * kDt);
  EXPECT_EQ(gen.state().position_m.x(), expected);
  EXPECT_EQ(gen.state().velocity_m_s.x(), 0.0);
}

TEST(SwingFootGenerator, ReleaseBeyondTheSpeedLimitShortensTheStep) {
  SwingParams params;
  params.release_speed_limit_m_s = 0.3;
  SwingFootGenerator gen(params);
  gen.start(make_step());
  int k = 1;
  for (; k <= 20; ++k) gen.advance(1.0 + k * kDt);
  gen.on_horizontal_contact(0);
  for (; k <= 90; ++k) gen.advance(1.0 + k * kDt);  // held until t = 1.45
  const double x_cur = gen.state().position_m.x();
  const double t = 1.0 + 90 * kDt;
  const Eigen::Vector3d target = gen.on_horizontal_release(0, t);
  EXPECT_NEAR(target.x(), x_cur + 0.3 * (gen.horizontal_end_s() - t), 1e-12);
  EXPECT_LT(target.x(), 0.3);
}

TEST(SwingFootGenerator, VerticalContactFreezesEveryAxis) {
  SwingFootGenerator gen;
  gen.start(make_step());
  int k = 1;
  for (; k <= 120; ++k) gen.advance(1.0 + k * kDt);  // t = 1.6, early landing
  gen.on_vertical_contact(1.6);
  EXPECT_TRUE(gen.landed());
  ASSERT_TRUE(gen.contact_s().has_value());
  EXPECT_EQ(*gen.contact_s(), 1.6);
  const Eigen::Vector3d p = gen.state().position_m;
  EXPECT_FALSE(gen.on_horizontal_contact(0));
  for (; k <= 160; ++k) gen.advance(1.0 + k * kDt);
  EXPECT_EQ(gen.state().position_m, p);
  EXPECT_EQ(gen.state().velocity_m_s, Eigen::Vector3d::Zero());
}

TEST(SwingFootGenerator, UnreleasedCollisionLandsWhereItStopped) {
  SwingFootGenerator gen;
  const SwingStep step = make_step();
  gen.start(step);
  int k = 1;
  for (; k <= 16; ++k) gen.advance(1.0 + k * kDt);
  gen.on_horizontal_contact(0);
  for (; 1.0 + k * kDt <= step.landing_s + 1e-9; ++k) gen.advance(1.0 + k * kDt);
  EXPECT_LT(gen.state().position_m.x(), 0.05);  // almost the initial position
  EXPECT_NEAR(gen.state().position_m.z(), 0.0, 1e-12);
}

// After a release the landing can be moved later: the foot stays up longer (at the old landing
// time it is still in the air) and lands on its target at the new time.
TEST(SwingFootGenerator, DelayedLandingKeepsTheFootUpAndLandsLater) {
  const SwingParams params;
  SwingFootGenerator plain(params), delayed(params);
  const SwingStep step = make_step();
  plain.start(step);
  delayed.start(step);
  const double delay = 0.1;
  const int n_old = static_cast<int>(std::lround((step.landing_s - step.lift_off_s) / kDt));
  const int n_new = n_old + static_cast<int>(std::lround(delay / kDt));
  double z_plain = 0, z_delayed = 0;
  for (int k = 1; k <= n_new; ++k) {
    const double t = step.lift_off_s + k * kDt;
    if (k == 30) delayed.delay_landing(delay);
    if (k <= n_old) z_plain = plain.advance(t).position_m.z();
    const SoleState& s = delayed.advance(t);
    if (k == n_old) z_delayed = s.position_m.z();
    if (k == n_new) {
      EXPECT_NEAR(s.position_m.x(), step.target_m.x(), 1e-9);
      EXPECT_NEAR(s.position_m.z(), step.target_m.z(), 1e-9);
    }
  }
  EXPECT_NEAR(delayed.planned_landing_s(), step.landing_s + delay, 1e-12);
  EXPECT_NEAR(z_plain, step.target_m.z(), 1e-9);
  EXPECT_GT(z_delayed, step.target_m.z() + 0.01);
  delayed.delay_landing(-1.0);  // a negative delay changes nothing
  EXPECT_NEAR(delayed.planned_landing_s(), step.landing_s + delay, 1e-12);
}

// Over a remembered obstacle: the foot rises in place to horizontal_start_height_m, only then
// moves forward, still reaches its target, and its apex is at least min_apex_m.
TEST(SwingFootGenerator, ClearanceOverAKnownObstacleRisesFirstThenMoves) {
  const SwingParams params;
  SwingFootGenerator gen(params);
  SwingStep step = make_step();
  step.horizontal_start_height_m = step.start_m.z() + 0.03;
  step.min_apex_m = step.start_m.z() + 0.05;
  gen.start(step);
  const int n = static_cast<int>(std::lround((step.landing_s - step.lift_off_s) / kDt));
  double max_z = 0.0;
  bool moved = false;
  for (int k = 1; k <= n; ++k) {
    const SoleState& s = gen.advance(step.lift_off_s + k * kDt);
    if (s.position_m.x() != step.start_m.x()) {
      if (!moved) {
        EXPECT_GE(s.position_m.z(), step.horizontal_start_height_m - 0.002) << "moved at tick " << k;
      }
      moved = true;
    }
    max_z = std::max(max_z, s.position_m.z());
  }
  EXPECT_TRUE(moved);
  EXPECT_GE(max_z, step.min_apex_m - 1e-9);
  EXPECT_NEAR(gen.state().position_m.x(), step.target_m.x(), 1e-9);
  EXPECT_NEAR(gen.state().position_m.y(), step.target_m.y(), 1e-9);
  // Without the constraint the same step moves forward from the first tick.
  SwingFootGenerator plain(params);
  plain.start(make_step());
  EXPECT_NE(plain.advance(step.lift_off_s + kDt).position_m.x(), step.start_m.x());
}

TEST(SwingFootGenerator, InvalidParamsThrowInputError) {
  SwingParams p;
  p.swing_height_m = -0.01;
  EXPECT_THROW(p.validate(), InputError);
  p = SwingParams();
  p.descent_speed_m_s = 1.0;
  p.constant_descent_s = 0.1;  // 0.1 m of constant descent above a 0.05 m apex
  EXPECT_THROW(SwingFootGenerator{p}, InputError);
  p = SwingParams();
  p.lift_fraction = std::nan("");
  EXPECT_THROW(p.validate(), InputError);
  try {
    SwingParams q;
    q.stop_time_s = 0.0;
    q.validate();
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("stop_time_s"), std::string::npos);
  }
  EXPECT_NO_THROW(SwingParams().validate());
  EXPECT_NO_THROW(SupportTimingParams().validate());
  SupportTimingParams tp;
  tp.late_tolerance_s = -0.01;
  try {
    tp.validate();
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("late_tolerance_s"), std::string::npos);
  }
  EXPECT_NO_THROW(RollingParams().validate());
  RollingParams r;
  r.heel_strike_pitch_rad = 0.2;
  EXPECT_THROW(r.validate(), InputError);
}

// ----- Rolling ----------------------------------------------------------------------------------

TEST(Rolling, PitchProfileHitsKnotsAndIsContinuous) {
  const RollingTiming timing{0.9, 1.0, 1.7, 1.8};
  const RollingParams params{0.15, -0.1};
  EXPECT_EQ(rolling_pitch(0.85, timing, params).position_m, 0.0);
  EXPECT_EQ(rolling_pitch(1.0, timing, params).position_m, 0.15);
  EXPECT_EQ(rolling_pitch(1.7, timing, params).position_m, -0.1);
  EXPECT_EQ(rolling_pitch(1.8, timing, params).position_m, 0.0);
  double prev = 0.0;
  for (int i = 1; i <= 2000; ++i) {
    const double t = 0.85 + i * 1e-3 * 0.5;
    const AxisSample s = rolling_pitch(t, timing, params);
    EXPECT_LT(std::abs(s.position_m - prev), 0.005) << t;
    const double fd = (rolling_pitch(t + 1e-6, timing, params).position_m - rolling_pitch(t - 1e-6, timing, params).position_m) / 2e-6;
    EXPECT_NEAR(s.velocity_m_s, fd, 1e-5) << t;
    prev = s.position_m;
  }
  EXPECT_EQ(rolling_pitch(1.2, timing, RollingParams{}).position_m, 0.0);  // disabled
}

TEST(Rolling, PivotMovesFromToeToHeel) {
  const Eigen::Vector3d toe(0.13, 0.0, 0.0), heel(-0.1, 0.0, 0.0);
  EXPECT_EQ(pivot_vector(0.9, 1.0, 1.7, toe, heel), toe);
  EXPECT_EQ(pivot_vector(1.7, 1.0, 1.7, toe, heel), heel);
  EXPECT_NEAR((pivot_vector(1.0 + 1e-9, 1.0, 1.7, toe, heel) - toe).norm(), 0.0, 1e-9);
  EXPECT_NEAR((pivot_vector(1.7 - 1e-9, 1.0, 1.7, toe, heel) - heel).norm(), 0.0, 1e-9);
  EXPECT_NEAR(pivot_vector(1.35, 1.0, 1.7, toe, heel).x(), 0.5 * (toe.x() + heel.x()), 1e-12);  // symmetric
}

TEST(Rolling, Eq6KeepsThePivotPointFixedAndEq7ComposesRotations) {
  const Eigen::Vector3d sole(0.3, -0.1, 0.02), pivot(0.13, 0.0, 0.0), s2a(0.0, 0.0, 0.105);
  const Eigen::Vector3d xc(0.004, -0.002, 0.001);
  const Eigen::Matrix3d Rc =
      (Eigen::AngleAxisd(0.03, Eigen::Vector3d::UnitY()) * Eigen::AngleAxisd(-0.02, Eigen::Vector3d::UnitX()))
          .toRotationMatrix();
  const AnklePose flat = ankle_from_sole(sole, pivot, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero(),
                                         Eigen::Matrix3d::Identity(), s2a);
  EXPECT_NEAR((flat.position_m - (sole + s2a)).norm(), 0.0, 1e-15);
  Eigen::Vector3d pivot_world_ref;
  for (double pitch : {0.0, 0.1, -0.2, 0.3}) {
    const Eigen::Matrix3d Rs = rolling_rotation(pitch);
    const AnklePose pose = ankle_from_sole(sole, pivot, Rs, xc, Rc, s2a);
    EXPECT_NEAR((pose.rotation - Rc * Rs).norm(), 0.0, 1e-15);
    // The foot is rigid: its pivot point is at ankle + R_ankle (pivot - s2a) in the world.
    const Eigen::Vector3d pivot_world = pose.position_m + pose.rotation * (pivot - s2a);
    if (pitch == 0.0) pivot_world_ref = pivot_world;
    EXPECT_NEAR((pivot_world - pivot_world_ref).norm(), 0.0, 1e-15) << pitch;
  }
  EXPECT_NEAR((pivot_world_ref - (sole + Rc * pivot + xc)).norm(), 0.0, 1e-15);
  EXPECT_NEAR(rolling_rotation(0.2)(0, 2), std::sin(0.2), 1e-15);  // +pitch: toe (+x) goes down
}

// ----- No heap allocation per tick -------------------------------------------------------------

TEST(NoHeap, PerTickCallsDoNotAllocate) {
  SwingFootGenerator gen;
  const SwingStep step = make_step();
  const RollingTiming rt{0.9, 1.0, 1.7, 1.8};
  const RollingParams rp{0.1, -0.1};
  const SupportTimingParams tp;
  SupportTiming timing{0.7, 1.7, 0.2, 1.7};
  double sink = 0.0;
  const long before = g_allocations.load();
  gen.start(step);
  for (int k = 1; k <= 200; ++k) {
    const double t = 1.0 + k * kDt;
    if (k == 30) gen.on_horizontal_contact(0);
    if (k == 50) sink += gen.on_horizontal_release(0, t).x();
    if (k > 140) gen.extend_one_tick();
    if (k == 170) gen.on_vertical_contact(t);
    const SoleState& s = gen.advance(t);
    const auto up = update_support_timing(timing, t, k == 170 ? std::optional<double>(t) : std::nullopt, tp);
    timing = up.timing;
    const AxisSample pitch = rolling_pitch(t, rt, rp);
    const Eigen::Vector3d pivot = pivot_vector(t, 1.0, 1.7, Eigen::Vector3d(0.13, 0, 0), Eigen::Vector3d(-0.1, 0, 0));
    const AnklePose pose = ankle_from_sole(s.position_m, pivot, rolling_rotation(pitch.position_m),
                                           Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity(),
                                           Eigen::Vector3d(0, 0, 0.1));
    sink += pose.position_m.sum() + min_velocity_step(0.0, 0.1, 0.3, 0.5, kDt).position_m +
            stop_step(0.0, 0.3, 0.04, kDt).position_m;
  }
  const long after = g_allocations.load();
  EXPECT_EQ(after - before, 0);
  EXPECT_TRUE(std::isfinite(sink));
  // The counter works: a vector allocates.
  const long b2 = g_allocations.load();
  std::vector<double>* v = new std::vector<double>(10);
  delete v;
  EXPECT_GE(g_allocations.load() - b2, 2);
}

}  // namespace
}  // namespace biped::controller
