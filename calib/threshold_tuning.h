// Tuning the contact-detection thresholds of eqs. (22)-(23) from probe logs (`biped tune record`:
// the detection observing only, /truth every tick), issue 27 item 2.
//
// 1. Reading (read_tuning_log): each log is replayed through a controller rebuilt from the log
//    alone (as `biped replay` does) and, tick by tick, what each foot's detector was given is read
//    back (ReactiveSwing::detector_input: x_c and the contact F_z exactly as the detector saw
//    them, with the planned swing motion the contact estimate used). The swings are the single
//    supports of the logged walk phase; the true first contact of each comes from /truth (the
//    simulator's contact force on that foot) and is labelled a horizontal collision or an early,
//    on-time or late landing against the plan's landing time.
// 2. Fits (Ceres, robust losses): per signal, the free-swing noise (mean and spread against the
//    planned swing acceleration and velocity, and the tick-to-tick correlation) and the rise after
//    a true contact (jump and rate per unit impact speed).
// 3. Choice: the smallest threshold whose predicted false detections per 1000 swings stay within
//    the bound (the predicted delay grows with the threshold, the false rate falls, so that is the
//    delay-optimal feasible one); the release from the free-swing spread.
// 4. Check: the controller's own ContactDetector run over every swing's logged signals, first
//    crossing per swing, at the log's thresholds (it must reproduce the logged detector tick for
//    tick) and at the tuned ones.
//
// No file is written here and no clock is read: the command (cli/cmd_tune.cpp) writes the report,
// the YAML snippet and the figures (plot/tuning_figures.h).
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "controller/contact_detector.h"

