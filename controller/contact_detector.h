// Collision and contact detection of the paper's Section IV-B for one foot: horizontal
// collision from the admittance displacement, |x_c| >= x_contact per axis (eq. (22)), and
// vertical contact from the vertical force, F_z >= F_z_contact (eq. (23)). Each test goes
// through a hysteresis switch (a release threshold below the detection threshold, a number of
// consecutive ticks to confirm each change and a minimum time in a state) so that a signal
// hovering near a threshold does not make the state chatter. Changes come out as events with
// the value at the change.
//
// Pure mathematics: counts ticks, reads no clock; no heap allocation.
#pragma once

#include <Eigen/Core>
#include <array>

namespace biped::controller {

/// Settings of one hysteresis switch. The switch turns on when value >= detect_threshold on
/// detect_ticks consecutive ticks, off when value < release_threshold on release_ticks
/// consecutive ticks, and never changes less than min_hold_ticks ticks after its last change.
struct HysteresisParams {
  double detect_threshold = 1.0;   ///< in the unit of the signal
  double release_threshold = 0.5;  ///< <= detect_threshold
  int detect_ticks = 1;            ///< >= 1
  int release_ticks = 4;           ///< >= 1
  int min_hold_ticks = 4;          ///< >= 0
  /// Throws biped::InputError naming owner.field, the value and the allowed range.
  void validate(const char* owner = "HysteresisParams") const;
};

/// A state change of a switch.
enum class SwitchChange { kNone, kDetected, kReleased };

/// A two-state detector with hysteresis on a scalar signal.
class HysteresisSwitch {
 public:
  /// Parameters are validated by the owner (asserted).
  explicit HysteresisSwitch(const HysteresisParams& params = HysteresisParams());
  /// One tick with the current value; returns the change, if any. NaN counts as neither.
  SwitchChange step(double value);
  /// Current state.
  bool active() const { return active_; }
  /// Sets the state; the next change may happen at once (no hold from a reset).
  void reset(bool active = false);

 private:
  HysteresisParams params_;
  bool active_ = false;
  int confirm_count_ = 0;
  int ticks_in_state_ = 0;
};

/// Thresholds of one foot's detector.
struct ContactDetectorParams {
  double horizontal_detect_m = 0.015;   ///< x_contact of eq. (22), on |x_c| per axis
  double horizontal_release_m = 0.008;  ///< release when |x_c| falls below this
  int horizontal_detect_ticks = 1;      ///< consecutive ticks to confirm a collision
  int horizontal_release_ticks = 4;     ///< consecutive ticks to confirm a release
  double vertical_detect_n = 50.0;      ///< F_z contact of eq. (23)
  double vertical_release_n = 25.0;     ///< release when F_z falls below this
  int vertical_detect_ticks = 1;        ///< consecutive ticks to confirm a contact
  int vertical_release_ticks = 4;       ///< consecutive ticks to confirm a loss of contact
  int min_hold_ticks = 4;               ///< minimum ticks between two changes of one axis
  /// Throws biped::InputError naming the field, its value and the allowed range.
  void validate() const;
};

/// Axis of a detection: world x and y (horizontal collision), z (vertical contact).
enum class ContactAxis : int { kX = 0, kY = 1, kZ = 2 };

/// Kind of a detection event.
enum class ContactEventKind { kDetected, kReleased };

/// One state change. value is the signed displacement x_c (m) for kX/kY and F_z (N) for kZ,
/// taken on the tick of the change.
struct ContactEvent {
  ContactAxis axis = ContactAxis::kX;
  ContactEventKind kind = ContactEventKind::kDetected;
  double value = 0.0;
};

/// The events of one tick (at most one per axis), in the order x, y, z.
struct ContactEvents {
  std::array<ContactEvent, 3> event{};
  int count = 0;
  bool empty() const { return count == 0; }
};

/// Detector of one foot.
class ContactDetector {
 public:
  /// Throws biped::InputError when params are invalid.
  explicit ContactDetector(const ContactDetectorParams& params = ContactDetectorParams());

  /// One tick: horizontal admittance displacement (x, y) in the world frame (m) and the
  /// measured vertical force F_z (N, positive when the ground pushes the foot up).
  ContactEvents step(const Eigen::Vector2d& horizontal_displacement_m, double vertical_force_n);

  /// Current horizontal collision state of axis 0 (x) or 1 (y).
  bool horizontal_contact(int axis) const { return horizontal_[axis].active(); }
  /// Current vertical contact state.
  bool vertical_contact() const { return vertical_.active(); }

  /// Clears the horizontal states and sets the vertical one (e.g. true for a foot in support,
  /// false at lift-off), without events.
  void reset(bool vertical_contact = false);

 private:
  std::array<HysteresisSwitch, 2> horizontal_;
  HysteresisSwitch vertical_;
};

}  // namespace biped::controller
