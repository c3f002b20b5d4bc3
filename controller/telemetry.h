// Every internal signal of the walking controller worth plotting, one plain struct per tick.
// `visit_fields` lists each field with its name and unit, in a fixed order: the recorder, the
// replay comparison and the plots all walk the struct through it, so a field added here is
// logged, compared and exported without touching them.
#pragma once

#include <array>
#include <cstdint>

namespace biped::controller {

/// Maximum vertices of the logged support polygon.
constexpr int kTelemetryPolygonVertices = 8;

/// Telemetry of one control tick (world frame of the controller: x forward, z up).
struct Telemetry {
  std::uint64_t tick = 0;
  double time_s = 0.0;
  std::int32_t phase = 0;            ///< WalkPhase (walk_schedule.h)
  std::int32_t swing_foot = -1;      ///< Foot index swinging, -1 in double support
  std::int32_t step_index = 0;       ///< footprints completed
  // Pattern generator (x, y).
  std::array<double, 2> ideal_cog_m{};
  std::array<double, 2> ideal_zmp_m{};
  std::array<double, 2> ref_cog_m{};
  std::array<double, 2> ref_cog_vel_m_s{};
  std::array<double, 2> ref_zmp_unsaturated_m{};
  std::array<double, 2> ref_zmp_m{};
  std::uint8_t zmp_saturated = 0;
  std::uint8_t replanned = 0;        ///< the pattern generator was replanned this tick
  // Support polygon: vertices (x, y), counter-clockwise; unused ones repeat the last.
  std::int32_t support_vertex_count = 0;
  std::array<double, 2 * kTelemetryPolygonVertices> support_polygon_m{};
  std::array<double, 2> support_min_m{};  ///< bounding box of the polygon (x, y)
  std::array<double, 2> support_max_m{};
  // Estimation from the sensors.
  std::array<double, 3> measured_cog_m{};
  std::array<double, 2> measured_cog_vel_m_s{};
  std::array<double, 2> measured_zmp_m{};
  std::uint8_t measured_zmp_valid = 0;
  std::array<double, 2> foot_fz_n{};      ///< vertical force per foot (right, left)
  std::array<double, 4> foot_cop_m{};     ///< per foot centre of pressure, world (xR, yR, xL, yL)
  // Stabilizer.
  std::array<double, 2> desired_zmp_m{};  ///< p_d after ZMP feedback
  std::array<double, 2> force_ref_n{};    ///< vertical force reference per foot
  std::array<double, 4> cop_ref_m{};      ///< per foot COP reference, world (xR, yR, xL, yL)
  std::array<double, 4> damping_rad{};    ///< per foot roll, pitch correction (R roll, R pitch, L roll, L pitch)
  double force_difference_m = 0.0;        ///< foot height difference correction dz
  std::array<double, 2> posture_correction_rad{};  ///< waist roll, pitch
  std::array<double, 2> imu_roll_pitch_rad{};
  // Feet and waist targets.
  std::array<double, 6> sole_target_m{};  ///< planned sole positions (xR, yR, zR, xL, yL, zL)
  std::array<double, 6> sole_command_m{}; ///< sole positions sent to IK (with corrections)
  std::array<double, 6> landing_target_m{};  ///< current landing target per foot
  std::array<double, 3> waist_command_m{};
  std::array<double, 3> com_command_m{};
  // Inverse kinematics.
  double ik_com_residual_m = 0.0;
  double ik_sole_residual_m = 0.0;
  std::uint8_t ik_converged = 1;
  std::int32_t ik_limit_joint = -1;        ///< kJointNames index of a leg joint at its limit, -1
  std::uint32_t ik_failures = 0;           ///< ticks so far whose IK did not converge
  // Reactive swing control (part 2; zero while it is off).
  std::array<double, 6> admittance_m{};    ///< per foot x_c (xR, yR, zR, xL, yL, zL)
  std::array<double, 6> contact_state{};  ///< per foot x, y, z contact flags (1 in contact, 0 free)
  double single_support_duration_s = 0.0;  ///< current single support duration (after updates)
  double next_double_support_s = 0.0;      ///< next double support duration (after updates)
  std::array<double, 2> rolling_pitch_rad{};  ///< foot rolling pitch per foot (eqs. (6)-(7)), + = toe down, rad
};

/// Calls v(name, unit, field) for every field of t in declaration order.
template <class T, class V>
void visit_fields(T& t, V&& v) {
  v("tick", "", t.tick);
  v("time_s", "s", t.time_s);
  v("phase", "", t.phase);
  v("swing_foot", "", t.swing_foot);
  v("step_index", "", t.step_index);
  v("ideal_cog_m", "m", t.ideal_cog_m);
  v("ideal_zmp_m", "m", t.ideal_zmp_m);
  v("ref_cog_m", "m", t.ref_cog_m);
  v("ref_cog_vel_m_s", "m/s", t.ref_cog_vel_m_s);
  v("ref_zmp_unsaturated_m", "m", t.ref_zmp_unsaturated_m);
  v("ref_zmp_m", "m", t.ref_zmp_m);
  v("zmp_saturated", "", t.zmp_saturated);
  v("replanned", "", t.replanned);
  v("support_vertex_count", "", t.support_vertex_count);
  v("support_polygon_m", "m", t.support_polygon_m);
  v("support_min_m", "m", t.support_min_m);
  v("support_max_m", "m", t.support_max_m);
  v("measured_cog_m", "m", t.measured_cog_m);
  v("measured_cog_vel_m_s", "m/s", t.measured_cog_vel_m_s);
  v("measured_zmp_m", "m", t.measured_zmp_m);
  v("measured_zmp_valid", "", t.measured_zmp_valid);
  v("foot_fz_n", "N", t.foot_fz_n);
  v("foot_cop_m", "m", t.foot_cop_m);
  v("desired_zmp_m", "m", t.desired_zmp_m);
  v("force_ref_n", "N", t.force_ref_n);
  v("cop_ref_m", "m", t.cop_ref_m);
  v("damping_rad", "rad", t.damping_rad);
  v("force_difference_m", "m", t.force_difference_m);
  v("posture_correction_rad", "rad", t.posture_correction_rad);
  v("imu_roll_pitch_rad", "rad", t.imu_roll_pitch_rad);
  v("sole_target_m", "m", t.sole_target_m);
  v("sole_command_m", "m", t.sole_command_m);
  v("landing_target_m", "m", t.landing_target_m);
  v("waist_command_m", "m", t.waist_command_m);
  v("com_command_m", "m", t.com_command_m);
  v("ik_com_residual_m", "m", t.ik_com_residual_m);
  v("ik_sole_residual_m", "m", t.ik_sole_residual_m);
  v("ik_converged", "", t.ik_converged);
  v("ik_limit_joint", "", t.ik_limit_joint);
  v("ik_failures", "", t.ik_failures);
  v("admittance_m", "m", t.admittance_m);
  v("contact_state", "", t.contact_state);
  v("single_support_duration_s", "s", t.single_support_duration_s);
  v("next_double_support_s", "s", t.next_double_support_s);
  v("rolling_pitch_rad", "rad", t.rolling_pitch_rad);
}

/// Kinds of controller events (telemetry and summary.json `events`).
enum class EventKind : int {
  kLiftOff = 0,
  kLanding = 1,
  kHorizontalContact = 2,
  kHorizontalRelease = 3,
  kEarlyLanding = 4,
  kLateLanding = 5,
};

/// Name used in logs and summaries.
inline const char* event_kind_name(EventKind k) {
  switch (k) {
    case EventKind::kLiftOff: return "lift_off";
    case EventKind::kLanding: return "landing";
    case EventKind::kHorizontalContact: return "horizontal_contact";
    case EventKind::kHorizontalRelease: return "horizontal_release";
    case EventKind::kEarlyLanding: return "early_landing";
    case EventKind::kLateLanding: return "late_landing";
  }
  return "unknown";
}

/// One event: what happened to which foot, when, with the values that matter.
struct Event {
  double t_s = 0.0;
  std::int32_t foot = 0;            ///< Foot index
  std::int32_t kind = 0;            ///< EventKind
  std::int32_t axis = -1;           ///< 0 x, 1 y, 2 z for contacts; -1 otherwise
  double value = 0.0;               ///< displacement (m) or force (N) at detection
  std::array<double, 3> position_m{};  ///< sole position at the event (world)
  std::array<double, 3> target_m{};    ///< landing target after the event (world)
};

/// Maximum number of events one tick can emit.
constexpr int kMaxEventsPerTick = 8;

/// The events of one tick, appended as they happen (beyond kMaxEventsPerTick they are dropped).
struct EventSink {
  std::array<Event, kMaxEventsPerTick>* events = nullptr;
  int* count = nullptr;
  double t_s = 0.0;  ///< the tick's time
  template <class Vec3>
  void add(EventKind kind, int foot, int axis, double value, const Vec3& position, const Vec3& target) const {
    if (*count >= kMaxEventsPerTick) return;
    Event& e = (*events)[static_cast<std::size_t>((*count)++)];
    e.t_s = t_s;
    e.foot = foot;
    e.kind = static_cast<int>(kind);
    e.axis = axis;
    e.value = value;
    e.position_m = {position.x(), position.y(), position.z()};
    e.target_m = {target.x(), target.y(), target.z()};
  }
};

template <class T, class V>
void visit_fields_event(T& e, V&& v) {
  v("t_s", "s", e.t_s);
  v("foot", "", e.foot);
  v("kind", "", e.kind);
  v("axis", "", e.axis);
  v("value", "", e.value);
  v("position_m", "m", e.position_m);
  v("target_m", "m", e.target_m);
}

}  // namespace biped::controller
