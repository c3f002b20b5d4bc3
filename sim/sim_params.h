// Parameters of the ODE simulation: plain structs with documented defaults (the defaults are
// repeated, with the same values, in data/params/sim.yaml, which is what the commands load).
#pragma once

#include <array>
#include <string>

namespace biped::sim {

/// Ground contact. Softness comes from a spring/damper pair per contact point, mapped to ODE's
/// ERP = h kp / (h kp + kd) and CFM = 1 / (h kp + kd) for the physics step h.
struct ContactParams {
  double friction_mu = 1.0;                ///< Coulomb friction (pyramid approximation, dContactApprox1)
  double stiffness_n_m = 1.0e6;            ///< contact spring per contact point
  double damping_ns_m = 2.0e3;             ///< contact damper per contact point
  double surface_layer_m = 0.0005;         ///< penetration allowed before correction
  double max_correcting_vel_m_s = 0.1;     ///< cap on the penetration-correcting velocity
  int max_contacts_per_pair = 8;           ///< contact points kept per geom pair

  void validate() const;
};

/// Position servos like HRP-2's: each physics step the joint motor is asked for the velocity
/// gain (q_des - q) + dq_des, with q_des interpolated linearly over the control period, and can
/// apply at most the URDF effort limit. An implicit (velocity-level) servo: stable with light
/// links at a 1 ms step.
struct ServoParams {
  double position_gain_1_s = 200.0;        ///< velocity command per rad of error
  double effort_scale = 1.0;               ///< multiplies the URDF effort limits
  /// With world_step, a servo's motor row is normally left unbounded while its torque stays
  /// within the effort limit and bounded only when it would exceed it (the same solution, much
  /// faster). True solves every motor row bounded every step: the reference formulation, for
  /// cross-checks. quick_step always solves them bounded.
  bool always_bounded = false;

  void validate() const;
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
};

/// Everything the simulator needs besides the model and the terrain.
struct SimParams {
  double physics_step_s = 0.001;           ///< ODE step; the control period must be a multiple
  std::string stepper = "world_step";      ///< world_step (dWorldStep, Dantzig LCP) | quick_step
  int quick_step_iterations = 50;          ///< iterations when stepper = quick_step
  double gravity_m_s2 = 9.81;              ///< magnitude, pointing -z
  double spawn_clearance_m = 0.0;          ///< gap between the lowest sole and the terrain at spawn
  bool sensor_noise = false;               ///< add Gaussian noise to every sensor
  ContactParams contact;
  ServoParams servo;
  NoiseParams noise;

  void validate() const;
};

}  // namespace biped::sim
