// Parameters of the ODE simulation: plain structs with inline defaults, each field declared once
// in its struct's visit (key, range, one-line doc; base/param_schema.h). data/params/sim.yaml
// (`biped params --yaml sim`), the binding (app/), validate() and `biped params` come from those
// declarations.
#pragma once

#include <array>
#include <string>

#include "base/param_schema.h"

namespace biped::sim {

/// Ground contact. Softness comes from a spring/damper pair per contact point, mapped to ODE's
/// ERP = h kp / (h kp + kd) and CFM = 1 / (h kp + kd) for the physics step h.
struct ContactParams {
  double friction_mu = 1.0;
  double stiffness_n_m = 1.0e6;
  double damping_ns_m = 2.0e3;
  double surface_layer_m = 0.0005;
  double max_correcting_vel_m_s = 0.1;
  int max_contacts_per_pair = 8;
  std::string friction_bound = "ode";

  void validate() const;

  /// The parameter-file keys (sim.contact.*), each declared once.
  template <class V>
  void visit(V& v) { visit_fields(*this, v); }
  template <class V>
  void visit(V& v) const { visit_fields(*this, v); }
  template <class P, class V>
  static void visit_fields(P& p, V& v) {
    v("friction_mu", p.friction_mu, {0.0, 10.0}, "Coulomb friction (pyramid approximation, dContactApprox1)");
    v("stiffness_n_m", p.stiffness_n_m, {1.0, 1e9}, "contact spring per contact point (ERP and CFM from it and the damper)");
    v("damping_ns_m", p.damping_ns_m, {0.0, 1e7}, "contact damper per contact point");
    v("surface_layer_m", p.surface_layer_m, {0.0, 0.01}, "penetration allowed before correction");
    v("max_correcting_vel_m_s", p.max_correcting_vel_m_s, {1e-6, 100.0}, "cap on the penetration-correcting velocity");
    v("max_contacts_per_pair", p.max_contacts_per_pair, {1, 64}, "contact points kept per geom pair");
    v("friction_bound", p.friction_bound, params::OneOf{{"ode", "pyramid"}},
      "ode: each friction row bounded by mu times its normal force solved without friction, as dWorldStep does "
      "(friction can end outside mu times the final normal force); pyramid: by the final normal force (needs "
      "sim.stepper = tree_step)");
  }
};

/// Position servos like HRP-2's: each physics step the joint motor is asked for the velocity
/// gain (q_des - q) + dq_des, with q_des interpolated linearly over the control period, and can
/// apply at most the URDF effort limit. An implicit (velocity-level) servo: stable with light
/// links at a 1 ms step.
struct ServoParams {
  double position_gain_1_s = 200.0;
  double effort_scale = 1.0;
  /// With world_step, a servo's motor row is normally left unbounded while its torque stays
  /// within the effort limit and bounded only when it would exceed it (the same solution, much
  /// faster). True solves every motor row bounded every step: the reference formulation, for
  /// cross-checks. quick_step always solves them bounded. Not a parameter-file key.
  bool always_bounded = false;

  void validate() const;

  /// The parameter-file keys (sim.servo.*), each declared once.
  template <class V>
  void visit(V& v) { visit_fields(*this, v); }
  template <class V>
  void visit(V& v) const { visit_fields(*this, v); }
  template <class P, class V>
  static void visit_fields(P& p, V& v) {
    v("position_gain_1_s", p.position_gain_1_s, {1e-3, 2000.0}, "joint velocity command per rad of position error");
    v("effort_scale", p.effort_scale, {1e-3, 10.0}, "multiplies the URDF effort limits");
  }
};

/// Gaussian sensor noise (used when SimParams::sensor_noise is true), standard deviations.
struct NoiseParams {
  double encoder_rad = 1.0e-5;
  double encoder_velocity_rad_s = 1.0e-3;
  double force_n = 2.0;
  double torque_nm = 0.2;
  double gyro_rad_s = 2.0e-3;
  double accel_m_s2 = 2.0e-2;

  void validate() const;