namespace biped::calib {

/// What the truth says the first contact of a swing was.
enum class ContactKind {
  kNone,           ///< no contact from the foot's free swing to the end of the label window
  kCollision,      ///< horizontal force at least as large as the vertical one (a block's face, an edge)
  kEarlyLanding,   ///< a landing before the plan's landing time (by more than the tolerance)
  kOnTimeLanding,  ///< a landing within the tolerance of the plan's landing time
  kLateLanding,    ///< a landing after it (observe-only logs: after the detector stopped watching)
  kNeverFree,      ///< the truth never shows the foot off the ground (or the detector never watched it)
};
/// "none", "collision", "early", "on_time", "late", "never_free".
const char* contact_kind_name(ContactKind kind);

/// One control tick of a swing: what the detector was given and what the truth says.
struct SwingTick {
  std::uint64_t tick = 0;   ///< control tick of the walk
  double time_s = 0.0;      ///< log time, s
  bool airborne = false;    ///< the detector was stepped (the foot compliant, kSwing)
  bool descending = false;  ///< eq. (23) is watched (descent or constant-speed phase)
  Eigen::Vector2d horizontal_m = Eigen::Vector2d::Zero();  ///< x_c (world x, y) given to the detector, m
  double vertical_n = 0.0;    ///< F_z given to the detector (0 while not descending), N
  double contact_fz_n = 0.0;  ///< the contact-force estimate's z (also before airborne), N
  bool clear_of_ground = false;  ///< the lift-off clearance is passed (see DetectorInput)
  Eigen::Vector3d swing_velocity_m_s = Eigen::Vector3d::Zero();      ///< planned swing velocity, world
  Eigen::Vector3d swing_acceleration_m_s2 = Eigen::Vector3d::Zero(); ///< planned swing acceleration, world
  std::array<bool, 3> logged_state{};  ///< the log's contact_state flags of the foot (x, y, z)
  /// A tick after the single support's planned end, up to controller.reactive.max_extension_s:
  /// where an acting controller extends the single support (eq. (15)) and keeps watching F_z,
  /// but an observe-only probe has ended it. Re-detection steps F_z there (the logged contact
  /// estimate with no swing acceleration, as in the constant-speed descent); the probe's foot is
  /// held at its planned height meanwhile, so this part of the signal is an approximation.
  bool extension = false;
  int truth = -1;  ///< -1: no /truth sample at this tick; 0: the foot free; 1: in contact
};

/// The true first contact of a swing.
struct TruthContact {
  ContactKind kind = ContactKind::kNone;
  double time_s = 0.0;          ///< first /truth sample with contact, s
  double last_free_s = 0.0;     ///< the /truth sample before it (free), s
  int tick_index = -1;          ///< index in Swing::ticks of time_s (-1: after the swing's ticks)
  int last_free_index = -1;     ///< index in Swing::ticks of last_free_s (-1: before them)
  double impact_speed_m_s = 0.0;  ///< truth sole speed into the contact (horizontal for a collision, down for a landing)
  Eigen::Vector3d force_n = Eigen::Vector3d::Zero();  ///< truth contact force at time_s, world
};

/// One single support of one foot.
struct Swing {
  std::string log;        ///< path of the log
  int foot = 0;           ///< Foot index (0 right, 1 left)
  int number = 0;         ///< swings of the log before this one
  double lift_off_s = 0.0;
  double planned_landing_s = 0.0;  ///< lift-off + the single support's planned duration, s
  std::vector<SwingTick> ticks;    ///< every tick of the single support, then its extension ticks
  int first_airborne = -1;  ///< index of the first airborne tick (-1: never)
  /// First tick index the truth shows the foot off the ground (-1: none, or never airborne); it
  /// may come before first_airborne: the foot can hit something before the controller watches it.
  int free_from = -1;
  TruthContact contact;
  /// Logged detector events of the swing (kHorizontalContact / kHorizontalRelease): (tick index, axis, kind).
  std::vector<std::array<int, 3>> logged_events;
};

/// Options of the labelling.
struct LabelOptions {
  /// A landing within this of the plan's landing time is on time, s, [0, 1]; never less than the
  /// truth period (the contact time is known only to it).
  double on_time_tolerance_s = 0.0075;
  /// A contact up to this long after the plan's landing still labels the swing (late), s, [0, 5].
  double late_window_s = 0.3;
  /// A first contact whose horizontal truth force is at least this times its vertical one is a
  /// collision, (0, 100].
  double collision_force_ratio = 1.0;
  /// Throws biped::InputError naming the field, the value and the allowed range.
  void validate() const;
};

/// The swings of one log.
struct TuningLog {
  std::string path;
  std::string robot;       ///< the URDF's robot name, total mass and sole-link mass
  controller::ContactDetectorParams current;  ///< the log's controller.reactive detector settings
  bool observe_only = false;       ///< controller.reactive.observe_only of the log
  double truth_period_s = 0.0;     ///< spacing of /truth samples, s
  std::size_t ticks = 0;           ///< /sensors frames replayed
  /// Ticks on which the replayed x_c differs from the logged admittance_m (0: the replay is the
  /// walk's; another build may differ).
  std::size_t replay_mismatch_ticks = 0;
  std::vector<Swing> swings;
  std::vector<std::string> warnings;
};

/// Replays one log and labels its swings. Throws biped::InputError naming the file for a missing
/// or non-MCAP file, a log without the metadata, attachment or channels replay needs, a log
/// without /truth messages, or a message that does not decode.
TuningLog read_tuning_log(const std::string& path, const LabelOptions& options = {});

// ---- re-detection ------------------------------------------------------------------------

/// First crossings of one swing by the controller's ContactDetector.
struct Redetection {
  int horizontal_index = -1;  ///< tick index of the first horizontal detection (-1: none)
  int horizontal_axis = -1;   ///< its axis (0 x, 1 y)
  int vertical_index = -1;    ///< tick index of the first vertical detection (-1: none)
  /// The tick the detector starts watching with these params' vertical_release_n (the kLiftOff ->
  /// kSwing test) differs from the log's: the logged signals after it are not what the
  /// controller would have seen, so this swing's re-detection is approximate.
  bool watch_start_moved = false;
};

/// Runs a fresh ContactDetector(params) over the swing's airborne ticks, as the controller does
/// (reset at lift-off, stepped on each airborne tick with x_c and F_z), then, until a vertical
/// detection, over the extension ticks (no x_c, the F_z there).
Redetection redetect(const Swing& swing, const controller::ContactDetectorParams& params);

/// Where re-detection at a log's own thresholds differs from its logged detector.
struct RedetectionCheck {
  std::size_t swings = 0, ticks = 0;   ///< compared
  std::size_t mismatched_ticks = 0;    ///< ticks whose state (x, y or z flag) differs
  std::size_t mismatched_events = 0;   ///< logged horizontal events not reproduced (or extra)
  std::string first_mismatch;          ///< where, empty when none
};

/// Steps ContactDetector(log.current) over every swing and compares its state after each tick
/// with the logged contact_state flags, and its horizontal changes with the logged events.
RedetectionCheck check_redetection(const TuningLog& log);

// ---- scoring -----------------------------------------------------------------------------

/// Which of the two tests.
enum class Signal { kHorizontal = 0, kVertical = 1 };

/// A swing scored for one signal.
struct SwingScore {
  bool has_free = false;   ///< the foot was free while watched (false detections can be counted)
  bool target = false;     ///< a true contact this signal should detect in the watch window
  bool false_detection = false;  ///< a first crossing before the true first contact
  bool detected = false;   ///< target and detected after the last free truth sample
  double delay_s = 0.0;    ///< detection time minus the truth contact time (detected), s
};

/// Scores `r` for `signal`: horizontal targets are collisions inside the single support, vertical
/// ones landings inside the single support or its extension ticks.
SwingScore score(const Swing& swing, const Redetection& r, Signal signal);

/// Scores of a set of swings at one set of thresholds.
struct ScoreSummary {
  std::size_t swings = 0;          ///< with a free part
  std::size_t false_detections = 0;
  double false_per_1000 = 0.0;
  std::size_t targets = 0, detected = 0, missed = 0;
  double delay_median_ms = 0.0, delay_p90_ms = 0.0, delay_max_ms = 0.0;  ///< NaN when none detected
  std::size_t watch_start_moved = 0;  ///< swings whose re-detection is approximate (see Redetection)
};

/// Re-detects every swing at `params` and summarises `signal`.
ScoreSummary summarise(const std::vector<const Swing*>& swings, const controller::ContactDetectorParams& params,
                       Signal signal);

// ---- fits --------------------------------------------------------------------------------

/// One free-swing sample of a signal with the planned swing motion along its axis.
struct NoiseSample {
  double value = 0.0;          ///< signed signal (x_c axis in m, F_z in N)
  double accel_m_s2 = 0.0;     ///< planned swing acceleration along the axis
  double velocity_m_s = 0.0;   ///< planned swing velocity along the axis
  int run = 0;                 ///< consecutive samples of one swing share a run id
};

/// The free-swing model of a signal: value = mean + sigma * e, e standard normal with lag-1
/// correlation rho between consecutive samples of a run, where
///   mean  = mean_offset + mean_per_accel * a + mean_per_velocity * v,
///   sigma = sigma_floor + sigma_per_accel * |a|.
struct NoiseFit {
  double mean_offset = 0.0, mean_per_accel = 0.0, mean_per_velocity = 0.0;  ///< signal unit, per m/s^2, per m/s
  double sigma_floor = 0.0, sigma_per_accel = 0.0;  ///< signal unit, per m/s^2
  double lag1_correlation = 0.0;  ///< of the standardised residuals, [0, 1)
  std::size_t samples = 0, runs = 0;
  double residual_rms = 0.0;      ///< of the mean fit, signal unit
  bool converged = false;
  std::vector<double> standardised;  ///< (value - mean) / sigma per sample, in sample order
  double mean(double a, double v) const { return mean_offset + mean_per_accel * a + mean_per_velocity * v; }
  double sigma(double a) const;
};

/// Options of the robust fits.
struct FitOptions {
  /// Huber loss scale of the mean fit, in robust spreads of the residuals, (0, 100]
  double huber_scale = 1.5;
  /// Cauchy loss scale of the spread and rise fits, in the residuals' expected spread, (0, 100]
  double cauchy_scale = 3.0;
  std::size_t min_samples = 30;  ///< fewer is an InputError, [4, 1e9]
  int max_iterations = 100;   ///< Ceres iterations, [1, 10000]
  void validate() const;
};

/// Fits NoiseFit with Ceres: the mean by Huber-robust least squares, then the spread from the
/// absolute residuals (E|r| = sqrt(2/pi) sigma) with a Cauchy loss, then rho (pairs of
/// consecutive samples of a run within 5 sigma). Deterministic.
/// Throws biped::InputError when there are fewer than min_samples samples or one is not finite;
/// `what` names the signal in the message.
NoiseFit fit_noise(const std::vector<NoiseSample>& samples, const std::string& what, const FitOptions& options = {});

/// The signal of one true contact over the ticks after it.
struct RiseSample {
  /// time since the rise's start, s (>= 0): the truth contact sample, or the first tick after it
  /// that the test watches
  double tau_s = 0.0;
  double rise = 0.0;           ///< signal minus its level on the tick before the start (signal unit)
  double impact_speed_m_s = 0.0;
  int contact = 0;             ///< contact id
};

/// rise = v * (jump_per_speed + rate_per_speed * tau) for impact speed v and time tau after it.
struct RiseFit {
  double jump_per_speed = 0.0;  ///< signal unit per m/s
  double rate_per_speed = 0.0;  ///< signal unit per s per m/s
  std::size_t samples = 0, contacts = 0;
  double residual_rms = 0.0;
  bool converged = false;
  std::vector<double> residuals;  ///< per sample, signal unit
  double rise(double v, double tau) const { return v * (jump_per_speed + rate_per_speed * tau); }
};

/// Fits RiseFit with Ceres (Cauchy loss). Throws biped::InputError for no contact or fewer than
/// 3 samples, or a sample that is not finite.
RiseFit fit_rise(const std::vector<RiseSample>& samples, const std::string& what, const FitOptions& options = {});

// ---- the choice --------------------------------------------------------------------------

/// The regressors of one free tick for the false-detection prediction: per axis the planned
/// acceleration and velocity (horizontal: x and y; vertical: z in [0]).
struct FreeTick {
  std::array<double, 2> accel_m_s2{};
  std::array<double, 2> velocity_m_s{};
};

/// One true contact for the delay prediction.
struct ContactForDelay {
  double level_before = 0.0;   ///< signal on the tick before the rise starts (0 if not watched)
  double impact_speed_m_s = 0.0;
  /// From the truth contact to the first tick the test watches (the rise's start), s
  double wait_s = 0.0;
};

/// What the prediction of one signal needs: the models and the data's free ticks and contacts.
struct SignalModel {
  Signal signal = Signal::kHorizontal;
  std::array<NoiseFit, 2> noise;  ///< horizontal: x, y; vertical: [0]
  RiseFit rise;
  std::vector<std::vector<FreeTick>> free_swings;  ///< per swing with a free part, its free ticks
  std::vector<ContactForDelay> contacts;
  int detect_ticks = 1;           ///< consecutive ticks to confirm (adds detect_ticks - 1 ticks)
  double tick_s = 0.005;          ///< control period, s
};

/// Predicted false detections per 1000 swings at threshold `theta`: per swing
/// 1 - prod(1 - p_i)^((1 - rho) / (1 + rho)) over its free ticks, p_i the model's probability that
/// tick i crosses (|x_c| on either axis, or F_z, at or above theta), averaged over the swings.
double predicted_false_per_1000(const SignalModel& m, double theta);
/// Predicted mean delay at `theta`, s: per contact its wait plus the first tick n >= 0 with
/// level_before + rise(v, n T) >= theta, plus detect_ticks - 1 ticks; +inf if the rise never gets there.
double predicted_mean_delay_s(const SignalModel& m, double theta);

/// The choice rule.
struct ChoiceOptions {
  double max_false_per_1000 = 1.0;  ///< bound on predicted false detections per 1000 swings, [0, 1000]
  double release_quantile = 0.99;   ///< the release sits at this free-swing quantile of the worst tick, (0.5, 1)
  double release_min_fraction = 0.25;  ///< release at least this fraction of the threshold, [0, 1]
  double release_max_fraction = 0.8;   ///< and at most this fraction, [0, 1]
  double search_min = 0.0;   ///< the search interval of the threshold (signal unit); > search_min
  double search_max = 0.0;
  double tolerance = 0.0;    ///< bisection stops when the bracket is this narrow (signal unit), > 0
  void validate() const;
};

/// A chosen threshold.
struct ThresholdChoice {
  double detect = 0.0;   ///< signal unit
  double release = 0.0;  ///< signal unit
  double predicted_false_per_1000 = 0.0;
  double predicted_mean_delay_s = 0.0;
  bool feasible = true;  ///< false: even search_max exceeds the bound (detect = search_max)
};

/// The smallest threshold in [search_min, search_max] with predicted_false_per_1000 <= the bound
/// (bisection: the prediction falls with the threshold), and its release: the release_quantile
/// level of the free tick with the widest spread (|mean| + z sigma), clamped to
/// [release_min_fraction, release_max_fraction] of the threshold.
ThresholdChoice choose_threshold(const SignalModel& m, const ChoiceOptions& options);

// ---- the whole tuning --------------------------------------------------------------------

/// Options of tune_thresholds.
struct TuningOptions {
  LabelOptions label;
  FitOptions fit;
  double max_false_per_1000 = 1.0;  ///< see ChoiceOptions, [0, 1000]
  double rise_window_s = 0.03;      ///< ticks after a true contact that the rise fit uses, s, (0, 1]
  int curve_points = 41;            ///< thresholds on each curve, [3, 1000]
  void validate() const;
};

/// One point of a threshold curve: model and re-detection at one threshold.
struct CurvePoint {
  double threshold = 0.0;
  double predicted_false_per_1000 = 0.0;
  double predicted_mean_delay_ms = 0.0;
  ScoreSummary measured;
};

/// The tuning of one signal.
struct SignalTuning {
  Signal signal = Signal::kHorizontal;
  std::string key_detect, key_release;  ///< controller.reactive keys
  std::string unit;                     ///< "m" or "N"
  SignalModel model;
  ThresholdChoice choice;
  double current_detect = 0.0, current_release = 0.0;  ///< the first log's
  ScoreSummary current_score, tuned_score;  ///< exact re-detection
  double current_predicted_false_per_1000 = 0.0, current_predicted_mean_delay_ms = 0.0;
  std::vector<CurvePoint> curve;
  /// Fit residual samples for the figures: standardised free-swing residuals against |a| (per
  /// noise axis) and the rise residuals against the time after contact.
  std::vector<std::array<double, 2>> noise_residuals;  ///< (|a|, standardised residual)
  std::vector<std::array<double, 2>> rise_residuals;   ///< (tau ms, residual)
};

/// Labels of the swings by kind, over all logs.
struct LabelCounts {
  std::size_t swings = 0, never_free = 0, none = 0, collision = 0, early = 0, on_time = 0, late = 0;
};

/// What tune_thresholds found.
struct ThresholdTuning {
  std::vector<std::string> logs;
  std::string robot;
  double truth_period_s = 0.0;  ///< the coarsest of the logs
  LabelCounts labels;
  std::array<SignalTuning, 2> signals;  ///< indexed by Signal
  controller::ContactDetectorParams current, tuned;
  std::vector<RedetectionCheck> checks;  ///< per log, at its own thresholds
  double max_false_per_1000 = 1.0;
  std::vector<std::string> warnings;
};

/// Reads every log (read_tuning_log), fits, chooses and checks. Throws biped::InputError for an
/// empty list; naming the file for a bad log, a log without /truth, a log without free-swing
/// samples, a log whose robot or detector settings differ from the first log's; naming the
/// signal when a fit has too few samples.
ThresholdTuning tune_thresholds(const std::vector<std::string>& paths, const TuningOptions& options = {});
/// The same from logs already read.
ThresholdTuning tune_thresholds(const std::vector<TuningLog>& logs, const TuningOptions& options = {});

/// The text the command prints (a short table per threshold).
std::string format_tuning(const ThresholdTuning& t);
/// The Markdown report; `figures` are file names of PNGs beside it to link (may be empty).
std::string tuning_report_markdown(const ThresholdTuning& t, const std::vector<std::string>& figures);
/// The YAML snippet `controller: reactive: {...}` with the tuned thresholds.
std::string tuned_yaml(const ThresholdTuning& t);

}  // namespace biped::calib
