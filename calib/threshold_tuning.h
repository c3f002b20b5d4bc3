// Tuning the contact-detection thresholds of eqs. (22)-(23) from probe logs (`biped tune record`:
// the detection observing only, /truth every tick), issue 27 item 2.
//
// 1. Reading (read_tuning_log): each log is replayed through a controller rebuilt from the log
//    alone (as `biped replay` does) and, tick by tick, what each foot's detector was given is read
//    back (ReactiveSwing::detector_input: x_c and the contact F_z exactly as the detector saw
//    them, with the planned swing motion the contact estimate used). The swings are the single
//    supports of the logged walk phase; the true first contact of each comes from /truth (the
//    simulator's contact force on that foot) and is labelled a horizontal collision or an early,
//    on-time or late landing against the plan's landing time. A log is cut at its first large
//    waist tilt (from /truth): the swings from there on are a near-fall's or a fall's.
// 2. Fits (Ceres): per signal, the tail of the free swing (a generalised extreme-value law of each
//    swing's largest free-swing value, by maximum likelihood: a false detection is a swing whose
//    largest value reaches the threshold, so this predicts what re-detection counts) and the rise
//    after a true contact (a jump, a linear rise, a plateau).
// 3. Choice: the smallest threshold whose predicted false detections per 1000 swings stay within
//    the bound (the predicted delay grows with the threshold, the false rate falls, so that is the
//    delay-optimal feasible one); the release at a high quantile of the swing maxima.
// 4. Check: the controller's own ContactDetector run over every swing's logged signals, first
//    crossing per swing, at the log's thresholds (it must reproduce the logged detector tick for
//    tick) and at the tuned ones.
//
// No file is written here and no clock is read: the command (cli/cmd_tune.cpp) writes the report,
// the YAML snippet and the figures (plot/tuning_figures.h).
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "controller/contact_detector.h"
#include "controller/walking_params.h"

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
  /// The contact-force estimate (sole frame; the admittance's input, eq. (17)), N. Not on extension ticks.
  Eigen::Vector3d contact_n = Eigen::Vector3d::Zero();
  /// The swing sole from the encoders (the controller's estimate, world), m. Not on extension ticks.
  Eigen::Vector3d sole_m = Eigen::Vector3d::Zero();
  /// The swing sole's command, trajectory + admittance displacement (world), m. Not on extension ticks.
  Eigen::Vector3d command_m = Eigen::Vector3d::Zero();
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
  /// The /truth contact force on this foot at this tick (world, zero without a sample), N, and
  /// its number of contact points.
  Eigen::Vector3d truth_force_n = Eigen::Vector3d::Zero();
  int truth_contacts = 0;
  double waist_tilt_deg = 0.0;  ///< /truth waist tilt from the vertical at this tick, deg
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
  /// The truth shows the foot touching something on an airborne (watched) tick before its free
  /// part: a contact at lift-off (a toe on a tile's edge, a sole against a block's face). The
  /// admittance is still displaced by it on the first free ticks, so this swing is scored for no
  /// false detection and its horizontal signal is neither fitted nor a collision target.
  bool lift_off_contact = false;
  /// Index of the first tick at or after the log's cut (TuningLog::cut_s; -1: none): later ticks
  /// are no free ticks, and a first contact there is no target.
  int cut_index = -1;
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
  controller::ReactiveParams reactive;  ///< the log's controller.reactive settings (the admittance's gains)
  double stop_time_s = 0.0;        ///< the log's controller.swing.stop_time_s
  double foot_mass_kg = 0.0;       ///< the mass below each ankle sensor (the controller's foot geometry)
  double truth_period_s = 0.0;     ///< spacing of /truth samples, s
  std::size_t ticks = 0;           ///< /sensors frames replayed
  /// Ticks on which the replayed x_c differs from the logged admittance_m (0: the replay is the
  /// walk's; another build may differ).
  std::size_t replay_mismatch_ticks = 0;
  std::vector<Swing> swings;  ///< the walk's, up to its first large tilt
  /// The fall (/truth, the criteria of app/walk_loop.h): its time (waist tilt over kFallTilt_deg
  /// or waist below kFallWaistHeight_m; the end of a log that stopped before its duration, as a
  /// walk stopping on its fall does) and its start (the first tick past kLargeTilt_deg after the
  /// waist was last below half of it), s; -1: the walk did not fall.
  double fall_s = -1.0, fall_start_s = -1.0;
  /// The first tick the waist tilts past kLargeTilt_deg (-1: never), s. An observe-only probe
  /// does not react to what it hits: from there on it is in a near-fall (or a fall) that an acting
  /// controller would not have had, and its swing foot's signals carry the body's tipping.
  double first_large_tilt_s = -1.0;
  /// Where the log is cut: first_large_tilt_s, else fall_start_s (-1: not cut), s.
  double cut_s = -1.0;
  /// Swings lifting off (first airborne tick) at or after cut_s: left out of `swings`.
  std::size_t swings_cut = 0;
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
  /// Scored for false detections: the foot was free while watched, and no contact at lift-off.
  bool has_free = false;
  bool target = false;     ///< a true contact this signal should detect in the watch window
  /// The first crossing on a scored free tick: from the first tick the truth shows the foot
  /// free to the last before its first contact, in the single support itself.
  bool false_detection = false;
  /// The first crossing while the truth showed the foot touching, before its free part: no false
  /// detection (and no detection of the labelled contact either).
  bool crossing_in_contact = false;
  /// The first crossing on a free tick after the single support's planned end (an extension
  /// tick): an observe-only probe has ended its single support there, and the F_z it logs is its
  /// own transition to double support, not what an acting controller would see. Not scored.
  bool crossing_on_extension = false;
  /// The first crossing on a free tick at or after the log's cut (Swing::cut_index): not scored.
  bool crossing_after_cut = false;
  bool detected = false;   ///< target and detected after the last free truth sample
  double delay_s = 0.0;    ///< detection time minus the truth contact time (detected), s
};

