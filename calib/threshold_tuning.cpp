#include "calib/threshold_tuning.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include <ceres/ceres.h>

#include "app/config.h"
#include "app/log_input.h"
#include "app/log_schema.h"
#include "app/params.h"
#include "app/scenario.h"
#include "app/walk_loop.h"
#include "base/input_error.h"
#include "calib/foot_sensor_fit.h"
#include "controller/telemetry.h"
#include "controller/walk_schedule.h"
#include "controller/walking_controller.h"
#include "recorder/mcap_reader.h"
#include "robot/robot_model.h"
#include "robot/sensor_frame.h"

namespace biped::calib {
namespace {

using controller::ContactDetector;
using controller::ContactDetectorParams;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
// Impact speeds below this give no usable rise (the foot was at rest when it touched).
constexpr double kMinImpactSpeed_m_s = 1e-3;

void range(const std::string& key, double v, double lo, double hi, bool open_lo = false) {
  if (std::isfinite(v) && (open_lo ? v > lo : v >= lo) && v <= hi) return;
  std::ostringstream os;
  os << key << " = " << v << ": expected a number in " << (open_lo ? "(" : "[") << lo << ", " << hi << "]";
  throw InputError(os.str());
}

std::string fmt(const char* f, double a) {
  char b[96];
  std::snprintf(b, sizeof b, f, a);
  return b;
}

double sorted_quantile(std::vector<double> v, double q) {  // nearest rank
  if (v.empty()) return kNaN;
  std::sort(v.begin(), v.end());
  const double rank = std::ceil(q * static_cast<double>(v.size()));
  const std::size_t i = rank < 1.0 ? 0 : static_cast<std::size_t>(rank) - 1;
  return v[std::min(i, v.size() - 1)];
}

ceres::Solver::Options solver_options(int max_iterations) {
  ceres::Solver::Options so;
  so.linear_solver_type = ceres::DENSE_QR;
  so.max_num_iterations = max_iterations;
  so.num_threads = 1;  // deterministic
  so.logging_type = ceres::SILENT;
  so.minimizer_progress_to_stdout = false;
  so.function_tolerance = 1e-12;
  so.gradient_tolerance = 1e-14;
  so.parameter_tolerance = 1e-12;
  return so;
}

// rise ~ min(j + r tau, j + h), residual scaled by s.
struct RiseResidual {
  RiseResidual(double rise, double tau, double s) : rise_(rise), tau_(tau), s_(s) {}
  template <class T>
  bool operator()(const T* p, T* r) const {
    const T ramp = p[0] + p[1] * T(tau_), top = p[0] + p[2];
    r[0] = (T(rise_) - (ramp < top ? ramp : top)) / T(s_);
    return true;
  }
  double rise_, tau_, s_;
};

// The GEV shape from its unbounded parameter: (-0.5, 1).
template <class T>
T gev_shape(const T& u) {
  using std::tanh;
  return T(0.25) + T(0.75) * tanh(u);
}

// log of the GEV's t(z) = (1 + xi z)^(-1/xi) (exp(-z) at xi = 0), or false outside the support.
template <class T>
bool gev_log_t(const T& z, const T& xi, T* log_t) {
  using std::log;
  if (xi * xi < T(1e-16)) {  // Gumbel limit (first order in xi)
    *log_t = -z + T(0.5) * xi * z * z;
    return true;
  }
  const T w = T(1.0) + xi * z;
  if (!(w > T(0.0))) return false;
  *log_t = -log(w) / xi;
  return true;
}

// Negative log-likelihood of GEV(mu, exp(log_sigma), gev_shape(u)) over standardised maxima
// above a censoring level, with `censored` more known only to lie at or below it.
struct GevNegLogLikelihood {
  GevNegLogLikelihood(const std::vector<double>* x, double level, double censored)
      : x_(x), level_(level), censored_(censored) {}
  template <class T>
  bool operator()(const T* p, T* cost) const {
    using std::exp;
    const T mu = p[0], log_sigma = p[1], xi = gev_shape(p[2]);
    const T sigma = exp(log_sigma);
    T sum(0.0);
    for (double x : *x_) {
      const T z = (T(x) - mu) / sigma;
      T log_t;
      if (!gev_log_t(z, xi, &log_t)) return false;
      // -log f = log sigma - (xi + 1) log t + t
      sum += log_sigma - (xi + T(1.0)) * log_t + exp(log_t);
    }
    if (censored_ > 0.0) {  // -log F(level) = t(level) each
      T log_t;
      if (!gev_log_t((T(level_) - mu) / sigma, xi, &log_t)) return false;
      sum += T(censored_) * exp(log_t);
    }
    cost[0] = sum;
    return true;
  }
  const std::vector<double>* x_;
  double level_, censored_;
};

double safe_scale(double s, double fallback) { return std::isfinite(s) && s > 0.0 ? s : fallback; }

// ---- reading -----------------------------------------------------------------------------

struct ReplayedTick {
  std::uint64_t t_ns = 0;
  std::int32_t phase = 0, swing_foot = -1;
  double single_support_s = 0.0;
  std::array<controller::DetectorInput, 2> input{};
  std::array<double, 6> admittance_m{};
  std::array<Eigen::Vector3d, 2> sole_m{};  // from the encoders (the estimate)
  Eigen::Vector3d swing_command_m = Eigen::Vector3d::Zero();  // trajectory + admittance
};
struct LoggedTick {
  std::array<double, 6> contact_state{};
  std::array<double, 6> admittance_m{};
};
struct TruthSample {
  std::uint64_t t_ns = 0;
  std::array<int, 2> count{};
  std::array<Eigen::Vector3d, 2> force_n{};
  std::array<Eigen::Vector3d, 2> sole_m{};
  double tilt_deg = 0.0;   // waist from the vertical
  double waist_z_m = 0.0;
};

std::string robot_identity(const RobotModel& m) {
  double total = 0.0;
  for (const Link& l : m.links) total += l.mass_kg;
  const double foot = m.links[static_cast<std::size_t>(m.frame(FrameNames::kRightSole).link)].mass_kg;
  return "'" + m.name + "' (" + fmt("%.4f", total) + " kg, foot " + fmt("%.4f", foot) + " kg)";
}

// The waist's tilt from the vertical, deg: acos of R(2, 2) of its orientation, as walk_loop.cpp
// measures it for the fall criteria.
double waist_tilt_deg(const std::array<double, 4>& q_wxyz) {
  const double w = q_wxyz[0], x = q_wxyz[1], y = q_wxyz[2], z = q_wxyz[3];
  const double n2 = w * w + x * x + y * y + z * z;
  const double r22 = n2 > 0.0 ? 1.0 - 2.0 * (x * x + y * y) / n2 : 1.0;
  return std::acos(std::clamp(r22, -1.0, 1.0)) * 180.0 / M_PI;
}

bool is_free(const TruthSample& s, int f) { return s.count[static_cast<std::size_t>(f)] == 0; }

void label_swing(Swing& sw, const std::vector<TruthSample>& truth, const std::map<std::uint64_t, int>& index_of_ns,
                 double truth_period_s, const LabelOptions& o) {
  const int f = sw.foot;
  TruthContact& c = sw.contact;
  if (sw.free_from < 0) {
    c.kind = ContactKind::kNeverFree;
    return;
  }
  const std::uint64_t free_ns = sw.ticks[static_cast<std::size_t>(sw.free_from)].tick * kControlPeriod_ns;
  const auto end_ns = static_cast<std::uint64_t>(std::llround((sw.planned_landing_s + o.late_window_s) * 1e9));
  auto it = std::lower_bound(truth.begin(), truth.end(), free_ns,
                             [](const TruthSample& s, std::uint64_t t) { return s.t_ns < t; });
  for (; it != truth.end() && it->t_ns <= end_ns; ++it) {
    if (is_free(*it, f)) continue;
    const TruthSample& prev = *(it - 1);  // free_ns is a free sample, so `it` is past it
    const auto fi = static_cast<std::size_t>(f);
    c.time_s = static_cast<double>(it->t_ns) * 1e-9;
    c.last_free_s = static_cast<double>(prev.t_ns) * 1e-9;
    c.force_n = it->force_n[fi];
    const double dt = c.time_s - c.last_free_s;
    const Eigen::Vector3d vel = (it->sole_m[fi] - prev.sole_m[fi]) / dt;
    const double horizontal = c.force_n.head<2>().norm();
    if (horizontal >= o.collision_force_ratio * std::fabs(c.force_n.z())) {
      c.kind = ContactKind::kCollision;
      c.impact_speed_m_s = vel.head<2>().norm();
    } else {
      const double tol = std::max(o.on_time_tolerance_s, truth_period_s);
      const double late = c.time_s - sw.planned_landing_s;
      c.kind = late < -tol ? ContactKind::kEarlyLanding : (late > tol ? ContactKind::kLateLanding : ContactKind::kOnTimeLanding);
      c.impact_speed_m_s = std::max(0.0, -vel.z());
    }
    auto idx = [&](std::uint64_t t_ns) {
      const auto j = index_of_ns.find(t_ns);
      return j == index_of_ns.end() ? -1 : j->second;
    };
    c.tick_index = idx(it->t_ns);
    c.last_free_index = idx(prev.t_ns);
    return;
  }
  c.kind = ContactKind::kNone;
}

// The free tick range of a swing: [first, last] (first > last: none), from the first tick the truth
// shows the foot free to the last before its first contact and before the log's cut, all ticks up
// to there included.
std::pair<int, int> free_range(const Swing& sw) {
  if (sw.free_from < 0 || sw.contact.kind == ContactKind::kNeverFree) return {0, -1};
  int last = static_cast<int>(sw.ticks.size()) - 1;
  if (sw.contact.tick_index >= 0) last = sw.contact.last_free_index;
  if (sw.cut_index >= 0) last = std::min(last, sw.cut_index - 1);
  return {sw.free_from, last};
}

// The ticks on which a crossing of `signal` is a false detection. Horizontal: from the first tick
// the detector watches the airborne foot to the last one the truth shows it free of what it then
// touches. The ground the sole still touches at lift-off is not an obstacle: a crossing there is
// a collision the controller would react to, false as any other (so a swing with a contact at
// lift-off is scored too). Vertical (watched only while the foot comes down): the free part of a
// swing without a contact at lift-off, whose after-effect on the contact estimate the free part
// would carry.
bool is_collision_target(const Swing& sw);

std::pair<int, int> scored_range(const Swing& sw, Signal signal) {
  auto [first, last] = free_range(sw);
  if (signal == Signal::kHorizontal && sw.first_airborne >= 0 && sw.contact.kind != ContactKind::kNeverFree &&
      first <= last) {
    first = std::min(first, sw.first_airborne);
    // A landing's first contact tick: the closed loop detects the landing on it (median delay 0)
    // and a horizontal crossing of the impact on that tick is a collision it reacts to.
    if (!is_collision_target(sw) && sw.contact.tick_index > last) {
      last = sw.contact.tick_index;
      if (sw.cut_index >= 0) last = std::min(last, sw.cut_index - 1);
    }
  }
  return {first, last};
}

// Scored for false detections of `signal` (scored_range).
bool scored(const Swing& sw, Signal signal) {
  const auto [first, last] = scored_range(sw, signal);
  return first <= last && (signal == Signal::kHorizontal || !sw.lift_off_contact);
}

double horizontal_signal(const SwingTick& t) { return std::max(std::fabs(t.horizontal_m.x()), std::fabs(t.horizontal_m.y())); }

// The true first contact came before the log's cut (Swing::cut_index).
bool contact_before_cut(const Swing& sw) { return sw.cut_index < 0 || sw.contact.tick_index < sw.cut_index; }

bool is_landing_target(const Swing& sw) {
  const ContactKind k = sw.contact.kind;
  return (k == ContactKind::kEarlyLanding || k == ContactKind::kOnTimeLanding || k == ContactKind::kLateLanding) &&
         sw.contact.tick_index >= 0 && contact_before_cut(sw);
}

bool is_collision_target(const Swing& sw) {
  return sw.contact.kind == ContactKind::kCollision && sw.contact.tick_index >= 0 && !sw.lift_off_contact &&
         contact_before_cut(sw) &&
         !sw.ticks[static_cast<std::size_t>(sw.contact.tick_index)].extension;
}

// Watched by the signal: the horizontal test on airborne ticks, the vertical one on descending
// airborne ticks and on extension ticks.
bool watched(const SwingTick& t, Signal s) {
  if (s == Signal::kHorizontal) return t.airborne;
  return (t.airborne && t.descending) || t.extension;
}

}  // namespace

const char* contact_kind_name(ContactKind kind) {
  switch (kind) {
    case ContactKind::kNone: return "none";
    case ContactKind::kCollision: return "collision";
    case ContactKind::kEarlyLanding: return "early";
    case ContactKind::kOnTimeLanding: return "on_time";
    case ContactKind::kLateLanding: return "late";
    case ContactKind::kNeverFree: return "never_free";
  }
  return "unknown";
}

void LabelOptions::validate() const {
  range("on_time_tolerance_s", on_time_tolerance_s, 0.0, 1.0);
  range("late_window_s", late_window_s, 0.0, 5.0);
  range("collision_force_ratio", collision_force_ratio, 0.0, 100.0, true);
}

TuningLog read_tuning_log(const std::string& path, const LabelOptions& options) {
  options.validate();
  TuningLog out;
  out.path = path;
  recorder::McapReader reader;
  reader.open(path);  // InputError naming the path: missing file, not MCAP

  const std::vector<recorder::MetadataRecord> metadata = reader.metadata();
  app::LogParams lp = app::read_log_params(metadata, path);  // InputError naming the path: no parameters
  const std::string& scenario_yaml = app::log_scenario_yaml(metadata, path);
  const RobotModel model = app::robot_model_from_log(reader, path);
  out.robot = robot_identity(model);
  const app::Scenario scenario = app::scenario_from_text(scenario_yaml, path + " (scenario metadata)", {});
  out.warnings = lp.notes;
  const controller::ControllerParams cp = app::bind_controller_params(lp.params);
  const controller::WalkPlanParams plan = app::walk_plan(scenario);
  controller::WalkingController ctrl(model, cp, plan);
  out.current = ctrl.params().reactive.detector();
  out.observe_only = ctrl.params().reactive.observe_only;
  out.reactive = ctrl.params().reactive;
  out.stop_time_s = ctrl.params().swing.stop_time_s;
  out.foot_mass_kg = ctrl.geometry().foot_mass_kg;

  const recorder::MessageSpec spec_sensors = app::sensors_spec(), spec_tel = app::telemetry_spec(),
                              spec_truth = app::truth_spec(), spec_event = app::event_spec();
  const app::InChannel in_sensors = app::open_channel(reader, path, app::Topics::kSensors, &spec_sensors, true);
  const app::InChannel in_tel = app::open_channel(reader, path, app::Topics::kController, &spec_tel, true);
  const app::InChannel in_truth = app::open_channel(reader, path, app::Topics::kTruth, &spec_truth, false);
  const app::InChannel in_events = app::open_channel(reader, path, app::Topics::kEvents, &spec_event, false);
  {
    const auto& counts = reader.statistics().channel_message_counts;
    const auto n = [&](const app::InChannel& c) -> std::uint64_t {
      if (c.info == nullptr) return 0;
      const auto it = counts.find(c.id);
      return it == counts.end() ? 0 : it->second;
    };
    if (in_truth.info == nullptr || (reader.indexed() && n(in_truth) == 0)) {
      throw InputError(path + ": no " + std::string(app::Topics::kTruth) +
                       " messages (the simulator's ground truth): the true contacts cannot be labelled; record probe "
                       "logs with `biped tune record`");
    }
  }

  std::vector<ReplayedTick> replayed;
  std::map<std::uint64_t, LoggedTick> logged;
  std::vector<TruthSample> truth;
  std::vector<controller::Event> events;
  SensorFrame frame{};
  controller::Telemetry tm{};
  app::TruthRecord tr{};
  controller::Event ev{};
  std::vector<recorder::MessageView> batch;
  while (reader.next_batch_views(&batch)) {
    for (const recorder::MessageView& m : batch) {
      if (m.channel_id == in_sensors.id) {
        app::decode_message_into(in_sensors, m, app::visit_sensors, path, frame);
        const controller::ControllerOutput& o = ctrl.step(frame);
        ReplayedTick r;
        r.t_ns = m.log_time_ns;
        r.phase = o.telemetry.phase;
        r.swing_foot = o.telemetry.swing_foot;
        r.single_support_s = o.telemetry.single_support_duration_s;
        r.admittance_m = o.telemetry.admittance_m;
        for (int f = 0; f < 2; ++f) r.input[static_cast<std::size_t>(f)] = ctrl.reactive().detector_input(f);
        r.sole_m = ctrl.estimate().sole_m;
        r.swing_command_m = ctrl.reactive().command_m();
        replayed.push_back(r);
      } else if (m.channel_id == in_tel.id) {
        app::decode_message_into(in_tel, m, app::visit_telemetry, path, tm);
        logged[m.log_time_ns] = LoggedTick{tm.contact_state, tm.admittance_m};
      } else if (m.channel_id == in_truth.id) {
        app::decode_message_into(in_truth, m, app::visit_truth, path, tr);
        TruthSample s;
        s.t_ns = m.log_time_ns;
        s.count = {static_cast<int>(tr.contact_count[0]), static_cast<int>(tr.contact_count[1])};
        s.force_n = {Eigen::Vector3d(tr.right_contact_force_n[0], tr.right_contact_force_n[1], tr.right_contact_force_n[2]),
                     Eigen::Vector3d(tr.left_contact_force_n[0], tr.left_contact_force_n[1], tr.left_contact_force_n[2])};
        s.sole_m = {Eigen::Vector3d(tr.right_sole_pose[0], tr.right_sole_pose[1], tr.right_sole_pose[2]),
                    Eigen::Vector3d(tr.left_sole_pose[0], tr.left_sole_pose[1], tr.left_sole_pose[2])};
        s.tilt_deg = waist_tilt_deg(tr.waist_orientation_wxyz);
        s.waist_z_m = tr.waist_position_m[2];
        truth.push_back(s);
      } else if (in_events.info != nullptr && m.channel_id == in_events.id) {
        app::decode_message_into(in_events, m, app::visit_event, path, ev);
        events.push_back(ev);
      }
    }
  }
  out.ticks = replayed.size();
  if (truth.empty()) {
    throw InputError(path + ": no " + std::string(app::Topics::kTruth) +
                     " messages (the simulator's ground truth): the true contacts cannot be labelled; record probe "
                     "logs with `biped tune record`");
  }
  std::sort(truth.begin(), truth.end(), [](const TruthSample& a, const TruthSample& b) { return a.t_ns < b.t_ns; });
  out.truth_period_s = truth.size() > 1 ? static_cast<double>(truth[1].t_ns - truth[0].t_ns) * 1e-9 : kControlPeriod_s;
  std::map<std::uint64_t, std::size_t> truth_at;
  for (std::size_t i = 0; i < truth.size(); ++i) truth_at[truth[i].t_ns] = i;
  for (const ReplayedTick& r : replayed) {
    const auto it = logged.find(r.t_ns);
    if (it == logged.end() || it->second.admittance_m != r.admittance_m) ++out.replay_mismatch_ticks;
  }
  if (out.replay_mismatch_ticks > 0) {
    out.warnings.push_back(path + ": the replayed admittance differs from the logged one on " +
                           std::to_string(out.replay_mismatch_ticks) +
                           " ticks (a log of another build?): the detector inputs read back are the replay's");
  }

  // The fall, as walk_loop.cpp finds it: the first tick past a fall criterion, and the start of the
  // tilt that led to it (a tilt past kLargeTilt_deg starts an excursion once the waist has been
  // back below half of it). /truth holds each tick's state before its simulation step, so the
  // tick a walk that stops on its fall (a sweep's, a probe's) meets the criterion is not logged:
  // a log ending before its duration is such a fall, at its end.
  {
    bool rearmed = true;
    double excursion_s = -1.0;
    for (const TruthSample& s : truth) {
      const double t_s = static_cast<double>(s.t_ns) * 1e-9;
      if (s.tilt_deg < 0.5 * app::kLargeTilt_deg) rearmed = true;
      if (s.tilt_deg > app::kLargeTilt_deg && rearmed) {
        rearmed = false;
        excursion_s = t_s;
        if (out.first_large_tilt_s < 0.0) out.first_large_tilt_s = t_s;
      }
      if (s.tilt_deg > app::kFallTilt_deg || s.waist_z_m < app::kFallWaistHeight_m) {
        out.fall_s = t_s;
        break;
      }
    }
    const recorder::MetadataRecord* md_run = app::find_metadata(metadata, app::MetadataNames::kRun);
    if (out.fall_s < 0.0 && md_run != nullptr && md_run->values.count("duration_s") > 0 && !replayed.empty()) {
      const double duration_s = std::strtod(md_run->values.at("duration_s").c_str(), nullptr);
      const double end_s = static_cast<double>(replayed.back().t_ns + kControlPeriod_ns) * 1e-9;
      if (std::isfinite(duration_s) && end_s < duration_s - 2.0 * kControlPeriod_s) out.fall_s = end_s;
    }
    if (out.fall_s >= 0.0) out.fall_start_s = excursion_s >= 0.0 && !rearmed ? excursion_s : out.fall_s;
    out.cut_s = out.first_large_tilt_s >= 0.0 ? out.first_large_tilt_s : out.fall_start_s;
  }
  auto set_truth = [&](SwingTick& t, std::uint64_t t_ns, int f) {
    const auto ts = truth_at.find(t_ns);
    if (ts == truth_at.end()) return;
    const TruthSample& s = truth[ts->second];
    const auto fi = static_cast<std::size_t>(f);
    t.truth = is_free(s, f) ? 0 : 1;
    t.truth_force_n = s.force_n[fi];
    t.truth_contacts = s.count[fi];
    t.waist_tilt_deg = s.tilt_deg;
  };

  // ---- swings --------------------------------------------------------------------------------
  const auto single = static_cast<std::int32_t>(controller::WalkPhase::kSingleSupport);
  std::array<int, 2> numbers{};
  for (std::size_t b = 0; b < replayed.size();) {
    const ReplayedTick& rb = replayed[b];
    if (rb.phase != single || rb.swing_foot < 0 || rb.swing_foot > 1) {
      ++b;
      continue;
    }
    const int f = rb.swing_foot;
    const auto fi = static_cast<std::size_t>(f);
    std::size_t e = b + 1;
    while (e < replayed.size() && replayed[e].phase == single && replayed[e].swing_foot == f &&
           replayed[e].t_ns - replayed[e - 1].t_ns == kControlPeriod_ns) {
      ++e;
    }
    Swing sw;
    sw.log = path;
    sw.foot = f;
    sw.number = numbers[fi]++;
    sw.lift_off_s = static_cast<double>(rb.t_ns) * 1e-9;
    sw.planned_landing_s = sw.lift_off_s + rb.single_support_s;
    std::map<std::uint64_t, int> index_of_ns;
    for (std::size_t k = b; k < e; ++k) {
      const ReplayedTick& r = replayed[k];
      const controller::DetectorInput& in = r.input[fi];
      SwingTick t;
      t.tick = r.t_ns / kControlPeriod_ns;
      t.time_s = static_cast<double>(r.t_ns) * 1e-9;
      t.airborne = in.airborne;
      t.descending = in.descending;
      t.horizontal_m = in.horizontal_m;
      t.vertical_n = in.vertical_n;
      t.contact_fz_n = in.contact_n.z();
      t.contact_n = in.contact_n;
      t.sole_m = r.sole_m[fi];
      t.command_m = r.swing_command_m;
      t.clear_of_ground = in.clear_of_ground;
      t.swing_velocity_m_s = in.swing_velocity_m_s;
      t.swing_acceleration_m_s2 = in.swing_acceleration_m_s2;
      const auto lt = logged.find(r.t_ns);
      if (lt != logged.end()) {
        for (int a = 0; a < 3; ++a) t.logged_state[static_cast<std::size_t>(a)] = lt->second.contact_state[3 * fi + static_cast<std::size_t>(a)] != 0.0;
      }
      set_truth(t, r.t_ns, f);
      index_of_ns[r.t_ns] = static_cast<int>(sw.ticks.size());
      sw.ticks.push_back(t);
    }
    for (std::size_t i = 0; i < sw.ticks.size(); ++i) {
      if (sw.ticks[i].airborne) {
        sw.first_airborne = static_cast<int>(i);
        break;
      }
    }
    // The extension: the ticks after the planned end while an acting controller would still watch.
    const int extension_ticks = sw.first_airborne < 0 ? 0 : controller::to_ticks(ctrl.params().reactive.max_extension_s);
    for (std::size_t k = e; k < replayed.size() && k < e + static_cast<std::size_t>(extension_ticks); ++k) {
      const ReplayedTick& r = replayed[k];
      if (r.swing_foot == f || r.t_ns - replayed[k - 1].t_ns != kControlPeriod_ns) break;
      SwingTick t;
      t.tick = r.t_ns / kControlPeriod_ns;
      t.time_s = static_cast<double>(r.t_ns) * 1e-9;
      t.extension = true;
      t.descending = true;
      t.vertical_n = r.input[fi].contact_n.z();  // not swinging: no acceleration taken out
      t.contact_fz_n = t.vertical_n;
      set_truth(t, r.t_ns, f);
      index_of_ns[r.t_ns] = static_cast<int>(sw.ticks.size());
      sw.ticks.push_back(t);
    }
    // The foot is off the ground from the first tick the truth shows it free, watched or not
    // yet (a block can be hit while the controller still waits for the lift-off clearance).
    if (sw.first_airborne >= 0) {
      for (std::size_t i = 0; i < sw.ticks.size() && !sw.ticks[i].extension; ++i) {
        if (sw.ticks[i].truth == 0) {
          sw.free_from = static_cast<int>(i);
          break;
        }
      }
    }
    for (const controller::Event& x : events) {
      if (x.foot != f) continue;
      if (x.kind != static_cast<int>(controller::EventKind::kHorizontalContact) &&
          x.kind != static_cast<int>(controller::EventKind::kHorizontalRelease)) {
        continue;
      }
      const auto t_ns = static_cast<std::uint64_t>(std::llround(x.t_s * 1e9));
      const auto it = index_of_ns.find(t_ns);
      if (it != index_of_ns.end()) sw.logged_events.push_back({it->second, x.axis, x.kind});
    }
    // A contact at lift-off: the truth shows the foot touching on a watched tick before it is free.
    if (sw.first_airborne >= 0) {
      const std::size_t end_i = sw.free_from >= 0 ? static_cast<std::size_t>(sw.free_from) : sw.ticks.size();
      for (std::size_t i = static_cast<std::size_t>(sw.first_airborne); i < end_i; ++i) {
        const SwingTick& t = sw.ticks[i];
        if (t.extension) break;
        if (t.airborne && t.truth == 1) {
          sw.lift_off_contact = true;
          break;
        }
      }
    }
    label_swing(sw, truth, index_of_ns, out.truth_period_s, options);
    if (out.cut_s >= 0.0) {
      for (std::size_t i = 0; i < sw.ticks.size(); ++i) {
        if (sw.ticks[i].time_s >= out.cut_s - 1e-9) {
          sw.cut_index = static_cast<int>(i);
          break;
        }
      }
    }
    if (sw.cut_index == 0 || (sw.cut_index > 0 && sw.first_airborne >= 0 && sw.cut_index <= sw.first_airborne)) {
      ++out.swings_cut;
    } else {
      out.swings.push_back(std::move(sw));
    }
    b = e;
  }
  return out;
}

// ---- re-detection ------------------------------------------------------------------------

Redetection redetect(const Swing& swing, const ContactDetectorParams& params) {
  Redetection r;
  ContactDetector det(params);
  det.reset(false);
  int watch = -1;
  for (std::size_t i = 0; i < swing.ticks.size(); ++i) {
    const SwingTick& t = swing.ticks[i];
    if (t.clear_of_ground && t.contact_fz_n < params.vertical_release_n) {
      watch = static_cast<int>(i);
      break;
    }
  }
  r.watch_start_moved = watch != swing.first_airborne;
  for (std::size_t i = 0; i < swing.ticks.size(); ++i) {
    const SwingTick& t = swing.ticks[i];
    if (t.extension && (r.vertical_index >= 0 || swing.first_airborne < 0)) break;
    if (!t.airborne && !t.extension) continue;
    const controller::ContactEvents ev = det.step(t.horizontal_m, t.vertical_n);
    for (int k = 0; k < ev.count; ++k) {
      const controller::ContactEvent& e = ev.event[static_cast<std::size_t>(k)];
      if (e.kind != controller::ContactEventKind::kDetected) continue;
      if (e.axis == controller::ContactAxis::kZ) {
        if (r.vertical_index < 0) r.vertical_index = static_cast<int>(i);
      } else if (r.horizontal_index < 0) {
        r.horizontal_index = static_cast<int>(i);
        r.horizontal_axis = static_cast<int>(e.axis);
      }
    }
  }
  return r;
}

RedetectionCheck check_redetection(const TuningLog& log) {
  RedetectionCheck c;
  auto note = [&](const Swing& sw, std::size_t i, const std::string& what) {
    if (!c.first_mismatch.empty()) return;
    c.first_mismatch = log.path + ": " + foot_name(sw.foot) + " swing " + std::to_string(sw.number) + ", tick " +
                       std::to_string(i < sw.ticks.size() ? sw.ticks[i].tick : 0) + ": " + what;
  };
  for (const Swing& sw : log.swings) {
    ++c.swings;
    ContactDetector det(log.current);
    det.reset(false);
    std::vector<std::array<int, 3>> events;
    for (std::size_t i = 0; i < sw.ticks.size(); ++i) {
      const SwingTick& t = sw.ticks[i];
      if (t.extension) break;  // not watched by the logged controller
      bool vertical_now = false;
      if (t.airborne) {
        const controller::ContactEvents ev = det.step(t.horizontal_m, t.vertical_n);
        for (int k = 0; k < ev.count; ++k) {
          const controller::ContactEvent& e = ev.event[static_cast<std::size_t>(k)];
          if (e.axis == controller::ContactAxis::kZ) {
            vertical_now = vertical_now || e.kind == controller::ContactEventKind::kDetected;
            continue;
          }
          events.push_back({static_cast<int>(i), static_cast<int>(e.axis),
                            static_cast<int>(e.kind == controller::ContactEventKind::kDetected
                                                 ? controller::EventKind::kHorizontalContact
                                                 : controller::EventKind::kHorizontalRelease)});
        }
      }
      // A controller that acts on its detection ends the swing at a vertical one (its detector
      // is reset at that tick's landing): compared up to there.
      if (vertical_now && !log.observe_only) break;
      ++c.ticks;
      const std::array<bool, 3> state = {det.horizontal_contact(0), det.horizontal_contact(1), det.vertical_contact()};
      if (state != t.logged_state) {
        ++c.mismatched_ticks;
        note(sw, i, std::string("re-detected state (x, y, z) = (") + (state[0] ? "1" : "0") + ", " + (state[1] ? "1" : "0") +
                        ", " + (state[2] ? "1" : "0") + "), logged (" + (t.logged_state[0] ? "1" : "0") + ", " +
                        (t.logged_state[1] ? "1" : "0") + ", " + (t.logged_state[2] ? "1" : "0") + ")");
      }
    }
    const std::size_t n = std::min(events.size(), sw.logged_events.size());
    std::size_t same = 0;
    for (std::size_t k = 0; k < n; ++k) same += events[k] == sw.logged_events[k] ? 1 : 0;
    const std::size_t diff = std::max(events.size(), sw.logged_events.size()) - same;
    if (diff > 0 && log.observe_only) {
      c.mismatched_events += diff;
      note(sw, 0, std::to_string(events.size()) + " re-detected horizontal events, " +
                      std::to_string(sw.logged_events.size()) + " logged, " + std::to_string(same) + " the same");
    }
  }
  return c;
}

// ---- scoring -----------------------------------------------------------------------------

SwingScore score(const Swing& swing, const Redetection& r, Signal signal) {
  SwingScore s;
  s.has_free = scored(swing, signal);
  if (swing.contact.kind == ContactKind::kNeverFree) return s;
  const int d = signal == Signal::kHorizontal ? r.horizontal_index : r.vertical_index;
  // A crossing at or before the last tick the truth shows free came before any true contact.
  const int last_free = swing.contact.tick_index >= 0 ? swing.contact.last_free_index : static_cast<int>(swing.ticks.size()) - 1;
  s.target = signal == Signal::kHorizontal ? is_collision_target(swing) : is_landing_target(swing);
  if (d < 0) return s;
  if (signal == Signal::kHorizontal && s.has_free && !s.target && d > last_free &&
      d <= scored_range(swing, signal).second && !swing.ticks[static_cast<std::size_t>(d)].extension) {
    s.false_detection = true;  // on the landing's impact: the closed loop reacts to it as a collision
    return s;
  }
  if (d <= last_free) {
    if (signal == Signal::kHorizontal && s.has_free && swing.free_from >= 0 && d < swing.free_from &&
        !swing.ticks[static_cast<std::size_t>(d)].extension && (swing.cut_index < 0 || d < swing.cut_index)) {
      s.false_detection = true;  // against the ground the sole leaves: not an obstacle
    } else if (swing.free_from < 0 || d < swing.free_from) {
      s.crossing_in_contact = true;
    } else if (swing.cut_index >= 0 && d >= swing.cut_index) {
      s.crossing_after_cut = true;
    } else if (swing.ticks[static_cast<std::size_t>(d)].extension) {
      s.crossing_on_extension = true;
    } else {
      s.false_detection = s.has_free;
    }
    return s;
  }
  if (s.target) {
    s.detected = true;
    s.delay_s = swing.ticks[static_cast<std::size_t>(d)].time_s - swing.contact.time_s;
  }
  return s;
}

namespace {

// A target whose first crossing came before its contact (falsely, in an earlier contact, or on
// the probe's extension, or after the cut) has no delay to measure.
bool delay_measured(const SwingScore& s) {
  return s.target && !s.false_detection && !s.crossing_in_contact && !s.crossing_on_extension && !s.crossing_after_cut;
}

}  // namespace

ScoreSummary summarise(const std::vector<const Swing*>& swings, const ContactDetectorParams& params, Signal signal) {
  ScoreSummary out;
  std::vector<double> delays_ms;
  for (const Swing* sw : swings) {
    const Redetection r = redetect(*sw, params);
    const SwingScore s = score(*sw, r, signal);
    if (r.watch_start_moved) ++out.watch_start_moved;
    if (s.crossing_in_contact) ++out.crossings_in_contact;
    if (s.crossing_on_extension) ++out.crossings_on_extension;
    if (s.crossing_after_cut) ++out.crossings_after_cut;
    if (s.has_free) {
      ++out.swings;
      if (s.false_detection) ++out.false_detections;
    }
    if (delay_measured(s)) {
      ++out.targets;
      if (s.detected) {
        ++out.detected;
        delays_ms.push_back(1e3 * s.delay_s);
      } else {
        ++out.missed;
      }
    }
  }
  out.false_per_1000 = out.swings > 0 ? 1000.0 * static_cast<double>(out.false_detections) / static_cast<double>(out.swings) : 0.0;
  out.delay_median_ms = sorted_quantile(delays_ms, 0.5);
  out.delay_p90_ms = sorted_quantile(delays_ms, 0.9);
  out.delay_max_ms = delays_ms.empty() ? kNaN : *std::max_element(delays_ms.begin(), delays_ms.end());
  return out;
}

std::vector<FalseCrossing> false_crossings(const std::vector<const Swing*>& swings, const ContactDetectorParams& params,
                                           Signal signal) {
  std::vector<FalseCrossing> out;
  for (const Swing* sw : swings) {
    const Redetection r = redetect(*sw, params);
    if (!score(*sw, r, signal).false_detection) continue;
    const bool h = signal == Signal::kHorizontal;
    const SwingTick& t = sw->ticks[static_cast<std::size_t>(h ? r.horizontal_index : r.vertical_index)];
    out.push_back({sw->log, sw->foot, sw->number, t.time_s, t.time_s - sw->lift_off_s,
                   h ? std::fabs(t.horizontal_m[r.horizontal_axis]) : t.vertical_n, t.waist_tilt_deg});
  }
  return out;
}

double free_swing_maximum(const Swing& swing, Signal signal, int detect_ticks) {
  assert(detect_ticks >= 1);
  if (!scored(swing, signal)) return kNaN;
  const auto [first, last] = scored_range(swing, signal);
  const int axes = signal == Signal::kHorizontal ? 2 : 1;
  double best = -kInf;
  for (int j = 0; j < axes; ++j) {
    // The detector confirms after detect_ticks consecutive ticks at or above the threshold: the
    // largest value held that long is the largest minimum over a window of consecutive watched ticks.
    std::vector<double> run;
    for (int i = first; i <= last; ++i) {
      const SwingTick& t = swing.ticks[static_cast<std::size_t>(i)];
      if (t.extension || !watched(t, signal)) {
        run.clear();
        continue;
      }
      run.push_back(signal == Signal::kHorizontal ? std::fabs(t.horizontal_m[j]) : t.vertical_n);
      if (static_cast<int>(run.size()) >= detect_ticks) {
        best = std::max(best, *std::min_element(run.end() - detect_ticks, run.end()));
      }
    }
  }
  return best;
}

// ---- fits --------------------------------------------------------------------------------

void FitOptions::validate() const {
  range("cauchy_scale", cauchy_scale, 0.0, 100.0, true);
  range("censor_quantile", censor_quantile, 0.0, 0.9);
  range("min_swings", static_cast<double>(min_swings), 4.0, 1e9);
  range("max_iterations", max_iterations, 1.0, 10000.0);
}

double TailFit::cdf(double m) const {
  double log_t = 0.0;
  if (!gev_log_t((m - location) / scale, shape, &log_t)) return shape > 0.0 ? 0.0 : 1.0;  // below / above the support
  return std::exp(-std::exp(log_t));
}

double TailFit::quantile(double p) const {
  assert(p > 0.0 && p < 1.0);
  const double y = -std::log(p);  // t(m) = y
  if (std::fabs(shape) < 1e-8) return location - scale * std::log(y);
  return location + scale * (std::pow(y, -shape) - 1.0) / shape;
}

double TailFit::false_probability(double theta) const {
  // P(M >= theta) = 1 - exp(-t): expm1 keeps the far tail's small probabilities exact.
  double log_t = 0.0;
  const double above = gev_log_t((theta - location) / scale, shape, &log_t) ? -std::expm1(-std::exp(log_t))
                                                                            : (shape > 0.0 ? 1.0 : 0.0);
  return watched_fraction * above;
}

TailFit fit_tail(const std::vector<double>& maxima, std::size_t unwatched, const std::string& what, const FitOptions& options) {
  options.validate();
  if (maxima.size() < options.min_swings) {
    throw InputError(what + ": " + std::to_string(maxima.size()) + " free-swing maxima (scored swings watching a free tick), "
                     "expected at least " + std::to_string(options.min_swings) + " (more probe walks)");
  }
  for (std::size_t i = 0; i < maxima.size(); ++i) {
    if (!std::isfinite(maxima[i])) throw InputError(what + ": free-swing maximum " + std::to_string(i) + " is not finite");
  }
  TailFit fit;
  fit.swings = maxima.size();
  fit.unwatched = unwatched;
  fit.watched_fraction = static_cast<double>(maxima.size()) / static_cast<double>(maxima.size() + unwatched);
  // Standardised data: the solver works on numbers of order one whatever the unit.
  std::vector<double> sorted(maxima);
  std::sort(sorted.begin(), sorted.end());
  const double centre = sorted_quantile(sorted, 0.5);
  const double spread = safe_scale(robust_spread(sorted), safe_scale(sorted.back() - sorted.front(), 1.0));
  std::vector<double> x(maxima.size());
  double mean = 0.0, sq = 0.0;
  for (std::size_t i = 0; i < maxima.size(); ++i) {
    x[i] = (maxima[i] - centre) / spread;
    mean += x[i];
  }
  mean /= static_cast<double>(x.size());
  for (double v : x) sq += (v - mean) * (v - mean);
  const double sd = std::max(std::sqrt(sq / static_cast<double>(x.size())), 1e-3);
  // Start: the Gumbel of the same mean and variance, with a slightly heavy tail (xi = 0.1), its
  // location moved down until every maximum is inside the support.
  const double sigma0 = std::sqrt(6.0) * sd / M_PI;
  double p[3] = {mean - 0.5772 * sigma0, std::log(sigma0), std::atanh((0.1 - 0.25) / 0.75)};
  // The tail only: the maxima at or below the censor_quantile level enter by their number (a
  // mixture below it, e.g. walks with and without sensor noise, does not bend the tail's fit).
  std::vector<double> above;
  double level = -kInf;
  if (options.censor_quantile > 0.0) {
    level = (sorted_quantile(sorted, options.censor_quantile) - centre) / spread;
    for (double v : x) {
      if (v > level) above.push_back(v);
    }
  } else {
    above = x;
  }
  fit.censor_level = options.censor_quantile > 0.0 ? centre + spread * level : -kInf;
  fit.censored = x.size() - above.size();
  const GevNegLogLikelihood nll(&above, level, static_cast<double>(fit.censored));
  for (int k = 0; k < 60; ++k) {
    double c = 0.0;
    if (nll(p, &c) && std::isfinite(c)) break;
    p[1] += std::log(2.0);
  }
  ceres::GradientProblemSolver::Options so;
  so.max_num_iterations = options.max_iterations;
  so.logging_type = ceres::SILENT;
  so.minimizer_progress_to_stdout = false;
  so.function_tolerance = 1e-12;
  so.gradient_tolerance = 1e-10;
  so.parameter_tolerance = 1e-12;
  ceres::GradientProblem problem(new ceres::AutoDiffFirstOrderFunction<GevNegLogLikelihood, 3>(
      new GevNegLogLikelihood(&above, level, static_cast<double>(fit.censored))));
  ceres::GradientProblemSolver::Summary summary;
  ceres::Solve(so, problem, p, &summary);
  fit.converged = summary.termination_type == ceres::CONVERGENCE;
  fit.location = centre + spread * p[0];
  fit.scale = spread * std::exp(p[1]);
  fit.shape = gev_shape(p[2]);
  // Per swing and in the data's units (the standardisation adds log(spread) to each density term;
  // the censored terms are probabilities).
  fit.neg_log_likelihood =
      (summary.final_cost + static_cast<double>(above.size()) * std::log(spread)) / static_cast<double>(x.size());
  return fit;
}

RiseFit fit_rise(const std::vector<RiseSample>& samples, const std::string& what, const FitOptions& options) {
  options.validate();
  std::vector<int> ids;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const RiseSample& s = samples[i];
    if (!std::isfinite(s.tau_s) || !std::isfinite(s.rise)) {
      throw InputError(what + ": rise sample " + std::to_string(i) + " is not finite");
    }
    ids.push_back(s.contact);
  }
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  if (ids.empty() || samples.size() < 3) {
    throw InputError(what + ": " + std::to_string(ids.size()) + " true contacts with " + std::to_string(samples.size()) +
                     " samples after them, expected at least 1 contact and 3 samples (probe walks that hit something)");
  }
  RiseFit fit;
  fit.samples = samples.size();
  fit.contacts = ids.size();
  // Start: the jump from the first samples, the plateau from the highest, the rate from the
  // samples in between (least squares through the jump).
  std::vector<double> first, all;
  double tau_max = 0.0;
  for (const RiseSample& s : samples) {
    all.push_back(s.rise);
    if (s.tau_s < 1e-9) first.push_back(s.rise);
    tau_max = std::max(tau_max, s.tau_s);
  }
  const double j0 = first.empty() ? sorted_quantile(all, 0.1) : sorted_quantile(first, 0.5);
  const double top0 = std::max(j0, sorted_quantile(all, 0.9));
  double num = 0.0, den = 0.0;
  for (const RiseSample& s : samples) {
    if (s.rise >= top0 || s.tau_s <= 0.0) continue;
    num += s.tau_s * (s.rise - j0);
    den += s.tau_s * s.tau_s;
  }
  const double scale = safe_scale(robust_spread(all), safe_scale(top0 - j0, 1.0));
  double p[3] = {j0, den > 0.0 ? std::max(0.0, num / den) : 0.0, top0 - j0};
  if (!(p[1] > 0.0)) p[1] = (top0 - j0) / std::max(tau_max, kControlPeriod_s);
  {
    ceres::Problem::Options po;
    po.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
    ceres::Problem problem(po);
    ceres::CauchyLoss loss(options.cauchy_scale);
    for (const RiseSample& s : samples) {
      problem.AddResidualBlock(new ceres::AutoDiffCostFunction<RiseResidual, 1, 3>(new RiseResidual(s.rise, s.tau_s, scale)),
                               &loss, p);
    }
    problem.SetParameterLowerBound(p, 1, 0.0);
    problem.SetParameterLowerBound(p, 2, 0.0);
    ceres::Solver::Summary summary;
    ceres::Solve(solver_options(options.max_iterations), &problem, &summary);
    fit.converged = summary.termination_type == ceres::CONVERGENCE;
  }
  fit.jump = p[0];
  fit.rate_per_s = p[1];
  fit.plateau = p[0] + p[2];
  double sq = 0.0;
  for (const RiseSample& s : samples) {
    const double r = s.rise - fit.rise(s.tau_s);
    fit.residuals.push_back(r);
    sq += r * r;
  }
  fit.residual_rms = std::sqrt(sq / static_cast<double>(samples.size()));
  return fit;
}

