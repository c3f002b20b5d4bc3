// Waist attitude from the IMU's gyro and accelerometer: a complementary filter on SO(3). The
// gyro is integrated every control tick; the accelerometer's specific force (gravity and the
// body's own acceleration) pulls the estimate's "up" toward its direction, slowly, and only while
// its magnitude is close to g (not through impacts). Yaw is not observable this way and drifts
// with the gyro; the controller takes its yaw from the plan anyway.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "base/param_schema.h"

namespace biped::controller {

struct AttitudeEstimatorParams {
  double accel_correction_gain_1_s = 0.01;
  double accel_gate_m_s2 = 1.5;
  /// Throws biped::InputError naming the field, its value and the allowed range.
  void validate() const;

  /// The parameter-file keys (controller.attitude.*), each declared once (base/param_schema.h).
  template <class V>
  void visit(V& v) { visit_fields(*this, v); }
  template <class V>
  void visit(V& v) const { visit_fields(*this, v); }
  template <class P, class V>
  static void visit_fields(P& p, V& v) {
    v("accel_correction_gain_1_s", p.accel_correction_gain_1_s, {0.0, 100.0},
      "filter: rate at which the accelerometer pulls the gyro-integrated tilt back; 0: gyro only");
    v("accel_gate_m_s2", p.accel_gate_m_s2, {1e-6, 100.0},
      "filter: the accelerometer corrects only while its magnitude is within this of g");
  }
};

class AttitudeEstimator {
 public:
  AttitudeEstimator(const AttitudeEstimatorParams& params, double dt_s, double gravity_m_s2);

  /// Levels the estimate on the measured specific force (the robot at rest), yaw zero.
  void reset(const Eigen::Vector3d& accel_m_s2);
  /// One control tick: gyro and accelerometer in the IMU frame. Returns the IMU frame's attitude
  /// in the world.
  const Eigen::Quaterniond& update(const Eigen::Vector3d& gyro_rad_s, const Eigen::Vector3d& accel_m_s2);
  const Eigen::Quaterniond& attitude() const { return q_; }

 private:
  AttitudeEstimatorParams params_;
  double dt_s_;
  double gravity_m_s2_;
  Eigen::Quaterniond q_ = Eigen::Quaterniond::Identity();
};

}  // namespace biped::controller
