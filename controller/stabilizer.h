// The stabilizer of the paper's Fig. 7 (Kajita et al. 2010; notes/pattern-generator.md 4): ZMP
// feedback from the COG error, distribution of the desired ZMP and the weight between the feet,
// foot damping control of the ankle torques (eq. (18)), foot force difference control, and body
// posture control from the IMU attitude. Terrain adaptation (terrain_adaptation.h) changes its
// foot damping at fixed points.
#pragma once

#include <array>
#include <cstdint>

#include <Eigen/Core>

#include "controller/foot_geometry.h"
#include "controller/pattern_generator.h"
#include "controller/state_estimator.h"
#include "controller/support_polygon.h"
#include "controller/terrain_adaptation.h"
#include "controller/walking_params.h"

namespace biped::controller {

/// What the stabilizer needs of one tick besides the estimate.
struct StabilizerInput {
  std::uint64_t tick = 0;
  const PatternGeneratorOutput* pattern = nullptr;
  const ConvexPolygon* support = nullptr;  ///< the support polygon the desired ZMP is clamped into
  int swing_foot = -1;                     ///< single support: the lifted foot; -1 in double support
  int last_landed_foot = -1;
};

/// The desired ZMP and its distribution.
struct StabilizerOutput {
  Eigen::Vector2d desired_zmp_m = Eigen::Vector2d::Zero();
  std::array<double, 2> force_ref_n{};  ///< reference vertical force per foot
  std::array<Eigen::Vector2d, 2> cop_ref_m{Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()};  ///< reference COP per foot, world
};

class Stabilizer {
 public:
  /// A swing foot's damping rotation returns to a flat sole with this time constant (s).
  static constexpr double kSwingRelaxTime_s = 0.2;

  Stabilizer(const StabilizerParams& params, const FootGeometry& geometry, double gravity_m_s2);

  /// One tick. `soles_m`: the planned soles (terrain adaptation may lower or move them).
  const StabilizerOutput& update(const StabilizerInput& in, StateEstimator& estimator, TerrainAdaptation& terrain,
                                 std::array<Eigen::Vector3d, 2>& soles_m);

  /// Foot damping rotation of `foot` (roll, pitch), rad.
  const RollPitch& damping_rad(int foot) const { return feet_[static_cast<std::size_t>(foot)].damping; }
  /// Height difference of the feet from the force difference control, m: positive lowers the left
  /// sole and raises the right one by half of it each (the left foot is to carry more).
  double force_difference_m() const { return force_difference_m_; }
  /// Waist roll and pitch correction of the posture control, rad.
  const RollPitch& posture_rad() const { return posture_rad_; }
  const StabilizerOutput& output() const { return out_; }

 private:
  struct Foot {
    RollPitch damping{};  ///< the damping rotation
    RollPitch hold{};     ///< the angle it relaxes to (found at landing or by ground following)
  };
  void zmp_feedback(const StabilizerInput& in, const Estimate& est);
  void distribute(const StabilizerInput& in, const std::array<Eigen::Vector3d, 2>& soles_m, std::array<double, 2>& share);
  void foot_damping(int foot, double share, const StabilizerInput& in, StateEstimator& estimator, TerrainAdaptation& terrain,
                    Eigen::Vector3d& sole_m);
  void force_difference(const StabilizerInput& in, const Estimate& est, const TerrainAdaptation& terrain);
  void posture(const Estimate& est);

  StabilizerParams params_;
  FootGeometry geometry_;
  double weight_n_ = 0.0;
  std::array<Foot, 2> feet_{};
  double force_difference_m_ = 0.0;
  RollPitch posture_rad_{};
  StabilizerOutput out_;
};

}  // namespace biped::controller