// ---- the choice --------------------------------------------------------------------------

double predicted_false_per_1000(const SignalModel& m, double theta) { return 1000.0 * m.tail.false_probability(theta); }

double empirical_false_per_1000(const SignalModel& m, double theta) {
  if (m.swing_maxima.empty()) return 0.0;
  std::size_t n = 0;
  for (double v : m.swing_maxima) n += v >= theta ? 1 : 0;
  return 1000.0 * static_cast<double>(n) / static_cast<double>(m.swing_maxima.size());
}

double predicted_mean_delay_s(const SignalModel& m, double theta) {
  if (m.contacts.empty()) return kNaN;
  double sum = 0.0;
  const double T = m.tick_s;
  for (const ContactForDelay& c : m.contacts) {
    const double need = theta - c.level_before;
    double n = 0.0;
    if (need > m.rise.jump) {
      if (!(need <= m.rise.plateau) || !(m.rise.rate_per_s > 0.0)) return kInf;
      n = std::ceil((need - m.rise.jump) / (m.rise.rate_per_s * T) - 1e-9);
    }
    sum += c.wait_s + (n + static_cast<double>(m.detect_ticks - 1)) * T;
  }
  return sum / static_cast<double>(m.contacts.size());
}

void ChoiceOptions::validate() const {
  range("max_false_per_1000", max_false_per_1000, 0.0, 1000.0);
  if (!(release_quantile > 0.5 && release_quantile < 1.0)) {
    throw InputError("release_quantile = " + fmt("%g", release_quantile) + ": expected a number in (0.5, 1)");
  }
  range("release_min_fraction", release_min_fraction, 0.0, 1.0);
  range("release_max_fraction", release_max_fraction, release_min_fraction, 1.0);
  if (!(std::isfinite(search_min) && std::isfinite(search_max) && search_max > search_min)) {
    throw InputError("search_min = " + fmt("%g", search_min) + ", search_max = " + fmt("%g", search_max) +
                     ": expected finite numbers with search_max > search_min");
  }
  range("tolerance", tolerance, 0.0, search_max - search_min, true);
}