/// Scores `r` for `signal`: horizontal targets are collisions inside the single support of swings
/// without a contact at lift-off, vertical ones landings inside the single support or its
/// extension ticks.
SwingScore score(const Swing& swing, const Redetection& r, Signal signal);

/// Scores of a set of swings at one set of thresholds.
struct ScoreSummary {
  std::size_t swings = 0;          ///< with a free part
  std::size_t false_detections = 0;
  double false_per_1000 = 0.0;
  std::size_t targets = 0, detected = 0, missed = 0;
  double delay_median_ms = 0.0, delay_p90_ms = 0.0, delay_max_ms = 0.0;  ///< NaN when none detected
  std::size_t watch_start_moved = 0;  ///< swings whose re-detection is approximate (see Redetection)
  /// First crossings not scored (SwingScore).
  std::size_t crossings_in_contact = 0, crossings_on_extension = 0, crossings_after_cut = 0;
};

/// Re-detects every swing at `params` and summarises `signal`.
ScoreSummary summarise(const std::vector<const Swing*>& swings, const controller::ContactDetectorParams& params,
                       Signal signal);

// ---- fits --------------------------------------------------------------------------------

/// The largest value a swing's scored free ticks (SwingScore::has_free: from the first tick the
/// truth shows the foot free to the last before its first contact, in the single support, the
/// ticks the signal's test watches) hold for `detect_ticks` consecutive watched ticks: per axis
/// |x_c| for the horizontal test (the larger axis), F_z for the vertical one. A first crossing of
/// threshold theta is a false detection exactly when this reaches theta. -inf when no scored tick
/// is watched (the swing cannot detect falsely); NaN when the swing is not scored.
double free_swing_maximum(const Swing& swing, Signal signal, int detect_ticks);

