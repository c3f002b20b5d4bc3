// Hand-made inputs for the unit tests of the controller's components (walk schedule, state
// estimator, pattern planner, reactive swing, stabilizer, terrain adaptation, foot rolling):
// the HRP-2 model, a standing sensor frame and the ankle sensor's reading of a known contact.
// No simulator: every number a component sees is built here or in the test.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>

#include "controller/foot_geometry.h"
#include "controller/telemetry.h"
#include "robot/robot_model.h"
#include "robot/sensor_frame.h"
#include "robot/urdf_loader.h"

namespace biped::controller::test {

constexpr double kDt = kControlPeriod_s;
constexpr double kG =
    9.81;  // ControllerParams::pattern.gravity_m_s2, what the controller hands its components

/// The model the commands use (tests run from the repository root).
inline const RobotModel& hrp2() {
  static const RobotModel m = load_urdf_file("data/hrp2/hrp2.urdf");
  return m;
}

inline const FootGeometry& hrp2_geometry() {
  static const FootGeometry g = FootGeometry::of(hrp2());
  return g;
}

/// The robot standing in half-sitting: encoders, an IMU whose waist has attitude `attitude` at
/// the end of the tick (the accelerometer reads gravity in it) and turned there from `previous`
/// during the tick (the gyro reads the constant rate of that turn), no force on the feet. The
/// attitude filter of a state estimator whose estimate was `previous` then estimates `attitude`
/// (exactly with its accelerometer correction off, AttitudeEstimatorParams::
/// accel_correction_gain_1_s = 0).
inline SensorFrame standing_frame(const Eigen::Quaterniond& attitude, const Eigen::Quaterniond& previous) {
  SensorFrame s;
  s.q_rad = half_sitting_posture();
  const Eigen::Vector3d accel = attitude.conjugate() * Eigen::Vector3d(0.0, 0.0, kG);
  s.imu.accel_m_s2 = {accel.x(), accel.y(), accel.z()};
  const Eigen::AngleAxisd turn(previous.conjugate() * attitude);  // in the IMU frame
  const Eigen::Vector3d gyro = turn.axis() * (turn.angle() / kControlPeriod_s);
  s.imu.gyro_rad_s = {gyro.x(), gyro.y(), gyro.z()};
  return s;
}

/// The robot standing still in half-sitting with the waist at `attitude` (level by default).
inline SensorFrame standing_frame(const Eigen::Quaterniond& attitude = Eigen::Quaterniond::Identity()) {
  return standing_frame(attitude, attitude);
}

/// The IMU (waist) tilted by `roll` about x, then `pitch` about y (the decomposition
/// roll_pitch_of() inverts: R = Ry(pitch) Rx(roll)).
inline Eigen::Quaterniond tilt(double roll, double pitch) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                            Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()));
}

/// What the ankle sensor of `foot` reads when the ground pushes on the sole with `force_n`
/// (sole axes) at the point `cop_sole_m` of the sole's bottom face (sole frame): the force and
/// its moment about the sensor's origin, in the sensor frame.
inline Wrench wrench_at(const FootGeometry& g, int foot, const Eigen::Vector2d& cop_sole_m,
                        const Eigen::Vector3d& force_n) {
  const Eigen::Isometry3d& X_sole_ft = g.X_sole_ft[static_cast<std::size_t>(foot)];
  const Eigen::Vector3d lever =
      Eigen::Vector3d(cop_sole_m.x(), cop_sole_m.y(), 0.0) - X_sole_ft.translation();
  const Eigen::Vector3d f = X_sole_ft.linear().transpose() * force_n;
  const Eigen::Vector3d t = X_sole_ft.linear().transpose() * lever.cross(force_n);
  Wrench w;
  w.force_n = {f.x(), f.y(), f.z()};
  w.torque_nm = {t.x(), t.y(), t.z()};
  return w;
}

/// A vertical load `fz_n` with its centre of pressure at `cop_sole_m`.
inline Wrench load_at(const FootGeometry& g, int foot, const Eigen::Vector2d& cop_sole_m, double fz_n) {
  return wrench_at(g, foot, cop_sole_m, Eigen::Vector3d(0.0, 0.0, fz_n));
}

/// The events of one tick, as the controller collects them.
struct EventLog {
  std::array<Event, kMaxEventsPerTick> events{};
  int count = 0;
  EventSink sink(double t_s) {
    count = 0;
    return EventSink{&events, &count, t_s};
  }
  bool has(EventKind kind) const {
    for (int i = 0; i < count; ++i) {
      if (events[static_cast<std::size_t>(i)].kind == static_cast<int>(kind)) return true;
    }
    return false;
  }
  const Event* find(EventKind kind) const {
    for (int i = 0; i < count; ++i) {
      if (events[static_cast<std::size_t>(i)].kind == static_cast<int>(kind))
        return &events[static_cast<std::size_t>(i)];
    }
    return nullptr;
  }
};

}  // namespace biped::controller::test