namespace {

// The release of a threshold chosen from the tail model: the release_quantile of the swing
// maxima, clamped to its fractions of the threshold.
double model_release(const SignalModel& m, const ChoiceOptions& o, double detect) {
  return std::clamp(m.tail.quantile(o.release_quantile), o.release_min_fraction * detect, o.release_max_fraction * detect);
}

}  // namespace

ThresholdChoice choose_threshold(const SignalModel& m, const ChoiceOptions& o) {
  o.validate();
  ThresholdChoice c;
  const double bound = o.max_false_per_1000;
  double lo = o.search_min, hi = o.search_max;
  if (predicted_false_per_1000(m, lo) <= bound) {
    c.detect = lo;
  } else if (predicted_false_per_1000(m, hi) > bound) {
    c.detect = hi;
    c.feasible = false;
  } else {
    while (hi - lo > o.tolerance) {  // invariant: lo infeasible, hi feasible
      const double mid = 0.5 * (lo + hi);
      (predicted_false_per_1000(m, mid) <= bound ? hi : lo) = mid;
    }
    c.detect = hi;
  }
  c.release = model_release(m, o, c.detect);
  c.predicted_false_per_1000 = predicted_false_per_1000(m, c.detect);
  c.predicted_mean_delay_s = predicted_mean_delay_s(m, c.detect);
  return c;
}