/// Options of the fits.
struct FitOptions {
  /// Cauchy loss scale of the rise fit, in robust spreads of the rises, (0, 100]
  double cauchy_scale = 3.0;
  std::size_t min_swings = 8;  ///< fewer swing maxima is an InputError, [4, 1e9]
  /// The tail fit uses the swing maxima above this quantile of them by value and those at or
  /// below it by number only (censored), [0, 0.9]: the false rates that matter are in the tail,
  /// and below it the maxima may be a mixture (walks with and without sensor noise).
  double censor_quantile = 0.5;
  int max_iterations = 200;    ///< Ceres iterations, [1, 10000]
  void validate() const;
};

/// The free-swing tail of a signal: the maxima M of the scored swings that watch a free tick
/// follow a generalised extreme-value law
///   P(M <= m) = exp(-(1 + shape (m - location) / scale)^(-1 / shape))   (Gumbel at shape 0),
/// heavy-tailed for shape > 0 (a Frechet tail: an exceedance falls as a power of the threshold),
/// bounded above for shape < 0. A scored swing detects falsely at threshold theta with
/// probability watched_fraction * P(M >= theta).
struct TailFit {
  double location = 0.0;  ///< signal unit (m or N)
  double scale = 1.0;     ///< signal unit, > 0
  double shape = 0.0;     ///< xi, fitted in (-0.5, 1)
  double watched_fraction = 1.0;  ///< of the scored swings, those with a watched free tick
  std::size_t swings = 0;         ///< maxima fitted
  std::size_t unwatched = 0;      ///< scored swings without a watched free tick
  double censor_level = 0.0;      ///< maxima at or below it entered censored (-inf: none), signal unit
  std::size_t censored = 0;       ///< their number
  double neg_log_likelihood = 0.0;  ///< at the fit, per swing, in the data's units
  bool converged = false;
  /// P(M <= m).
  double cdf(double m) const;
  /// m with P(M <= m) = p, p in (0, 1).
  double quantile(double p) const;
  /// Per scored swing: the probability of a first crossing on a free tick at threshold theta.
  double false_probability(double theta) const;
};

/// Fits TailFit by maximum likelihood, censored below FitOptions::censor_quantile (Ceres' gradient
/// solver, L-BFGS, the data standardised by its median and spread first, the shape bounded
/// through a tanh). `unwatched` scored swings have
/// no watched free tick. Deterministic. Throws biped::InputError for fewer than min_swings maxima
/// or one that is not finite; `what` names the signal.
TailFit fit_tail(const std::vector<double>& maxima, std::size_t unwatched, const std::string& what,
                 const FitOptions& options = {});

/// One sample of the signal after a true contact.
struct RiseSample {
  /// time since the rise's start, s (>= 0): the truth contact sample, or the first tick after it
  /// that the test watches
  double tau_s = 0.0;
  /// the running maximum since the rise's start of the signal minus its level on the tick before
  /// it (signal unit): a threshold is first crossed where the running maximum reaches it
  double rise = 0.0;
  int contact = 0;  ///< contact id
};

/// rise(tau) = min(jump + rate_per_s tau, plateau), plateau >= jump, rate_per_s >= 0: a jump
/// within the first watched tick, a linear rise, a plateau (the admittance's displacement limit;
/// the impact force at once, plateau = jump, for a landing).
struct RiseFit {
  double jump = 0.0;        ///< signal unit
  double rate_per_s = 0.0;  ///< signal unit per s
  double plateau = 0.0;     ///< signal unit
  std::size_t samples = 0, contacts = 0;
  double residual_rms = 0.0;
  bool converged = false;
  std::vector<double> residuals;  ///< per sample, signal unit
  double rise(double tau_s) const { return std::min(jump + rate_per_s * tau_s, plateau); }
};

/// Fits RiseFit with Ceres (Cauchy loss; rate and plateau - jump bounded below by 0). Throws
/// biped::InputError for no contact or fewer than 3 samples, or a sample that is not finite.
RiseFit fit_rise(const std::vector<RiseSample>& samples, const std::string& what, const FitOptions& options = {});

// ---- the choice --------------------------------------------------------------------------

/// One true contact for the delay prediction.
struct ContactForDelay {
  double level_before = 0.0;   ///< signal on the tick before the rise starts (0 if not watched)
  /// From the truth contact to the first tick the test watches (the rise's start), s
  double wait_s = 0.0;
};

