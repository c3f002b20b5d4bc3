// Tests of controller/foot_admittance: eq. (17) with exact ZOH against the closed-form step
// responses (under-, critically and over-damped, and without spring), clamping, phase gain
// changes, eq. (18) against its closed form, validation, and no heap allocation per tick.
#include "controller/foot_admittance.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>
#include <string>
#include <vector>

#include "base/input_error.h"

#include "tests/support/alloc_counter.h"

namespace {
using biped::test::g_allocations;
}  // namespace


namespace biped::controller {
namespace {

constexpr double kDt = 0.005;

// Closed-form response of M x'' + D x' + K x = u (constant) from rest.
double step_response(double M, double D, double K, double u, double t) {
  if (K == 0.0) {
    const double tau = M / D;
    return (u / D) * (t - tau * (-std::expm1(-t / tau)));
  }
  const double xss = u / K;
  const double wn = std::sqrt(K / M);
  const double zeta = D / (2.0 * std::sqrt(K * M));
  if (zeta < 1.0) {
    const double wd = wn * std::sqrt(1.0 - zeta * zeta);
    return xss * (1.0 - std::exp(-zeta * wn * t) * (std::cos(wd * t) + zeta / std::sqrt(1.0 - zeta * zeta) * std::sin(wd * t)));
  }
  if (zeta == 1.0) return xss * (1.0 - (1.0 + wn * t) * std::exp(-wn * t));
  const double root = wn * std::sqrt(zeta * zeta - 1.0);
  const double r1 = -zeta * wn + root, r2 = -zeta * wn - root;
  return xss * (1.0 + (r2 * std::exp(r1 * t) - r1 * std::exp(r2 * t)) / (r1 - r2));
}

struct Case {
  const char* name;
  double M, D, K, force_error;
};

TEST(AdmittanceAxis, ExactZohMatchesClosedFormStepResponse) {
  const Case cases[] = {
      {"under-damped", 2.0, 40.0, 2000.0, 20.0},    // zeta 0.32
      {"critically damped", 1.0, 2.0 * std::sqrt(1500.0), 1500.0, -15.0},
      {"over-damped", 1.0, 500.0, 1000.0, 30.0},    // zeta 7.9
      {"stiff", 5.0, 300.0, 3000.0, 10.0},
      {"no spring", 3.0, 200.0, 0.0, 2.0},
  };
  for (const Case& c : cases) {
    AdmittanceAxis axis(kDt, 10.0);
    axis.set_gains(AdmittanceAxisGains{c.M, c.D, c.K, 1.0});
    double max_err = 0.0, max_abs = 0.0;
    for (int k = 1; k <= 600; ++k) {
      const double x = axis.step(c.force_error);
      const double ref = step_response(c.M, c.D, c.K, c.force_error, k * kDt);
      max_err = std::max(max_err, std::abs(x - ref));
      max_abs = std::max(max_abs, std::abs(ref));
    }
    EXPECT_LT(max_err, 1e-12 * max_abs) << c.name << " max error " << max_err << " of " << max_abs;
  }
}

TEST(AdmittanceAxis, ClosedFormCheckCanFail) {
  // Explicit Euler at 5 ms would be far off this tolerance: the comparison has teeth.
  const double M = 2.0, D = 40.0, K = 2000.0, u = 20.0;
  double x = 0.0, v = 0.0, max_err = 0.0;
  for (int k = 1; k <= 200; ++k) {
    const double a = (u - D * v - K * x) / M;
    x += kDt * v;
    v += kDt * a;
    max_err = std::max(max_err, std::abs(x - step_response(M, D, K, u, k * kDt)));
  }
  EXPECT_GT(max_err, 1e-4);
}

TEST(AdmittanceAxis, ForceGainScalesAndZeroBlocks) {
  AdmittanceAxis a(kDt, 1.0), b(kDt, 1.0), blocked(kDt, 1.0);
  a.set_gains(AdmittanceAxisGains{2.0, 300.0, 1500.0, 1.0});
  b.set_gains(AdmittanceAxisGains{2.0, 300.0, 1500.0, 0.5});
  blocked.set_gains(AdmittanceAxisGains{2.0, 300.0, 1500.0, 0.0});
  for (int k = 0; k < 50; ++k) {
    a.step(40.0);
    b.step(80.0);
    blocked.step(1000.0);
  }
  EXPECT_NEAR(a.displacement_m(), b.displacement_m(), 1e-15);
  EXPECT_EQ(blocked.displacement_m(), 0.0);
}

TEST(AdmittanceAxis, DisplacementIsClampedAndRecovers) {
  AdmittanceAxis axis(kDt, 0.02);
  axis.set_gains(AdmittanceAxisGains{1.0, 200.0, 1000.0, 1.0});
  for (int k = 0; k < 200; ++k) {
    const double x = axis.step(100.0);  // steady state 0.1 m, beyond the 0.02 m limit
    EXPECT_LE(x, 0.02);
  }
  EXPECT_EQ(axis.displacement_m(), 0.02);
  EXPECT_TRUE(axis.saturated());
  EXPECT_EQ(axis.velocity_m_s(), 0.0);
  for (int k = 0; k < 400; ++k) axis.step(0.0);
  EXPECT_FALSE(axis.saturated());
  EXPECT_NEAR(axis.displacement_m(), 0.0, 1e-6);
}

TEST(AdmittanceAxis, PhaseGainChangeKeepsTheState) {
  AdmittanceAxis axis(kDt, 1.0);
  axis.set_gains(AdmittanceAxisGains{2.0, 300.0, 1500.0, 1.0});
  for (int k = 0; k < 20; ++k) axis.step(30.0);
  const double x = axis.displacement_m(), v = axis.velocity_m_s();
  const Eigen::Matrix2d phi_before = axis.phi();
  axis.set_gains(AdmittanceAxisGains{1.0, 100.0, 3000.0, 1.0});
  EXPECT_EQ(axis.displacement_m(), x);
  EXPECT_EQ(axis.velocity_m_s(), v);
  EXPECT_GT((axis.phi() - phi_before).norm(), 1e-3);
  // The discrete model is exp(A dt): Phi(2 dt) = Phi(dt)^2 checked against another axis at 2 dt.
  AdmittanceAxis twice(2 * kDt, 1.0);
  twice.set_gains(AdmittanceAxisGains{1.0, 100.0, 3000.0, 1.0});
  EXPECT_NEAR((twice.phi() - axis.phi() * axis.phi()).norm(), 0.0, 1e-13);
  EXPECT_NEAR((twice.gamma() - (axis.phi() * axis.gamma() + axis.gamma())).norm(), 0.0, 1e-16);
}

TEST(FootAdmittance, ThreeAxesAndSignConvention) {
  FootAdmittanceGains gains;
  gains.axis[0] = {2.0, 300.0, 1500.0, 1.0};
  gains.axis[1] = {1.0, 100.0, 500.0, 1.0};
  gains.axis[2] = {2.0, 300.0, 1500.0, 0.0};
  FootAdmittance foot(FootAdmittanceParams(), gains);
  // The foot pushes an obstacle forward harder than the reference (0): it yields backward.
  const Eigen::Vector3d f_ref(0.0, 0.0, -100.0), f_meas(30.0, -10.0, -300.0);
  Eigen::Vector3d x;
  for (int k = 0; k < 1000; ++k) x = foot.step(f_ref, f_meas);  // 5 s: settled to e^-26
  EXPECT_NEAR(x.x(), -30.0 / 1500.0, 1e-8);
  EXPECT_NEAR(x.y(), 10.0 / 500.0, 1e-8);
  EXPECT_EQ(x.z(), 0.0);  // K_f = 0: blocked
  EXPECT_EQ(foot.displacement_m(), x);
  foot.reset();
  EXPECT_EQ(foot.displacement_m(), Eigen::Vector3d::Zero());
}

TEST(FootDamping, MatchesClosedFormFirstOrderResponseAndClamps) {
  FootDampingParams params;
  params.max_angle_rad = 0.8;
  params.axis[0] = {100.0, 100.0 / 1.5, 1.0};
  params.axis[1] = {80.0, 0.0, 0.5};  // no spring: pure integrator
  FootDamping damping(params);
  const Eigen::Vector2d tau_ref(5.0, -4.0), tau_meas(2.0, 0.0);
  for (int k = 1; k <= 400; ++k) {
    const Eigen::Vector2d d = damping.step(tau_ref, tau_meas);
    const double t = k * kDt;
    const double roll = (3.0 / (100.0 / 1.5)) * (-std::expm1(-(100.0 / 1.5) / 100.0 * t));
    const double pitch = 0.5 * (-4.0) * t / 80.0;
    EXPECT_NEAR(d[0], roll, 1e-14);
    EXPECT_NEAR(d[1], pitch, 1e-14);
  }
  // The clamp.
  params.max_angle_rad = 0.05;
  FootDamping clamped(params);
  for (int k = 0; k < 2000; ++k) clamped.step(Eigen::Vector2d(100.0, -100.0), Eigen::Vector2d::Zero());
  EXPECT_EQ(clamped.angles_rad()[0], 0.05);
  EXPECT_EQ(clamped.angles_rad()[1], -0.05);
  // Eq. (19): RPY(roll, pitch, 0) = Ry(pitch) Rx(roll).
  const Eigen::Matrix3d R = clamped.rotation();
  const Eigen::Matrix3d ref =
      (Eigen::AngleAxisd(-0.05, Eigen::Vector3d::UnitY()) * Eigen::AngleAxisd(0.05, Eigen::Vector3d::UnitX()))
          .toRotationMatrix();
  EXPECT_NEAR((R - ref).norm(), 0.0, 1e-15);
}

TEST(Validation, NamesTheFieldAndValue) {
  AdmittanceAxisGains g;
  g.mass_kg = 0.0;
  try {
    g.validate("swing.x");
    FAIL();
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("swing.x.mass_kg"), std::string::npos) << what;
    EXPECT_NE(what.find("(0, "), std::string::npos) << what;
  }
  FootAdmittanceGains fg;
  fg.axis[2].force_gain = -1.0;
  EXPECT_THROW(fg.validate(), InputError);
  EXPECT_THROW(FootAdmittance(FootAdmittanceParams(), fg), InputError);
  FootAdmittanceParams p;
  p.max_displacement_m[1] = 0.0;
  EXPECT_THROW(FootAdmittance{p}, InputError);
  FootDampingParams dp;
  dp.axis[1].damping_nm_s_per_rad = 0.0;
  EXPECT_THROW(FootDamping{dp}, InputError);
  EXPECT_NO_THROW(FootAdmittance());
  EXPECT_NO_THROW(FootDamping());
}

TEST(NoHeap, StepAndGainChangesDoNotAllocate) {
  FootAdmittance foot;
  FootDamping damping;
  FootAdmittanceGains stance, swing;
  stance.axis[0].force_gain = 0.0;
  swing.axis[0].stiffness_n_per_m = 800.0;
  double sink = 0.0;
  const long before = g_allocations.load();
  for (int k = 0; k < 500; ++k) {
    foot.set_gains(k % 100 < 50 ? stance : swing);
    sink += foot.step(Eigen::Vector3d(0, 0, -300), Eigen::Vector3d(5, -3, -320)).sum();
    sink += damping.step(Eigen::Vector2d(1, 2), Eigen::Vector2d(0, 0)).sum() + damping.rotation().trace();
  }
  EXPECT_EQ(g_allocations.load() - before, 0);
  EXPECT_TRUE(std::isfinite(sink));
  const long b2 = g_allocations.load();
  auto* v = new std::vector<double>(3);
  delete v;
  EXPECT_GE(g_allocations.load() - b2, 2);  // the counter counts
}

}  // namespace
}  // namespace biped::controller
