// Tuning the swing foot's admittance (eq. (17): M x'' + D_T x' + K_T x = K_f (F_ref - F)) from
// probe logs (`biped tune record`: the detection observing only, /truth every tick), issue 27
// item 3. The admittance trades detection speed and impact force (a softer foot gives way
// sooner, so x_c reaches the threshold of eq. (22) sooner and the foot pushes less) against the
// deviation it makes in free swing (the force estimate is never exactly zero in the air: the
// foot's inertia, the sensor's noise), which must stay well below the detection threshold.
//
// 1. Data (admittance_data): the swings of read_tuning_log. Free swings: the horizontal force
//    the admittance was given on every watched tick before the first true contact. Collisions:
//    the first true contacts the truth labels horizontal, along the axis of the truth force, with
//    the force, the command (trajectory + x_c) and the logged x_c from the first watched tick.
//    Re-filtering either through the log's gains reproduces the logged x_c exactly (checked).
// 2. Identification (Ceres, robust loss, standard errors from its covariance):
//    - the foot's response to its command in free swing: the encoder sole follows the command of
//      d + 1 ticks before through a first-order lag tau_f (one offset per swing and axis);
//    - the impact the admittance sees: in this simulation a foot meeting a block's face is a
//      position-servoed leg on a stiff contact, and the contact's first burst is over within one
//      or two control ticks (a spring-damper contact model is not identifiable at 200 Hz); its
//      impulse J = h sum f grows with the speed into the obstacle as J = m_i v, m_i the impact's
//      effective mass ((1 + e) times the mass that stops, e the restitution).
// 3. The model of a collision: the logged contact force of each collision re-filtered through
//    candidate gains (exact ZOH, the controller's own AdmittanceAxis), with the foot's own inertia
//    fed back as the force estimate sees it (RefilterModel); the detection is the first
//    tick |x_c| >= x_contact, interpolated between ticks. The impact's force is the input, not
//    an outcome: it is over before the admittance has moved the foot, so the gains change when
//    the collision is detected (and the free swing), not the impact's peak, which is reported.
// 4. Choice (tune_admittance): M, D_T, K_T (K_f kept: only the ratios matter) minimising the
//    collisions' mean (delay / target)^2 subject to, as penalties: the largest free-swing |x_c|
//    re-filtered at the candidate gains (the same feedback) at most a fraction of the threshold, and the admittance's
//    fast pole no faster than the foot can follow (its time constant at least tau_f + (d + 1) h:
//    the sole follows the command of the tick before), and with the foot's inertia fed back no
//    discrete pole slower than the admittance's own slowest (feedback_spectral_radius: a virtual
//    mass too small for the foot makes that loop oscillate at the tick rate, or diverge); the
//    damping ratio D_T / (2 sqrt(M K_T)) is bounded to its range. Among equally fast gains the
//    least free-swing deviation wins (a small weight on it). A grid over (M, K_T, zeta) gives the
//    start, Ceres refines it over (log M, log K_T, zeta): the fastest gains.
// 5. The controller detects on its ticks: gains that detect every collision on the same tick as
//    the fastest (or sooner) are as fast. Among those meeting the requirements, on a denser grid,
//    the tuned gains are the ones with the least free-swing deviation (the stiffest foot that is
//    as fast: the most margin to a false detection, the least the admittance moves the planned
//    swing).
//
// Not modelled: the held foot and its release after a detection, and the z axis, which the same
// gains drive while the foot descends (with controller.reactive.landing_vertical_force_gain).
//
// No file is written here and no clock is read: the command (cli/cmd_tune.cpp) writes the
// report, the figure and the YAML snippet.
#pragma once

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "calib/threshold_tuning.h"
#include "controller/foot_admittance.h"
#include "controller/walking_params.h"