// ---- the whole tuning --------------------------------------------------------------------

void TuningOptions::validate() const {
  label.validate();
  fit.validate();
  range("max_false_per_1000", max_false_per_1000, 0.0, 1000.0);
  range("rise_window_s", rise_window_s, 0.0, 1.0, true);
  range("curve_points", curve_points, 3.0, 1000.0);
}

namespace {

// The data of one signal over all swings: the scored swings' maxima, the contacts and their rise samples.
SignalModel build_model(Signal signal, const std::vector<const Swing*>& swings, const TuningOptions& o,
                        const ContactDetectorParams& current, std::vector<RiseSample>* rise) {
  SignalModel m;
  m.signal = signal;
  m.tick_s = kControlPeriod_s;
  m.detect_ticks = signal == Signal::kHorizontal ? current.horizontal_detect_ticks : current.vertical_detect_ticks;
  int contact_id = 0;
  for (const Swing* sw : swings) {
    // Every scored swing can detect falsely, also one whose free ticks the vertical test does not
    // watch (-inf: it cannot cross).
    const double top = free_swing_maximum(*sw, signal, m.detect_ticks);
    if (!std::isnan(top)) m.swing_maxima.push_back(top);
    const bool target = signal == Signal::kHorizontal ? is_collision_target(*sw) : is_landing_target(*sw);
    if (!target || sw->contact.last_free_index < 0) continue;
    if (sw->contact.impact_speed_m_s < kMinImpactSpeed_m_s) continue;
    // The signal rises from the contact, or from the first tick the test watches after it (a
    // block hit during the lift-off is seen once the foot is airborne: the wait adds to the delay).
    std::size_t start = static_cast<std::size_t>(sw->contact.tick_index);
    while (start < sw->ticks.size() && !watched(sw->ticks[start], signal)) ++start;
    if (start >= sw->ticks.size()) continue;
    const SwingTick& before = sw->ticks[start - 1];  // start > last_free_index >= 0
    const double level = !watched(before, signal) ? 0.0 : (signal == Signal::kHorizontal ? horizontal_signal(before) : before.vertical_n);
    const double t0 = sw->ticks[start].time_s;
    m.contacts.push_back({level, t0 - sw->contact.time_s});
    double running = -kInf;
    for (std::size_t i = start; i < sw->ticks.size(); ++i) {
      const SwingTick& t = sw->ticks[i];
      const double tau = t.time_s - t0;
      if (tau > o.rise_window_s + 1e-9 || !watched(t, signal)) break;
      running = std::max(running, (signal == Signal::kHorizontal ? horizontal_signal(t) : t.vertical_n) - level);
      rise->push_back({tau, running, contact_id});
    }
    ++contact_id;
  }
  return m;
}

// FNV-1a of what the scoring reads of a swing: two probe walks of one noise seed are the same
// walk up to where their scenarios differ (a phase-map cell's block comes at one swing), and
// their swings before it are the same swing twice.
std::uint64_t swing_hash(const Swing& sw) {
  std::uint64_t h = 1469598103934665603ull;
  auto add = [&h](const void* p, std::size_t n) {
    const auto* b = static_cast<const unsigned char*>(p);
    for (std::size_t i = 0; i < n; ++i) h = (h ^ b[i]) * 1099511628211ull;
  };
  add(&sw.foot, sizeof sw.foot);
  add(&sw.cut_index, sizeof sw.cut_index);
  for (const SwingTick& t : sw.ticks) {
    add(&t.tick, sizeof t.tick);
    const double v[4] = {t.horizontal_m.x(), t.horizontal_m.y(), t.vertical_n, t.contact_fz_n};
    add(v, sizeof v);
    const int f[5] = {t.airborne, t.descending, t.extension, t.clear_of_ground, t.truth};
    add(f, sizeof f);
  }
  return h;
}

// x rounded up to a multiple of 1 / per_unit, as the decimal the snippet prints parses back.
double ceil_to(double x, double per_unit) { return std::ceil(x * per_unit - 1e-9) / per_unit; }

// The release of a threshold chosen from the re-detected curve: at the logs' ratio of release to
// threshold, rounded up, at most the threshold.
double curve_release(const ContactDetectorParams& current, Signal signal, double detect, double step) {
  const double ratio = signal == Signal::kHorizontal ? current.horizontal_release_m / current.horizontal_detect_m
                                                     : current.vertical_release_n / current.vertical_detect_n;
  return std::min(detect, ceil_to(ratio * detect, step));
}

}  // namespace

