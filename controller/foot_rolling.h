// The paper's foot rolling (Section IV-D, eqs. (6)-(7)): the rear foot turns about its toe from
// the middle of the double support to its lift-off, in the air the pivot moves to the heel and
// the pitch to the heel-strike pitch at the planned landing, and after the touch-down the foot
// turns flat about its heel by the middle of the next double support. Fifth-order rest-to-rest
// segments whose knots move with the detected lift-off, contact and double-support durations.
#pragma once

#include <array>

#include <Eigen/Core>

#include "controller/swing_trajectory.h"
#include "controller/walk_schedule.h"

namespace biped::controller {

/// What the rolling of one tick needs to know about the walk.
struct RollingInput {
  double t_s = 0.0;
  const WalkSchedule* schedule = nullptr;
  bool touched_down = false;    ///< the swing foot's landing was detected in this single support
  int last_landed_foot = -1;    ///< the foot that landed last (-1: none yet)
  std::array<double, 2> sole_x_m{};  ///< planned sole x per foot
};

class FootRolling {
 public:
  /// `sole_half_length_m`: the toe and heel pivots, from the sole centre.
  FootRolling(const RollingParams& params, double sole_half_length_m);

  /// A lift-off / touch-down of `foot` at `t_s` (the pitches the segments start from).
  void on_lift_off(int foot);
  void on_touch_down(int foot, double t_s);
  /// The pitch and pivot of both feet for this tick.
  void update(const RollingInput& in);

  /// Commanded pitch about the pivot, rad.
  double pitch_rad(int foot) const { return feet_[static_cast<std::size_t>(foot)].pitch_rad; }
  /// Pivot point in the sole frame (m): toe, heel, or the sole centre when the feet are flat.
  const Eigen::Vector3d& pivot_m(int foot) const { return feet_[static_cast<std::size_t>(foot)].pivot_m; }

 private:
  struct Foot {
    double pitch_rad = 0.0;
    Eigen::Vector3d pivot_m = Eigen::Vector3d::Zero();
    double lift_pitch_rad = 0.0;   ///< pitch at lift-off
    double touch_pitch_rad = 0.0;  ///< pitch at touch-down
    double touch_time_s = 0.0;
  };
  /// This tick's pitch and pivot of `foot` (pivot in the sole frame).
  std::pair<double, Eigen::Vector3d> sample(int foot, const RollingInput& in) const;

  RollingParams params_;
  Eigen::Vector3d toe_m_, heel_m_;
  std::array<Foot, 2> feet_{};
};

}  // namespace biped::controller
