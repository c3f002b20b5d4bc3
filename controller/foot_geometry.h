// What the controller takes from the robot model once: where each ankle force sensor sits in its
// sole frame, the sole's size, the IMU in the waist, the masses. Constants, no state.
#pragma once

#include <array>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "controller/support_polygon.h"
#include "robot/robot_model.h"

namespace biped::controller {

struct FootGeometry {
  std::array<Eigen::Isometry3d, 2> X_sole_ft{Eigen::Isometry3d::Identity(), Eigen::Isometry3d::Identity()};  ///< ankle F/T frame in the sole frame
  std::array<Eigen::Vector3d, 2> ankle_in_sole_m{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};  ///< ankle joint origin in the sole frame
  double sole_half_length_m = 0.1086;  ///< from the foot's box collision geometry
  double sole_half_width_m = 0.069;
  Eigen::Isometry3d X_BI = Eigen::Isometry3d::Identity();  ///< IMU in the waist
  double foot_mass_kg = 0.0;   ///< the sole link (below the ankle sensor)
  double total_mass_kg = 0.0;

  /// From the model's sole, ankle F/T and IMU frames and the sole link's box collision.
  static FootGeometry of(const RobotModel& model);
  /// The sole's outline centred at `sole_m` (world x, y), shrunk by `margin_m`.
  ConvexPolygon sole_polygon(const Eigen::Vector3d& sole_m, double margin_m) const;
};

}  // namespace biped::controller