// ---- choosing from the re-detected curve ------------------------------------------------------

// The smallest such threshold: the fastest detection, the fewest contacts missed.
void choose_from_curve(SignalTuning& st, double step, const controller::ContactDetectorParams& current) {
  int from = -1;
  for (int k = static_cast<int>(st.curve.size()) - 1; k >= 0; --k) {
    const ScoreSummary& m = st.curve[static_cast<std::size_t>(k)].measured;
    if (m.false_detections != 0) break;
    from = k;
  }
  if (from < 0) return;
  ThresholdChoice& c = st.choice;
  c.detect = ceil_to(st.curve[static_cast<std::size_t>(from)].threshold, step);
  c.release = curve_release(current, st.signal, c.detect, step);
  c.predicted_false_per_1000 = predicted_false_per_1000(st.model, c.detect);
  c.predicted_mean_delay_s = predicted_mean_delay_s(st.model, c.detect);
  c.feasible = true;
  c.from_curve = true;
  const int n = st.curve[static_cast<std::size_t>(from)].measured.swings;
  c.false_bound_95_per_1000 = n > 0 ? 3000.0 / static_cast<double>(n) : kInf;
}



namespace {

ContactDetectorParams with_threshold(ContactDetectorParams p, Signal signal, double th) {
  if (signal == Signal::kHorizontal) {
    p.horizontal_detect_m = th;
    p.horizontal_release_m = std::min(p.horizontal_release_m, th);
  } else {
    p.vertical_detect_n = th;
    p.vertical_release_n = std::min(p.vertical_release_n, th);
  }
  return p;
}

// x rounded down to a multiple of 1 / per_unit.
double floor_to(double x, double per_unit) { return std::floor(x * per_unit + 1e-9) / per_unit; }

}  // namespace

