// Foot force control of the paper's Section IV-A: the translational admittance of eq. (17),
// M x'' + D x' + K x = K_f (F_ref - F_meas) per foot and world axis, and the foot damping
// controller of eq. (18), D_R delta' + K_R delta = K_m (tau_ref - tau_meas), for roll and pitch.
//
// Discretisation: both are integrated at the control rate with the EXACT zero-order-hold
// discretisation (the input is held constant over a tick): for eq. (17) the discrete model
// [x v]_{k+1} = Phi [x v]_k + Gamma u_k comes from the exponential of the augmented matrix
// [[A, B], [0, 0]] dt (scaling and squaring with a Taylor series, computed only when the gains
// change); for eq. (18) from expm1. For a constant input the result equals the continuous
// solution at the tick instants to rounding (about 1e-12 relative).
//
// Sign convention: F and tau are the force and torque the FOOT APPLIES TO THE ENVIRONMENT, in
// world axes (i.e. minus the ankle sensor's reading of SensorFrame, which is the ground's
// wrench on the foot). With that convention a positive K_f is compliant: pushing harder than
// the reference moves the foot back (x_c has the sign of F_ref - F_meas).
//
// Which gains are on in which phase is the caller's choice (the paper's first key component);
// typical use: swing foot horizontal K_f > 0 with a soft spring so that a collision is
// absorbed and shows up in x_c (eq. (22)), swing vertical K_f = 0 (the paper blocks the
// external force in single support), stance foot stiff or K_f = 0 horizontally, vertical
// compliance around landing. Set a phase's gains with set_gains(); the state is kept.
//
// Pure mathematics: no clock, no file, no global, no heap allocation.
#pragma once

#include <Eigen/Core>
#include <array>
#include "robot/sensor_frame.h"

namespace biped::controller {

/// Gains of eq. (17) for one axis.
struct AdmittanceAxisGains {
  // Defaults: poles -11 and -89 rad/s (zeta 1.6), 1 mm per 1.5 N at rest.
  double mass_kg = 1.5;                ///< M, > 0
  double damping_n_s_per_m = 150.0;    ///< D_T, >= 0
  double stiffness_n_per_m = 1500.0;   ///< K_T, >= 0
  double force_gain = 1.0;             ///< K_f (dimensionless), >= 0; 0 blocks the force
  /// Throws biped::InputError naming owner.field, the value and the allowed range.
  void validate(const char* owner = "AdmittanceAxisGains") const;
  /// Exact equality of all four gains.
  bool operator==(const AdmittanceAxisGains& o) const {
    return mass_kg == o.mass_kg && damping_n_s_per_m == o.damping_n_s_per_m &&
           stiffness_n_per_m == o.stiffness_n_per_m && force_gain == o.force_gain;
  }
  bool operator!=(const AdmittanceAxisGains& o) const { return !(*this == o); }
};

/// Gains of eq. (17) for the three world axes x, y, z of one foot, for one walking phase.
struct FootAdmittanceGains {
  std::array<AdmittanceAxisGains, 3> axis{};
  /// Throws biped::InputError naming the axis and field.
  void validate() const;
};

/// Fixed settings of one foot's admittance.
struct FootAdmittanceParams {
  double dt_s = kControlPeriod_s;  ///< control period
  /// |x_c| is clamped to this per world axis (m); the velocity pushing further is zeroed.
  std::array<double, 3> max_displacement_m{0.04, 0.04, 0.04};
  /// Throws biped::InputError naming the field, its value and the allowed range.
  void validate() const;
};

/// Eq. (17) on one axis, exact ZOH at dt. Default-constructed gains are the struct defaults.
class AdmittanceAxis {
 public:
  /// Preconditions (asserted): dt_s > 0, max_displacement_m > 0.
  explicit AdmittanceAxis(double dt_s = kControlPeriod_s, double max_displacement_m = 0.04);

  /// Sets the gains (validated by the caller; asserted); recomputes the discrete model only
  /// if they differ from the current ones. Displacement and velocity are kept.
  void set_gains(const AdmittanceAxisGains& gains);

  /// One tick with force_error_n = F_ref - F_meas (N) held over the tick. Returns x_c (m).
  double step(double force_error_n);

  /// Sets the state (m, m/s), clamped to the limit.
  void reset(double displacement_m = 0.0, double velocity_m_s = 0.0);

