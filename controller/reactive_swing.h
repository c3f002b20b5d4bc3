// The paper's reactive swing-foot control (Sections III-IV): the swing foot's admittance
// (eq. (17), phase-dependent gains: key component 1), collision detection on its displacement
// and force (eqs. (22)-(23)), and what a detection does: a horizontal contact stops the axis
// (the stop position goes to the pattern generator at once), a release retargets it under the
// speed limit (eq. (14)), a vertical contact ends the single support (eq. (15)) and sizes the next
// double support (eq. (16)): key component 2, landing position and timing updated at once. The
// additions beyond the paper are their own groups: ReleaseParams (release deadline and retreat,
// release delay and capture shift, all applying when the last held axis of a foot is released)
// and ClearanceParams (landing height from the feet, rise to
// the stance height, obstacle memory).
#pragma once

#include <array>
#include <limits>

#include <Eigen/Core>

#include "controller/contact_detector.h"
#include "controller/foot_admittance.h"
#include "controller/foot_geometry.h"
#include "controller/state_estimator.h"
#include "controller/swing_trajectory.h"
#include "controller/telemetry.h"
#include "controller/walk_schedule.h"
#include "controller/walking_params.h"

namespace biped::controller {

/// What a foot is doing. A supporting foot is in kStance, or in kLanding during the landing
/// phase after an off-plan landing; the swing foot of a single support goes kLiftOff (still
/// unloading, stiff) -> kSwing (in the air, compliant, watched for collisions) <-> kHeld (an
/// axis stopped by a horizontal collision) -> kTouchdown (its landing was detected; the single
/// support ends after this tick).
enum class FootMode { kStance, kLanding, kLiftOff, kSwing, kHeld, kTouchdown };

/// Name for logs and tests.
const char* foot_mode_name(FootMode m);

/// What the reactive control needs of one tick.
struct ReactiveInput {
  double t_s = 0.0;
  const Estimate* estimate = nullptr;  ///< wrenches, the soles from the encoders, the COG
  std::array<Eigen::Vector3d, 2> planned_soles_m{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
};

/// What one foot's detector was given on the last react(), for reading the signals of eqs.
/// (22)-(23) back from a replayed log exactly as the detector saw them (tuning; nothing in the
/// controller reads it).
struct DetectorInput {
  bool swinging = false;    ///< the single support's swing foot, before its touchdown
  bool airborne = false;    ///< mode kSwing: the detector was stepped this tick
  bool descending = false;  ///< vertical phase descent or constant: F_z is watched
  Eigen::Vector2d horizontal_m = Eigen::Vector2d::Zero();  ///< x_c (world x, y) given to the detector, m
  double vertical_n = 0.0;  ///< value given for eq. (23): contact F_z while descending, else 0, N
  /// Contact-force estimate (the reading minus what the foot's weight and planned acceleration
  /// account for), sole frame, N.
  Eigen::Vector3d contact_n = Eigen::Vector3d::Zero();
  /// The swing trajectory's desired state the estimate used (world), m/s and m/s^2.
  Eigen::Vector3d swing_velocity_m_s = Eigen::Vector3d::Zero();
  Eigen::Vector3d swing_acceleration_m_s2 = Eigen::Vector3d::Zero();
  double lift_height_m = 0.0;  ///< swing trajectory height above its lift-off height, m
  /// lift_height_m is past the clearance after which a foot whose contact F_z is below
  /// controller.reactive.vertical_release_n becomes airborne (kLiftOff -> kSwing)
  bool clear_of_ground = false;
};

/// What it did.
struct Reaction {
  bool replan = false;    ///< the landing position or timing changed: replan the pattern
  int landed_foot = -1;   ///< the swing foot's landing was detected (eq. (23)) ...
  Eigen::Vector3d landing_m = Eigen::Vector3d::Zero();  ///< ... where the encoders put it
};

class ReactiveSwing {
 public:
  ReactiveSwing(const ReactiveParams& params, const ReleaseParams& release, const ClearanceParams& clearance,
                const SwingParams& swing, const FootGeometry& geometry, double gravity_m_s2, double com_height_m);

  /// Lift-off of `foot` at `t_s` from `start_m` toward `target_m`, landing after `ticks`, the
  /// other sole at height `stance_z_m`.
  void start_swing(int foot, const Eigen::Vector3d& start_m, const Eigen::Vector3d& target_m, double stance_z_m, double t_s,
                   int ticks, const EventSink& events);
  /// One tick of the admittance and the detection for both feet (the swing foot of `schedule`'s
  /// single support is compliant and watched), with what the detections do to the plan.
  Reaction react(const ReactiveInput& in, WalkSchedule& schedule, const EventSink& events);
  /// The swing foot's sole command this tick (trajectory + admittance displacement).
  Eigen::Vector3d advance(int foot, double t_s);
  /// `foot` landed at `position_m`: its admittance, detector and obstacle memory. Returns the
  /// landing's offset from the footprint as planned at lift-off (the release capture's shift
  /// taken out: it is this step's balance correction, not a new walking line).
  Eigen::Vector3d on_landing(int foot, const Eigen::Vector3d& position_m);