double delay_edge(const std::vector<const Swing*>& swings, const ContactDetectorParams& base, Signal signal, double from,
                  double to, double tolerance) {
  if (!(tolerance > 0.0)) throw std::invalid_argument("delay_edge: tolerance must be > 0");
  // The contacts measured at `from`: their swing and delay.
  std::vector<std::pair<const Swing*, double>> measured;
  {
    const ContactDetectorParams p = with_threshold(base, signal, from);
    for (const Swing* sw : swings) {
      const SwingScore s = score(*sw, redetect(*sw, p), signal);
      if (delay_measured(s) && s.detected) {
        measured.emplace_back(sw, s.delay_s);
      }
    }
  }
  auto same = [&](double th) {
    const ContactDetectorParams p = with_threshold(base, signal, th);
    for (const auto& [sw, delay] : measured) {
      const SwingScore s = score(*sw, redetect(*sw, p), signal);
      if (!s.detected || s.delay_s != delay) return false;
    }
    return true;
  };
  if (to <= from) return from;
  if (same(to)) return to;
  double lo = from, hi = to;  // invariant: same(lo), !same(hi)
  while (hi - lo > tolerance) {
    const double mid = 0.5 * (lo + hi);
    (same(mid) ? lo : hi) = mid;
  }
  return lo;
}

ThresholdTuning tune_thresholds(const std::vector<std::string>& paths, const TuningOptions& options) {
  options.validate();
  if (paths.empty()) throw InputError("tune thresholds: no logs given (expected one or more probe logs of `biped tune record`)");
  std::vector<TuningLog> logs;
  for (const std::string& p : paths) logs.push_back(read_tuning_log(p, options.label));
  return tune_thresholds(logs, options);
}

ThresholdTuning tune_thresholds(const std::vector<TuningLog>& logs, const TuningOptions& options) {
  options.validate();
  if (logs.empty()) throw InputError("tune thresholds: no logs given (expected one or more probe logs of `biped tune record`)");
  ThresholdTuning t;
  t.max_false_per_1000 = options.max_false_per_1000;
  const TuningLog& first = logs.front();
  t.robot = first.robot;
  t.current = first.current;
  std::vector<const Swing*> swings;
  std::set<std::uint64_t> seen;
  for (const TuningLog& log : logs) {
    t.logs.push_back(log.path);
    if (log.robot != first.robot) {
      throw InputError(log.path + ": robot " + log.robot + " differs from " + first.path + "'s " + first.robot +
                       ": thresholds are tuned for one robot at a time");
    }
    const ContactDetectorParams& a = log.current;
    const ContactDetectorParams& b = first.current;
    auto same = [&](const char* key, double x, double y) {
      if (x == y) return;
      throw InputError(log.path + ": controller.reactive." + key + " = " + fmt("%.17g", x) + " differs from " + first.path +
                       "'s " + fmt("%.17g", y) + ": the logs' current thresholds must be the same");
    };
    same("horizontal_detect_m", a.horizontal_detect_m, b.horizontal_detect_m);
    same("horizontal_release_m", a.horizontal_release_m, b.horizontal_release_m);
    same("vertical_detect_n", a.vertical_detect_n, b.vertical_detect_n);
    same("vertical_release_n", a.vertical_release_n, b.vertical_release_n);
    same("horizontal_release_ticks", a.horizontal_release_ticks, b.horizontal_release_ticks);
    same("min_hold_ticks", a.min_hold_ticks, b.min_hold_ticks);
    if (!log.observe_only) {
      throw InputError(log.path + ": controller.reactive.observe_only = false: after a detection the controller reacted, "
                                  "so the logged signals are not what a detection at another threshold would have seen; "
                                  "record probe logs with `biped tune record`");
    }
    bool any_free = false;
    for (const Swing& sw : log.swings) {
      const auto [lo, hi] = free_range(sw);
      any_free = any_free || lo <= hi;
    }
    if (!any_free && log.swings_cut == 0) {
      throw InputError(log.path + ": no free-swing samples (no single support in which the detector watched the foot "
                                  "while /truth shows it free): a standing log, or a walk without steps?");
    }
    if (log.fall_s >= 0.0) ++t.labels.logs_fell;
    if (log.first_large_tilt_s >= 0.0) ++t.labels.logs_tilted;
    t.labels.cut += log.swings_cut;
    if (!any_free) {
      t.warnings.push_back(log.path + ": every swing reaches its first large tilt or fall (" + fmt("%.3f", log.cut_s) +
                           " s): nothing of this log is used");
    }
    t.truth_period_s = std::max(t.truth_period_s, log.truth_period_s);
    for (const std::string& w : log.warnings) t.warnings.push_back(w);
    for (const Swing& sw : log.swings) {
      if (!seen.insert(swing_hash(sw)).second) {
        ++t.labels.duplicates;
        continue;
      }
      swings.push_back(&sw);
      ++t.labels.swings;
      if (sw.lift_off_contact) ++t.labels.lift_off_contact;
      if (sw.cut_index >= 0) ++t.labels.truncated;
      switch (sw.contact.kind) {
        case ContactKind::kNeverFree: ++t.labels.never_free; break;
        case ContactKind::kNone: ++t.labels.none; break;
        case ContactKind::kCollision: ++t.labels.collision; break;
        case ContactKind::kEarlyLanding: ++t.labels.early; break;
        case ContactKind::kOnTimeLanding: ++t.labels.on_time; break;
        case ContactKind::kLateLanding: ++t.labels.late; break;
      }
    }
    t.checks.push_back(check_redetection(log));
  }
  if (t.truth_period_s > kControlPeriod_s + 1e-12) {
    t.warnings.push_back("/truth every " + fmt("%.0f", t.truth_period_s * 1e3) +
                         " ms: true contact times, hence delays, are known only to that (`biped tune record` logs it every tick)");
  }

  t.tuned = t.current;
  for (int si = 0; si < 2; ++si) {
    const Signal sig = static_cast<Signal>(si);
    SignalTuning& st = t.signals[static_cast<std::size_t>(si)];
    st.signal = sig;
    const bool h = sig == Signal::kHorizontal;
    st.key_detect = h ? "controller.reactive.horizontal_detect_m" : "controller.reactive.vertical_detect_n";
    st.key_release = h ? "controller.reactive.horizontal_release_m" : "controller.reactive.vertical_release_n";
    st.unit = h ? "m" : "N";
    st.current_detect = h ? t.current.horizontal_detect_m : t.current.vertical_detect_n;
    st.current_release = h ? t.current.horizontal_release_m : t.current.vertical_release_n;
    std::vector<RiseSample> rise;
    st.model = build_model(sig, swings, options, t.current, &rise);
    {
      std::vector<double> maxima;
      std::size_t unwatched = 0;
      for (double v : st.model.swing_maxima) (std::isfinite(v) ? maxima.push_back(v) : static_cast<void>(++unwatched));
      st.model.tail = fit_tail(maxima, unwatched,
                               h ? "horizontal |x_c| in free swing (largest per swing)" : "vertical F_z in free swing (largest per swing, descending)",
                               options.fit);
      std::sort(maxima.begin(), maxima.end());
      for (std::size_t i = 0; i < maxima.size(); ++i) {
        const double pp = (static_cast<double>(i) + 0.5) / static_cast<double>(maxima.size());
        st.tail_quantiles.push_back({st.model.tail.quantile(pp), maxima[i]});
      }
    }
    st.model.rise = fit_rise(rise, h ? "horizontal x_c after a collision" : "vertical F_z after a landing", options.fit);
    for (std::size_t i = 0; i < rise.size(); ++i) st.rise_residuals.push_back({1e3 * rise[i].tau_s, st.model.rise.residuals[i]});

    ChoiceOptions co;
    co.max_false_per_1000 = options.max_false_per_1000;
    // The horizontal displacement saturates at the admittance's limit; forces above a few
    // hundred newtons are the robot's weight.
    co.search_min = h ? 1e-4 : 1.0;
    co.search_max = h ? 0.04 : 500.0;
    co.tolerance = h ? 1e-6 : 1e-3;
    const double step = h ? 1e4 : 2.0;  // 0.1 mm, 0.5 N: rounded up, so still within the bound
    st.choice = choose_threshold(st.model, co);
    st.choice.detect = std::min(co.search_max, ceil_to(st.choice.detect, step));
    st.choice.release = std::min(st.choice.detect, ceil_to(st.choice.release, step));
    st.choice.predicted_false_per_1000 = predicted_false_per_1000(st.model, st.choice.detect);
    st.choice.predicted_mean_delay_s = predicted_mean_delay_s(st.model, st.choice.detect);
    st.current_predicted_false_per_1000 = predicted_false_per_1000(st.model, st.current_detect);
    st.current_predicted_mean_delay_ms = 1e3 * predicted_mean_delay_s(st.model, st.current_detect);
    // The curve: one threshold changed at a time, the log's release kept (the release moves the
    // start of the vertical watch, not the first crossing).
    // From where half the swings cross (the tail model checked against re-detection where it
    // counts many) to twice the larger of the two thresholds.
    const double lo = std::max(co.search_min, std::min({0.5 * st.current_detect, 0.5 * st.choice.detect, st.model.tail.quantile(0.5)}));
    const double hi = 2.0 * std::max(st.current_detect, st.choice.detect);
    for (int k = 0; k < options.curve_points; ++k) {
      // Spaced geometrically: as many points where the swing maxima lie as over the delays' range.
      const double th = lo * std::pow(hi / lo, static_cast<double>(k) / static_cast<double>(options.curve_points - 1));
      const ContactDetectorParams p = with_threshold(t.current, sig, th);
      CurvePoint cp;
      cp.threshold = th;
      cp.predicted_false_per_1000 = predicted_false_per_1000(st.model, th);
      cp.predicted_mean_delay_ms = 1e3 * predicted_mean_delay_s(st.model, th);
      cp.measured = summarise(swings, p, sig);
      const double n = static_cast<double>(cp.measured.swings);
      const double q = cp.predicted_false_per_1000 / 1000.0;
      const double count = static_cast<double>(cp.measured.false_detections);
      const double sd = std::sqrt(n * q * (1.0 - q));
      cp.false_z = sd > 0.0 ? (count - n * q) / sd : (count == n * q ? 0.0 : kInf);
      // Below the censoring level the model holds the number of maxima there, not their law.
      if (th >= st.model.tail.censor_level) st.max_abs_false_z = std::max(st.max_abs_false_z, std::fabs(cp.false_z));
      st.curve.push_back(cp);
    }
    if (st.max_abs_false_z > kTailMisfitZ) choose_from_curve(st, step, t.current);
    // Between the fastest threshold within the bound and the largest one as fast on every
    // contact measured there: the middle on a log scale (ThresholdChoice::delay_edge).
    if (st.choice.feasible) {
      ThresholdChoice& c = st.choice;
      c.false_edge = c.detect;
      c.delay_edge = delay_edge(swings, t.current, sig, c.false_edge, co.search_max, co.tolerance);
      const double top = std::max(c.false_edge, floor_to(c.delay_edge, step));
      c.detect = std::clamp(std::round(std::sqrt(c.false_edge * c.delay_edge) * step) / step, c.false_edge, top);
      c.release = c.from_curve ? curve_release(t.current, sig, c.detect, step)
                               : std::min(c.detect, ceil_to(model_release(st.model, co, c.detect), step));
      c.predicted_false_per_1000 = predicted_false_per_1000(st.model, c.detect);
      c.predicted_mean_delay_s = predicted_mean_delay_s(st.model, c.detect);
    }
    if (h) {
      t.tuned.horizontal_detect_m = st.choice.detect;
      t.tuned.horizontal_release_m = st.choice.release;
    } else {
      t.tuned.vertical_detect_n = st.choice.detect;
      t.tuned.vertical_release_n = st.choice.release;
    }
  }
  t.tuned.validate();
  for (int si = 0; si < 2; ++si) {
    SignalTuning& st = t.signals[static_cast<std::size_t>(si)];
    st.current_score = summarise(swings, t.current, st.signal);
    st.tuned_score = summarise(swings, t.tuned, st.signal);
    st.current_false = false_crossings(swings, t.current, st.signal);
    st.tuned_false = false_crossings(swings, t.tuned, st.signal);
  }
  return t;
}

