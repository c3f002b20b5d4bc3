// The walking controller: footstep plan, walking phase state machine, online COG/ZMP pattern
// generator, swing-foot trajectories, stabilizer (paper Fig. 7) and whole-body inverse
// kinematics. A deterministic function of (model, parameters, sequence of sensor frames): it
// owns its state and reads no clock, file, random source or global. Nothing allocates inside
// step() after construction.
//
// Frames: the controller's world frame is fixed at its first tick: the waist above the origin
// (x, y), yaw zero, the initial soles on z = 0. It never learns where the robot really is; it
// keeps its own planned foot placements and estimates the COG from the encoders and the IMU
// relative to the stance foot.
#pragma once

#include <array>
#include <limits>
#include <vector>

#include "controller/attitude_estimator.h"
#include "controller/contact_detector.h"
#include "controller/foot_admittance.h"
#include "controller/kinematics.h"
#include "controller/pattern_generator.h"
#include "controller/support_polygon.h"
#include "controller/swing_trajectory.h"
#include "controller/telemetry.h"
#include "controller/walking_params.h"
#include "robot/robot_model.h"
#include "robot/sensor_frame.h"

namespace biped::controller {

/// Maximum number of events one tick can emit.
constexpr int kMaxEventsPerTick = 8;

/// What the controller returns each tick.
struct ControllerOutput {
  JointCommand command;
  Telemetry telemetry;
  std::array<Event, kMaxEventsPerTick> events{};
  int event_count = 0;
};

/// One support phase of the walk, in control ticks.
struct WalkPhaseSpec {
  WalkPhase type = WalkPhase::kStand;
  int ticks = 0;             ///< duration in control ticks (may change online)
  int swing_foot = -1;       ///< single support: the swinging foot
  int footprint = -1;        ///< single support: index of the footprint the swing foot lands on
};

/// A planned foot placement: which foot, where its sole centre lands (world, m).
struct Footprint {
  int foot = 0;
  Eigen::Vector3d sole_m = Eigen::Vector3d::Zero();
};

class WalkingController {
 public:
  /// Builds the controller for `model` (kept by reference: it must outlive the controller).
  /// Throws InputError on invalid parameters.
  WalkingController(const RobotModel& model, const ControllerParams& params, const WalkPlanParams& walk);

  /// One control tick: reads the sensor frame, returns the joint command and telemetry.
  const ControllerOutput& step(const SensorFrame& sensors);

  /// The footprints of the plan (initial stance first, then every landing), as planned now.
  const std::vector<Footprint>& footprints() const { return footprints_; }
  /// Planned walking distance: x of the final feet's midpoint minus the initial one, m.
  double planned_distance_m() const;
  /// The support phases of the walk, as planned now.
  const std::vector<WalkPhaseSpec>& phases() const { return phases_; }
  /// True once the plan has ended and the robot is standing on both feet.
  bool walk_finished() const;
  /// Footprints completed so far.
  int steps_completed() const { return steps_completed_; }
  const ControllerParams& params() const { return params_; }

 private:
  void initialise(const SensorFrame& s);
  void build_plan();
  void enter_phase(std::size_t index);
  void replan();
  Eigen::Vector2d zmp_point(int foot, const Eigen::Vector3d& sole_m) const;
  ConvexPolygon sole_polygon(const Eigen::Vector3d& sole_m, double margin_m) const;
  void estimate(const SensorFrame& s);
  /// The waist's rotation in the world, yaw removed (the controller walks straight, its yaw is
  /// the plan's): from the filter's IMU attitude, or the sensor frame's ideal one.
  Eigen::Matrix3d waist_rotation(const SensorFrame& s) const;
  void stabilize(const PatternGeneratorOutput& pg);
  void react(double t);
  void land(int foot, const Eigen::Vector3d& position);
  /// A held swing foot stops waiting for a release and retreats behind where it touched.
  void retreat_behind_contact(int axis, double t);
  void update_rolling(double t);
  void add_event(EventKind kind, int foot, int axis, double value, const Eigen::Vector3d& position,
                 const Eigen::Vector3d& target);

  const RobotModel& model_;
  ControllerParams params_;
  WalkPlanParams walk_;
  Kinematics kin_;
  KinematicsState kin_state_;
  KinematicsState est_state_;
  PatternGenerator pg_;
  SwingFootGenerator swing_;
  SupportTimingParams timing_params_;
  ZmpPhasePlan plan_scratch_;
  WaistForComOptions waist_options_;

  // Model constants (sole frame geometry).
  std::array<Eigen::Isometry3d, 2> X_sole_ft_{};   ///< ankle F/T frame in the sole frame
  std::array<Eigen::Vector3d, 2> ankle_in_sole_{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};  ///< ankle joint origin in the sole frame
  double sole_half_length_m_ = 0.1086;
  double sole_half_width_m_ = 0.069;
  Eigen::Isometry3d X_BI_ = Eigen::Isometry3d::Identity();  ///< IMU in the waist
  double mass_kg_ = 0.0;

  // Plan.
  std::vector<Footprint> footprints_;
  std::vector<WalkPhaseSpec> phases_;
  std::size_t phase_index_ = 0;
  int phase_tick_ = 0;
  int phase_start_tick_ = 0;
  int steps_completed_ = 0;