namespace biped::calib {

/// One free swing: the horizontal force the admittance was given on each watched tick, N
/// (F_ref - F of eq. (17) with F_ref = 0: the contact estimate on the foot), and what it gave.
struct FreeSwing {
  std::string log;
  int foot = 0, number = 0;
  /// Per world axis (0 x, 1 y), per watched tick: the force, N; the logged (replayed) x_c, m;
  /// the swing command (trajectory + x_c), m; the encoder sole, m.
  std::array<std::vector<double>, 2> force_n, logged_x_c, command_m, sole_m;
  std::size_t ticks() const { return force_n[0].size(); }
};

/// One horizontal collision along its axis, signed so that the foot moved in the + direction;
/// the vectors run from the swing's first watched tick, or from the contact if it came before.
struct Collision {
  std::string log;
  int foot = 0, number = 0, axis = 0;
  double direction = 1.0;        ///< +1 / -1: the world axis' sign the foot moved in
  double speed_m_s = 0.0;        ///< planned swing speed into the contact at the contact tick
  int contact_index = 0;         ///< index of the first true contact tick in the vectors below
  int watch_index = 0;           ///< index of the swing's first watched tick (the admittance compliant)
  std::vector<double> force_n;   ///< the contact force pushing the foot back (sign-adjusted), N
  std::vector<double> command_m; ///< swing command along the direction, m
  std::vector<double> x_c_m;     ///< the logged x_c along the direction, m
  std::vector<bool> in_contact;  ///< /truth shows the foot touching
  /// Ticks from the contact to the logged detection, re-detected at the log's thresholds on this
  /// axis (-1: none within the vectors).
  int logged_detection_ticks = -1;
};

/// The data of a set of probe logs.
struct AdmittanceData {
  std::vector<std::string> logs;
  controller::ReactiveParams current;  ///< of the first log
  double stop_time_s = 0.0;            ///< controller.swing.stop_time_s of the first log
  double foot_mass_kg = 0.0;           ///< the mass below the ankle sensor (the controller's foot geometry)
  std::vector<FreeSwing> free;
  std::vector<Collision> collisions;
  /// Largest |re-filtered - logged| x_c over the free ticks at the log's gains, m (0: exact).
  double refilter_error_m = 0.0;
  std::vector<std::string> warnings;
};

/// Collects the free swings and the collisions. Throws biped::InputError for an empty set, logs
/// of different robots or admittance settings, or a set without free-swing ticks.
AdmittanceData admittance_data(const std::vector<TuningLog>& logs);

/// A fitted parameter with its standard error (Ceres covariance scaled by the residual variance).
struct Estimated {
  double value = 0.0, stderr_ = 0.0;
};

/// The foot's response to its command in free swing: sole(t) = lag_tau(command(t - d h)) + offset.
struct FootResponseFit {
  bool fitted = false;
  std::string problem;
  Estimated time_constant_s;
  int delay_ticks = 0;
  double residual_rms_m = 0.0;
  int samples = 0, segments = 0;
};
/// Fits it on the free swings (both axes), delays 0..max_delay_ticks, Huber loss.
FootResponseFit fit_foot_response(const std::vector<FreeSwing>& free, int max_delay_ticks = 4);

/// The impact the admittance sees: each collision's first burst of contact ticks gives an impulse
/// J = h sum f, fitted as J = m_i v over the collisions.
struct ImpactFit {
  bool fitted = false;
  std::string problem;
  Estimated impact_mass_kg;
  double residual_rms_ns = 0.0;
  int collisions = 0;
  double median_burst_ticks = 0.0;  ///< ticks in contact in the first burst
  double median_peak_force_n = 0.0, max_peak_force_n = 0.0;  ///< the first burst's largest force
  std::vector<std::array<double, 2>> points;     ///< (speed, impulse) per collision
  std::vector<std::array<double, 2>> residuals;  ///< (speed, impulse - m_i v)
};
/// Fits it (Ceres, Huber loss after a least-squares pass).
ImpactFit fit_impact(const std::vector<Collision>& collisions);

/// What re-filtering needs besides the gains. The force estimate takes out the foot's planned
/// acceleration only: a different x_c moves the foot (below the sensor, foot_mass_kg) with another
/// acceleration, which the estimate then sees as a force, d + 1 ticks later (the foot follows the
/// command of the tick before). That feedback is added to the logged force; at the logs' gains it
/// is zero. With a virtual mass M below foot_mass_kg it makes the loop unstable.
struct RefilterModel {
  double max_displacement_m = 0.04;
  double foot_mass_kg = 0.0;
  int response_delay_ticks = 0;
};
/// x_c of eq. (17) with `gains` over `input` (the admittance's force input per tick, N; the
/// logged run's x_c in `logged_x`), the controller's own AdmittanceAxis stepped from
/// `watch_index` (0 before it, as the controller holds it), with the feedback above.
std::vector<double> refilter(const std::vector<double>& input, const std::vector<double>& logged_x, int watch_index,
                             const controller::AdmittanceAxisGains& gains, const RefilterModel& model);

/// The detection of one collision with other gains: its logged force re-filtered.
struct CollisionOutcome {
  bool detected = false;
  double delay_s = 0.0;  ///< from the contact tick to |x_c| = x_contact (interpolated), s
};
/// Re-filters `col`'s logged force through `gains` from its first watched tick; detected when
/// |x_c| reaches `detect_m` at or after the contact tick, within the collision's ticks (else
/// the delay is the ticks' span).
CollisionOutcome redetect_collision(const Collision& col, const controller::AdmittanceAxisGains& gains,
                                    const RefilterModel& model, double detect_m);

/// Largest free-swing |x_c| (either axis, any swing) re-filtered through `gains`, m.
double free_swing_deviation_m(const std::vector<FreeSwing>& free, const controller::AdmittanceAxisGains& gains,
                              const RefilterModel& model);

/// The largest magnitude of the discrete poles of the admittance with that feedback (free swing,
/// no contact): above 1 the loop is unstable, near it a tick-rate oscillation decays slowly.
double feedback_spectral_radius(const controller::AdmittanceAxisGains& gains, const RefilterModel& model);

/// Damping ratio D / (2 sqrt(M K)) (infinite for K = 0).
double damping_ratio(const controller::AdmittanceAxisGains& g);
/// Time constant of the admittance's faster pole, s.
double fast_time_constant_s(const controller::AdmittanceAxisGains& g);

/// The requirements of the choice.
struct AdmittanceTuningOptions {
  double detect_within_s = 0.01;       ///< detection delay target, s, (0, 1]
  double deviation_fraction = 0.25;    ///< free-swing |x_c| at most this times x_contact, (0, 1]
  double min_damping_ratio = 0.7, max_damping_ratio = 2.0;  ///< (0, 100], min <= max
  double detect_m = 0.0;               ///< x_contact; 0: the logs' controller.reactive.horizontal_detect_m
  /// Throws biped::InputError naming the option, the value and the allowed range.
  void validate() const;
};

/// One set of gains scored by the model.
struct GainScore {
  controller::AdmittanceAxisGains gains;
  double objective = 0.0;  ///< the mean of (delay / target)^2 plus the penalties
  double median_delay_s = 0.0, p90_delay_s = 0.0, max_delay_s = 0.0;
  int missed = 0;  ///< collisions not detected within their logged ticks
  double deviation_m = 0.0, damping_ratio = 0.0, fast_time_constant_s = 0.0;
  /// The largest pole magnitude per tick with the foot's inertia fed back, and of the admittance alone.
  double feedback_radius = 0.0, alone_radius = 0.0;
  bool deviation_ok = false, damping_ok = false, follow_ok = false, delay_ok = false, stable_ok = false;
  /// Each collision's detection tick (the first tick at or after the contact tick with |x_c| >=
  /// the threshold, counted from it), -1 where it is not detected.
  std::vector<int> detection_ticks;
  /// Every requirement but the delay target met.
  bool meets_requirements() const { return deviation_ok && damping_ok && follow_ok && stable_ok; }
  /// Detects every collision `fastest` detects, on its tick or sooner.
  bool as_fast_as(const GainScore& fastest) const;
};

/// The whole result.
struct AdmittanceTuning {
  AdmittanceData data;  ///< without the per-tick vectors' copies in the report
  AdmittanceTuningOptions options;
  FootResponseFit response;
  ImpactFit impact;
  GainScore current, grid_best;
  GainScore fastest;  ///< the objective's minimum (step 4)
  GainScore tuned;    ///< as fast as `fastest` on every collision's tick, the least deviation (step 5)
  /// At the logs' gains and threshold: collisions whose re-filtered detection tick differs from
  /// the logged one, of those the logs detected.
  int model_mismatched = 0, model_checked = 0;
  std::vector<std::string> warnings;
};

/// Scores gains on the data with the fitted models.
GainScore score_gains(const AdmittanceData& data, const FootResponseFit& response,
                      const controller::AdmittanceAxisGains& gains, const AdmittanceTuningOptions& options);

/// A grid of gains: masses and stiffnesses spaced geometrically over their ranges (ends
/// included), damping ratios geometrically over the options' range; K_f = force_gain.
struct GainGrid {
  int masses = 16;
  double mass_lo_kg = 0.1, mass_hi_kg = 10.0;
  int stiffnesses = 16;
  double stiffness_lo_n_m = 100.0, stiffness_hi_n_m = 1e5;
  int damping_ratios = 6;
};
std::vector<controller::AdmittanceAxisGains> gain_grid(const GainGrid& grid, const AdmittanceTuningOptions& options,
                                                       double force_gain);

/// Identifies, checks the model and chooses the gains. Throws biped::InputError when a model
/// cannot be fitted (no collision in the logs, too few free-swing samples).
AdmittanceTuning tune_admittance(const AdmittanceData& data, const AdmittanceTuningOptions& options);

/// The Markdown report.
std::string admittance_report_markdown(const AdmittanceTuning& t, const std::string& figure_name);
/// The YAML snippet (controller: reactive: swing_mass_kg, swing_damping_ns_m, swing_stiffness_n_m).
std::string admittance_tuned_yaml(const AdmittanceTuning& t);

}  // namespace biped::calib