// ---- output ------------------------------------------------------------------------------

namespace {

std::string ms(double v) { return std::isfinite(v) ? fmt("%.1f", v) : std::string("-"); }

std::string value_text(const SignalTuning& s, double v) {
  return s.signal == Signal::kHorizontal ? fmt("%.1f mm", 1e3 * v) : fmt("%.1f N", v);
}

std::string score_row(const char* name, const std::string& detect, const std::string& release, const ScoreSummary& s,
                      double pred_false, double pred_delay_ms) {
  std::ostringstream o;
  o << "| " << name << " | " << detect << " | " << release << " | " << ms(s.delay_median_ms) << " | " << ms(s.delay_p90_ms)
    << " | " << ms(s.delay_max_ms) << " | " << s.false_detections << " / " << s.swings << " = " << fmt("%.1f", s.false_per_1000)
    << " | " << s.missed << " / " << s.targets << " | " << fmt("%.2f", pred_false) << " | " << ms(pred_delay_ms) << " |\n";
  return o.str();
}

}  // namespace

std::string format_tuning(const ThresholdTuning& t) {
  std::ostringstream o;
  o << "tune thresholds: " << t.logs.size() << " logs, robot " << t.robot << "; " << t.labels.swings << " swings: "
    << t.labels.collision << " collisions, " << t.labels.early << " early, " << t.labels.on_time << " on-time, "
    << t.labels.late << " late landings, " << t.labels.none << " without contact, " << t.labels.never_free
    << " never free; " << t.labels.lift_off_contact << " with a contact at lift-off (not scored); " << t.labels.duplicates
    << " more the same as one of these (same noise seed, same walk so far) left out\n";
  o << "  " << t.labels.logs_tilted << " logs tilted past " << fmt("%.0f", app::kLargeTilt_deg) << " deg (" << t.labels.logs_fell
    << " of them fell): " << t.labels.cut << " swings from the first large tilt on left out, " << t.labels.truncated
    << " in progress there cut\n";
  std::size_t mism = 0, ticks = 0;
  for (const RedetectionCheck& c : t.checks) {
    mism += c.mismatched_ticks + c.mismatched_events;
    ticks += c.ticks;
  }
  o << "  re-detection at the logs' own thresholds: " << (mism == 0 ? "matches the logged detector on every one of " : "DIFFERS from the logged detector; compared ")
    << ticks << " swing ticks\n";
  for (const RedetectionCheck& c : t.checks) {
    if (!c.first_mismatch.empty()) o << "    " << c.first_mismatch << "\n";
  }
  o << "  bound: " << fmt("%g", t.max_false_per_1000) << " predicted false detections per 1000 swings\n";
  for (const SignalTuning& s : t.signals) {
    o << "  " << s.key_detect << ": current " << value_text(s, s.current_detect) << " -> tuned "
      << value_text(s, s.choice.detect) << (s.choice.feasible ? "" : " (the bound is not reached in the search range)")
      << "; release " << value_text(s, s.current_release) << " -> " << value_text(s, s.choice.release) << "\n";
    if (s.choice.from_curve) {
      o << "    its fastest edge from the re-detected curve (the tail model is " << fmt("%.1f", s.max_abs_false_z)
        << " standard deviations from re-detection): the smallest threshold from which on no swing is re-detected "
           "falsely; these swings exclude at most "
        << fmt("%.0f", s.choice.false_bound_95_per_1000) << " false detections per 1000 swings (95 %), not the bound\n";
    }
    if (s.choice.delay_edge > 0.0) {
      o << "    between " << value_text(s, s.choice.false_edge) << " (the fastest within the bound) and "
        << value_text(s, s.choice.delay_edge)
        << " (the largest detecting every contact measured there on the same tick): their geometric mean\n";
    }
    for (int k = 0; k < 2; ++k) {
      const ScoreSummary& sc = k == 0 ? s.current_score : s.tuned_score;
      o << "    " << (k == 0 ? "current" : "tuned  ") << ": delay median " << ms(sc.delay_median_ms) << " ms, p90 "
        << ms(sc.delay_p90_ms) << " ms, max " << ms(sc.delay_max_ms) << " ms over " << sc.detected << " contacts; false "
        << sc.false_detections << " / " << sc.swings << " swings (" << fmt("%.1f", sc.false_per_1000) << " per 1000), missed "
        << sc.missed << " / " << sc.targets << "; predicted false "
        << fmt("%.3g", k == 0 ? s.current_predicted_false_per_1000 : s.choice.predicted_false_per_1000) << " per 1000\n";
    }
    const TailFit& f = s.model.tail;
    o << "    tail: GEV of " << f.swings << " swing maxima (" << f.unwatched << " unwatched), shape "
      << fmt("%.3f", f.shape) << "; predicted against re-detected false detections over the curve: largest |z| "
      << fmt("%.2f", s.max_abs_false_z) << "\n";
  }
  for (const std::string& w : t.warnings) o << "  warning: " << w << "\n";
  return o.str();
}

namespace {

std::string base_name(const std::string& path) {
  const std::size_t p = path.find_last_of('/');
  return p == std::string::npos ? path : path.substr(p + 1);
}

void false_list(std::ostringstream& o, const SignalTuning& s, const char* which, double th,
                const std::vector<FalseCrossing>& list) {
  o << "- " << s.key_detect.substr(std::string("controller.reactive.").size()) << " " << which << " ("
    << value_text(s, th) << "): " << list.size() << (list.empty() ? "\n" : ":\n");
  for (const FalseCrossing& c : list) {
    o << "  - " << base_name(c.log) << ", " << foot_name(c.foot) << " swing " << c.swing << ", t = " << fmt("%.3f", c.time_s)
      << " s (" << fmt("%.0f", 1e3 * c.since_lift_off_s) << " ms after lift-off), " << value_text(s, c.value)
      << ", waist tilt " << fmt("%.1f", c.waist_tilt_deg) << " deg\n";
  }
}

}  // namespace