  /// The swing foot's mode (kLiftOff, kSwing, kHeld, kTouchdown) in the current single support.
  FootMode swing_mode() const;
  const SwingFootGenerator& swing() const { return swing_; }
  /// The last swing sole command (trajectory + admittance displacement).
  const Eigen::Vector3d& command_m() const { return command_m_; }
  /// No landing at the planned end: the swing descends one more tick (eq. (15)).
  void extend_one_tick() { swing_.extend_one_tick(); }
  const Eigen::Vector3d& admittance_m(int foot) const { return feet_[static_cast<std::size_t>(foot)].x_c; }
  const ContactDetector& detector(int foot) const { return feet_[static_cast<std::size_t>(foot)].detector; }
  /// What `foot`'s detector was given on the last react().
  const DetectorInput& detector_input(int foot) const { return feet_[static_cast<std::size_t>(foot)].input; }

 private:
  /// Obstacle a foot was stopped by and landed in front of (sole xy where it landed, top height).
  struct Obstacle {
    bool valid = false;
    Eigen::Vector2d at_m = Eigen::Vector2d::Zero();
    double top_m = 0.0;
  };
  struct Foot {
    FootAdmittance admittance;
    ContactDetector detector;
    Eigen::Vector3d x_c = Eigen::Vector3d::Zero();  ///< admittance displacement
    Obstacle obstacle;                              ///< until its next lift-off
    DetectorInput input;                            ///< of the last react(), read only by tuning
  };
  /// What the current swing met, for the obstacle memory (reset at each lift-off).
  struct SwingRecord {
    bool collided = false;       ///< a horizontal contact was detected
    bool release_acted = false;  ///< it was released and retargeted (eq. (14))
    double max_z_m = 0.0;        ///< highest swing command, m
    double held_release_z_m = std::numeric_limits<double>::quiet_NaN();  ///< swing height at a release not acted on, m
  };
  /// A horizontal collision on one axis.
  struct AxisContact {
    double position_m = 0.0;   ///< sole x or y when it was detected
    double direction = 0.0;    ///< +1 / -1: the way the sole moved on that axis
    double time_s = 0.0;
    double height_m = 0.0;     ///< sole z when it was detected
  };
  struct Tick {  // what the handlers of one foot's events share
    int foot = -1;
    double t_s = 0.0;
    double phase_end_s = 0.0;  ///< the single support's end when the tick began
    Eigen::Vector3d contact_n = Eigen::Vector3d::Zero();
  };

  /// Horizontal axis 0 or 1 of the swing is stopping or stopped by a collision.
  bool axis_held(int axis) const {
    const HorizontalMode m = swing_.horizontal_mode(axis);
    return m == HorizontalMode::kStopping || m == HorizontalMode::kStopped;
  }
  /// Contact force on the foot: the reading minus what the foot's own weight and acceleration
  /// below the sensor account for (reading = contact + m (g - a)).
  Eigen::Vector3d contact_force(int foot, const Wrench& w, bool swinging) const;
  void retreat_at_deadline(const Tick& k, WalkSchedule& schedule, Reaction& r);
  void retreat_behind_contact(int axis, double t_s, WalkSchedule& schedule, Reaction& r);
  /// A vertical contact of a held foot above where it was stopped: the held axes retreat
  /// (ReleaseParams::retreat_on_held_contact). True when it did (the contact is not a landing).
  bool retreat_on_held_contact(const Tick& k, const ReactiveInput& in, WalkSchedule& schedule, Reaction& r);
  void horizontal_detected(const Tick& k, int axis, double value, const ReactiveInput& in, WalkSchedule& schedule,
                           Reaction& r, const EventSink& events);
  void horizontal_released(const Tick& k, int axis, double value, const ReactiveInput& in, WalkSchedule& schedule,
                           Reaction& r, const EventSink& events);
  /// The release capture: the later landing lets the lateral DCM run further from the stance
  /// foot (xi - p grows as e^(w t)); the landing moves outward by that extra drift.
  void capture_shift(const Tick& k, int delay_ticks, const ReactiveInput& in, const WalkSchedule& schedule,
                     Eigen::Vector3d& target);
  void vertical_detected(const Tick& k, const ReactiveInput& in, WalkSchedule& schedule, Reaction& r,
                         const EventSink& events);

  ReactiveParams params_;
  ReleaseParams release_;
  ClearanceParams clearance_;
  SwingParams swing_params_;
  FootGeometry geometry_;
  double gravity_m_s2_;
  double com_height_m_;
  SupportTimingParams timing_;
  SwingFootGenerator swing_;
  std::array<Foot, 2> feet_;
  FootMode mode_ = FootMode::kLiftOff;  ///< of the swing foot: kLiftOff, kSwing or kTouchdown
  bool retreating_ = false;  ///< retreating from what holds it (retreat_at_release_deadline)
  double swing_start_z_m_ = 0.0;
  Eigen::Vector3d planned_target_m_ = Eigen::Vector3d::Zero();  ///< the swing's footprint as planned at lift-off
  Eigen::Vector3d command_m_ = Eigen::Vector3d::Zero();         ///< last swing sole command (with x_c)
  double capture_shift_y_m_ = 0.0;  ///< this swing's release-capture shifts of the landing, summed
  SwingRecord record_;
  std::array<AxisContact, 2> axis_contact_{};
};

}  // namespace biped::controller
