// Calibration of the swing-foot force sensing: the mass below an ankle force sensor and the
// sensor's constant force bias, fitted with Ceres to samples of a foot in free swing, and the
// contact-detection thresholds that the remaining noise floor calls for.
//
// The model (the walking controller's, see WalkingController::react, plus a bias): with no
// contact, the sensor force expressed in the sole frame S is
//
//   reading_S = R_WS^T * m * (g - a_W) + bias_S,      g = (0, 0, -g_m_s2) in world W,
//
// for the mass m (kg) below the sensor, the sole's world orientation R_WS and the world
// acceleration a_W of that mass. Pure mathematics: no file, no clock, no global.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <string>
#include <vector>

namespace biped::calib {

/// One control tick of a foot in free swing (no contact).
struct FootSample {
  /// Ankle force-sensor force expressed in the sole frame (rotated by X_sole_ft), N.
  Eigen::Vector3d reading_sole_n = Eigen::Vector3d::Zero();
  /// Orientation of the sole frame in the world (z up), R_WS.
  Eigen::Matrix3d R_world_sole = Eigen::Matrix3d::Identity();
  /// World acceleration of the mass below the sensor, m/s^2 (for a sole that does not rotate,
  /// the sole frame's acceleration).
  Eigen::Vector3d accel_world_m_s2 = Eigen::Vector3d::Zero();
};

/// Options of fit_foot_sensor.
struct FootFitOptions {
  /// Huber loss scale on the norm of a sample's 3-axis force residual, N, (0, 1e4]: residuals
  /// below it count quadratically, above it linearly, so that a few samples with an unnoticed
  /// contact do not bias the fit.
  double huber_scale_n = 5.0;
  std::size_t min_samples = 50;      ///< fewer samples is an InputError, [4, 1e9]
  double gravity_m_s2 = 9.81;        ///< magnitude of g, pointing -z in world, (0, 100]
  double initial_mass_kg = 1.0;      ///< start of the solve, [0, 1e3]
  int max_iterations = 100;          ///< Ceres iterations at most, [1, 10000]

  /// Throws biped::InputError naming the field, the value and the allowed range.
  void validate() const;
};

/// What fit_foot_sensor found. Residuals are reading_S - model, per sole axis (x, y, z), N:
/// the contact-force estimate during free swing, i.e. the noise floor of contact detection.
struct FootSensorFit {
  double mass_kg = 0.0;                                           ///< m below the sensor
  Eigen::Vector3d bias_sole_n = Eigen::Vector3d::Zero();          ///< constant force bias, sole frame
  Eigen::Vector3d residual_rms_n = Eigen::Vector3d::Zero();       ///< RMS of every sample's residual
  Eigen::Vector3d residual_max_abs_n = Eigen::Vector3d::Zero();   ///< largest |residual|
  Eigen::Vector3d residual_median_n = Eigen::Vector3d::Zero();    ///< median residual
  /// Robust spread: 1.4826 * median(|residual - median|) (the standard deviation for Gaussian
  /// noise, insensitive to the outliers the Huber loss discounts).
  Eigen::Vector3d residual_spread_n = Eigen::Vector3d::Zero();
  std::size_t sample_count = 0;
  std::string termination;   ///< Ceres' termination type, e.g. "CONVERGENCE"
  bool converged = false;    ///< Ceres reported CONVERGENCE
  int iterations = 0;        ///< Ceres iterations done
};

/// Least squares (Ceres, Huber loss) of the model above for m and bias_S. Deterministic
/// (single thread). Throws biped::InputError when there are fewer than options.min_samples
/// samples, a sample is not finite, or the options are invalid.
FootSensorFit fit_foot_sensor(const std::vector<FootSample>& samples, const FootFitOptions& options = {});

/// The rule recommend_thresholds applies (defaults documented per field).
///
///   vertical_detect_n    = max(vertical_floor_n, k_sigma * spread_z)
///   vertical_release_n   = release_fraction * vertical_detect_n
///   horizontal_detect_m  = max(horizontal_floor_m,
///                              horizontal_margin * k_sigma * max(spread_x, spread_y) / K_T)
///   horizontal_release_m = release_fraction * horizontal_detect_m
///
/// spread_* is FootSensorFit::residual_spread_n. The horizontal admittance (eq. (17)) answers a
/// constant force F with the static displacement F / K_T, so a force k_sigma standard deviations
/// above the noise floor moves the foot by that much; the margin covers the slowly varying part
/// of the residual that the admittance integrates. The thresholds assume the controller's
/// contact estimate is as good as the fitted model (mass and bias corrected).
struct ThresholdRule {
  double k_sigma = 6.0;                ///< detection this many robust standard deviations up, (0, 100]
  /// Lowest vertical threshold, N, [0, 1e4]: the landing impact rises through tens of newtons
  /// in a tick, and a threshold of a few newtons would fire on unmodelled swing dynamics.
  double vertical_floor_n = 20.0;
  double release_fraction = 0.5;       ///< release at this fraction of detection, (0, 1)
  double swing_stiffness_n_m = 1500.0; ///< K_T, controller.reactive.swing_stiffness_n_m, (0, 1e7]
  double horizontal_margin = 2.0;      ///< on the static displacement, [1, 100]
  double horizontal_floor_m = 0.004;   ///< lowest horizontal threshold, m, [0, 1]

  /// Throws biped::InputError naming the field, the value and the allowed range.
  void validate() const;
};

/// Contact-detection thresholds, in the units of controller.reactive.
struct DetectionThresholds {
  double vertical_detect_n = 0.0;     ///< controller.reactive.vertical_detect_n
  double vertical_release_n = 0.0;    ///< controller.reactive.vertical_release_n
  double horizontal_detect_m = 0.0;   ///< controller.reactive.horizontal_detect_m
  double horizontal_release_m = 0.0;  ///< controller.reactive.horizontal_release_m
};

/// Thresholds from a fit's residual spread by `rule` (see ThresholdRule).
DetectionThresholds recommend_thresholds(const FootSensorFit& fit, const ThresholdRule& rule = {});

/// Robust spread of values: 1.4826 * median(|v - median(v)|); 0 for no values.
double robust_spread(std::vector<double> values);

}  // namespace biped::calib