std::string tuning_report_markdown(const ThresholdTuning& t, const std::vector<std::string>& figures) {
  std::ostringstream o;
  o << "# Contact-detection thresholds tuned from probe logs\n\n";
  o << "`biped tune thresholds` over " << t.logs.size() << " logs (robot " << t.robot << "; /truth every "
    << fmt("%.0f", t.truth_period_s * 1e3) << " ms). Bound: " << fmt("%g", t.max_false_per_1000)
    << " predicted false detections per 1000 swings.\n\n";
  o << "## Swings and their true first contact\n\n";
  o << "| swings | collision | early landing | on-time landing | late landing | no contact | never free | contact at "
       "lift-off | logs tilted (fell) | swings left out (large tilt) | swings cut there | duplicates left out |\n";
  o << "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";
  o << "| " << t.labels.swings << " | " << t.labels.collision << " | " << t.labels.early << " | " << t.labels.on_time << " | "
    << t.labels.late << " | " << t.labels.none << " | " << t.labels.never_free << " | " << t.labels.lift_off_contact << " | "
    << t.labels.logs_tilted << " (" << t.labels.logs_fell << ") | " << t.labels.cut << " | " << t.labels.truncated << " | "
    << t.labels.duplicates << " |\n\n";
  o << "Each log is cut at its first large tilt (from /truth: the first tick the waist tilts past "
    << fmt("%.0f", app::kLargeTilt_deg) << " deg, beyond what a walk reaches; else at its fall): a swing lifting off after it "
       "is left out, one in progress keeps its ticks before it as free ticks and its first contact if that came "
       "before it (the contact that tipped the robot, typically). A swing whose detector inputs and truth are the "
       "same, tick for tick, as an earlier log's (walks of one noise seed are one walk until their scenarios differ) "
       "is counted once. "
       "An observe-only probe does not react to what it hits, so what follows is a near-fall or a fall an acting "
       "controller would not have had, and the swing foot's signals there carry the body's tipping. A swing "
       "with a contact at lift-off (the truth shows the foot touching on a watched tick before it is free) is scored "
       "for no false detection: the admittance still carries that contact on its first free ticks. "
       "A false detection is a first crossing on a free tick (the truth shows the foot free, and it has not touched "
       "anything since it left the ground) of the single support itself; F_z is re-detected also on the ticks after "
       "an observe-only single support's planned end, up to controller.reactive.max_extension_s (where an acting "
       "controller extends the single support, eq. (15)) for the delays of late landings, but a crossing there while "
       "the foot is free is the probe's own transition to double support and is not scored. "
       "Delays are from the first /truth sample with contact to the detector's first crossing.\n\n";
  o << "## Current against tuned (exact re-detection on the logged signals)\n\n";
  o << "| threshold | detect | release | delay median (ms) | p90 (ms) | max (ms) | false / swings = per 1000 | missed / "
       "contacts | predicted false per 1000 | predicted mean delay (ms) |\n";
  o << "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";
  for (const SignalTuning& s : t.signals) {
    const std::string name = s.key_detect.substr(std::string("controller.reactive.").size());
    o << score_row((name + ", current").c_str(), value_text(s, s.current_detect), value_text(s, s.current_release),
                   s.current_score, s.current_predicted_false_per_1000, s.current_predicted_mean_delay_ms);
    o << score_row((name + ", tuned").c_str(), value_text(s, s.choice.detect), value_text(s, s.choice.release), s.tuned_score,
                   s.choice.predicted_false_per_1000, 1e3 * s.choice.predicted_mean_delay_s);
  }
  {
    const std::size_t n = t.signals[0].current_score.swings;
    o << "\nWith " << n << " scored swings, re-detection resolves false rates down to about "
      << fmt("%.0f", n > 0 ? 3000.0 / static_cast<double>(n) : 0.0)
      << " per 1000 (none in n swings puts the rate below 3 / n at 95 %): below that, only the tail model speaks.\n";
  }
  for (const SignalTuning& s : t.signals) {
    if (!s.choice.from_curve) continue;
    o << "\n" << s.key_detect << " is chosen from the re-detected curve, not from the tail model (" << fmt("%.1f", s.max_abs_false_z)
      << " standard deviations from re-detection, above " << fmt("%g", kTailMisfitZ)
      << "): its fastest edge is the smallest curve threshold from which on no swing is re-detected falsely, the "
         "release at the logs' ratio; the swings exclude at most "
      << fmt("%.0f", s.choice.false_bound_95_per_1000) << " false detections per 1000 (95 %), not the bound.\n";
  }
  for (const SignalTuning& s : t.signals) {
    if (!(s.choice.delay_edge > 0.0)) continue;
    o << "\n" << s.key_detect << " lies between " << value_text(s, s.choice.false_edge)
      << ", the smallest threshold within the bound (the fastest detection), and " << value_text(s, s.choice.delay_edge)
      << ", the largest at which re-detection still detects every contact it detects there on the same tick: over that "
         "interval the delay is the same and the false detections only fall, and the tuned value is its middle on a log "
         "scale (the geometric mean), the same ratio of margin to either edge.\n";
  }
  o << "\nFirst crossings not scored (current / tuned): ";
  for (const SignalTuning& s : t.signals) {
    o << (s.signal == Signal::kHorizontal ? "horizontal " : "; vertical ") << s.current_score.crossings_in_contact << " / "
      << s.tuned_score.crossings_in_contact << " while the truth showed the foot touching, "
      << s.current_score.crossings_on_extension << " / " << s.tuned_score.crossings_on_extension << " on a free extension tick, "
      << s.current_score.crossings_after_cut << " / " << s.tuned_score.crossings_after_cut << " free after the log's cut";
  }
  o << ".\n\n";
  const std::size_t moved = t.signals[0].tuned_score.watch_start_moved;
  if (moved > 0) {
    o << "With the tuned controller.reactive.vertical_release_n, the start of the watch (the kLiftOff -> kSwing test) "
         "moves in "
      << moved << " swings: their re-detection at the tuned thresholds is approximate.\n\n";
  }
  o << "## False detections\n\n";
  for (const SignalTuning& s : t.signals) {
    false_list(o, s, "current", s.current_detect, s.current_false);
    false_list(o, s, "tuned", s.choice.detect, s.tuned_false);
  }
  o << "\n## Fitted models\n\n";
  o << "Free swing: the largest value M of each scored swing (|x_c| on either axis; F_z while descending) follows a "
       "generalised extreme-value law P(M <= m) = exp(-(1 + xi (m - mu) / sigma)^(-1/xi)), fitted by maximum likelihood "
       "to the maxima above the censoring level (those at or below it by their number only); "
       "a scored swing detects falsely at theta with probability (watched fraction) P(M >= theta). z: re-detected "
       "minus predicted false detections over the binomial standard deviation, the largest |z| over the curve's "
       "thresholds above the censoring level. Rise after a true contact (running maximum above the level before it): min(jump + rate tau, plateau).\n\n";
  o << "| signal | swing maxima | unwatched | censored at | largest | mu | sigma | xi | upper end (xi < 0) | NLL per swing | "
       "converged | largest abs z |\n";
  o << "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";
  for (const SignalTuning& s : t.signals) {
    const TailFit& f = s.model.tail;
    const bool h = s.signal == Signal::kHorizontal;
    const double k = h ? 1e3 : 1.0;
    const double largest = s.tail_quantiles.empty() ? kNaN : s.tail_quantiles.back()[1];
    o << "| " << (h ? "abs x_c (mm)" : "F_z (N)") << " | " << f.swings << " | " << f.unwatched << " | "
      << (f.censored > 0 ? fmt("%.4g", k * f.censor_level) + " (" + std::to_string(f.censored) + ")" : std::string("-")) << " | "
      << fmt("%.4g", k * largest) << " | " << fmt("%.4g", k * f.location) << " | " << fmt("%.4g", k * f.scale) << " | "
      << fmt("%.3f", f.shape) << " | " << (f.shape < 0.0 ? fmt("%.4g", k * (f.location - f.scale / f.shape)) : std::string("-"))
      << " | "
      << fmt("%.4g", f.neg_log_likelihood) << " | " << (f.converged ? "yes" : "no") << " | " << fmt("%.2f", s.max_abs_false_z)
      << " |\n";
  }
  o << "\n| rise | contacts | samples | jump | rate (per s) | plateau | residual RMS | converged |\n| --- | --- | --- | --- | --- | --- | --- | --- |\n";
  for (const SignalTuning& s : t.signals) {
    const RiseFit& r = s.model.rise;
    const bool h = s.signal == Signal::kHorizontal;
    const double k = h ? 1e3 : 1.0;
    o << "| " << (h ? "x_c after a collision (mm)" : "F_z after a landing (N)") << " | " << r.contacts << " | " << r.samples
      << " | " << fmt("%.4g", k * r.jump) << " | " << fmt("%.4g", k * r.rate_per_s) << " | " << fmt("%.4g", k * r.plateau)
      << " | " << fmt("%.4g", k * r.residual_rms) << " | " << (r.converged ? "yes" : "no") << " |\n";
  }
  o << "\n## The tail model against re-detection\n\n";
  o << "| threshold | predicted false per 1000 | re-detected false / swings | z |\n| --- | --- | --- | --- |\n";
  for (const SignalTuning& s : t.signals) {
    for (std::size_t i = 0; i < s.curve.size(); i += std::max<std::size_t>(1, s.curve.size() / 10)) {
      const CurvePoint& c = s.curve[i];
      o << "| " << value_text(s, c.threshold) << " | " << fmt("%.2f", c.predicted_false_per_1000) << " | "
        << c.measured.false_detections << " / " << c.measured.swings << " | " << fmt("%.2f", c.false_z) << " |\n";
    }
  }
  o << "\n## Re-detection at the logs' own thresholds\n\n";
  for (std::size_t i = 0; i < t.checks.size(); ++i) {
    const RedetectionCheck& c = t.checks[i];
    o << "- " << t.logs[i] << ": " << c.swings << " swings, " << c.ticks << " ticks, "
      << (c.mismatched_ticks + c.mismatched_events == 0 ? "identical to the logged detector"
                                                        : std::to_string(c.mismatched_ticks) + " ticks and " +
                                                              std::to_string(c.mismatched_events) + " events differ (" +
                                                              c.first_mismatch + ")")
      << "\n";
  }
  if (!figures.empty()) {
    o << "\n## Figures\n\n";
    for (const std::string& f : figures) o << "![" << f << "](" << f << ")\n\n";
  }
  if (!t.warnings.empty()) {
    o << "\n## Warnings\n\n";
    for (const std::string& w : t.warnings) o << "- " << w << "\n";
  }
  o << "\nAdvice to test with a paired sweep, not to adopt as defaults.\n";
  return o.str();
}

std::string tuned_yaml(const ThresholdTuning& t) {
  std::ostringstream o;
  o << "# Contact-detection thresholds tuned by `biped tune thresholds` (at most " << fmt("%g", t.max_false_per_1000)
    << " predicted false detections per 1000 swings) from:\n";
  for (const std::string& p : t.logs) o << "#   " << p << "\n";
  o << "# Under a scenario's `params:` as it is, or as --set arguments:\n";
  o << "#   --set controller.reactive.horizontal_detect_m=" << fmt("%.10g", t.tuned.horizontal_detect_m)
    << " --set controller.reactive.horizontal_release_m=" << fmt("%.10g", t.tuned.horizontal_release_m)
    << " --set controller.reactive.vertical_detect_n=" << fmt("%.10g", t.tuned.vertical_detect_n)
    << " --set controller.reactive.vertical_release_n=" << fmt("%.10g", t.tuned.vertical_release_n) << "\n";
  o << "controller:\n  reactive:\n";
  o << "    horizontal_detect_m: " << fmt("%.10g", t.tuned.horizontal_detect_m) << "\n";
  o << "    horizontal_release_m: " << fmt("%.10g", t.tuned.horizontal_release_m) << "\n";
  o << "    vertical_detect_n: " << fmt("%.10g", t.tuned.vertical_detect_n) << "\n";
  o << "    vertical_release_n: " << fmt("%.10g", t.tuned.vertical_release_n) << "\n";
  return o.str();
}

}  // namespace biped::calib
