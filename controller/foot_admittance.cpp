#include "controller/foot_admittance.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cassert>
#include <cmath>
#include <sstream>
#include <string>

#include "base/input_error.h"

namespace biped::controller {
namespace {

void check_range(const std::string& owner, const char* field, double value, double lo, bool lo_open, double hi,
                 bool hi_open) {
  const bool lo_ok = lo_open ? value > lo : value >= lo;
  const bool hi_ok = hi_open ? value < hi : value <= hi;
  if (lo_ok && hi_ok) return;
  std::ostringstream msg;
  msg << owner << "." << field << " = " << value << " is outside the allowed range " << (lo_open ? "(" : "[")
      << lo << ", " << hi << (hi_open ? ")" : "]");
  throw InputError(msg.str());
}

// exp(A) of a 3x3 matrix by scaling and squaring with a Taylor series (the scaled norm is at
// most 0.5, so 18 terms are far below rounding).
Eigen::Matrix3d expm3(const Eigen::Matrix3d& a) {
  const double norm = a.cwiseAbs().rowwise().sum().maxCoeff();
  int squarings = 0;
  if (norm > 0.5) squarings = static_cast<int>(std::ceil(std::log2(norm / 0.5)));
  const Eigen::Matrix3d scaled = a * std::ldexp(1.0, -squarings);
  Eigen::Matrix3d result = Eigen::Matrix3d::Identity();
  Eigen::Matrix3d term = Eigen::Matrix3d::Identity();
  for (int k = 1; k <= 18; ++k) {
    term = (term * scaled) / static_cast<double>(k);
    result += term;
  }
  for (int i = 0; i < squarings; ++i) result = (result * result).eval();
  return result;
}

const FootAdmittanceParams& validated(const FootAdmittanceParams& params) {
  params.validate();
  return params;
}

}  // namespace

void AdmittanceAxisGains::validate(const char* owner) const {
  check_range(owner, "mass_kg", mass_kg, 0.0, true, 1e4, false);
  check_range(owner, "damping_n_s_per_m", damping_n_s_per_m, 0.0, false, 1e7, false);
  check_range(owner, "stiffness_n_per_m", stiffness_n_per_m, 0.0, false, 1e8, false);
  check_range(owner, "force_gain", force_gain, 0.0, false, 100.0, false);
}

void FootAdmittanceGains::validate() const {
  static constexpr const char* kNames[3] = {"FootAdmittanceGains.axis[0] (x)", "FootAdmittanceGains.axis[1] (y)",
                                            "FootAdmittanceGains.axis[2] (z)"};
  for (int i = 0; i < 3; ++i) axis[i].validate(kNames[i]);
}

void FootAdmittanceParams::validate() const {
  check_range("FootAdmittanceParams", "dt_s", dt_s, 0.0, true, 0.1, false);
  static constexpr const char* kNames[3] = {"max_displacement_m[0]", "max_displacement_m[1]",
                                            "max_displacement_m[2]"};
  for (int i = 0; i < 3; ++i) check_range("FootAdmittanceParams", kNames[i], max_displacement_m[i], 0.0, true, 0.5, false);
}

// ---------------------------------------------------------------------------------------------

AdmittanceAxis::AdmittanceAxis(double dt_s, double max_displacement_m)
    : dt_s_(dt_s), max_displacement_m_(max_displacement_m) {
  assert(dt_s > 0.0 && max_displacement_m > 0.0);
  // Force a computation of the discrete model for the default gains.
  const AdmittanceAxisGains defaults;
  gains_.mass_kg = -1.0;
  set_gains(defaults);
}

void AdmittanceAxis::set_gains(const AdmittanceAxisGains& gains) {
  if (gains == gains_) return;
  assert(gains.mass_kg > 0.0 && gains.damping_n_s_per_m >= 0.0 && gains.stiffness_n_per_m >= 0.0);
  gains_ = gains;
  // x' = v, v' = (u - D v - K x) / M, u held constant: augmented state [x, v, u].
  Eigen::Matrix3d aug = Eigen::Matrix3d::Zero();
  aug(0, 1) = 1.0;
  aug(1, 0) = -gains.stiffness_n_per_m / gains.mass_kg;
  aug(1, 1) = -gains.damping_n_s_per_m / gains.mass_kg;
  aug(1, 2) = 1.0 / gains.mass_kg;
  const Eigen::Matrix3d e = expm3(aug * dt_s_);
  phi_ = e.topLeftCorner<2, 2>();
  gamma_ = e.topRightCorner<2, 1>();
}

double AdmittanceAxis::step(double force_error_n) {
  const double u = gains_.force_gain * force_error_n;
  const double x = phi_(0, 0) * x_m_ + phi_(0, 1) * v_m_s_ + gamma_(0) * u;
  const double v = phi_(1, 0) * x_m_ + phi_(1, 1) * v_m_s_ + gamma_(1) * u;
  x_m_ = x;
  v_m_s_ = v;
  saturated_ = false;
  if (std::abs(x_m_) > max_displacement_m_) {
    x_m_ = std::copysign(max_displacement_m_, x_m_);
    if (v_m_s_ * x_m_ > 0.0) v_m_s_ = 0.0;
    saturated_ = true;
  }
  return x_m_;
}

void AdmittanceAxis::reset(double displacement_m, double velocity_m_s) {
  x_m_ = std::clamp(displacement_m, -max_displacement_m_, max_displacement_m_);
  v_m_s_ = velocity_m_s;
  saturated_ = false;
}

// ---------------------------------------------------------------------------------------------

FootAdmittance::FootAdmittance(const FootAdmittanceParams& params, const FootAdmittanceGains& gains)
    : axes_{AdmittanceAxis(validated(params).dt_s, params.max_displacement_m[0]),
            AdmittanceAxis(params.dt_s, params.max_displacement_m[1]),
            AdmittanceAxis(params.dt_s, params.max_displacement_m[2])} {
  gains.validate();
  set_gains(gains);
}

void FootAdmittance::set_gains(const FootAdmittanceGains& gains) {
  for (int i = 0; i < 3; ++i) axes_[i].set_gains(gains.axis[i]);
}

Eigen::Vector3d FootAdmittance::step(const Eigen::Vector3d& f_ref_n, const Eigen::Vector3d& f_meas_n) {
  Eigen::Vector3d out;
  for (int i = 0; i < 3; ++i) out[i] = axes_[i].step(f_ref_n[i] - f_meas_n[i]);
  return out;
}

void FootAdmittance::reset() {
  for (auto& a : axes_) a.reset();
}

Eigen::Vector3d FootAdmittance::displacement_m() const {
  return Eigen::Vector3d(axes_[0].displacement_m(), axes_[1].displacement_m(), axes_[2].displacement_m());
}

Eigen::Vector3d FootAdmittance::velocity_m_s() const {
  return Eigen::Vector3d(axes_[0].velocity_m_s(), axes_[1].velocity_m_s(), axes_[2].velocity_m_s());
}

// ---------------------------------------------------------------------------------------------

void DampingAxisGains::validate(const char* owner) const {
  check_range(owner, "damping_nm_s_per_rad", damping_nm_s_per_rad, 0.0, true, 1e6, false);
  check_range(owner, "stiffness_nm_per_rad", stiffness_nm_per_rad, 0.0, false, 1e6, false);
  check_range(owner, "torque_gain", torque_gain, 0.0, false, 100.0, false);
}

void FootDampingParams::validate() const {
  check_range("FootDampingParams", "dt_s", dt_s, 0.0, true, 0.1, false);
  check_range("FootDampingParams", "max_angle_rad", max_angle_rad, 0.0, true, 0.8, false);
  axis[0].validate("FootDampingParams.axis[0] (roll)");
  axis[1].validate("FootDampingParams.axis[1] (pitch)");
}

FootDamping::FootDamping(const FootDampingParams& params) : params_(params) { params_.validate(); }

void FootDamping::set_gains(const std::array<DampingAxisGains, 2>& gains) {
  assert(gains[0].damping_nm_s_per_rad > 0.0 && gains[1].damping_nm_s_per_rad > 0.0);
  params_.axis = gains;
}

Eigen::Vector2d FootDamping::step(const Eigen::Vector2d& tau_ref_nm, const Eigen::Vector2d& tau_meas_nm) {
  for (int i = 0; i < 2; ++i) {
    const DampingAxisGains& g = params_.axis[i];
    // delta' = (K_m e - K_R delta) / D_R with e held: exact step
    // delta+ = delta + phi (K_m e - K_R delta) / D_R, phi = (1 - exp(-a dt)) / a, a = K_R / D_R.
    const double a = g.stiffness_nm_per_rad / g.damping_nm_s_per_rad;
    const double a_dt = a * params_.dt_s;
    const double phi = a_dt > 1e-12 ? -std::expm1(-a_dt) / a : params_.dt_s;
    const double drive = g.torque_gain * (tau_ref_nm[i] - tau_meas_nm[i]);
    const double d = delta_rad_[i] + phi * (drive - g.stiffness_nm_per_rad * delta_rad_[i]) / g.damping_nm_s_per_rad;
    delta_rad_[i] = std::clamp(d, -params_.max_angle_rad, params_.max_angle_rad);
  }
  return delta_rad_;
}

Eigen::Matrix3d FootDamping::rotation() const {
  return (Eigen::AngleAxisd(delta_rad_[1], Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(delta_rad_[0], Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

}  // namespace biped::controller