  // State.
  bool initialised_ = false;
  std::uint64_t tick_ = 0;
  std::array<Eigen::Vector3d, 2> foot_planned_{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};  ///< current planned sole position per foot
  std::array<Eigen::Vector3d, 2> foot_command_{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};  ///< sole position sent to IK (before corrections)
  double initial_com_z_m_ = 0.0;
  double ground_z_ = 0.0;  ///< smoothed height of the stance soles (COG height reference)
  JointCommand q_command_;
  Eigen::Vector3d waist_position_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d measured_cog_ = Eigen::Vector3d::Zero();
  Eigen::Vector2d measured_cog_prev_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d measured_cog_vel_ = Eigen::Vector2d::Zero();
  std::array<double, 2> fz_{};
  std::array<Wrench, 2> last_wrench_{};
  std::array<Eigen::Vector2d, 2> cop_sole_{Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()};  ///< measured COP per foot in its sole frame
  Eigen::Vector2d measured_zmp_ = Eigen::Vector2d::Zero();
  bool measured_zmp_valid_ = false;
  std::array<double, 2> roll_pitch_ = {0.0, 0.0};
  std::array<std::array<double, 2>, 2> damping_{};  ///< per foot (roll, pitch)
  std::array<std::array<double, 2>, 2> damping_hold_{};  ///< per foot: the angle found at landing
  /// Ground following: the sole's roll and pitch (IMU + encoders) at the tick it was last
  /// followed, per foot, and that tick (its rotation per tick drives the lead; -2: never).
  std::array<Eigen::Vector2d, 2> follow_ground_rad_{Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()};
  std::array<std::int64_t, 2> follow_tick_{-2, -2};
  std::array<int, 2> landing_ticks_left_{};  ///< landing compliance ticks remaining, per foot
  // Landing edge damping about the rim point the sole rests on (ReactiveParams::landing_edge_pivot).
  std::array<bool, 2> edge_pivot_valid_{};
  std::array<Eigen::Vector3d, 2> edge_pivot_m_{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};  ///< sole frame
  std::array<std::array<double, 2>, 2> edge_pivot_start_rad_{};  ///< damping angles at the first rest
  std::array<Eigen::Vector3d, 2> edge_pivot_shift_m_{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};  ///< applied so far
  int last_landed_foot_ = -1;  ///< the foot that landed last (-1: none yet)
  /// The swing foot retreats from what holds it (ReactiveParams::retreat_at_release_deadline).
  bool held_retreat_ = false;
  // Foot rolling (eqs. (6)-(7)): per foot the commanded pitch about the pivot (sole frame, m),
  // the pitch at lift-off, and the pitch and time at touch-down.
  std::array<double, 2> rolling_pitch_{0.0, 0.0};
  std::array<Eigen::Vector3d, 2> pivot_{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  std::array<double, 2> lift_pitch_{0.0, 0.0};
  std::array<double, 2> touch_pitch_{0.0, 0.0};
  std::array<double, 2> touch_time_s_{0.0, 0.0};
  /// Whether each foot's last landing was off the plan (ReactiveParams::off_plan_damping_nms_rad).
  std::array<bool, 2> landed_off_plan_{false, false};
  /// Whether each foot's on-plan landing turned out to be on tilted ground (ReactiveParams::off_plan_tilt_rad).
  std::array<bool, 2> landed_tilted_{false, false};
  double capture_shift_y_ = 0.0;  ///< this swing's release-capture shifts of the landing, summed, m (y)
  bool pending_state_reset_ = false;  ///< put the pattern's reference COG on the measured one
  std::array<int, 2> unsupported_ticks_{};  ///< ticks a supporting foot has not touched the ground
  double force_difference_ = 0.0;
  std::array<double, 2> posture_{};
  bool pending_replan_ = false;
  // Reactive swing control.
  std::array<FootAdmittance, 2> admittance_;
  std::array<ContactDetector, 2> detector_;
  AttitudeEstimator attitude_;  ///< waist attitude from the gyro and the accelerometer
  std::array<Eigen::Vector3d, 2> x_c_{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  double foot_mass_kg_ = 0.0;
  int planned_ss_ticks_ = 0;          ///< single support duration as planned at lift-off
  bool swing_contact_ = false;        ///< vertical contact detected in this single support
  bool airborne_ = false;
  double swing_start_z_ = 0.0;
  Eigen::Vector3d swing_planned_target_ = Eigen::Vector3d::Zero();  ///< the swing's footprint as planned at lift-off
  /// What the current swing met, for the obstacle memory (reset at each lift-off).
  struct SwingRecord {
    bool collided = false;       ///< a horizontal contact was detected
    bool release_acted = false;  ///< it was released and retargeted (eq. (14))
    double max_z_m = 0.0;        ///< highest swing command, m
    double held_release_z_m = std::numeric_limits<double>::quiet_NaN();  ///< swing height at a release not acted on, m
  };
  SwingRecord swing_record_;
  /// Obstacle a foot was stopped by and landed in front of (sole xy where it landed, top height).
  struct Obstacle {
    bool valid = false;
    Eigen::Vector2d at_m = Eigen::Vector2d::Zero();
    double top_m = 0.0;
  };
  std::array<Obstacle, 2> obstacle_{};  ///< per foot, until its next lift-off
  std::array<double, 2> contact_position_{};   ///< sole x, y when a horizontal collision was detected
  std::array<double, 2> contact_direction_{};
  std::array<double, 2> contact_time_s_{};  ///< when the horizontal collision on that axis was detected  ///< +1 / -1: the way the sole moved on that axis             ///< the swing foot has unloaded since lift-off
  Eigen::Vector3d swing_command_ = Eigen::Vector3d::Zero();
  std::array<Eigen::Vector3d, 2> measured_sole_{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};  ///< from the encoders  ///< last swing sole command (with x_c)
  std::uint32_t ik_failures_ = 0;
  ConvexPolygon support_;
  ControllerOutput out_;
};

}  // namespace biped::controller