/// What the prediction of one signal needs: the models and the data's swing maxima and contacts.
struct SignalModel {
  Signal signal = Signal::kHorizontal;
  TailFit tail;
  RiseFit rise;
  std::vector<double> swing_maxima;  ///< free_swing_maximum of each scored swing (-inf: none watched)
  std::vector<ContactForDelay> contacts;
  int detect_ticks = 1;           ///< consecutive ticks to confirm (adds detect_ticks - 1 ticks)
  double tick_s = 0.005;          ///< control period, s
};

/// Predicted false detections per 1000 scored swings at threshold `theta`: 1000
/// tail.false_probability(theta).
double predicted_false_per_1000(const SignalModel& m, double theta);
/// Measured on the model's data: 1000 times the fraction of swing_maxima at or above `theta`
/// (what re-detection counts on the same swings).
double empirical_false_per_1000(const SignalModel& m, double theta);
/// Predicted mean delay at `theta`, s: per contact its wait plus the first tick n >= 0 with
/// level_before + rise(n T) >= theta, plus detect_ticks - 1 ticks; +inf if the rise never gets there.
double predicted_mean_delay_s(const SignalModel& m, double theta);

/// The choice rule.
struct ChoiceOptions {
  double max_false_per_1000 = 1.0;  ///< bound on predicted false detections per 1000 swings, [0, 1000]
  double release_quantile = 0.99;   ///< the release sits at this quantile of the swing maxima, (0.5, 1)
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
  /// True when the tail model was too far from re-detection (SignalTuning::max_abs_false_z above
  /// kTailMisfitZ) and the fastest edge (false_edge) came from the re-detected curve instead: the
  /// smallest curve threshold from which on no swing is re-detected falsely.
  bool from_curve = false;
  /// With from_curve: the false detections per 1000 swings that the swings can exclude at 95 %
  /// (none seen in n swings: 3000 / n, the rule of three).
  double false_bound_95_per_1000 = 0.0;
  /// The two edges the threshold is chosen between (tune_thresholds). false_edge: the smallest
  /// threshold within the bound (the tail model's, or the re-detected curve's with from_curve),
  /// the fastest detection. delay_edge: the largest threshold at which re-detection still detects
  /// every contact it detects at false_edge on the same tick (delay_edge()). Over that interval
  /// the delay is the same and the false detections only fall; `detect` is its middle on a log
  /// scale (their geometric mean), the same ratio of margin to either edge, both of them
  /// estimates from a finite set of swings. 0 when not set (choose_threshold alone).
  double false_edge = 0.0, delay_edge = 0.0;
};

/// Binomial standard deviations between the tail model's and the re-detected false detections
/// beyond which the model is not used to choose (SignalTuning::max_abs_false_z).
inline constexpr double kTailMisfitZ = 3.0;

/// The smallest threshold in [search_min, search_max] with predicted_false_per_1000 <= the bound
/// (bisection: the prediction falls with the threshold), and its release: the release_quantile
/// of the swing maxima (tail.quantile), clamped to [release_min_fraction, release_max_fraction]
/// of the threshold.
ThresholdChoice choose_threshold(const SignalModel& m, const ChoiceOptions& options);

// ---- the whole tuning --------------------------------------------------------------------

/// Options of tune_thresholds.
struct TuningOptions {
  LabelOptions label;
  FitOptions fit;
  double max_false_per_1000 = 1.0;  ///< see ChoiceOptions, [0, 1000]
  double rise_window_s = 0.05;      ///< ticks after a true contact that the rise fit uses, s, (0, 1]
  int curve_points = 41;            ///< thresholds on each curve (spaced geometrically), [3, 1000]
  void validate() const;
};

/// One point of a threshold curve: model and re-detection at one threshold.
struct CurvePoint {
  double threshold = 0.0;
  double predicted_false_per_1000 = 0.0;
  double predicted_mean_delay_ms = 0.0;
  ScoreSummary measured;
  /// The measured false detections against the predicted: (measured - predicted count) over the
  /// binomial standard deviation of the predicted count (0 when both are 0).
  double false_z = 0.0;
};

