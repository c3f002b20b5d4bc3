// What a controller may read from the robot, and what it sends back. Fixed-size plain data:
// copied into logs field by field and re-fed in replay.
#pragma once

#include <array>
#include <cstdint>

#include "robot/robot_model.h"

namespace biped {

/// A 6-axis wrench measured by an ankle force/torque sensor, expressed in the sensor frame and
/// taken about the sensor frame's origin. It is the wrench the ground (through the sole)
/// applies to the foot.
struct Wrench {
  std::array<double, 3> force_n{};
  std::array<double, 3> torque_nm{};
};

/// The waist IMU, expressed in the IMU frame.
struct ImuReading {
  std::array<double, 3> gyro_rad_s{};    ///< angular velocity
  std::array<double, 3> accel_m_s2{};    ///< specific force (reads +g upward at rest)
};

/// One sample of every sensor, taken at the end of control tick `tick`. Only what HRP-2's own
/// sensors measure: no attitude (the controller estimates it from the gyro and accelerometer),
/// nothing of the simulator's truth.
struct SensorFrame {
  std::uint64_t tick = 0;                          ///< control tick counter, time = tick * 5 ms
  double time_s = 0.0;                             ///< simulated time at the sample
  std::array<double, kNumJoints> q_rad{};          ///< encoder angles, kJointNames order
  std::array<double, kNumJoints> dq_rad_s{};       ///< encoder velocities
  std::array<Wrench, 2> ankle_ft{};                ///< indexed by Foot (0 right, 1 left)
  ImuReading imu;
};

/// Desired angles for every actuated joint; the servos track them until the next command.
struct JointCommand {
  std::array<double, kNumJoints> q_des_rad{};
};

/// Control period of the walking controller (the paper's sampling period).
constexpr double kControlPeriod_s = 0.005;
/// Control period in nanoseconds, the unit of log time stamps.
constexpr std::uint64_t kControlPeriod_ns = 5000000;

}  // namespace biped

namespace biped {

/// Calls v(name, unit, field) for every field of a SensorFrame in a fixed order (logs, replay).
template <class F, class V>
void visit_sensor_fields(F& f, V&& v) {
  v("tick", "", f.tick);
  v("time_s", "s", f.time_s);
  v("q_rad", "rad", f.q_rad);
  v("dq_rad_s", "rad/s", f.dq_rad_s);
  v("right_force_n", "N", f.ankle_ft[0].force_n);
  v("right_torque_nm", "N m", f.ankle_ft[0].torque_nm);
  v("left_force_n", "N", f.ankle_ft[1].force_n);
  v("left_torque_nm", "N m", f.ankle_ft[1].torque_nm);
  v("imu_gyro_rad_s", "rad/s", f.imu.gyro_rad_s);
  v("imu_accel_m_s2", "m/s^2", f.imu.accel_m_s2);
}

/// Calls v(name, unit, field) for every field of a JointCommand.
template <class C, class V>
void visit_command_fields(C& c, V&& v) {
  v("q_des_rad", "rad", c.q_des_rad);
}

}  // namespace biped