  /// Current displacement x_c (m).
  double displacement_m() const { return x_m_; }
  /// Current velocity x_c' (m/s).
  double velocity_m_s() const { return v_m_s_; }
  /// True when the last step hit the displacement limit.
  bool saturated() const { return saturated_; }
  /// Gains in use.
  const AdmittanceAxisGains& gains() const { return gains_; }
  /// Discrete state matrix Phi = exp(A dt).
  const Eigen::Matrix2d& phi() const { return phi_; }
  /// Discrete input vector Gamma = int_0^dt exp(A s) ds B (per unit of K_f * force error).
  const Eigen::Vector2d& gamma() const { return gamma_; }

 private:
  double dt_s_;
  double max_displacement_m_;
  AdmittanceAxisGains gains_;
  Eigen::Matrix2d phi_ = Eigen::Matrix2d::Identity();
  Eigen::Vector2d gamma_ = Eigen::Vector2d::Zero();
  double x_m_ = 0.0;
  double v_m_s_ = 0.0;
  bool saturated_ = false;
};

/// Eq. (17) for the three world axes of one foot.
class FootAdmittance {
 public:
  /// Throws biped::InputError when params or gains are invalid.
  explicit FootAdmittance(const FootAdmittanceParams& params = FootAdmittanceParams(),
                          const FootAdmittanceGains& gains = FootAdmittanceGains());

  /// Switches to a phase's gains (validate them once at load time; asserted here).
  void set_gains(const FootAdmittanceGains& gains);

  /// One tick: f_ref_n and f_meas_n are world-frame forces the foot applies to the environment
  /// (N). Returns the displacement x_c (world, m).
  Eigen::Vector3d step(const Eigen::Vector3d& f_ref_n, const Eigen::Vector3d& f_meas_n);

  /// Zeroes the state.
  void reset();

  /// Current displacement x_c (world, m).
  Eigen::Vector3d displacement_m() const;
  /// Current velocity (world, m/s).
  Eigen::Vector3d velocity_m_s() const;
  /// One axis (0 x, 1 y, 2 z).
  const AdmittanceAxis& axis(int i) const { return axes_[i]; }

 private:
  std::array<AdmittanceAxis, 3> axes_;
};

/// Gains of eq. (18) for one rotation axis.
struct DampingAxisGains {
  double damping_nm_s_per_rad = 100.0;      ///< D_R, > 0
  double stiffness_nm_per_rad = 100.0 / 1.5;  ///< K_R, >= 0 (time constant D_R / K_R = 1.5 s)
  double torque_gain = 1.0;                 ///< K_m (dimensionless), >= 0
  /// Throws biped::InputError naming owner.field, the value and the allowed range.
  void validate(const char* owner = "DampingAxisGains") const;
};

/// Settings of the foot damping controller (roll and pitch of one foot).
struct FootDampingParams {
  double dt_s = kControlPeriod_s;              ///< control period
  double max_angle_rad = 0.1745;    ///< |delta| clamp (10 deg)
  std::array<DampingAxisGains, 2> axis{};  ///< 0 roll (about x), 1 pitch (about y)
  /// Throws biped::InputError naming the field, its value and the allowed range.
  void validate() const;
};

/// Eq. (18) for roll and pitch of one foot, exact ZOH. Torques in N m, angles in rad.
class FootDamping {
 public:
  /// Throws biped::InputError when params are invalid.
  explicit FootDamping(const FootDampingParams& params = FootDampingParams());

  /// Changes the gains (validated by the caller; asserted). The angles are kept.
  void set_gains(const std::array<DampingAxisGains, 2>& gains);

  /// One tick with the reference and measured ankle torques (x, y), the torques the foot
  /// applies to the environment in world axes. Returns (delta_roll, delta_pitch) (rad).
  Eigen::Vector2d step(const Eigen::Vector2d& tau_ref_nm, const Eigen::Vector2d& tau_meas_nm);

  /// Zeroes the angles.
  void reset() { delta_rad_.setZero(); }

  /// Current (delta_roll, delta_pitch) (rad).
  const Eigen::Vector2d& angles_rad() const { return delta_rad_; }

  /// wR_c of eq. (19): RPY(delta_roll, delta_pitch, 0) = Ry(pitch) Rx(roll).
  Eigen::Matrix3d rotation() const;

 private:
  FootDampingParams params_;
  Eigen::Vector2d delta_rad_ = Eigen::Vector2d::Zero();
};

}  // namespace biped::controller