/// One false detection (the first crossing on a scored free tick), for the report.
struct FalseCrossing {
  std::string log;
  int foot = 0;          ///< Foot index
  int swing = 0;         ///< Swing::number
  double time_s = 0.0;   ///< of the crossing tick
  double since_lift_off_s = 0.0;
  double value = 0.0;    ///< the crossing value: |x_c| on its axis (m) or F_z (N)
  double waist_tilt_deg = 0.0;  ///< /truth at that tick
};

/// The first crossings of `params` that are false detections of `signal`, in swing order.
std::vector<FalseCrossing> false_crossings(const std::vector<const Swing*>& swings,
                                           const controller::ContactDetectorParams& params, Signal signal);

/// The tuning of one signal.
struct SignalTuning {
  Signal signal = Signal::kHorizontal;
  std::string key_detect, key_release;  ///< controller.reactive keys
  std::string unit;                     ///< "m" or "N"
  SignalModel model;
  ThresholdChoice choice;
  double current_detect = 0.0, current_release = 0.0;  ///< the first log's
  ScoreSummary current_score, tuned_score;  ///< exact re-detection
  std::vector<FalseCrossing> current_false, tuned_false;  ///< the false detections counted there
  double current_predicted_false_per_1000 = 0.0, current_predicted_mean_delay_ms = 0.0;
  std::vector<CurvePoint> curve;
  /// The largest |false_z| over the curve's thresholds at or above the tail fit's censoring level
  /// (how far the tail model is from what re-detection measures, in binomial standard deviations).
  double max_abs_false_z = 0.0;
  /// Fit residuals for the figures: the sorted swing maxima against the model's quantile at their
  /// plotting positions (i - 0.5) / n, and the rise residuals against the time after contact.
  std::vector<std::array<double, 2>> tail_quantiles;  ///< (model quantile, observed maximum), signal unit
  std::vector<std::array<double, 2>> rise_residuals;  ///< (tau ms, residual)
};

/// The choice from the re-detected curve (ThresholdChoice::from_curve): the smallest threshold of
/// st.curve from which on (every larger one too) no swing is re-detected falsely, rounded up to
/// 1 / step_per_unit, its release at `current`'s ratio of release to threshold. Leaves st.choice
/// as it is when even the curve's largest threshold has a false detection.
void choose_from_curve(SignalTuning& st, double step_per_unit, const controller::ContactDetectorParams& current);

/// The largest threshold in [from, to] at which re-detection of `signal` on `swings` (the
/// other settings as in `base`, the release at most the threshold, as on the curve) detects every
/// contact it detects at `from` on the same tick, none of them later or missed, and each is still
/// a contact to detect (not preceded by a false crossing). Every swing's first crossing can only
/// come later as the threshold rises, so this holds on an interval: bisection to `tolerance`
/// (signal unit, > 0). `from` itself when even a little more delays a contact.
double delay_edge(const std::vector<const Swing*>& swings, const controller::ContactDetectorParams& base, Signal signal,
                  double from, double to, double tolerance);

/// Labels of the swings by kind, over all logs.
struct LabelCounts {
  std::size_t swings = 0, never_free = 0, none = 0, collision = 0, early = 0, on_time = 0, late = 0;
  std::size_t lift_off_contact = 0;  ///< of `swings`, with a contact at lift-off (Swing::lift_off_contact)
  std::size_t cut = 0;          ///< left out: lifting off after the log's cut (TuningLog::cut_s)
  std::size_t truncated = 0;    ///< of `swings`, those in progress at the cut (Swing::cut_index)
  std::size_t logs_tilted = 0;  ///< logs with a large tilt (TuningLog::first_large_tilt_s)
  std::size_t logs_fell = 0;    ///< logs that fell
  /// Swings left out as the same, tick for tick (the detector's inputs, the truth), as one
  /// already counted: walks of one noise seed are one walk until their scenarios differ.
  std::size_t duplicates = 0;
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