  /// The parameter-file keys (sim.noise.*), each declared once.
  template <class V>
  void visit(V& v) { visit_fields(*this, v); }
  template <class V>
  void visit(V& v) const { visit_fields(*this, v); }
  template <class P, class V>
  static void visit_fields(P& p, V& v) {
    v("encoder_rad", p.encoder_rad, {0.0, 1.0}, "joint encoders: standard deviation");
    v("encoder_velocity_rad_s", p.encoder_velocity_rad_s, {0.0, 10.0}, "joint velocities: standard deviation");
    v("force_n", p.force_n, {0.0, 1000.0}, "ankle force sensors: standard deviation per axis");
    v("torque_nm", p.torque_nm, {0.0, 100.0}, "ankle torque sensors: standard deviation per axis");
    v("gyro_rad_s", p.gyro_rad_s, {0.0, 10.0}, "IMU gyro: standard deviation per axis");
    v("accel_m_s2", p.accel_m_s2, {0.0, 100.0}, "IMU accelerometer: standard deviation per axis");
  }
};

/// HRP-2's foot: a shock absorber of rubber bushes (and a rubber sole) between the ankle force
/// sensor and the sole plate. When enabled, each foot's sole plate (its collision box and part
/// of the foot link's mass) is its own body, joined to the rest of the foot by a passive element
/// that gives way vertically and in roll and pitch (a spring and a damper on each, solved
/// implicitly; sideways and in yaw it is rigid), and the ankle force sensor reads the wrench
/// through that element, as on the robot. The defaults are the per-foot flexibility that the
/// published HRP-2 state estimators model (stack-of-tasks/state-observation, tools/hrp2.hpp:
/// 4e4 N/m, 400 N m/rad, 600 N s/m, 10 N m s/rad; an earlier identified set there: 5.32e4,
/// 510, 200, 20): estimates of the whole compliance below the ankle, not measurements of the
/// bushes alone (data/hrp2/README.md).
struct FootComplianceParams {
  bool enabled = false;
  double sole_plate_mass_kg = 0.4;
  double vertical_stiffness_n_m = 4.0e4;
  double vertical_damping_ns_m = 600.0;
  double rotational_stiffness_nm_rad = 400.0;
  double rotational_damping_nms_rad = 10.0;

  void validate() const;

  /// The parameter-file keys (sim.foot_compliance.*), each declared once.
  template <class V>
  void visit(V& v) { visit_fields(*this, v); }
  template <class V>
  void visit(V& v) const { visit_fields(*this, v); }
  template <class P, class V>
  static void visit_fields(P& p, V& v) {
    v("enabled", p.enabled, "a compliant element between the ankle sensor and the sole plate (false: a rigid foot)");
    v("sole_plate_mass_kg", p.sole_plate_mass_kg, {0.01, 1.0}, "mass of the sole plate below the element (taken from the foot link's mass)");
    v("vertical_stiffness_n_m", p.vertical_stiffness_n_m, {1e3, 1e8}, "the element's vertical spring, per foot");
    v("vertical_damping_ns_m", p.vertical_damping_ns_m, {0.0, 1e6}, "its vertical damper");
    v("rotational_stiffness_nm_rad", p.rotational_stiffness_nm_rad, {10.0, 1e7}, "its roll and pitch spring");
    v("rotational_damping_nms_rad", p.rotational_damping_nms_rad, {0.0, 1e5}, "its roll and pitch damper");
  }
};

/// Everything the simulator needs besides the model and the terrain.
struct SimParams {
  /// The parameter files' section of these parameters ("sim.physics_step_s", ...).
  static constexpr const char* kKeyPrefix = "sim";

  double physics_step_s = 0.001;
  std::string stepper = "tree_step";
  int quick_step_iterations = 50;
  double gravity_m_s2 = 9.81;
  double spawn_clearance_m = 0.0;
  bool sensor_noise = true;
  ContactParams contact;
  ServoParams servo;
  NoiseParams noise;
  FootComplianceParams foot_compliance;

  /// Every declared field against its declaration, then the physics step against the control
  /// period; throws biped::InputError naming the dotted key.
  void validate() const;

  /// The parameter-file keys (sim.*), each declared once.
  template <class V>
  void visit(V& v) { visit_fields(*this, v); }
  template <class V>
  void visit(V& v) const { visit_fields(*this, v); }
  template <class P, class V>
  static void visit_fields(P& p, V& v) {
    v("physics_step_s", p.physics_step_s, {1e-4, 0.005}, "ODE step; the control period 0.005 s must be a whole multiple of it");
    v("stepper", p.stepper, params::OneOf{{"world_step", "tree_step", "quick_step"}},
      "tree_step (dWorldStep's equations and LCP solution, solved along the robot's tree; with the compliant foot "
      "world_step is used), world_step (dWorldStep, dense Dantzig LCP) or quick_step (iterative)");
    v("quick_step_iterations", p.quick_step_iterations, {1, 1000}, "iterations when the stepper is quick_step");
    v("gravity_m_s2", p.gravity_m_s2, {0.0, 100.0}, "magnitude of gravity, pointing -z");
    v("spawn_clearance_m", p.spawn_clearance_m, {0.0, 0.1}, "gap between the lowest sole and the terrain at spawn");
    v("sensor_noise", p.sensor_noise, "Gaussian noise on every sensor, seeded by the scenario seed (false: noise-free sensors, for tests)");
    v.group("contact", p.contact, "ground contact");
    v.group("servo", p.servo, "joint position servos");
    v.group("noise", p.noise, "sensor noise, standard deviations when sensor_noise is true");
    v.group("foot_compliance", p.foot_compliance, "HRP-2's shock absorber between the ankle sensor and the sole");
  }
};

}  // namespace biped::sim
