// Key component 2's pattern side (paper Section II, Fig. 3): the COG/ZMP pattern generator
// replanned from the walk schedule whenever the footprints or the timing change, and put back on
// the measured COG at each landing (the feedback, with the ZMP saturated into the new support,
// then plans the way back from where the robot really is).
#pragma once

#include <Eigen/Core>

#include "controller/pattern_generator.h"
#include "controller/walk_schedule.h"

namespace biped::controller {

struct PatternPlannerParams {
  PatternGeneratorParams pattern;
  ZmpAnchor anchor;                 ///< where the planned ZMP sits under each foot
  int lookahead_steps = 4;          ///< single supports planned ahead (terminal rest after)
  double final_shift_s = 0.8;       ///< the terminal rest's duration
  double measured_state_gain = 1.0;       ///< at a landing the reference COG moves by this fraction of its difference to the measured one ...
  double measured_state_band_m = 0.003;   ///< ... beyond this dead band on the position ...
  double measured_state_band_m_s = 0.0;   ///< ... and this one on the velocity
};

class PatternPlanner {
 public:
  explicit PatternPlanner(const PatternPlannerParams& params);

  /// Starts at rest with the COG at `cog_m` (world x, y).
  void start(const Eigen::Vector2d& cog_m);
  /// The ZMP plan of the coming phases from `schedule` with the feet at `feet`.
  void replan(const WalkSchedule& schedule, const std::array<Eigen::Vector3d, 2>& feet);
  /// A landing: the reference COG moves toward the measured one (only the part beyond the dead
  /// bands: the small errors of an undisturbed walk and sensor noise stay with the stabilizer).
  void reset_to_measured(const Eigen::Vector3d& cog_m, const Eigen::Vector2d& cog_vel_m_s);
  /// This tick's pattern, its reference ZMP saturated into `support`.
  PatternGeneratorOutput step(const ConvexPolygon& support) { return pg_.step(support); }
  const PatternGenerator& generator() const { return pg_; }
  const PatternPlannerParams& params() const { return params_; }

 private:
  PatternPlannerParams params_;
  PatternGenerator pg_;
  ZmpPhasePlan plan_;
};

}  // namespace biped::controller
