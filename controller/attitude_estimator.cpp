#include "controller/attitude_estimator.h"

#include <cmath>

#include "base/input_error.h"

namespace biped::controller {

void AttitudeEstimatorParams::validate() const { params::check(*this, "AttitudeEstimatorParams"); }

AttitudeEstimator::AttitudeEstimator(const AttitudeEstimatorParams& params, double dt_s, double gravity_m_s2)
    : params_(params), dt_s_(dt_s), gravity_m_s2_(gravity_m_s2) {
  params_.validate();
}

void AttitudeEstimator::reset(const Eigen::Vector3d& accel_m_s2) {
  // At rest the specific force points up: the rotation taking it onto the world's z axis.
  q_ = accel_m_s2.norm() > 0.0 ? Eigen::Quaterniond::FromTwoVectors(accel_m_s2, Eigen::Vector3d::UnitZ())
                               : Eigen::Quaterniond::Identity();
}

const Eigen::Quaterniond& AttitudeEstimator::update(const Eigen::Vector3d& gyro_rad_s, const Eigen::Vector3d& accel_m_s2) {
  Eigen::Vector3d w = gyro_rad_s;
  const double a = accel_m_s2.norm();
  if (a > 0.0 && std::abs(a - gravity_m_s2_) < params_.accel_gate_m_s2) {
    // Estimated "up" in the IMU frame; the correction turns it toward the measured one
    // (d up / dt = up x w, so w += k (measured x up) moves it along the measured direction).
    const Eigen::Vector3d up = q_.conjugate() * Eigen::Vector3d::UnitZ();
    w += params_.accel_correction_gain_1_s * (accel_m_s2 / a).cross(up);
  }
  const Eigen::Vector3d turn = w * dt_s_;
  const double angle = turn.norm();
  if (angle > 0.0) q_ = (q_ * Eigen::Quaterniond(Eigen::AngleAxisd(angle, turn / angle))).normalized();
  return q_;
}

}  // namespace biped::controller
