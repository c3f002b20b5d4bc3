#include "controller/reactive_swing.h"

#include <algorithm>
#include <cmath>

#include "robot/sensor_frame.h"

namespace biped::controller {
namespace {
// The swing foot counts as off the ground (compliant, watched for collisions) once it is
// commanded this far above its lift-off height and carries no weight any more.
constexpr double kAirborneClearance_m = 0.005;
// A remembered obstacle applies to the next swing of the foot if it starts within this of where
// the foot landed in front of it.
constexpr double kObstacleRecall_m = 0.05;
// A landing within this many ticks of the plan counts as on time: a foot that reaches the ground
// exactly at the planned landing is detected on the next tick.
constexpr double kOnTimeTicks = 1.5;

FootAdmittance make_admittance(const ReactiveParams& p) {
  const double m = p.max_displacement_m;
  return FootAdmittance(FootAdmittanceParams{kControlPeriod_s, {m, m, m}}, p.stance_gains());
}
}  // namespace

const char* foot_mode_name(FootMode m) {
  switch (m) {
    case FootMode::kStance: return "stance";
    case FootMode::kLanding: return "landing";
    case FootMode::kLiftOff: return "lift_off";
    case FootMode::kSwing: return "swing";
    case FootMode::kHeld: return "held";
    case FootMode::kTouchdown: return "touchdown";
  }
  return "unknown";
}

ReactiveSwing::ReactiveSwing(const ReactiveParams& params, const ReleaseParams& release, const ClearanceParams& clearance,
                             const SwingParams& swing, const FootGeometry& geometry, double gravity_m_s2, double com_height_m)
    : params_(params),
      release_(release),
      clearance_(clearance),
      swing_params_(swing),
      geometry_(geometry),
      gravity_m_s2_(gravity_m_s2),
      com_height_m_(com_height_m),
      timing_(params.timing(kControlPeriod_s)),
      swing_(swing),
      feet_{Foot{make_admittance(params), ContactDetector(params.detector()), Eigen::Vector3d::Zero(), Obstacle{}, {}},
            Foot{make_admittance(params), ContactDetector(params.detector()), Eigen::Vector3d::Zero(), Obstacle{}, {}}} {}

FootMode ReactiveSwing::swing_mode() const {
  if (mode_ != FootMode::kSwing) return mode_;
  for (int axis = 0; axis < 2; ++axis) {
    if (axis_held(axis)) return FootMode::kHeld;
  }
  return FootMode::kSwing;
}

void ReactiveSwing::start_swing(int foot, const Eigen::Vector3d& start_m, const Eigen::Vector3d& target_m,
                                double stance_z_m, double t_s, int ticks, const EventSink& events) {
  SwingStep st;
  st.start_m = start_m;
  st.target_m = target_m;
  // Where the feet have found the ground, not where the plan put it (the plan's height stays
  // the reference of the off-plan test at landing).
  const ClearanceParams& cl = clearance_;
  if (cl.enabled && cl.landing_height_from_feet) st.target_m.z() = 0.5 * (st.start_m.z() + stance_z_m);
  st.lift_off_s = t_s;
  st.landing_s = t_s + ticks * kControlPeriod_s;
  // The stance foot's height is ground the swing crosses: the apex clears it too, and a foot
  // that stands lower first rises to about that height before it moves forward.
  if (cl.enabled && cl.rise_to_stance_height) {
    st.min_apex_m = std::max(st.min_apex_m, stance_z_m + swing_params_.swing_height_m);
    if (stance_z_m - cl.rise_to_stance_margin_m > st.start_m.z()) {
      st.horizontal_start_height_m = stance_z_m - cl.rise_to_stance_margin_m;
    }
  }
  Foot& ft = feet_[static_cast<std::size_t>(foot)];
  Obstacle& ob = ft.obstacle;
  if (cl.enabled && ob.valid && (ob.at_m - st.start_m.head<2>()).norm() < kObstacleRecall_m) {
    st.min_apex_m = ob.top_m + cl.obstacle_clearance_m;
    st.horizontal_start_height_m = ob.top_m;
  }
  ob.valid = false;
  swing_.start(st);
  command_m_ = st.start_m;
  swing_start_z_m_ = st.start_m.z();
  planned_target_m_ = st.target_m;
  record_ = SwingRecord{};
  record_.max_z_m = st.start_m.z();
  mode_ = FootMode::kLiftOff;
  capture_shift_y_m_ = 0.0;
  retreating_ = false;
  ft.admittance.reset();
  ft.detector.reset(false);
  events.add(EventKind::kLiftOff, foot, -1, 0.0, st.start_m, st.target_m);
}

Eigen::Vector3d ReactiveSwing::contact_force(int foot, const Wrench& w, bool swinging) const {
  const Eigen::Vector3d reading =
      geometry_.X_sole_ft[static_cast<std::size_t>(foot)].linear() * Eigen::Vector3d(w.force_n[0], w.force_n[1], w.force_n[2]);
  const Eigen::Vector3d g(0.0, 0.0, -gravity_m_s2_);
  const Eigen::Vector3d a = swinging ? swing_.state().acceleration_m_s2 : Eigen::Vector3d::Zero();
  return reading - geometry_.foot_mass_kg * (g - a);
}

Reaction ReactiveSwing::react(const ReactiveInput& in, WalkSchedule& schedule, const EventSink& events) {
  Reaction r;
  const ReactiveParams& rp = params_;
  for (int f = 0; f < 2; ++f) {
    const bool swinging = schedule.swing_foot() == f && mode_ != FootMode::kTouchdown;
    Foot& ft = feet_[static_cast<std::size_t>(f)];
    Tick k;
    k.foot = f;
    k.t_s = in.t_s;
    k.contact_n = contact_force(f, in.estimate->wrench[static_cast<std::size_t>(f)], swinging);
    // The swing foot becomes compliant once it has left the ground: while it still unloads, the
    // friction of the push-off is not a collision.
    if (swinging && mode_ == FootMode::kLiftOff && k.contact_n.z() < rp.vertical_release_n &&
        swing_.state().position_m.z() - swing_start_z_m_ > kAirborneClearance_m) {
      mode_ = FootMode::kSwing;
    }
    const bool airborne = swinging && mode_ == FootMode::kSwing;
    const VerticalPhase vp = swing_.vertical_phase();
    const bool descending = vp == VerticalPhase::kDescent || vp == VerticalPhase::kConstant;
    k.phase_end_s = schedule.phase_end_s();
    if (airborne) retreat_at_deadline(k, schedule, r);
    if (!(airborne && rp.phase_gains)) {
      ft.admittance.set_gains(rp.stance_gains());
    } else {
      ft.admittance.set_gains(descending ? rp.descent_gains() : rp.swing_gains());
    }
    DetectorInput& seen = ft.input;
    seen = DetectorInput{};
    seen.swinging = swinging;
    seen.airborne = airborne;
    seen.descending = descending;
    seen.contact_n = k.contact_n;
    if (swinging) {
      seen.swing_velocity_m_s = swing_.state().velocity_m_s;
      seen.swing_acceleration_m_s2 = swing_.state().acceleration_m_s2;
      seen.lift_height_m = swing_.state().position_m.z() - swing_start_z_m_;
      seen.clear_of_ground = seen.lift_height_m > kAirborneClearance_m;
    }
    if (!airborne) {
      ft.x_c = ft.admittance.step(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
      continue;
    }
    // Eq. (17): the foot applies -contact to the environment, the reference is no force.
    ft.x_c = ft.admittance.step(Eigen::Vector3d::Zero(), -k.contact_n);
    // Vertical contact is looked for once the foot comes down (not while it leaves the ground).
    seen.horizontal_m = ft.x_c.head<2>();
    seen.vertical_n = descending ? k.contact_n.z() : 0.0;
    const ContactEvents ev = ft.detector.step(seen.horizontal_m, seen.vertical_n);
    for (int i = 0; i < ev.count; ++i) {
      const ContactEvent& e = ev.event[static_cast<std::size_t>(i)];
      const int axis = static_cast<int>(e.axis);
      if (e.axis != ContactAxis::kZ) {
        if (e.kind == ContactEventKind::kDetected) {
          horizontal_detected(k, axis, e.value, in, schedule, r, events);
        } else if (!retreating_) {  // retreating (retreat_at_release_deadline): a release changes nothing
          horizontal_released(k, axis, e.value, in, schedule, r, events);
        }
      } else if (e.kind == ContactEventKind::kDetected && rp.update_timing && !rp.observe_only) {
        if (!retreat_on_held_contact(k, in, schedule, r)) vertical_detected(k, in, schedule, r, events);
      }
    }
  }
  return r;
}

void ReactiveSwing::retreat_at_deadline(const Tick& k, WalkSchedule& schedule, Reaction& r) {
  // From release_min_time_to_landing_s before the planned landing a release would not be acted
  // on: a foot still held retreats now (retreat_m behind where it touched) instead of waiting for
  // a release that may not come while its toe scrapes along the obstacle's top edge.
  const ReactiveParams& rp = params_;
  const ReleaseParams& rl = release_;
  if (!(rp.swing_replan && !rp.observe_only && rl.enabled && rl.retreat_at_deadline && record_.collided &&
        !record_.release_acted &&
        k.phase_end_s - k.t_s < rl.min_time_to_landing_s)) {
    return;
  }
  for (int axis = 0; axis < 2; ++axis) {
    if (!axis_held(axis)) continue;
    retreating_ = true;
    retreat_behind_contact(axis, k.t_s, schedule, r);
  }
}

bool ReactiveSwing::retreat_on_held_contact(const Tick& k, const ReactiveInput& in, WalkSchedule& schedule, Reaction& r) {
  // Held with its toe against an obstacle's face and coming down, the sole feels the face's
  // friction (or its top edge) as a vertical contact: it is not standing on anything. It backs
  // off behind where it touched and keeps descending to the ground in front of the obstacle.
  const ReleaseParams& rl = release_;
  if (!(params_.swing_replan && rl.enabled && rl.retreat_on_held_contact && !retreating_)) return false;
  const double z = in.estimate->sole_m[static_cast<std::size_t>(k.foot)].z();
  bool retreated = false;
  for (int axis = 0; axis < 2; ++axis) {
    if (!axis_held(axis)) continue;
    if (z < axis_contact_[static_cast<std::size_t>(axis)].height_m + kAirborneClearance_m) continue;
    retreat_behind_contact(axis, k.t_s, schedule, r);
    retreated = true;
  }
  retreating_ = retreating_ || retreated;
  return retreated;
}

void ReactiveSwing::retreat_behind_contact(int axis, double t_s, WalkSchedule& schedule, Reaction& r) {
  // The swing axis tracks again, toward retreat_m behind where the foot touched (it lands in
  // front of what stopped it); the pattern generator gets the new landing at once.
  swing_.on_horizontal_release(axis, t_s);
  Eigen::Vector3d target = swing_.target_m();
  const AxisContact& c = axis_contact_[static_cast<std::size_t>(axis)];
  target[axis] = c.position_m - c.direction * release_.retreat_m;
  swing_.set_target(target);
  schedule.landing_footprint().sole_m.head<2>() = target.head<2>();
  r.replan = true;
}

void ReactiveSwing::horizontal_detected(const Tick& k, int axis, double value, const ReactiveInput& in,
                                        WalkSchedule& schedule, Reaction& r, const EventSink& events) {
  const ReactiveParams& rp = params_;
  const int f = k.foot;
  AxisContact& c = axis_contact_[static_cast<std::size_t>(axis)];
  // Where the sole really was when it touched (the encoders' view), and which way it was going.
  c.position_m = in.estimate->sole_m[static_cast<std::size_t>(f)][axis];
  c.height_m = in.estimate->sole_m[static_cast<std::size_t>(f)].z();
  c.time_s = k.t_s;
  record_.collided = true;
  c.direction = swing_.target_m()[axis] >= command_m_[axis] ? 1.0 : -1.0;
  if (rp.swing_replan && !rp.observe_only && swing_.on_horizontal_contact(axis) && rp.replan_on_contact) {
    // Key component 2: the landing position goes to the pattern generator as soon as the contact
    // is detected: the foot lands where it stopped unless it is released.
    const double floor = in.planned_soles_m[static_cast<std::size_t>(1 - f)][axis] + c.direction * rp.replan_min_step_m;
    const double stop = c.position_m;
    schedule.landing_footprint().sole_m[axis] =
        axis == 0 ? (c.direction > 0.0 ? std::max(stop, floor) : std::min(stop, floor)) : stop;
    r.replan = true;
  }
  events.add(EventKind::kHorizontalContact, f, axis, value, command_m_, swing_.target_m());
}

void ReactiveSwing::horizontal_released(const Tick& k, int axis, double value, const ReactiveInput& in,
                                        WalkSchedule& schedule, Reaction& r, const EventSink& events) {
  const ReactiveParams& rp = params_;
  const ReleaseParams& rl = release_;
  if (rp.observe_only) {  // logged, not acted on
    events.add(EventKind::kHorizontalRelease, k.foot, axis, value, command_m_, swing_.target_m());
    return;
  }
  if (rp.swing_replan && rl.enabled && k.phase_end_s - k.t_s < rl.min_time_to_landing_s) {
    // Too close to the planned landing to carry the foot over what it hit: it is not released
    // and lands where it is (the paper's 3 cm case). It has sprung forward as the contact force
    // vanished (the obstacle is now below it): bring it back to where it touched, a little
    // behind, so that it lands in front of the obstacle, not on its edge.
    record_.held_release_z_m = command_m_.z();
    retreat_behind_contact(axis, k.t_s, schedule, r);
    return;
  }
  if (rp.swing_replan && rl.enabled && axis_held(1 - axis)) {
    // The other axis still holds the foot: this one tracks its target again (eq. (14)), but the
    // foot is not free yet: no landing delay, and the deadline still applies to the other axis.
    const Eigen::Vector3d target = swing_.on_horizontal_release(axis, k.t_s);
    schedule.landing_footprint().sole_m.head<2>() = target.head<2>();
    r.replan = true;
    events.add(EventKind::kHorizontalRelease, k.foot, axis, value, command_m_, swing_.target_m());
    return;
  }
  if (rp.swing_replan) {
    // The landing comes later by the time the foot was held (at most release_delay_max_s), so
    // that it has passed what it hit before it comes down; then eq. (14): new landing target
    // under the speed limit. Both to the pattern generator at once.
    const double held_s = k.t_s - axis_contact_[static_cast<std::size_t>(axis)].time_s;
    const int delay = rl.enabled ? to_ticks(std::min(rl.delay_max_s, held_s)) : 0;
    if (delay > 0 && rp.update_timing) {
      schedule.delay_landing(delay);
      swing_.delay_landing(delay * kControlPeriod_s);
    }
    record_.release_acted = true;
    Eigen::Vector3d target = swing_.on_horizontal_release(axis, k.t_s);
    if (delay > 0 && rp.update_timing && rl.capture_gain > 0.0) capture_shift(k, delay, in, schedule, target);
    schedule.landing_footprint().sole_m.head<2>() = target.head<2>();
    r.replan = true;
  }
  events.add(EventKind::kHorizontalRelease, k.foot, axis, value, command_m_, swing_.target_m());
}

void ReactiveSwing::capture_shift(const Tick& k, int delay_ticks, const ReactiveInput& in, const WalkSchedule& schedule,
                                  Eigen::Vector3d& target) {
  const ReleaseParams& rl = release_;
  const Estimate& est = *in.estimate;
  const double w = std::sqrt(gravity_m_s2_ / com_height_m_);
  const double p_y = in.planned_soles_m[static_cast<std::size_t>(1 - k.foot)].y();
  const double xi_y = est.cog_m.y() + est.cog_vel_m_s.y() / w;
  const double t_new = schedule.phase_end_s() - k.t_s;
  const double t_old = std::max(0.0, t_new - delay_ticks * kControlPeriod_s);
  const double drift = (xi_y - p_y) * (std::exp(w * t_new) - std::exp(w * t_old));
  if (drift * (target.y() - p_y) <= 0.0) return;  // outward only
  const double shift = std::clamp(rl.capture_gain * drift, -rl.capture_max_m, rl.capture_max_m);
  target.y() += shift;
  capture_shift_y_m_ += shift;
  swing_.set_target(target);
}

void ReactiveSwing::vertical_detected(const Tick& k, const ReactiveInput& in, WalkSchedule& schedule, Reaction& r,
                                      const EventSink& events) {
  // Landing detected (eq. (23)): stop the swing, end the single support now (eq. (15)) and size
  // the next double support (eq. (16)).
  swing_.on_vertical_contact(k.t_s);
  mode_ = FootMode::kTouchdown;
  const double early_s = schedule.planned_landing_s() - k.t_s;
  schedule.end_single_support(k.t_s, timing_);
  // The foot is where the encoders say it is (kinematics from the stance foot): commanding it
  // there, not at the possibly deeper command, avoids pressing it into the ground.
  const Eigen::Vector3d p = in.estimate->sole_m[static_cast<std::size_t>(k.foot)];
  const Eigen::Vector3d& planned = schedule.landing_footprint().sole_m;
  if (early_s > kOnTimeTicks * kControlPeriod_s) {
    events.add(EventKind::kEarlyLanding, k.foot, 2, k.contact_n.z(), p, planned);
  } else if (early_s < -kOnTimeTicks * kControlPeriod_s) {
    events.add(EventKind::kLateLanding, k.foot, 2, k.contact_n.z(), p, planned);
  }
  r.landed_foot = k.foot;
  r.landing_m = p;
  r.replan = true;
}

Eigen::Vector3d ReactiveSwing::advance(int foot, double t_s) {
  const Eigen::Vector3d p = swing_.advance(t_s).position_m + feet_[static_cast<std::size_t>(foot)].x_c;
  command_m_ = p;
  record_.max_z_m = std::max(record_.max_z_m, p.z());
  return p;
}

Eigen::Vector3d ReactiveSwing::on_landing(int foot, const Eigen::Vector3d& position_m) {
  Foot& ft = feet_[static_cast<std::size_t>(foot)];
  // Whatever the admittance had displaced is now part of the foot's placement.
  ft.x_c.setZero();
  ft.admittance.reset();
  ft.detector.reset(true);
  if (params_.swing_replan && !params_.observe_only) {
    // Stopped by something and not carried over it: remember it for this foot's next swing.
    ft.obstacle.valid = record_.collided && !record_.release_acted;
    ft.obstacle.at_m = position_m.head<2>();
    ft.obstacle.top_m = std::isnan(record_.held_release_z_m) ? record_.max_z_m : record_.held_release_z_m;
  }
  Eigen::Vector3d delta = position_m - planned_target_m_;
  delta.y() -= capture_shift_y_m_;
  capture_shift_y_m_ = 0.0;
  return delta;
}

}  // namespace biped::controller
