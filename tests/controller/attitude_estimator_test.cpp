// Tests of controller/attitude_estimator: levelling on gravity, gyro integration against the
// closed-form rotation, the accelerometer correction's exponential convergence (small-angle
// closed form), the gate that ignores impacts, and validation.
#include "controller/attitude_estimator.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "base/input_error.h"

namespace biped::controller {
namespace {

constexpr double kDt = 0.005;
constexpr double kG = 9.81;

// Angle between the estimate's "up" and the truth's, rad.
double tilt_error(const Eigen::Quaterniond& est, const Eigen::Quaterniond& truth) {
  const Eigen::Vector3d a = est.conjugate() * Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d b = truth.conjugate() * Eigen::Vector3d::UnitZ();
  return std::acos(std::clamp(a.dot(b), -1.0, 1.0));
}

// Specific force an IMU at rest with attitude q reads: +g up, in its own frame.
Eigen::Vector3d at_rest(const Eigen::Quaterniond& q) { return q.conjugate() * Eigen::Vector3d(0, 0, kG); }

TEST(AttitudeEstimator, ResetLevelsOnGravity) {
  AttitudeEstimatorParams p;
  AttitudeEstimator e(p, kDt, kG);
  const Eigen::Quaterniond truth(Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 0).normalized()));
  e.reset(at_rest(truth));
  EXPECT_LT(tilt_error(e.attitude(), truth), 1e-12);
}

TEST(AttitudeEstimator, IntegratesTheGyroLikeTheClosedFormRotation) {
  AttitudeEstimatorParams p;
  p.accel_correction_gain_1_s = 0.0;  // gyro only
  AttitudeEstimator e(p, kDt, kG);
  e.reset(Eigen::Vector3d(0, 0, kG));
  const Eigen::Vector3d w(0.2, -0.1, 0.4);  // constant body rate, rad/s
  for (int k = 0; k < 200; ++k) e.update(w, Eigen::Vector3d::Zero());
  const Eigen::Quaterniond expected(Eigen::AngleAxisd(w.norm() * 200 * kDt, w.normalized()));
  EXPECT_LT(e.attitude().angularDistance(expected), 1e-12);
}

TEST(AttitudeEstimator, AccelerometerPullsTheTiltBackExponentially) {
  AttitudeEstimatorParams p;
  p.accel_correction_gain_1_s = 0.5;
  AttitudeEstimator e(p, kDt, kG);
  const double e0 = 0.02;  // rad, a wrong start about x
  e.reset(at_rest(Eigen::Quaterniond(Eigen::AngleAxisd(e0, Eigen::Vector3d::UnitX()))));
  const Eigen::Quaterniond truth = Eigen::Quaterniond::Identity();
  for (int k = 1; k <= 400; ++k) {
    e.update(Eigen::Vector3d::Zero(), at_rest(truth));
    // Small angles: d err / dt = -k sin(err) ~ -k err, per tick (1 - k dt).
    const double expected = e0 * std::pow(1.0 - p.accel_correction_gain_1_s * kDt, k);
    if (k % 100 == 0) {
      EXPECT_NEAR(tilt_error(e.attitude(), truth), expected, 2e-6) << "tick " << k;
    }
  }
}

TEST(AttitudeEstimator, ImpactsOutsideTheGateDoNotCorrect) {
  AttitudeEstimatorParams p;
  p.accel_correction_gain_1_s = 5.0;
  AttitudeEstimator e(p, kDt, kG);
  e.reset(Eigen::Vector3d(0, 0, kG));
  // A sideways 3 g spike: outside the gate, ignored; the estimate stays level.
  for (int k = 0; k < 10; ++k) e.update(Eigen::Vector3d::Zero(), Eigen::Vector3d(30.0, 0.0, kG));
  EXPECT_LT(tilt_error(e.attitude(), Eigen::Quaterniond::Identity()), 1e-12);
  // Inside the gate (a 0.5 m/s^2 sideways acceleration) it does act.
  e.update(Eigen::Vector3d::Zero(), Eigen::Vector3d(0.5, 0.0, kG));
  EXPECT_GT(tilt_error(e.attitude(), Eigen::Quaterniond::Identity()), 1e-5);
}

TEST(AttitudeEstimator, ValidationNamesTheField) {
  AttitudeEstimatorParams p;
  p.accel_gate_m_s2 = 0.0;
  try {
    p.validate();
    FAIL() << "no error";
  } catch (const InputError& err) {
    EXPECT_NE(std::string(err.what()).find("accel_gate_m_s2 = 0"), std::string::npos) << err.what();
  }
  p = AttitudeEstimatorParams();
  p.accel_correction_gain_1_s = -1.0;
  EXPECT_THROW(p.validate(), InputError);
}

}  // namespace
}  // namespace biped::controller
