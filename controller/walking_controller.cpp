#include "controller/walking_controller.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "robot/input_error.h"

namespace biped::controller {
namespace {

// The swing foot counts as off the ground (compliant, watched for collisions) once it is
// commanded this far above its lift-off height and carries no weight any more.
constexpr double kAirborneClearance_m = 0.005;

// A remembered obstacle applies to the next swing of the foot if it starts within this of where
// the foot landed in front of it.
constexpr double kObstacleRecall_m = 0.05;
// A desired ZMP within this of a sole is "on" it (landing_edge_reference_at_sole_only).
constexpr double kZmpOnSole_m = 0.005;
// A measured centre of pressure within this fraction of the sole's half length and half width
// is on the sole (1 % beyond its outline for the force sensor's error at the rim).
constexpr double kCopOnSoleFraction = 1.01;
// Toe-off only for a foot this far behind the other one (not from side-by-side feet).
constexpr double kRollingMinStepBehind_m = 0.05;

int to_ticks(double seconds) { return static_cast<int>(std::lround(seconds / kControlPeriod_s)); }

double smoothstep(double s) {
  s = std::clamp(s, 0.0, 1.0);
  return s * s * s * (10.0 - 15.0 * s + 6.0 * s * s);
}

Eigen::Matrix3d roll_pitch(double roll, double pitch) {
  return (Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) * Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

void put2(std::array<double, 2>& a, const Eigen::Vector2d& v) { a = {v.x(), v.y()}; }

// The part of d beyond a dead band of +-band (0 inside it).
double beyond(double d, double band) { return d > band ? d - band : (d < -band ? d + band : 0.0); }

// A gain that differs for a foot that landed off the plan: its own value there, unless it has
// none (the parameters' `inherit`), otherwise the stabilizer's.
double off_plan_or(bool off_plan, const std::optional<double>& off_plan_value, double stabilizer_value) {
  return off_plan && off_plan_value ? *off_plan_value : stabilizer_value;
}

}  // namespace

WalkingController::WalkingController(const RobotModel& model, const ControllerParams& params,
                                     const WalkPlanParams& walk)
    : model_(model),
      params_(params),
      walk_(walk),
      kin_(model),
      kin_state_(kin_.make_state()),
      est_state_(kin_.make_state()),
      pg_((params.validate(), walk.validate(), params.pattern), Eigen::Vector2d::Zero()),
      swing_(params.swing),
      timing_params_(params.reactive.timing(kControlPeriod_s)),
      admittance_{FootAdmittance(FootAdmittanceParams{kControlPeriod_s, {params.reactive.max_displacement_m,
                                                                         params.reactive.max_displacement_m,
                                                                         params.reactive.max_displacement_m}},
                                 params.reactive.stance_gains()),
                  FootAdmittance(FootAdmittanceParams{kControlPeriod_s, {params.reactive.max_displacement_m,
                                                                         params.reactive.max_displacement_m,
                                                                         params.reactive.max_displacement_m}},
                                 params.reactive.stance_gains())},
      detector_{ContactDetector(params.reactive.detector()), ContactDetector(params.reactive.detector())},
      attitude_(params.attitude, kControlPeriod_s, params.pattern.gravity_m_s2) {
  for (int f = 0; f < 2; ++f) {
    const Frame& sole = model_.frame(f == kRight ? FrameNames::kRightSole : FrameNames::kLeftSole);
    const Frame& ft = model_.frame(f == kRight ? FrameNames::kRightAnkleFt : FrameNames::kLeftAnkleFt);
    X_sole_ft_[static_cast<std::size_t>(f)] = sole.X_LF.inverse() * ft.X_LF;
    ankle_in_sole_[static_cast<std::size_t>(f)] = sole.X_LF.inverse().translation();
    // Sole size from the foot's box collision geometry.
    for (const Geometry& g : model_.links[static_cast<std::size_t>(sole.link)].collisions) {
      if (g.type == Geometry::Type::kBox) {
        sole_half_length_m_ = 0.5 * g.box_size_m.x();
        sole_half_width_m_ = 0.5 * g.box_size_m.y();
      }
    }
  }
  X_BI_ = model_.frame(FrameNames::kImu).X_LF;
  foot_mass_kg_ = model_.links[static_cast<std::size_t>(model_.frame(FrameNames::kRightSole).link)].mass_kg;
  mass_kg_ = model_.total_mass_kg();
  waist_options_.com_tolerance_m = 1e-7;
  waist_options_.max_iterations = 20;
  waist_options_.leg_ik.position_tolerance_m = 1e-10;
  waist_options_.leg_ik.rotation_tolerance_rad = 1e-10;
  waist_options_.leg_ik.max_iterations = 20;
  waist_options_.leg_ik.clamp_to_limits = params_.ik_clamp_to_limits;
  footprints_.reserve(static_cast<std::size_t>(walk_.steps) + 4);
  phases_.reserve(2 * static_cast<std::size_t>(walk_.steps) + 8);
}

double WalkingController::planned_distance_m() const {
  if (footprints_.size() < 2) return 0.0;
  const Footprint& a = footprints_[footprints_.size() - 1];
  const Footprint& b = footprints_[footprints_.size() - 2];
  return 0.5 * (a.sole_m.x() + b.sole_m.x()) - 0.5 * (footprints_[0].sole_m.x() + footprints_[1].sole_m.x());
}

bool WalkingController::walk_finished() const {
  return initialised_ && phase_index_ + 1 == phases_.size() && phases_.size() > 1;
}

Eigen::Vector2d WalkingController::zmp_point(int foot, const Eigen::Vector3d& sole_m) const {
  const Eigen::Vector3d& a = ankle_in_sole_[static_cast<std::size_t>(foot)];
  const double inward = foot == kRight ? params_.zmp_inward_offset_m : -params_.zmp_inward_offset_m;
  return Eigen::Vector2d(sole_m.x() + a.x() + params_.zmp_forward_offset_m, sole_m.y() + a.y() + inward);
}

ConvexPolygon WalkingController::sole_polygon(const Eigen::Vector3d& sole_m, double margin_m) const {
  return ConvexPolygon::rectangle(sole_m.head<2>(), sole_half_length_m_ - margin_m, sole_half_width_m_ - margin_m);
}

void WalkingController::build_plan() {
  // Footprints: the initial stance (right, left), then one per step, then the closing step that
  // brings the trailing foot beside the leading one.
  footprints_.clear();
  footprints_.push_back({kRight, foot_planned_[kRight]});
  footprints_.push_back({kLeft, foot_planned_[kLeft]});
  phases_.clear();
  if (!walk_.enabled || walk_.steps == 0) {
    phases_.push_back({WalkPhase::kStand, std::numeric_limits<int>::max() / 2, -1, -1});
    return;
  }
  const double mid_y = 0.5 * (foot_planned_[kRight].y() + foot_planned_[kLeft].y());
  std::array<double, 2> lateral{};  // sole centre y of each foot for the requested width
  for (int f = 0; f < 2; ++f) {
    const double side = f == kRight ? -1.0 : 1.0;
    lateral[static_cast<std::size_t>(f)] = mid_y + side * 0.5 * walk_.step_width_m - ankle_in_sole_[static_cast<std::size_t>(f)].y();
  }
  double x = foot_planned_[kRight].x();
  int foot = walk_.first_swing_foot;
  for (int k = 0; k < walk_.steps; ++k) {
    const std::size_t li = std::min(static_cast<std::size_t>(k), walk_.step_lengths_m.size() - 1);
    x += walk_.step_lengths_m[li];
    footprints_.push_back({foot, Eigen::Vector3d(x, lateral[static_cast<std::size_t>(foot)], 0.0)});
    foot = 1 - foot;
  }
  footprints_.push_back({foot, Eigen::Vector3d(x, lateral[static_cast<std::size_t>(foot)], 0.0)});

  phases_.push_back({WalkPhase::kStand, std::max(1, to_ticks(walk_.start_s)), -1, -1});
  phases_.push_back({WalkPhase::kDoubleSupport, to_ticks(params_.first_shift_s), -1, -1});
  for (std::size_t i = 2; i < footprints_.size(); ++i) {
    phases_.push_back({WalkPhase::kSingleSupport, to_ticks(walk_.single_support_s), footprints_[i].foot,
                       static_cast<int>(i)});
    const bool last = i + 1 == footprints_.size();
    phases_.push_back({WalkPhase::kDoubleSupport,
                       last ? to_ticks(params_.final_shift_s) : std::max(1, to_ticks(walk_.double_support_s)), -1,
                       -1});
  }
  phases_.push_back({WalkPhase::kStand, std::numeric_limits<int>::max() / 2, -1, -1});
}

void WalkingController::replan() {
  // Simulate the foot positions through the coming phases and turn each into a ZMP phase, up
  // to lookahead_steps single supports; then a (possibly virtual) final shift to both feet.
  ZmpPhasePlan& plan = plan_scratch_;
  plan.phase_count = 0;
  plan.elapsed_in_first_phase_s = phase_tick_ * kControlPeriod_s;
  std::array<Eigen::Vector3d, 2> pos = foot_planned_;
  std::array<bool, 2> loaded = {true, true};
  const WalkPhaseSpec& now = phases_[phase_index_];
  if (now.type == WalkPhase::kSingleSupport) loaded[static_cast<std::size_t>(now.swing_foot)] = false;
  auto zmp_of = [&](const std::array<bool, 2>& l) {
    if (l[0] && l[1]) return Eigen::Vector2d(0.5 * (zmp_point(kRight, pos[kRight]) + zmp_point(kLeft, pos[kLeft])));
    return l[0] ? zmp_point(kRight, pos[kRight]) : zmp_point(kLeft, pos[kLeft]);
  };
  int singles = 0;
  Eigen::Vector2d last_zmp = zmp_of(loaded);
  bool reached_end = false;
  for (std::size_t i = phase_index_; i < phases_.size(); ++i) {
    const WalkPhaseSpec& ph = phases_[i];
    if (ph.type == WalkPhase::kStand && i + 1 == phases_.size()) {
      reached_end = true;
      break;
    }
    if (plan.phase_count + 2 >= kMaxZmpPhases) break;
    ZmpPhase z;
    z.duration_s = ph.ticks * kControlPeriod_s;
    if (ph.type == WalkPhase::kSingleSupport) {
      if (singles == params_.lookahead_steps) break;
      ++singles;
      std::array<bool, 2> l = {true, true};
      l[static_cast<std::size_t>(ph.swing_foot)] = false;
      z.zmp_start_m = z.zmp_end_m = zmp_of(l);
      plan.push(z);
      last_zmp = z.zmp_end_m;
      pos[static_cast<std::size_t>(ph.swing_foot)] = footprints_[static_cast<std::size_t>(ph.footprint)].sole_m;
      continue;
    }
    // Double support or the initial stand: the ZMP moves to where the next phase needs it.
    z.zmp_start_m = last_zmp;
    Eigen::Vector2d target = zmp_of({true, true});
    if (i + 1 < phases_.size() && phases_[i + 1].type == WalkPhase::kSingleSupport) {
      std::array<bool, 2> l = {true, true};
      l[static_cast<std::size_t>(phases_[i + 1].swing_foot)] = false;
      target = zmp_of(l);
    }
    z.zmp_end_m = target;
    plan.push(z);
    last_zmp = target;
  }
  if (!reached_end) {
    // Terminal condition after the look-ahead: come to rest between the feet.
    ZmpPhase z;
    z.duration_s = params_.final_shift_s;
    z.zmp_start_m = last_zmp;
    z.zmp_end_m = zmp_of({true, true});
    plan.push(z);
    last_zmp = z.zmp_end_m;
  }
  plan.final_zmp_m = last_zmp;
  pg_.replan(plan);
  out_.telemetry.replanned = 1;
}

void WalkingController::enter_phase(std::size_t index) {
  const WalkPhaseSpec& prev = phases_[phase_index_];
  const double t = static_cast<double>(tick_) * kControlPeriod_s;
  if (prev.type == WalkPhase::kSingleSupport && !swing_contact_) {
    // The single support ended on time without a detected contact (update_timing off, or a
    // forced landing): the foot is where it was commanded, at the planned height.
    Eigen::Vector3d p = swing_command_;
    p.z() = footprints_[static_cast<std::size_t>(prev.footprint)].sole_m.z();
    land(prev.swing_foot, p);
  }
  phase_index_ = index;
  phase_tick_ = 0;
  phase_start_tick_ = static_cast<int>(tick_);
  const WalkPhaseSpec& ph = phases_[phase_index_];
  if (ph.type == WalkPhase::kSingleSupport) {
    SwingStep st;
    st.start_m = foot_planned_[static_cast<std::size_t>(ph.swing_foot)];
    st.target_m = footprints_[static_cast<std::size_t>(ph.footprint)].sole_m;
    const double stance_z = foot_planned_[static_cast<std::size_t>(1 - ph.swing_foot)].z();
    // Where the feet have found the ground, not where the plan put it (the plan's height stays
    // the reference of the off-plan test at landing).
    if (params_.reactive.landing_height_from_feet) st.target_m.z() = 0.5 * (st.start_m.z() + stance_z);
    st.lift_off_s = t;
    st.landing_s = t + ph.ticks * kControlPeriod_s;
    // The stance foot's height is ground the swing crosses: the apex clears it too, and a foot
    // that stands lower first rises to about that height before it moves forward.
    if (params_.reactive.rise_to_stance_height) {
      st.min_apex_m = std::max(st.min_apex_m, stance_z + params_.swing.swing_height_m);
      if (stance_z - params_.reactive.rise_to_stance_margin_m > st.start_m.z()) {
        st.horizontal_start_height_m = stance_z - params_.reactive.rise_to_stance_margin_m;
      }
    }
    Obstacle& ob = obstacle_[static_cast<std::size_t>(ph.swing_foot)];
    if (ob.valid && (ob.at_m - st.start_m.head<2>()).norm() < kObstacleRecall_m) {
      st.min_apex_m = ob.top_m + params_.reactive.obstacle_clearance_m;
      st.horizontal_start_height_m = ob.top_m;
    }
    ob.valid = false;
    swing_.start(st);
    swing_command_ = st.start_m;
    swing_start_z_ = st.start_m.z();
    swing_planned_target_ = st.target_m;
    swing_record_ = SwingRecord{};
    swing_record_.max_z_m = st.start_m.z();
    planned_ss_ticks_ = ph.ticks;
    lift_pitch_[static_cast<std::size_t>(ph.swing_foot)] = rolling_pitch_[static_cast<std::size_t>(ph.swing_foot)];
    swing_contact_ = false;
    airborne_ = false;
    capture_shift_y_ = 0.0;
    held_retreat_ = false;
    admittance_[static_cast<std::size_t>(ph.swing_foot)].reset();
    detector_[static_cast<std::size_t>(ph.swing_foot)].reset(false);
    add_event(EventKind::kLiftOff, ph.swing_foot, -1, 0.0, st.start_m, st.target_m);
  }
  pending_replan_ = true;
}

void WalkingController::add_event(EventKind kind, int foot, int axis, double value, const Eigen::Vector3d& position,
                                  const Eigen::Vector3d& target) {
  if (out_.event_count >= kMaxEventsPerTick) return;
  Event& e = out_.events[static_cast<std::size_t>(out_.event_count++)];
  e.t_s = static_cast<double>(tick_) * kControlPeriod_s;
  e.foot = foot;
  e.kind = static_cast<int>(kind);
  e.axis = axis;
  e.value = value;
  e.position_m = {position.x(), position.y(), position.z()};
  e.target_m = {target.x(), target.y(), target.z()};
}

void WalkingController::land(int foot, const Eigen::Vector3d& position) {
  const WalkPhaseSpec& ph = phases_[phase_index_];
  const std::size_t fi = static_cast<std::size_t>(ph.footprint);
  const Eigen::Vector3d planned = footprints_[fi].sole_m;
  foot_planned_[static_cast<std::size_t>(foot)] = position;
  touch_pitch_[static_cast<std::size_t>(foot)] = rolling_pitch_[static_cast<std::size_t>(foot)];
  touch_time_s_[static_cast<std::size_t>(foot)] = static_cast<double>(tick_) * kControlPeriod_s;
  // Landing phase (soft sole rotation) only on ground that was not where the plan expected it:
  // a landing off the planned time or height. On the expected ground the foot is stiff at once.
  const double t_plan = (phase_start_tick_ + planned_ss_ticks_) * kControlPeriod_s;
  const bool unexpected = std::abs(position.z() - planned.z()) > params_.reactive.landing_height_tolerance_m ||
                          std::abs(static_cast<double>(tick_) * kControlPeriod_s - t_plan) > params_.reactive.landing_time_tolerance_s;
  // Only the foot that landed last may reach down for the ground (the other one, now trailing,
  // unloads as it should before its lift-off).
  last_landed_foot_ = foot;
  const bool off_plan = params_.reactive.phase_gains && unexpected;
  landed_off_plan_[static_cast<std::size_t>(foot)] = off_plan;
  landed_tilted_[static_cast<std::size_t>(foot)] = false;
  if (off_plan) {
    landing_ticks_left_[static_cast<std::size_t>(foot)] = to_ticks(params_.reactive.landing_compliance_s);
    edge_pivot_valid_[static_cast<std::size_t>(foot)] = false;
  }
  // Whatever the admittance had displaced is now part of the foot's placement.
  x_c_[static_cast<std::size_t>(foot)].setZero();
  admittance_[static_cast<std::size_t>(foot)].reset();
  detector_[static_cast<std::size_t>(foot)].reset(true);
  if (ph.type == WalkPhase::kSingleSupport && params_.reactive.swing_replan) {
    // Stopped by something and not carried over it: remember it for this foot's next swing.
    Obstacle& ob = obstacle_[static_cast<std::size_t>(foot)];
    const SwingRecord& sr = swing_record_;
    ob.valid = sr.collided && !sr.release_acted;
    ob.at_m = position.head<2>();
    ob.top_m = std::isnan(sr.held_release_z_m) ? sr.max_z_m : sr.held_release_z_m;
  }
  // The following steps are replanned from where the foot really landed: the same step
  // lengths from there (measured from the footprint as planned at lift-off, before any contact
  // moved it). Their heights stay as planned: the controller knows nothing of the terrain, and
  // each landing finds its own height. A release capture's outward shift is this step's
  // balance correction, not a new walking line: the following steps keep their width.
  Eigen::Vector3d delta = position - (ph.type == WalkPhase::kSingleSupport ? swing_planned_target_ : planned);
  delta.y() -= capture_shift_y_;
  capture_shift_y_ = 0.0;
  footprints_[fi].sole_m = position;
  if (params_.reactive.swing_replan) {
    for (std::size_t k = fi + 1; k < footprints_.size(); ++k) footprints_[k].sole_m.head<2>() += delta.head<2>();
  }
  ++steps_completed_;
  pending_state_reset_ = params_.measured_state_at_landing;
  add_event(EventKind::kLanding, foot, 2, fz_[static_cast<std::size_t>(foot)], position, planned);
  pending_replan_ = true;
}

void WalkingController::retreat_behind_contact(int axis, double t) {
  // The swing axis tracks again, toward retreat_m behind where the foot touched (it lands in
  // front of what stopped it); the pattern generator gets the new landing at once.
  swing_.on_horizontal_release(axis, t);
  Eigen::Vector3d target = swing_.target_m();
  target[axis] = contact_position_[static_cast<std::size_t>(axis)] -
                 contact_direction_[static_cast<std::size_t>(axis)] * params_.reactive.retreat_m;
  swing_.set_target(target);
  footprints_[static_cast<std::size_t>(phases_[phase_index_].footprint)].sole_m.head<2>() = target.head<2>();
  pending_replan_ = true;
}

void WalkingController::react(double t) {
  const WalkPhaseSpec& ph = phases_[phase_index_];
  const ReactiveParams& rp = params_.reactive;
  for (int f = 0; f < 2; ++f) {
    const bool swinging = ph.type == WalkPhase::kSingleSupport && ph.swing_foot == f && !swing_contact_;
    FootAdmittance& adm = admittance_[static_cast<std::size_t>(f)];
    // Contact force on the foot: the sensor reading minus what the foot's own weight and
    // acceleration below the sensor account for (reading = contact + m (g - a)).
    const Wrench& w = last_wrench_[static_cast<std::size_t>(f)];
    const Eigen::Vector3d reading =
        X_sole_ft_[static_cast<std::size_t>(f)].linear() * Eigen::Vector3d(w.force_n[0], w.force_n[1], w.force_n[2]);
    const Eigen::Vector3d g(0.0, 0.0, -params_.pattern.gravity_m_s2);
    const Eigen::Vector3d a = swinging ? swing_.state().acceleration_m_s2 : Eigen::Vector3d::Zero();
    const Eigen::Vector3d contact = reading - foot_mass_kg_ * (g - a);
    // The swing foot becomes compliant once it has left the ground: while it still unloads,
    // the friction of the push-off is not a collision.
    if (swinging && !airborne_ && contact.z() < rp.vertical_release_n &&
        swing_.state().position_m.z() - swing_start_z_ > kAirborneClearance_m) {
      airborne_ = true;
    }
    const VerticalPhase vp = swing_.vertical_phase();
    const bool descending = vp == VerticalPhase::kDescent || vp == VerticalPhase::kConstant;
    // From release_min_time_to_landing_s before the planned landing a release would not be acted
    // on: a foot still held retreats now (retreat_m behind where it touched) instead of waiting
    // for a release that may not come while its toe scrapes along the obstacle's top edge.
    const double t_land_now = (phase_start_tick_ + phases_[phase_index_].ticks) * kControlPeriod_s;
    if (swinging && airborne_ && rp.swing_replan && rp.retreat_at_release_deadline && swing_record_.collided &&
        !swing_record_.release_acted && t_land_now - t < rp.release_min_time_to_landing_s) {
      for (int axis = 0; axis < 2; ++axis) {
        const HorizontalMode m = swing_.horizontal_mode(axis);
        if (m != HorizontalMode::kStopping && m != HorizontalMode::kStopped) continue;
        held_retreat_ = true;
        retreat_behind_contact(axis, t);
      }
    }
    if (!(swinging && airborne_ && rp.phase_gains)) {
      adm.set_gains(rp.stance_gains());
    } else {
      adm.set_gains(descending ? rp.descent_gains() : rp.swing_gains());
    }
    if (!swinging || !airborne_) {
      x_c_[static_cast<std::size_t>(f)] = adm.step(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
      continue;
    }
    // Eq. (17): the foot applies -contact to the environment, the reference is no force.
    x_c_[static_cast<std::size_t>(f)] = adm.step(Eigen::Vector3d::Zero(), -contact);
    // Vertical contact is looked for once the foot comes down (not while it leaves the ground).
    const ContactEvents ev = detector_[static_cast<std::size_t>(f)].step(
        x_c_[static_cast<std::size_t>(f)].head<2>(), descending ? contact.z() : 0.0);
    for (int i = 0; i < ev.count; ++i) {
      const ContactEvent& e = ev.event[static_cast<std::size_t>(i)];
      const int axis = static_cast<int>(e.axis);
      if (e.axis != ContactAxis::kZ) {
        if (e.kind == ContactEventKind::kDetected) {
          // Where the sole really was when it touched (the encoders' view), and which way it was
          // going.
          contact_position_[static_cast<std::size_t>(axis)] = measured_sole_[static_cast<std::size_t>(f)][axis];
          contact_time_s_[static_cast<std::size_t>(axis)] = t;
          swing_record_.collided = true;
          contact_direction_[static_cast<std::size_t>(axis)] =
              swing_.target_m()[axis] >= swing_command_[axis] ? 1.0 : -1.0;
          if (rp.swing_replan && swing_.on_horizontal_contact(axis) && rp.replan_on_contact) {
            // Key component 2: the landing position goes to the pattern generator as soon as
            // the contact is detected: the foot lands where it stopped unless it is released.
            const double dir = contact_direction_[static_cast<std::size_t>(axis)];
            const double floor = foot_planned_[static_cast<std::size_t>(1 - f)][axis] + dir * rp.replan_min_step_m;
            const double stop = contact_position_[static_cast<std::size_t>(axis)];
            footprints_[static_cast<std::size_t>(ph.footprint)].sole_m[axis] =
                axis == 0 ? (dir > 0.0 ? std::max(stop, floor) : std::min(stop, floor)) : stop;
            pending_replan_ = true;
          }
          add_event(EventKind::kHorizontalContact, f, axis, e.value, swing_command_, swing_.target_m());
        } else if (held_retreat_) {
          // Already retreating (retreat_at_release_deadline): a release now changes nothing.
        } else {
          // A release this close to the planned landing cannot carry the foot over what it hit:
          // the foot stays stopped and lands where it is (the paper's 3 cm case).
          if (rp.swing_replan && t_land_now - t < rp.release_min_time_to_landing_s) {
            // The foot is not released. It has sprung forward as the contact force vanished
            // (the obstacle is now below it): bring it back to where it touched, a little
            // behind, so that it lands in front of the obstacle, not on its edge.
            swing_record_.held_release_z_m = swing_command_.z();
            retreat_behind_contact(axis, t);
            continue;
          }
          if (rp.swing_replan) {
            // The landing comes later by the time the foot was held (at most release_delay_max_s),
            // so that it has passed what it hit before it comes down; then eq. (14): new landing
            // target under the speed limit. Both to the pattern generator at once. (A foot held on
            // both axes is delayed on each release: capping the sum at release_delay_max_s made
            // paper_3cm with sensor noise fall 7 times in 40 against 2, measured.)
            const int delay = to_ticks(std::min(rp.release_delay_max_s, t - contact_time_s_[static_cast<std::size_t>(axis)]));
            if (delay > 0 && rp.update_timing) {
              phases_[phase_index_].ticks += delay;
              planned_ss_ticks_ += delay;
              swing_.delay_landing(delay * kControlPeriod_s);
            }
            swing_record_.release_acted = true;
            Eigen::Vector3d target = swing_.on_horizontal_release(axis, t);
            if (delay > 0 && rp.update_timing && rp.release_capture_gain > 0.0) {
              // The later landing lets the lateral DCM run further from the stance foot
              // (xi - p grows as e^(w t)): move the landing outward by that extra drift.
              const double w = std::sqrt(params_.pattern.gravity_m_s2 / params_.com_height_m);
              const double p_y = foot_planned_[static_cast<std::size_t>(1 - f)].y();
              const double xi_y = measured_cog_.y() + measured_cog_vel_.y() / w;
              const double t_new = (phase_start_tick_ + phases_[phase_index_].ticks) * kControlPeriod_s - t;
              const double t_old = std::max(0.0, t_new - delay * kControlPeriod_s);
              const double drift = (xi_y - p_y) * (std::exp(w * t_new) - std::exp(w * t_old));
              if (drift * (target.y() - p_y) > 0.0) {  // outward only
                const double shift = std::clamp(rp.release_capture_gain * drift, -rp.release_capture_max_m, rp.release_capture_max_m);
                target.y() += shift;
                capture_shift_y_ += shift;
                swing_.set_target(target);
              }
            }
            footprints_[static_cast<std::size_t>(ph.footprint)].sole_m.head<2>() = target.head<2>();
            pending_replan_ = true;
          }
          add_event(EventKind::kHorizontalRelease, f, axis, e.value, swing_command_, swing_.target_m());
        }
        continue;
      }
      if (e.kind != ContactEventKind::kDetected || !rp.update_timing) continue;
      // Landing detected (eq. (23)): stop the swing, end the single support now (eq. (15)) and
      // size the next double support (eq. (16)).
      swing_.on_vertical_contact(t);
      swing_contact_ = true;
      const double t_land = (phase_start_tick_ + planned_ss_ticks_) * kControlPeriod_s;
      const double early_s = t_land - t;
      WalkPhaseSpec& cur = phases_[phase_index_];
      const int ss_ticks = cur.ticks;  // as extended so far
      cur.ticks = phase_tick_ + 1;
      if (phase_index_ + 1 < phases_.size()) {
        WalkPhaseSpec& next = phases_[phase_index_ + 1];
        const bool regular_ds = next.type == WalkPhase::kDoubleSupport && phase_index_ + 2 < phases_.size() &&
                                phases_[phase_index_ + 2].type == WalkPhase::kSingleSupport;
        if (regular_ds) {
          // Eq. (16) as the text means it: after an early contact the foot-rolling (and weight
          // transfer) time is kept, so the next double support grows by what the single support
          // lost, twice (T_ds + 2 (T_land - T_contact)); the formula as printed,
          // 2 (T_land - T_contact), would leave almost no double support for a contact just
          // before the plan. After a late contact, which eq. (16) leaves unchanged, it shrinks by
          // twice the delay (T_ds - 2 (T_contact - T_land), floored): while the foot looked for
          // the ground the COG kept going over the old stance foot. With the full T_ds, the LIPM
          // puts the divergent component 0.19 m ahead of the new foot when its single support
          // begins in late_contact (0.1 s late), past its toe, instead of 0.01 m for an on-time
          // landing; the robot fell there.
          const SupportTiming timing{ss_ticks * kControlPeriod_s, (phase_start_tick_ + ss_ticks) * kControlPeriod_s,
                                     next.ticks * kControlPeriod_s, t_land};
          next.ticks = to_ticks(update_support_timing(timing, t, t, timing_params_).timing.next_double_support_s);
        }
      }
      // The foot is where the encoders say it is (kinematics from the stance foot): commanding
      // it there, not at the possibly deeper command, avoids pressing it into the ground.
      const Eigen::Vector3d p = measured_sole_[static_cast<std::size_t>(f)];
      // Within a tick and a half of the plan counts as on time: a foot that reaches the ground
      // exactly at the planned landing is detected on the next tick.
      if (early_s > 1.5 * kControlPeriod_s) {
        add_event(EventKind::kEarlyLanding, f, 2, contact.z(), p, footprints_[static_cast<std::size_t>(ph.footprint)].sole_m);
      } else if (early_s < -1.5 * kControlPeriod_s) {
        add_event(EventKind::kLateLanding, f, 2, contact.z(), p, footprints_[static_cast<std::size_t>(ph.footprint)].sole_m);
      }
      land(f, p);
      pending_replan_ = true;
    }
  }
}

void WalkingController::update_rolling(double t) {
  // The paper's foot rolling (Section IV-D): the rear foot turns about its toe from the middle
  // of the double support to its lift-off (toe_off_pitch_rad), in the air the pivot moves to
  // the heel and the pitch to heel_strike_pitch_rad at the planned landing, and after the
  // touch-down the foot turns flat about its heel by the middle of the next double support.
  // Fifth-order rest-to-rest segments (rolling_pitch() of swing_trajectory.h, knot by knot:
  // here the knots move with the detected lift-off, contact and double-support durations).
  const RollingParams& rp = params_.rolling;
  const bool rolling = rp.toe_off_pitch_rad != 0.0 || rp.heel_strike_pitch_rad != 0.0;
  const WalkPhaseSpec& ph = phases_[phase_index_];
  const double t0 = phase_start_tick_ * kControlPeriod_s;
  const Eigen::Vector3d toe(sole_half_length_m_, 0.0, 0.0), heel(-sole_half_length_m_, 0.0, 0.0);
  for (int f = 0; f < 2; ++f) {
    const std::size_t fi = static_cast<std::size_t>(f);
    double pitch = 0.0;
    Eigen::Vector3d pivot = Eigen::Vector3d::Zero();
    if (ph.type == WalkPhase::kSingleSupport && ph.swing_foot == f) {
      const double t_land = (phase_start_tick_ + planned_ss_ticks_) * kControlPeriod_s;
      if (swing_contact_) {
        pitch = rolling_pitch_[fi];
        pivot = heel;
      } else {
        pitch = quintic_sample({lift_pitch_[fi], 0.0, 0.0}, {rp.heel_strike_pitch_rad, 0.0, 0.0}, t_land - t0, t - t0).position_m;
        pivot = pivot_vector(t, t0, t_land, toe, heel);
      }
    } else if (ph.type != WalkPhase::kSingleSupport) {
      const double mid = t0 + 0.5 * ph.ticks * kControlPeriod_s;
      const bool next_swing = phase_index_ + 1 < phases_.size() && phases_[phase_index_ + 1].type == WalkPhase::kSingleSupport &&
                              phases_[phase_index_ + 1].swing_foot == f;
      if (last_landed_foot_ == f && t < mid && touch_pitch_[fi] != 0.0) {
        // Just landed: flat about the heel by the middle of this double support.
        pitch = quintic_sample({touch_pitch_[fi], 0.0, 0.0}, {0.0, 0.0, 0.0}, mid - touch_time_s_[fi], t - touch_time_s_[fi]).position_m;
        pivot = heel;
      } else if (next_swing && rp.toe_off_pitch_rad > 0.0 &&
                 foot_planned_[fi].x() < foot_planned_[1 - fi].x() - kRollingMinStepBehind_m) {
        // The rear foot before its lift-off: up on its toe.
        const double lift = t0 + ph.ticks * kControlPeriod_s;
        pitch = quintic_sample({0.0, 0.0, 0.0}, {rp.toe_off_pitch_rad, 0.0, 0.0}, lift - mid, t - mid).position_m;
        pivot = toe;
      }
    }
    rolling_pitch_[fi] = pitch;
    // Without rolling the sole centre is the reference point, as it is for a flat foot.
    pivot_[fi] = rolling ? pivot : Eigen::Vector3d::Zero();
  }
}

Eigen::Matrix3d WalkingController::waist_rotation(const SensorFrame& s) const {
  const Eigen::Quaterniond q_wi =
      params_.attitude.ideal ? Eigen::Quaterniond(s.imu.attitude_truth_wxyz[0], s.imu.attitude_truth_wxyz[1],
                                                  s.imu.attitude_truth_wxyz[2], s.imu.attitude_truth_wxyz[3])
                             : attitude_.attitude();
  const Eigen::Matrix3d R_WB = q_wi.toRotationMatrix() * X_BI_.linear().transpose();
  const double yaw = std::atan2(R_WB(1, 0), R_WB(0, 0));
  return Eigen::AngleAxisd(-yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix() * R_WB;
}

void WalkingController::initialise(const SensorFrame& s) {
  // World frame: waist above the origin, yaw zero, the lower sole on z = 0.
  attitude_.reset(Eigen::Vector3d(s.imu.accel_m_s2[0], s.imu.accel_m_s2[1], s.imu.accel_m_s2[2]));
  const Eigen::Matrix3d R_WB = waist_rotation(s);
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  X_WB.linear() = R_WB;
  kin_.forward(X_WB, s.q_rad, est_state_);
  const double zmin = std::min(kin_.frame_pose(est_state_, kin_.sole_frame(kRight)).translation().z(),
                               kin_.frame_pose(est_state_, kin_.sole_frame(kLeft)).translation().z());
  X_WB.translation().z() = -zmin;
  kin_.forward(X_WB, s.q_rad, est_state_);
  for (int f = 0; f < 2; ++f) {
    Eigen::Vector3d p = kin_.frame_pose(est_state_, kin_.sole_frame(f)).translation();
    p.z() = 0.0;
    foot_planned_[static_cast<std::size_t>(f)] = p;
  }
  waist_position_ = X_WB.translation();
  initial_com_z_m_ = est_state_.com_W.z();
  measured_cog_ = est_state_.com_W;
  measured_cog_prev_ = measured_cog_.head<2>();
  q_command_.q_des_rad = s.q_rad;
  pg_ = PatternGenerator(params_.pattern, est_state_.com_W.head<2>());
  build_plan();
  phase_index_ = 0;
  phase_tick_ = 0;
  initialised_ = true;
  pending_replan_ = true;
}

void WalkingController::estimate(const SensorFrame& s) {
  // Waist attitude from the IMU (yaw taken from the plan: the controller walks straight). The
  // filter integrates from the tick after it was levelled at initialisation.
  if (tick_ > 0 && !params_.attitude.ideal) {
    attitude_.update(Eigen::Vector3d(s.imu.gyro_rad_s[0], s.imu.gyro_rad_s[1], s.imu.gyro_rad_s[2]),
                     Eigen::Vector3d(s.imu.accel_m_s2[0], s.imu.accel_m_s2[1], s.imu.accel_m_s2[2]));
  }
  const Eigen::Matrix3d R_WB = waist_rotation(s);
  const Eigen::Vector2d rp = roll_pitch_of(R_WB);
  roll_pitch_ = {rp.x(), rp.y()};

  // Foot forces and centres of pressure from the ankle sensors.
  last_wrench_ = s.ankle_ft;
  for (int f = 0; f < 2; ++f) {
    const Wrench& w = s.ankle_ft[static_cast<std::size_t>(f)];
    const Eigen::Isometry3d& X = X_sole_ft_[static_cast<std::size_t>(f)];
    const Eigen::Vector3d F = X.linear() * Eigen::Vector3d(w.force_n[0], w.force_n[1], w.force_n[2]);
    const Eigen::Vector3d T_ft = X.linear() * Eigen::Vector3d(w.torque_nm[0], w.torque_nm[1], w.torque_nm[2]);
    // Torque about the sole origin: tau_S = tau_ft + p_ft x F (p_ft: sensor origin in the sole frame).
    const Eigen::Vector3d T = T_ft + X.translation().cross(F);
    fz_[static_cast<std::size_t>(f)] = F.z();
    if (F.z() > 1.0) {
      cop_sole_[static_cast<std::size_t>(f)] = Eigen::Vector2d(-T.y() / F.z(), T.x() / F.z());
    } else {
      cop_sole_[static_cast<std::size_t>(f)].setZero();
    }
  }
  const double fz_sum = std::max(0.0, fz_[0]) + std::max(0.0, fz_[1]);
  measured_zmp_valid_ = fz_sum > 50.0;
  if (measured_zmp_valid_) {
    Eigen::Vector2d z = Eigen::Vector2d::Zero();
    for (int f = 0; f < 2; ++f) {
      const double fz = std::max(0.0, fz_[static_cast<std::size_t>(f)]);
      z += fz * (foot_planned_[static_cast<std::size_t>(f)].head<2>() + cop_sole_[static_cast<std::size_t>(f)]);
    }
    measured_zmp_ = z / fz_sum;
  }

  // COG from the encoders, the waist placed by the loaded sole(s) at their planned positions.
  double wr = 0.5;
  const WalkPhaseSpec& ph = phases_[phase_index_];
  if (ph.type == WalkPhase::kSingleSupport) {
    wr = ph.swing_foot == kRight ? 0.0 : 1.0;
  } else if (fz_sum > 50.0) {
    wr = std::clamp(std::max(0.0, fz_[0]) / fz_sum, 0.0, 1.0);
  }
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  X_WB.linear() = R_WB;
  kin_.forward(X_WB, s.q_rad, est_state_);
  // A rolling foot rests on its pivot (toe or heel), which stays where it is on the flat sole:
  // the pivot point is what is compared (the sole centre when the foot does not roll).
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();
  for (int f = 0; f < 2; ++f) {
    const double w = f == kRight ? wr : 1.0 - wr;
    if (w <= 0.0) continue;
    const Eigen::Vector3d& pv = pivot_[static_cast<std::size_t>(f)];
    const Eigen::Vector3d p = kin_.frame_pose(est_state_, kin_.sole_frame(f)) * pv;
    offset += w * (foot_planned_[static_cast<std::size_t>(f)] + pv - p);
  }
  measured_cog_ = est_state_.com_W + offset;
  for (int f = 0; f < 2; ++f) {
    // The flat-sole centre whose pivot is where the encoders put this foot's pivot.
    const Eigen::Vector3d& pv = pivot_[static_cast<std::size_t>(f)];
    measured_sole_[static_cast<std::size_t>(f)] = kin_.frame_pose(est_state_, kin_.sole_frame(f)) * pv + offset - pv;
  }
  const Eigen::Vector2d v_raw = (measured_cog_.head<2>() - measured_cog_prev_) / kControlPeriod_s;
  measured_cog_prev_ = measured_cog_.head<2>();
  const double tc = 1.0 / (2.0 * M_PI * params_.stabilizer.cog_velocity_filter_hz);
  const double a = kControlPeriod_s / (kControlPeriod_s + tc);
  measured_cog_vel_ += a * (v_raw - measured_cog_vel_);
}

void WalkingController::stabilize(const PatternGeneratorOutput& pg) {
  const StabilizerParams& sp = params_.stabilizer;
  Telemetry& tm = out_.telemetry;
  const WalkPhaseSpec& ph = phases_[phase_index_];
  const double dt = kControlPeriod_s;

  // ZMP feedback from the COG error.
  Eigen::Vector2d pd = pg.ref_zmp_m;
  if (sp.enabled && measured_zmp_valid_) {
    Eigen::Vector2d corr = sp.cog_position_gain * (measured_cog_.head<2>() - pg.ref_cog_m) +
                           sp.cog_velocity_gain_s * (measured_cog_vel_ - pg.ref_cog_vel_m_s);
    for (int i = 0; i < 2; ++i) corr[i] = std::clamp(corr[i], -sp.max_zmp_correction_m, sp.max_zmp_correction_m);
    pd = support_.clamp(pd + corr);
  }
  put2(tm.desired_zmp_m, pd);

  // Distribution between the feet.
  std::array<double, 2> share = {0.5, 0.5};
  std::array<Eigen::Vector2d, 2> cop_ref;
  for (int f = 0; f < 2; ++f) {
    cop_ref[static_cast<std::size_t>(f)] = sole_polygon(foot_planned_[static_cast<std::size_t>(f)], 0.0).clamp(pd);
  }
  if (ph.type == WalkPhase::kSingleSupport) {
    share[static_cast<std::size_t>(ph.swing_foot)] = 0.0;
    share[static_cast<std::size_t>(1 - ph.swing_foot)] = 1.0;
  } else {
    const Eigen::Vector2d cr = foot_planned_[kRight].head<2>(), cl = foot_planned_[kLeft].head<2>();
    const Eigen::Vector2d d = cr - cl;
    const double s = d.squaredNorm() > 1e-9 ? std::clamp((pd - cl).dot(d) / d.squaredNorm(), 0.0, 1.0) : 0.5;
    share = {s, 1.0 - s};
  }
  const double weight = mass_kg_ * params_.pattern.gravity_m_s2;
  for (int f = 0; f < 2; ++f) {
    tm.force_ref_n[static_cast<std::size_t>(f)] = share[static_cast<std::size_t>(f)] * weight;
    tm.cop_ref_m[2 * f] = cop_ref[static_cast<std::size_t>(f)].x();
    tm.cop_ref_m[2 * f + 1] = cop_ref[static_cast<std::size_t>(f)].y();
  }

  // Foot damping control of the ankle torques (eq. (18)), via the centre of pressure. In the
  // landing phase (a landing off the planned ground) a centre of pressure on the rim of the sole
  // means the sole is not flat on the ground (it rests on an edge or a corner of terrain the
  // controller cannot see): the foot then turns toward that edge quickly until it is flat (edge
  // damping), about the point it rests on, and keeps the angle it settled at as its reference
  // while it supports. Otherwise
  // the stiff damping toward the distributor's reference applies.
  const ReactiveParams& rp = params_.reactive;
  for (int f = 0; f < 2; ++f) {
    const std::size_t fi = static_cast<std::size_t>(f);
    auto& d = damping_[fi];
    auto& hold = damping_hold_[fi];
    const double fz = fz_[fi];
    const bool landing = landing_ticks_left_[fi] > 0;
    const bool swinging = ph.type == WalkPhase::kSingleSupport && ph.swing_foot == f;
    // The sole's roll and pitch from the IMU and the encoders, computed once per foot and tick
    // when the tilt test or ground following needs it.
    std::optional<Eigen::Vector2d> sole_angle;
    auto sole_roll_pitch = [&]() -> const Eigen::Vector2d& {
      if (!sole_angle) sole_angle = roll_pitch_of(kin_.frame_pose(est_state_, kin_.sole_frame(f)).linear());
      return *sole_angle;
    };
    // A landing on the plan whose loaded sole then tilts found ground other than the planned
    // floor (a slope under the whole sole): from then on it is off the plan too.
    const double since_touch_s = static_cast<double>(tick_) * kControlPeriod_s - touch_time_s_[fi];
    if (rp.phase_gains && rp.off_plan_tilt_rad > 0.0 && !landed_off_plan_[fi] && !swinging &&
        since_touch_s < rp.off_plan_tilt_window_s && fz > sp.ground_follow_min_load * weight) {
      const Eigen::Vector2d& tilt = sole_roll_pitch();
      if (std::abs(tilt.x()) > rp.off_plan_tilt_rad || std::abs(tilt.y()) > rp.off_plan_tilt_rad) {
        landed_off_plan_[fi] = true;
        landed_tilted_[fi] = true;
      }
    }
    const bool touching = sp.enabled && (landing || !swinging) && fz > (landing ? rp.vertical_release_n : sp.damping_min_force_n);
    const std::array<double, 2> d_before = d;
    if (touching && landing) {
      const Eigen::Vector2d c = cop_sole_[fi];
      const double ex = rp.landing_flat_fraction * sole_half_length_m_, ey = rp.landing_flat_fraction * sole_half_width_m_;
      // A centre of pressure on the rim where the stabilizer wants it (its reference is on the
      // rim too: the ZMP is saturated there) is no sign of a tilted sole.
      const bool ref_on_sole = !rp.landing_edge_reference_at_sole_only || sole_polygon(foot_planned_[fi], 0.0).distance(pd) < kZmpOnSole_m;
      const Eigen::Vector2d r = ref_on_sole ? Eigen::Vector2d(cop_ref[fi] - foot_planned_[fi].head<2>()) : Eigen::Vector2d::Zero();
      const Eigen::Vector2d err(std::clamp(c.x(), std::min(-ex, r.x()), std::max(ex, r.x())) - c.x(),
                                std::clamp(c.y(), std::min(-ey, r.y()), std::max(ey, r.y())) - c.y());
      const double lim = rp.landing_edge_rate_limit_rad_s;
      d[1] += dt * std::clamp(err.x() * fz / rp.landing_edge_damping_nms_rad, -lim, lim);   // pitch
      d[0] += dt * std::clamp(-err.y() * fz / rp.landing_edge_damping_nms_rad, -lim, lim);  // roll
    }
    // A supporting foot that should carry weight but does not touch the ground (it bounced off
    // at touch-down, or the ground under it is lower than where it stopped) reaches down.
    const bool expected = tm.force_ref_n[fi] > rp.landing_settle_force_n || (rp.landing_settle_in_landing_phase && landing);
    const bool unsupported = rp.phase_gains && last_landed_foot_ == f && !swinging && expected &&
                             fz < rp.vertical_release_n;
    unsupported_ticks_[fi] = unsupported ? unsupported_ticks_[fi] + 1 : 0;
    if (unsupported_ticks_[fi] > to_ticks(rp.landing_settle_delay_s)) foot_planned_[fi].z() -= dt * rp.landing_settle_speed_m_s;
    if (landing) {
      if (--landing_ticks_left_[fi] == 0 && rp.landing_hold_angle) hold = d;
    } else if (touching && share[fi] > 0.0) {
      const Eigen::Vector2d err = cop_ref[fi] - foot_planned_[fi].head<2>() - cop_sole_[fi];
      // Softer on a foot that landed off the plan: its sole turns onto a ground it did not expect.
      // Softer still on a sole that tilted after an on-plan landing.
      const double D = off_plan_or(landed_tilted_[fi], rp.tilted_damping_nms_rad,
                                   off_plan_or(landed_off_plan_[fi], rp.off_plan_damping_nms_rad, sp.damping_nms_rad));
      d[1] += dt * (err.x() * fz / D - (d[1] - hold[1]) / sp.damping_time_constant_s);   // pitch
      d[0] += dt * (-err.y() * fz / D - (d[0] - hold[0]) / sp.damping_time_constant_s);  // roll
      // Ground following: a loaded sole whose centre of pressure is well inside it rests on the
      // ground around that point; the encoders and the IMU then give its roll and pitch. The
      // angle the damping holds moves toward them and the command with it (keeping the
      // damping's own offset for the ankle torque), so the ankle turns and the body stays upright
      // instead of leaning with the sole. Beyond the dead band, while the sole turns away from
      // the held angle, the command also leads by the sole's own rotation since the last tick: a
      // sole tipping on a ridge or an edge is driven down onto the ground, where it stops.
      const Eigen::Vector2d c = cop_sole_[fi];
      // Out to a wider centre of pressure on a foot that landed off the plan (a phase-dependent
      // gain: landed_off_plan_ is only set with phase_gains): its sole may lie flat on ground that
      // falls away, with the body leaning over it.
      const double frac =
          off_plan_or(landed_off_plan_[fi], rp.off_plan_ground_follow_cop_fraction, sp.ground_follow_cop_fraction);
      auto cop_within = [&](double fraction) {
        return std::abs(c.x()) < fraction * sole_half_length_m_ && std::abs(c.y()) < fraction * sole_half_width_m_;
      };
      const bool loaded = sp.ground_follow_gain_1_s > 0.0 && fz > sp.ground_follow_min_load * weight;
      const bool follow = loaded && cop_within(frac);
      // With its centre of pressure further out a sole that landed off the plan may pivot on its
      // rim (or on a ridge or a corner of the ground under it): the lead alone then turns the
      // ankle with it, so that the sole comes down onto the ground and the body does not turn
      // with it (landed_off_plan_ is only set with phase_gains: a phase-dependent gain). A
      // centre of pressure measured beyond the sole's outline is no sole resting on anything.
      const bool lead_only = !follow && loaded && cop_within(kCopOnSoleFraction) && rp.off_plan_lead_at_rim &&
                             landed_off_plan_[fi];
      if (follow || lead_only) {
        const Eigen::Vector2d ground = sole_roll_pitch();
        const bool have_turn = follow_tick_[fi] + 1 == static_cast<std::int64_t>(tick_);
        const Eigen::Vector2d turn = have_turn ? Eigen::Vector2d(ground - follow_ground_rad_[fi]) : Eigen::Vector2d::Zero();
        follow_ground_rad_[fi] = ground;
        follow_tick_[fi] = static_cast<std::int64_t>(tick_);
        const double band = sp.ground_follow_dead_band_rad;
        for (int k = 0; k < 2; ++k) {
          const std::size_t ki = static_cast<std::size_t>(k);
          // The lead only while the sole turns away from the held angle (it tips), not while it
          // comes back toward it: on a sustained slope a lead on the way back overshoots (the
          // sideways slope falls at 14.2 s with it).
          if (std::abs(ground[k] - hold[ki]) >= band && turn[k] * (ground[k] - hold[ki]) > 0.0) {
            d[ki] += sp.ground_follow_lead * turn[k];
            hold[ki] += sp.ground_follow_lead * turn[k];
          }
          const double step = lead_only ? 0.0 : dt * sp.ground_follow_gain_1_s * beyond(ground[k] - hold[ki], band);
          d[ki] += step;
          hold[ki] += step;
        }
      }
    } else if (swinging) {
      // In the air: back to a flat sole for the next landing.
      hold = {0.0, 0.0};
      d[0] -= dt * d[0] / 0.2;
      d[1] -= dt * d[1] / 0.2;
    }
    d[0] = std::clamp(d[0], -sp.damping_limit_rad, sp.damping_limit_rad);
    d[1] = std::clamp(d[1], -sp.damping_limit_rad, sp.damping_limit_rad);
    if (touching && landing && rp.landing_edge_pivot) {
      // The edge damping turns the sole about the point it rests on (the centre of pressure at
      // the first loaded tick of this landing: on the rim when the sole rests on an edge), not
      // about its centre: that point stays on the ground and the sole centre, which is what the
      // placement holds, moves with the turn.
      // Turned about its centre, a sole resting on its toe on an unseen 4 deg ramp lifts the toe
      // off the ground as it lowers the heel, stays on its toe for 0.4 s and brakes the body.
      // The turn since that first rest, not the sum of each tick's: a sole that rocks between
      // two rims does not sink.
      if (!edge_pivot_valid_[fi]) {
        edge_pivot_valid_[fi] = true;
        edge_pivot_m_[fi] = Eigen::Vector3d(cop_sole_[fi].x(), cop_sole_[fi].y(), 0.0);
        edge_pivot_start_rad_[fi] = d_before;
        edge_pivot_shift_m_[fi].setZero();
      }
      const Eigen::Vector3d shift =
          (roll_pitch(edge_pivot_start_rad_[fi][0], edge_pivot_start_rad_[fi][1]) - roll_pitch(d[0], d[1])) * edge_pivot_m_[fi];
      foot_planned_[fi] += shift - edge_pivot_shift_m_[fi];
      edge_pivot_shift_m_[fi] = shift;
    }
    tm.damping_rad[2 * f] = d[0];
    tm.damping_rad[2 * f + 1] = d[1];
  }

  // Foot force difference control (both feet loaded).
  if (sp.enabled && ph.type != WalkPhase::kSingleSupport && measured_zmp_valid_) {
    const double dref = tm.force_ref_n[kLeft] - tm.force_ref_n[kRight];
    const double dmeas = fz_[kLeft] - fz_[kRight];
    // Softer with a foot on ground the plan did not expect (a phase-dependent gain).
    const double d_z = off_plan_or(landed_off_plan_[kLeft] || landed_off_plan_[kRight],
                                   rp.off_plan_force_difference_damping_ns_m, sp.force_difference_damping_ns_m);
    force_difference_ += dt * ((dref - dmeas) / d_z -
                               force_difference_ / sp.force_difference_time_constant_s);
  } else {
    force_difference_ -= dt * force_difference_ / sp.force_difference_time_constant_s;
  }
  force_difference_ = std::clamp(force_difference_, -sp.force_difference_limit_m, sp.force_difference_limit_m);
  tm.force_difference_m = force_difference_;

  // Body posture control from the IMU attitude.
  for (int i = 0; i < 2; ++i) {
    double& c = posture_[static_cast<std::size_t>(i)];
    const double g = sp.enabled ? sp.posture_gain_1_s : 0.0;
    c += dt * (-g * roll_pitch_[static_cast<std::size_t>(i)] - c / sp.posture_time_constant_s);
    c = std::clamp(c, -sp.posture_limit_rad, sp.posture_limit_rad);
  }
  put2(tm.posture_correction_rad, Eigen::Vector2d(posture_[0], posture_[1]));
}

const ControllerOutput& WalkingController::step(const SensorFrame& s) {
  out_.event_count = 0;
  out_.telemetry.replanned = 0;
  if (!initialised_) initialise(s);
  const double t = static_cast<double>(tick_) * kControlPeriod_s;

  // Walking phase state machine. A single support that reaches its planned end without a
  // detected landing is extended by one tick per tick (eq. (15)) while the foot keeps
  // descending at constant speed, up to max_extension_s.
  if (phase_tick_ >= phases_[phase_index_].ticks && phase_index_ + 1 < phases_.size()) {
    WalkPhaseSpec& cur = phases_[phase_index_];
    const bool extend = cur.type == WalkPhase::kSingleSupport && !swing_contact_ && params_.reactive.update_timing &&
                        cur.ticks - planned_ss_ticks_ < to_ticks(params_.reactive.max_extension_s);
    if (extend) {
      ++cur.ticks;
      swing_.extend_one_tick();
      pending_replan_ = true;
    } else {
      enter_phase(phase_index_ + 1);
    }
  }
  estimate(s);
  react(t);
  // The phase may have been shortened by a landing in react(): it still ends after this tick.
  const WalkPhaseSpec& ph = phases_[phase_index_];
  if (pending_replan_) {
    replan();
    pending_replan_ = false;
  }

  // Support polygon from the loaded feet.
  if (ph.type == WalkPhase::kSingleSupport) {
    support_ = sole_polygon(foot_planned_[static_cast<std::size_t>(1 - ph.swing_foot)], params_.support_margin_m);
  } else {
    support_ = ConvexPolygon::hull_of(sole_polygon(foot_planned_[kRight], params_.support_margin_m),
                                      sole_polygon(foot_planned_[kLeft], params_.support_margin_m));
  }

  if (pending_state_reset_) {
    // At a landing the pattern's reference COG (ideal + feedback) is put on the measured COG:
    // its feedback, with the ZMP saturated into the new support, then plans the way back from
    // where the robot really is.
    pending_state_reset_ = false;
    const IdealSample ideal = pg_.ideal_at(pg_.time_s());
    const FeedbackState& e = pg_.feedback_state();
    FeedbackState delta = FeedbackState::Zero();
    // Only the part beyond a dead band: the small errors of an undisturbed walk (and sensor
    // noise) stay with the stabilizer.
    for (int i = 0; i < 2; ++i) {
      delta(0, i) = beyond(measured_cog_[i] - (ideal.cog_m[i] + e(0, i)), params_.measured_state_band_m);
      delta(1, i) = beyond(measured_cog_vel_[i] - (ideal.cog_vel_m_s[i] + e(1, i)), params_.measured_state_band_m_s);
    }
    pg_.add_to_feedback_state(params_.measured_state_gain * delta);
  }
  const PatternGeneratorOutput pg = pg_.step(support_);
  stabilize(pg);

  update_rolling(t);

  // Sole targets. Eqs. (6)-(7): the rolling turns the sole about its pivot, which stays where
  // it is on the flat sole; the foot damping rotation is applied on top.
  std::array<Eigen::Isometry3d, 2> X_WS;
  for (int f = 0; f < 2; ++f) {
    Eigen::Vector3d p = foot_planned_[static_cast<std::size_t>(f)];
    if (ph.type == WalkPhase::kSingleSupport && ph.swing_foot == f && !swing_contact_) {
      if (swing_.waiting_to_rise() && params_.reactive.rise_wait_max_extension < 1.0) {
        // A foot rising out of a hole waits to move forward only while its leg can still reach.
        Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
        X_WB.linear() = roll_pitch(posture_[0], posture_[1]);
        X_WB.translation() = waist_position_;
        Eigen::Isometry3d X_S = Eigen::Isometry3d::Identity();
        X_S.translation() = swing_.state().position_m;
        if (kin_.leg_extension(f, X_WB, X_S) > params_.reactive.rise_wait_max_extension) swing_.end_horizontal_wait();
      }
      p = swing_.advance(t).position_m + x_c_[static_cast<std::size_t>(f)];
      swing_command_ = p;
      swing_record_.max_z_m = std::max(swing_record_.max_z_m, p.z());
    }
    foot_command_[static_cast<std::size_t>(f)] = p;
    p.z() += (f == kRight ? 0.5 : -0.5) * force_difference_;
    const Eigen::Matrix3d R_damp = roll_pitch(damping_[static_cast<std::size_t>(f)][0], damping_[static_cast<std::size_t>(f)][1]);
    const Eigen::Matrix3d R_roll = rolling_rotation(rolling_pitch_[static_cast<std::size_t>(f)]);
    const Eigen::Vector3d& pv = pivot_[static_cast<std::size_t>(f)];
    X_WS[static_cast<std::size_t>(f)] = Eigen::Isometry3d::Identity();
    X_WS[static_cast<std::size_t>(f)].translation() = p + R_damp * (pv - R_roll * pv);
    X_WS[static_cast<std::size_t>(f)].linear() = R_damp * R_roll;
  }

  // COG target: the pattern's reference COG at the walking height above the stance soles.
  double ground_z = 0.5 * (foot_planned_[kRight].z() + foot_planned_[kLeft].z());
  if (ph.type == WalkPhase::kSingleSupport) ground_z = foot_planned_[static_cast<std::size_t>(1 - ph.swing_foot)].z();
  // The ground under the robot moves when a foot lands higher or lower than planned: follow it
  // smoothly (first order), never in one tick, or the stiff servos would jerk the body.
  ground_z_ += (ground_z - ground_z_) * kControlPeriod_s / (kControlPeriod_s + params_.ground_height_time_constant_s);
  const double settle = params_.com_settle_s > 0.0 ? smoothstep(t / params_.com_settle_s) : 1.0;
  const double com_z = ground_z_ + initial_com_z_m_ + settle * (params_.com_height_m - initial_com_z_m_);
  const Eigen::Vector3d com_des(pg.ref_cog_m.x(), pg.ref_cog_m.y(), com_z);
  const Eigen::Matrix3d R_WB = roll_pitch(posture_[0], posture_[1]);
  const WaistForComResult ik = kin_.solve_waist_for_com(com_des, R_WB, X_WS[kRight], X_WS[kLeft], waist_position_,
                                                        q_command_.q_des_rad, kin_state_, waist_options_);
  waist_position_ = ik.waist_position_W;
  if (!ik.converged) ++ik_failures_;

  // Telemetry.
  Telemetry& tm = out_.telemetry;
  tm.tick = tick_;
  tm.time_s = t;
  tm.phase = static_cast<int>(ph.type);
  tm.swing_foot = ph.type == WalkPhase::kSingleSupport ? ph.swing_foot : -1;
  tm.step_index = steps_completed_;
  put2(tm.ideal_cog_m, pg.ideal.cog_m);
  put2(tm.ideal_zmp_m, pg.ideal.zmp_m);
  put2(tm.ref_cog_m, pg.ref_cog_m);
  put2(tm.ref_cog_vel_m_s, pg.ref_cog_vel_m_s);
  put2(tm.ref_zmp_unsaturated_m, pg.ref_zmp_unsaturated_m);
  put2(tm.ref_zmp_m, pg.ref_zmp_m);
  tm.zmp_saturated = pg.saturated ? 1 : 0;
  const int nv = static_cast<int>(std::min<std::size_t>(support_.size(), kTelemetryPolygonVertices));
  tm.support_vertex_count = nv;
  Eigen::Vector2d lo(1e9, 1e9), hi(-1e9, -1e9);
  for (int i = 0; i < kTelemetryPolygonVertices; ++i) {
    const Eigen::Vector2d v = nv > 0 ? support_.vertex(static_cast<std::size_t>(std::min(i, nv - 1))) : Eigen::Vector2d::Zero();
    tm.support_polygon_m[2 * i] = v.x();
    tm.support_polygon_m[2 * i + 1] = v.y();
  }
  for (std::size_t i = 0; i < support_.size(); ++i) {
    lo = lo.cwiseMin(support_.vertex(i));
    hi = hi.cwiseMax(support_.vertex(i));
  }
  put2(tm.support_min_m, lo);
  put2(tm.support_max_m, hi);
  tm.measured_cog_m = {measured_cog_.x(), measured_cog_.y(), measured_cog_.z()};
  put2(tm.measured_cog_vel_m_s, measured_cog_vel_);
  put2(tm.measured_zmp_m, measured_zmp_);
  tm.measured_zmp_valid = measured_zmp_valid_ ? 1 : 0;
  tm.foot_fz_n = {fz_[0], fz_[1]};
  for (int f = 0; f < 2; ++f) {
    tm.foot_cop_m[2 * f] = foot_planned_[static_cast<std::size_t>(f)].x() + cop_sole_[static_cast<std::size_t>(f)].x();
    tm.foot_cop_m[2 * f + 1] = foot_planned_[static_cast<std::size_t>(f)].y() + cop_sole_[static_cast<std::size_t>(f)].y();
    for (int i = 0; i < 3; ++i) {
      tm.sole_target_m[3 * f + i] = foot_planned_[static_cast<std::size_t>(f)][i];
      tm.sole_command_m[3 * f + i] = X_WS[static_cast<std::size_t>(f)].translation()[i];
    }
  }
  put2(tm.imu_roll_pitch_rad, Eigen::Vector2d(roll_pitch_[0], roll_pitch_[1]));
  for (int f = 0; f < 2; ++f) {
    Eigen::Vector3d target = foot_planned_[static_cast<std::size_t>(f)];
    if (ph.type == WalkPhase::kSingleSupport && ph.swing_foot == f) target = swing_.target_m();
    for (int i = 0; i < 3; ++i) tm.landing_target_m[3 * f + i] = target[i];
  }
  tm.waist_command_m = {waist_position_.x(), waist_position_.y(), waist_position_.z()};
  tm.com_command_m = {com_des.x(), com_des.y(), com_des.z()};
  tm.ik_com_residual_m = ik.com_residual_m;
  tm.ik_sole_residual_m = std::max(ik.leg[0].position_residual_m, ik.leg[1].position_residual_m);
  tm.ik_converged = ik.converged ? 1 : 0;
  tm.ik_limit_joint = ik.leg[0].limit_hit ? ik.leg[0].limit_joint : (ik.leg[1].limit_hit ? ik.leg[1].limit_joint : -1);
  tm.ik_failures = ik_failures_;
  for (int f = 0; f < 2; ++f) {
    for (int i = 0; i < 3; ++i) tm.admittance_m[3 * f + i] = x_c_[static_cast<std::size_t>(f)][i];
    tm.contact_state[3 * f] = detector_[static_cast<std::size_t>(f)].horizontal_contact(0) ? 1.0 : 0.0;
    tm.contact_state[3 * f + 1] = detector_[static_cast<std::size_t>(f)].horizontal_contact(1) ? 1.0 : 0.0;
    tm.contact_state[3 * f + 2] = detector_[static_cast<std::size_t>(f)].vertical_contact() ? 1.0 : 0.0;
  }
  {
    double ss = 0.0, ds = 0.0;
    for (std::size_t i = phase_index_; i < phases_.size(); ++i) {
      if (ss == 0.0 && phases_[i].type == WalkPhase::kSingleSupport) ss = phases_[i].ticks * kControlPeriod_s;
      if (ss != 0.0 && phases_[i].type == WalkPhase::kDoubleSupport) {
        ds = phases_[i].ticks * kControlPeriod_s;
        break;
      }
    }
    tm.single_support_duration_s = ss;
    tm.next_double_support_s = ds;
  }
  tm.rolling_pitch_rad = {rolling_pitch_[0], rolling_pitch_[1]};

  out_.command = q_command_;
  ++tick_;
  ++phase_tick_;
  return out_;
}

}  // namespace biped::controller
