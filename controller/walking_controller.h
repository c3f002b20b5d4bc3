// The walking controller of the paper's Fig. 7, wired from its components: the walk schedule
// (footstep plan and phases), the state estimator (sensors only), the pattern planner (LIPM
// pattern generator with feedback and ZMP saturation), the reactive swing control (Sections
// III-IV), the stabilizer with the terrain adaptation, the foot rolling, and the whole-body
// inverse kinematics. A deterministic function of (model, parameters, sequence of sensor
// frames): it owns its state and reads no clock, file, random source or global. Nothing
// allocates inside step() after construction.
//
// Frames: the controller's world frame is fixed at its first tick: the waist above the origin
// (x, y), yaw zero, the initial soles on z = 0. It never learns where the robot really is; it
// keeps its own planned foot placements and estimates the COG from the encoders and the IMU
// relative to the stance foot.
#pragma once

#include <array>
#include <vector>

#include "controller/foot_geometry.h"
#include "controller/foot_rolling.h"
#include "controller/kinematics.h"
#include "controller/pattern_planner.h"
#include "controller/reactive_swing.h"
#include "controller/stabilizer.h"
#include "controller/state_estimator.h"
#include "controller/telemetry.h"
#include "controller/terrain_adaptation.h"
#include "controller/walk_schedule.h"
#include "controller/walking_params.h"
#include "robot/robot_model.h"
#include "robot/sensor_frame.h"

namespace biped::controller {

/// What the controller returns each tick.
struct ControllerOutput {
  JointCommand command;
  Telemetry telemetry;
  std::array<Event, kMaxEventsPerTick> events{};
  int event_count = 0;
};

class WalkingController {
 public:
  /// Builds the controller for `model` (kept by reference: it must outlive the controller).
  /// Throws InputError on invalid parameters.
  WalkingController(const RobotModel& model, const ControllerParams& params, const WalkPlanParams& walk);

  /// One control tick: reads the sensor frame, returns the joint command and telemetry.
  const ControllerOutput& step(const SensorFrame& sensors);

  /// The footprints of the plan (initial stance first, then every landing), as planned now.
  const std::vector<Footprint>& footprints() const { return schedule_.footprints(); }
  /// Planned walking distance: x of the final feet's midpoint minus the initial one, m.
  double planned_distance_m() const { return schedule_.planned_distance_m(); }
  /// The support phases of the walk, as planned now.
  const std::vector<WalkPhaseSpec>& phases() const { return schedule_.phases(); }
  /// True once the plan has ended and the robot is standing on both feet.
  bool walk_finished() const { return initialised_ && schedule_.finished(); }
  /// Footprints completed so far.
  int steps_completed() const { return steps_completed_; }
  /// What `foot` is doing now.
  FootMode foot_mode(int foot) const;
  const ControllerParams& params() const { return params_; }
  /// The reactive swing control, read only (e.g. what its detectors were given this tick).
  const ReactiveSwing& reactive() const { return reactive_; }
  /// The state estimate of the last tick (sensors only).
  const Estimate& estimate() const { return estimator_.estimate(); }
  /// The feet's geometry and the mass below each ankle sensor, from the robot model.
  const FootGeometry& geometry() const { return geometry_; }

 private:
  EventSink event_sink(double t_s);
  void initialise(const SensorFrame& s);
  /// The walking phase state machine: a single support that reaches its planned end without a
  /// detected landing is extended by one tick per tick (eq. (15)) while the foot keeps
  /// descending at constant speed, up to max_extension_s; otherwise the next phase begins.
  void advance_phase(double t_s, const EventSink& events);
  void enter_next_phase(double t_s, const EventSink& events);
  /// A landing of `foot` at `position_m`: the plan, the pattern and the components follow it.
  void land(int foot, const Eigen::Vector3d& position_m, double t_s, const EventSink& events);
  SupportInput support_input() const;
  ConvexPolygon support_polygon() const;
  /// The soles' targets: planned placement, swing trajectory + admittance, force difference,
  /// foot damping and rolling rotations (eqs. (6)-(7): the rolling turns about the pivot).
  std::array<Eigen::Isometry3d, 2> sole_targets(double t_s);
  /// The COG target (the pattern's reference COG at the walking height above the stance soles)
  /// and the whole-body inverse kinematics to it.
  WaistForComResult solve_whole_body(double t_s, const PatternGeneratorOutput& pg, const std::array<Eigen::Isometry3d, 2>& X_WS);
  void write_pattern_telemetry(double t_s, const PatternGeneratorOutput& pg);
  void write_feet_telemetry(const std::array<Eigen::Isometry3d, 2>& X_WS, const WaistForComResult& ik);

  const RobotModel& model_;
  ControllerParams params_;
  WalkPlanParams walk_;
  Kinematics kin_;
  KinematicsState kin_state_;  ///< of the inverse kinematics
  FootGeometry geometry_;
  WaistForComOptions waist_options_;
  WalkSchedule schedule_;
  StateEstimator estimator_;
  PatternPlanner pattern_;
  ReactiveSwing reactive_;
  TerrainAdaptation terrain_;
  Stabilizer stabilizer_;
  FootRolling rolling_;

  bool initialised_ = false;
  std::uint64_t tick_ = 0;
  int steps_completed_ = 0;
  /// Each foot's placement as the controller has it (world, sole centre; the swing foot's is
  /// where it lifted off until it lands).
  std::array<Eigen::Vector3d, 2> planned_soles_m_{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  int last_landed_foot_ = -1;  ///< the foot that landed last (-1: none yet)
  bool pending_replan_ = false;       ///< the plan changed: replan the pattern this tick
  bool pending_state_reset_ = false;  ///< a landing: put the pattern's reference COG on the measured one
  double initial_com_z_m_ = 0.0;
  double ground_z_m_ = 0.0;  ///< smoothed height of the stance soles (COG height reference)
  Eigen::Vector3d waist_position_m_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d com_command_m_ = Eigen::Vector3d::Zero();
  /// The COM the last whole-body IK reached (world, m): the waist guess of the next one moves by
  /// the COM's change from it.
  Eigen::Vector3d ik_com_m_ = Eigen::Vector3d::Zero();
  JointCommand q_command_;
  std::uint32_t ik_failures_ = 0;
  ConvexPolygon support_;
  ControllerOutput out_;
};

}  // namespace biped::controller
