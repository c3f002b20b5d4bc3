// Calibration of the swing-foot force sensing and of the contact-detection thresholds from walk
// logs (MCAP written by `biped walk`), read the way replay reads them: the robot model from the
// log's URDF attachment, the controller parameters from its "params" metadata, the sensors from
// /sensors and the controller's own view of each tick from /controller. The simulator's /truth
// channel is never read: the calibration sees what a real robot's logs would hold.
//
// Which ticks are used (per foot): the controller's telemetry says the foot swings (phase single
// support, swing_foot = the foot), no contact flag of the foot is set (contact_state), the
// commanded sole (sole_command_m) is above its height at lift-off by airborne_clearance_m (the
// controller's own "airborne" test, which telemetry does not log), and the tick is at least
// swing_margin_s after the lift-off and before the end of the single support.
//
// The sample of such a tick: the force sensor reading rotated into the sole frame by X_sole_ft
// (computed from the model's frames exactly as WalkingController's constructor does), the sole's
// world orientation and the acceleration of the mass below the sensor, both from the logged
// encoders q_rad and IMU attitude by the controller's own forward kinematics. The acceleration
// is the central second difference, over accel_stencil_ticks control periods of 5 ms (default 4,
// i.e. +-20 ms), of the position of that mass's centre (the sole link's COM) relative to the
// stance sole, which stands still on the ground in single support: measured motion, not the
// commanded trajectory sole_command_m (the servos lag it). On the flat walk a 1-tick stencil
// fits the mass within 0.2 % without sensor noise but 30-40 % low with sim.sensor_noise (the
// encoder noise, amplified by the difference, biases the mass low); 4 ticks: within 2 % in both.
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "calib/foot_sensor_fit.h"

namespace biped::calib {

/// Options of the log calibration.
struct LogCalibrationOptions {
  double swing_margin_s = 0.05;        ///< skipped after lift-off and before landing, s, [0, 1]
  double airborne_clearance_m = 0.005; ///< commanded sole above its lift-off height by, m, [0, 0.2]
  /// Half-width h of the acceleration's central difference (p[k+h] - 2 p[k] + p[k-h]) / (h T)^2,
  /// in control ticks T = 5 ms, [1, 20]. Encoder noise enters the acceleration as 1/h^2; noise on
  /// the acceleration biases the fitted mass low (it is errors in the regressor, and with a sole
  /// held flat the mass is told from the z bias only by the acceleration's variation).
  int accel_stencil_ticks = 4;
  /// Fit options; gravity_m_s2 is replaced by the log's controller.pattern.gravity_m_s2.
  FootFitOptions fit;
  /// Threshold rule; swing_stiffness_n_m is replaced by the log's
  /// controller.reactive.swing_stiffness_n_m (of the first log).
  ThresholdRule rule;

  /// Throws biped::InputError naming the field, the value and the allowed range.
  void validate() const;
};

/// The free-swing samples of one log.
struct LogSamples {
  std::string path;
  std::array<std::vector<FootSample>, 2> samples;  ///< indexed by Foot (0 right, 1 left)
  std::array<std::vector<double>, 2> time_s;        ///< log time of each sample, s
  std::array<int, 2> swings{};                      ///< single supports that gave samples
  double model_foot_mass_kg = 0.0;  ///< mass of the sole link in the URDF (the controller's foot_mass_kg_)
  DetectionThresholds current;      ///< controller.reactive thresholds of the log's params
  double swing_stiffness_n_m = 0.0; ///< controller.reactive.swing_stiffness_n_m of the log
  double gravity_m_s2 = 0.0;        ///< controller.pattern.gravity_m_s2 of the log
  std::size_t ticks = 0;            ///< control ticks with both /sensors and /controller
  std::vector<std::string> warnings;  ///< e.g. parameters the log lacks (the current defaults used)
};

/// Reads one log's free-swing samples. Throws biped::InputError naming the file for a missing
/// file, a file that is not MCAP, a log without the "params" metadata, the URDF attachment or
/// the /sensors and /controller channels, or a message that does not decode.
LogSamples read_swing_samples(const std::string& path, const LogCalibrationOptions& options = {});

/// The calibration of one foot over all logs.
struct FootCalibration {
  int foot = 0;                     ///< Foot index
  int swings = 0;                   ///< single supports that gave samples
  double model_mass_kg = 0.0;       ///< the URDF's sole-link mass (what the controller subtracts)
  FootSensorFit fit;
  DetectionThresholds recommended;  ///< recommend_thresholds(fit, rule)
};

/// What calibrate_from_logs found.
struct LogCalibration {
  std::vector<std::string> log_paths;
  std::array<FootCalibration, 2> feet;  ///< indexed by Foot
  /// One set for both feet (the controller has one): the larger of the two feet's per field.
  DetectionThresholds recommended;
  DetectionThresholds current;          ///< controller.reactive of the first log
  double swing_stiffness_n_m = 0.0;     ///< K_T used by the rule (first log)
  std::vector<std::string> warnings;    ///< e.g. logs whose parameters or model differ
};

/// Pools the free-swing samples of every log per foot and fits each foot (fit_foot_sensor), then
/// recommends thresholds. Throws biped::InputError naming the file for a bad log (see
/// read_swing_samples) or a log without any free-swing sample, and naming the logs when a foot
/// has fewer samples than options.fit.min_samples, or for an empty list.
LogCalibration calibrate_from_logs(const std::vector<std::string>& paths, const LogCalibrationOptions& options = {});

/// The text `biped calib` prints: per foot samples, fitted mass vs the URDF's, bias, residual
/// RMS, spread and max, Ceres' termination; the recommended thresholds next to the current ones.
std::string format_calibration(const LogCalibration& c);

/// The YAML snippet `controller: reactive: {...}` with the recommended thresholds and a header
/// comment naming the logs.
std::string thresholds_yaml(const LogCalibration& c);

}  // namespace biped::calib
