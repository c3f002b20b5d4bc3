#include "calib/admittance_tuning.h"

#include <ceres/ceres.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <sstream>

#include "base/input_error.h"
#include "robot/sensor_frame.h"

namespace biped::calib {
namespace {

constexpr double kH_s = kControlPeriod_s;
constexpr int kPostContactTicks = 40;   // a collision's ticks kept after its contact tick
constexpr int kMinFreeTicks = 10;       // a free swing shorter than this is left out
constexpr double kMinSpeed_m_s = 0.02;  // a collision the plan does not move into is left out
constexpr double kPenaltyWeight = 30.0;
constexpr double kTieBreakWeight = 0.1;
// The penalties start this far inside their bounds, so that the optimum sits within them.
constexpr double kBoundMargin = 0.98;
// The foot response's time constant is fitted down to 0.1 ms.
const double kMinLogTau = std::log(1e-4);

std::string fmt(const char* f, double a) {
  char b[96];
  std::snprintf(b, sizeof b, f, a);
  return b;
}

void range(const std::string& key, double v, double lo, double hi) {
  if (std::isfinite(v) && v > lo && v <= hi) return;
  std::ostringstream os;
  os << key << " = " << v << ": expected a number in (" << lo << ", " << hi << "]";
  throw InputError(os.str());
}

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const double pos = q * static_cast<double>(v.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(pos));
  const std::size_t hi = std::min(v.size() - 1, lo + 1);
  return v[lo] + (pos - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

bool same_admittance(const controller::ReactiveParams& a, const controller::ReactiveParams& b) {
  return a.swing_mass_kg == b.swing_mass_kg && a.swing_damping_ns_m == b.swing_damping_ns_m &&
         a.swing_stiffness_n_m == b.swing_stiffness_n_m && a.swing_force_gain == b.swing_force_gain &&
         a.max_displacement_m == b.max_displacement_m && a.phase_gains == b.phase_gains;
}

controller::AdmittanceAxisGains horizontal_gains(const controller::ReactiveParams& p) {
  return p.swing_gains().axis[0];
}

// ---- foot response ---------------------------------------------------------------------------

// sole(k) = xhat(k) + offset, xhat(0) = sole(0) - offset, xhat(k) = xhat(k-1) + a (c(k-1-d) - xhat(k-1)).
struct ResponseResidual {
  ResponseResidual(const std::vector<double>* sole, const std::vector<double>* cmd, int delay)
      : sole_(sole), cmd_(cmd), delay_(delay) {}
  template <class T>
  bool operator()(const T* log_tau, const T* offset, T* r) const {
    const T a = T(1.0) - exp(-T(kH_s) / exp(log_tau[0]));
    T x = T((*sole_)[0]) - offset[0];
    r[0] = T(0.0);
    for (std::size_t k = 1; k < sole_->size(); ++k) {
      const long j = std::max(0L, static_cast<long>(k) - 1 - delay_);
      x = x + a * (T((*cmd_)[static_cast<std::size_t>(j)]) - x);
      r[k] = T((*sole_)[k]) - (x + offset[0]);
    }
    return true;
  }
  const std::vector<double>* sole_;
  const std::vector<double>* cmd_;
  int delay_;
};

// J = m_i v.
struct ImpactResidual {
  ImpactResidual(double v, double j) : v_(v), j_(j) {}
  template <class T>
  bool operator()(const T* m, T* r) const {
    r[0] = T(j_) - m[0] * T(v_);
    return true;
  }
  double v_, j_;
};

ceres::Solver::Options solver_options() {
  ceres::Solver::Options so;
  so.linear_solver_type = ceres::SPARSE_SCHUR;
  so.num_threads = 1;  // deterministic
  so.logging_type = ceres::SILENT;
  so.max_num_iterations = 100;
  so.function_tolerance = 1e-12;
  so.parameter_tolerance = 1e-12;
  return so;
}

double variance_of(ceres::Problem& problem, double* p) {
  ceres::Covariance::Options co;
  co.algorithm_type = ceres::SPARSE_QR;
  co.num_threads = 1;
  ceres::Covariance cov(co);
  std::vector<std::pair<const double*, const double*>> blocks{{p, p}};
  double var = 0.0;
  if (cov.Compute(blocks, &problem)) cov.GetCovarianceBlock(p, p, &var);
  return var;
}

double median_abs(const std::vector<double>& r) {
  std::vector<double> a(r.size());
  std::transform(r.begin(), r.end(), a.begin(), [](double v) { return std::fabs(v); });
  return quantile(a, 0.5);
}

}  // namespace

void AdmittanceTuningOptions::validate() const {
  range("--detect-within-ms", detect_within_s * 1e3, 0.0, 1000.0);
  range("--deviation-fraction", deviation_fraction, 0.0, 1.0);
  range("--min-damping-ratio", min_damping_ratio, 0.0, 100.0);
  range("--max-damping-ratio", max_damping_ratio, 0.0, 100.0);
  if (min_damping_ratio > max_damping_ratio) {
    throw InputError("--min-damping-ratio = " + fmt("%g", min_damping_ratio) + " is above --max-damping-ratio = " +
                     fmt("%g", max_damping_ratio));
  }
  if (detect_m != 0.0) range("--horizontal-detect-m", detect_m, 0.0, 0.2);
}

AdmittanceData admittance_data(const std::vector<TuningLog>& logs) {
  if (logs.empty()) throw InputError("no probe logs given");
  AdmittanceData d;
  const std::string& robot = logs.front().robot;
  std::size_t skipped_slow = 0, skipped_lift_off = 0;
  for (const TuningLog& log : logs) {
    d.logs.push_back(log.path);
    d.warnings.insert(d.warnings.end(), log.warnings.begin(), log.warnings.end());
    if (log.robot != robot) {
      throw InputError(log.path + ": a log of another robot (" + log.robot + ") than " + logs.front().path + " (" +
                       robot + ")");
    }
  }
  d.current = logs.front().reactive;
  d.stop_time_s = logs.front().stop_time_s;
  d.foot_mass_kg = logs.front().foot_mass_kg;
  for (const TuningLog& log : logs) {
    if (!same_admittance(log.reactive, d.current)) {
      throw InputError(log.path + ": its admittance (controller.reactive.swing_*, max_displacement_m, phase_gains) differs "
                       "from " + logs.front().path + "'s: tune from logs walked with one setting");
    }
  }
  if (!d.current.phase_gains) {
    throw InputError(logs.front().path + ": controller.reactive.phase_gains is false: the swing foot was never compliant");
  }
  const controller::AdmittanceAxisGains g = horizontal_gains(d.current);
  for (const TuningLog& log : logs) {
    for (const Swing& sw : log.swings) {
      if (sw.first_airborne < 0) continue;
      if (sw.lift_off_contact) {
        ++skipped_lift_off;
        continue;
      }
      const std::size_t n = sw.ticks.size();
      const auto watched_end = [&](std::size_t i) {
        const SwingTick& t = sw.ticks[i];
        return !t.airborne || t.extension || (sw.cut_index >= 0 && static_cast<int>(i) >= sw.cut_index);
      };
      // Free swing: from the first watched tick to the last free one before the first contact.
      FreeSwing fs;
      fs.log = log.path;
      fs.foot = sw.foot;
      fs.number = sw.number;
      for (std::size_t i = static_cast<std::size_t>(sw.first_airborne); i < n; ++i) {
        const SwingTick& t = sw.ticks[i];
        if (watched_end(i) || t.truth != 0) break;
        if (sw.contact.tick_index >= 0 && static_cast<int>(i) >= sw.contact.tick_index) break;
        for (std::size_t a = 0; a < 2; ++a) {
          fs.force_n[a].push_back(t.contact_n[static_cast<Eigen::Index>(a)]);
          fs.logged_x_c[a].push_back(t.horizontal_m[static_cast<Eigen::Index>(a)]);
          fs.command_m[a].push_back(t.command_m[static_cast<Eigen::Index>(a)]);
          fs.sole_m[a].push_back(t.sole_m[static_cast<Eigen::Index>(a)]);
        }
      }
      if (static_cast<int>(fs.ticks()) >= kMinFreeTicks) d.free.push_back(std::move(fs));

      // Collision.
      const TruthContact& c = sw.contact;
      if (c.kind != ContactKind::kCollision || c.tick_index < 0) continue;
      if (sw.cut_index >= 0 && c.tick_index >= sw.cut_index) continue;
      const int axis = std::fabs(c.force_n.x()) >= std::fabs(c.force_n.y()) ? 0 : 1;
      const double direction = c.force_n[axis] > 0.0 ? -1.0 : 1.0;
      const double speed = direction * sw.ticks[static_cast<std::size_t>(c.tick_index)].swing_velocity_m_s[axis];
      if (!(speed > kMinSpeed_m_s)) {
        ++skipped_slow;
        continue;
      }
      Collision col;
      col.log = log.path;
      col.foot = sw.foot;
      col.number = sw.number;
      col.axis = axis;
      col.direction = direction;
      col.speed_m_s = speed;
      // From the contact if it came before the first watched tick (a block hit while the foot still
      // rises to the lift-off clearance: the admittance sees the force only from then on).
      const int begin = std::min(sw.first_airborne, c.tick_index);
      int end = std::min(static_cast<int>(n), c.tick_index + kPostContactTicks);
      for (int i = begin; i < end; ++i) {
        if (i >= sw.first_airborne && watched_end(static_cast<std::size_t>(i))) {
          end = i;
          break;
        }
      }
      col.contact_index = c.tick_index - begin;
      col.watch_index = sw.first_airborne - begin;
      for (int i = begin; i < end; ++i) {
        const SwingTick& t = sw.ticks[static_cast<std::size_t>(i)];
        col.force_n.push_back(-direction * t.contact_n[axis]);
        col.command_m.push_back(direction * t.command_m[axis]);
        col.x_c_m.push_back(direction * t.horizontal_m[axis]);
        col.in_contact.push_back(t.truth == 1);
      }
      const Redetection rd = redetect(sw, log.current);
      if (rd.horizontal_index >= c.tick_index && rd.horizontal_index < end) col.logged_detection_ticks = rd.horizontal_index - c.tick_index;
      if (static_cast<int>(col.force_n.size()) > col.contact_index + 2) d.collisions.push_back(std::move(col));
    }
  }
  if (d.free.empty()) {
    throw InputError("no free-swing ticks in the logs (" + std::to_string(logs.size()) +
                     " logs): record probe walks with `biped tune record` (observe-only, /truth every tick)");
  }
  if (skipped_lift_off > 0) {
    d.warnings.push_back(std::to_string(skipped_lift_off) + " swings touched something at lift-off: left out");
  }
  if (skipped_slow > 0) {
    d.warnings.push_back(std::to_string(skipped_slow) + " collisions the plan did not move into (speed below " +
                         fmt("%.2f", kMinSpeed_m_s) + " m/s): left out");
  }
  // Re-filtering at the logs' gains reproduces the logged x_c (the foot's inertia feedback is
  // zero there: the plain admittance).
  const RefilterModel plain{d.current.max_displacement_m, 0.0, 0};
  for (const FreeSwing& fs : d.free) {
    for (std::size_t a = 0; a < 2; ++a) {
      const std::vector<double> x = refilter(fs.force_n[a], fs.logged_x_c[a], 0, g, plain);
      for (std::size_t k = 0; k < x.size(); ++k) {
        d.refilter_error_m = std::max(d.refilter_error_m, std::fabs(x[k] - fs.logged_x_c[a][k]));
      }
    }
  }
  if (d.refilter_error_m > 1e-9) {
    d.warnings.push_back("re-filtering the free swings at the logs' gains differs from the logged x_c by up to " +
                         fmt("%.3g", d.refilter_error_m * 1e3) + " mm (a log of another build?)");
  }
  return d;
}

FootResponseFit fit_foot_response(const std::vector<FreeSwing>& free, int max_delay_ticks) {
  FootResponseFit best;
  // One segment per swing and axis.
  std::vector<const std::vector<double>*> soles, cmds;
  for (const FreeSwing& fs : free) {
    for (std::size_t a = 0; a < 2; ++a) {
      soles.push_back(&fs.sole_m[a]);
      cmds.push_back(&fs.command_m[a]);
    }
  }
  best.segments = static_cast<int>(soles.size());
  for (const auto* s : soles) best.samples += static_cast<int>(s->size());
  if (best.samples < 50) {
    best.problem = "too few free-swing samples (" + std::to_string(best.samples) + ")";
    return best;
  }
  double best_cost = std::numeric_limits<double>::infinity();
  for (int d = 0; d <= max_delay_ticks; ++d) {
    double log_tau = std::log(0.01);
    std::vector<double> offset(soles.size(), 0.0);
    for (std::size_t i = 0; i < soles.size(); ++i) offset[i] = (*soles[i])[0] - (*cmds[i])[0];
    const auto solve = [&](ceres::LossFunction* loss, double* var) {
      ceres::Problem::Options po;
      po.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
      ceres::Problem problem(po);
      for (std::size_t i = 0; i < soles.size(); ++i) {
        problem.AddResidualBlock(new ceres::AutoDiffCostFunction<ResponseResidual, ceres::DYNAMIC, 1, 1>(
                                     new ResponseResidual(soles[i], cmds[i], d), static_cast<int>(soles[i]->size())),
                                 loss, &log_tau, &offset[i]);
      }
      problem.SetParameterLowerBound(&log_tau, 0, kMinLogTau);
      problem.SetParameterUpperBound(&log_tau, 0, std::log(1.0));
      ceres::Solver::Summary summary;
      ceres::Solve(solver_options(), &problem, &summary);
      // At the lower bound the lag is below what 5 ms ticks resolve: no variance to give.
      if (var != nullptr) *var = log_tau > kMinLogTau + 1e-6 ? variance_of(problem, &log_tau) : 0.0;
      return summary.final_cost;
    };
    const auto residuals = [&]() {
      std::vector<double> r;
      for (std::size_t i = 0; i < soles.size(); ++i) {
        ResponseResidual f(soles[i], cmds[i], d);
        std::vector<double> ri(soles[i]->size());
        f(&log_tau, &offset[i], ri.data());
        r.insert(r.end(), ri.begin(), ri.end());
      }
      return r;
    };
    solve(nullptr, nullptr);
    const double spread = 1.4826 * median_abs(residuals());
    double var = 0.0;
    double cost = 0.0;
    if (spread > 0.0) {
      ceres::HuberLoss huber(2.0 * spread);
      cost = solve(&huber, &var);
    } else {
      cost = solve(nullptr, &var);
    }
    if (cost < best_cost) {
      best_cost = cost;
      const std::vector<double> r = residuals();
      double sq = 0.0;
      for (double v : r) sq += v * v;
      const double dof = std::max(1.0, static_cast<double>(best.samples - best.segments - 1));
      best.fitted = true;
      best.delay_ticks = d;
      best.time_constant_s.value = std::exp(log_tau);
      best.time_constant_s.stderr_ = best.time_constant_s.value * std::sqrt(std::max(0.0, var) * sq / dof);
      best.residual_rms_m = std::sqrt(sq / static_cast<double>(r.size()));
    }
  }
  return best;
}

ImpactFit fit_impact(const std::vector<Collision>& collisions) {
  ImpactFit fit;
  std::vector<double> bursts, peaks;
  for (const Collision& col : collisions) {
    double impulse = 0.0, peak = 0.0;
    int ticks = 0;
    for (std::size_t k = static_cast<std::size_t>(col.contact_index); k < col.force_n.size() && col.in_contact[k]; ++k) {
      impulse += kH_s * std::max(0.0, col.force_n[k]);
      peak = std::max(peak, col.force_n[k]);
      ++ticks;
    }
    if (ticks == 0) continue;
    fit.points.push_back({col.speed_m_s, impulse});
    bursts.push_back(ticks);
    peaks.push_back(peak);
  }
  fit.collisions = static_cast<int>(fit.points.size());
  if (fit.collisions < 3) {
    fit.problem = "fewer than 3 horizontal collisions in the logs (" + std::to_string(fit.collisions) +
                  "): walk probe suites with blocks or tile fields";
    return fit;
  }
  fit.median_burst_ticks = quantile(bursts, 0.5);
  fit.median_peak_force_n = quantile(peaks, 0.5);
  fit.max_peak_force_n = *std::max_element(peaks.begin(), peaks.end());
  double m = 1.0, var = 0.0;
  const auto solve = [&](ceres::LossFunction* loss) {
    ceres::Problem::Options po;
    po.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
    ceres::Problem problem(po);
    for (const auto& p : fit.points) {
      problem.AddResidualBlock(new ceres::AutoDiffCostFunction<ImpactResidual, 1, 1>(new ImpactResidual(p[0], p[1])), loss, &m);
    }
    ceres::Solver::Options so = solver_options();
    so.linear_solver_type = ceres::DENSE_QR;
    ceres::Solver::Summary summary;
    ceres::Solve(so, &problem, &summary);
    var = variance_of(problem, &m);
  };
  const auto residuals = [&]() {
    std::vector<double> r;
    for (const auto& p : fit.points) r.push_back(p[1] - m * p[0]);
    return r;
  };
  solve(nullptr);
  const double spread = 1.4826 * median_abs(residuals());
  if (spread > 0.0) {
    ceres::HuberLoss huber(2.0 * spread);
    solve(&huber);
  }
  const std::vector<double> r = residuals();
  double sq = 0.0;
  for (std::size_t i = 0; i < r.size(); ++i) {
    sq += r[i] * r[i];
    fit.residuals.push_back({fit.points[i][0], r[i]});
  }
  fit.residual_rms_ns = std::sqrt(sq / static_cast<double>(r.size()));
  const double dof = std::max(1.0, static_cast<double>(r.size()) - 1.0);
  if (!(m > 0.0)) {
    fit.problem = "the impulse does not grow with the speed (fitted mass " + fmt("%.3g", m) + " kg)";
    return fit;
  }
  fit.fitted = true;
  fit.impact_mass_kg = {m, std::sqrt(std::max(0.0, var) * sq / dof)};
  return fit;
}

std::vector<double> refilter(const std::vector<double>& input, const std::vector<double>& logged_x, int watch_index,
                             const controller::AdmittanceAxisGains& gains, const RefilterModel& model) {
  controller::AdmittanceAxis ax(kH_s, model.max_displacement_m);
  ax.set_gains(gains);
  std::vector<double> x(input.size(), 0.0);
  // Before the first tick (and past a shorter logged_x: none logged) x_c is zero.
  const auto at = [](const std::vector<double>& v, long k) {
    return k >= 0 && static_cast<std::size_t>(k) < v.size() ? v[static_cast<std::size_t>(k)] : 0.0;
  };
  for (std::size_t k = static_cast<std::size_t>(std::max(0, watch_index)); k < input.size(); ++k) {
    // The foot follows the command of d + 1 ticks before: its acceleration from a different x_c
    // reaches the force estimate (which takes out only the planned acceleration) that much later.
    const long j = static_cast<long>(k) - 1 - model.response_delay_ticks;
    const double dd = (at(x, j) - 2.0 * at(x, j - 1) + at(x, j - 2)) - (at(logged_x, j) - 2.0 * at(logged_x, j - 1) + at(logged_x, j - 2));
    x[k] = ax.step(input[k] - model.foot_mass_kg * dd / (kH_s * kH_s));
  }
  return x;
}

CollisionOutcome redetect_collision(const Collision& col, const controller::AdmittanceAxisGains& gains,
                                    const RefilterModel& model, double detect_m) {
  CollisionOutcome out;
  std::vector<double> input(col.force_n.size());
  for (std::size_t k = 0; k < input.size(); ++k) input[k] = -col.force_n[k];
  const std::vector<double> x = refilter(input, col.x_c_m, col.watch_index, gains, model);
  double prev = 0.0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    const double ax = std::fabs(x[k]);
    if (static_cast<int>(k) >= col.contact_index && ax >= detect_m) {
      out.detected = true;
      const double ticks = static_cast<double>(static_cast<int>(k) - col.contact_index);
      // Interpolated within the tick before (a crossing at the contact tick itself counts 0).
      const double frac = ticks > 0.0 ? std::clamp((detect_m - prev) / std::max(1e-15, ax - prev), 0.0, 1.0) : 1.0;
      out.delay_s = ticks > 0.0 ? (ticks - 1.0 + frac) * kH_s : 0.0;
      return out;
    }
    prev = ax;
  }
  out.delay_s = static_cast<double>(static_cast<int>(x.size()) - col.contact_index) * kH_s;
  return out;
}

double free_swing_deviation_m(const std::vector<FreeSwing>& free, const controller::AdmittanceAxisGains& gains,
                              const RefilterModel& model) {
  double worst = 0.0;
  for (const FreeSwing& fs : free) {
    for (std::size_t a = 0; a < 2; ++a) {
      for (double v : refilter(fs.force_n[a], fs.logged_x_c[a], 0, gains, model)) worst = std::max(worst, std::fabs(v));
    }
  }
  return worst;
}

double feedback_spectral_radius(const controller::AdmittanceAxisGains& gains, const RefilterModel& model) {
  // State: x_k, v_k, x_{k-1}, ..., x_{k-2-d}; the next tick's input is the foot-inertia feedback
  // -m (x_j - 2 x_{j-1} + x_{j-2}) / h^2 with j = k - d (refilter's j for tick k + 1).
  controller::AdmittanceAxis ax(kH_s, 1.0);
  ax.set_gains(gains);
  const int d = model.response_delay_ticks;
  const int n = 2 + 2 + d;  // x, v and the past x_{k-1} .. x_{k-2-d}
  Eigen::MatrixXd S = Eigen::MatrixXd::Zero(n, n);
  S.topLeftCorner<2, 2>() = ax.phi();
  // Past values: column 0 is x_k, column 1 + i (i >= 1) is x_{k-i}.
  const auto col_of = [&](int lag) { return lag == 0 ? 0 : 1 + lag; };
  Eigen::RowVectorXd c = Eigen::RowVectorXd::Zero(n);
  const double g = -model.foot_mass_kg / (kH_s * kH_s);
  c(col_of(d)) += g;
  c(col_of(d + 1)) += -2.0 * g;
  c(col_of(d + 2)) += g;
  S.topRows<2>() += ax.gamma() * c;
  S(2, 0) = 1.0;                                  // x_{k-1} <- x_k
  for (int lag = 2; lag <= d + 2; ++lag) S(col_of(lag), col_of(lag - 1)) = 1.0;
  const Eigen::VectorXcd ev = S.eigenvalues();
  return ev.cwiseAbs().maxCoeff();
}

double damping_ratio(const controller::AdmittanceAxisGains& g) {
  if (g.stiffness_n_per_m <= 0.0) return std::numeric_limits<double>::infinity();
  return g.damping_n_s_per_m / (2.0 * std::sqrt(g.mass_kg * g.stiffness_n_per_m));
}

double fast_time_constant_s(const controller::AdmittanceAxisGains& g) {
  // Poles of M s^2 + D s + K: the real part of the faster one.
  const double M = g.mass_kg, D = g.damping_n_s_per_m, K = g.stiffness_n_per_m;
  const double disc = D * D - 4.0 * M * K;
  const double fast = disc >= 0.0 ? (D + std::sqrt(disc)) / (2.0 * M) : D / (2.0 * M);
  return fast > 0.0 ? 1.0 / fast : std::numeric_limits<double>::infinity();
}

namespace {

RefilterModel refilter_model(const AdmittanceData& data, const FootResponseFit& response) {
  return {data.current.max_displacement_m, data.foot_mass_kg, response.fitted ? response.delay_ticks : 0};
}

// The detection tick of a re-filtered collision, counted from its contact tick; -1: not detected.
int detection_tick(const CollisionOutcome& out) {
  return out.detected ? static_cast<int>(std::llround(std::ceil(out.delay_s / kH_s - 1e-9))) : -1;
}

// The penalised objective's residuals: per collision delay / target / sqrt(n),
// then the three penalties.
std::vector<double> objective_residuals(const AdmittanceData& data, const FootResponseFit& response,
                                        const controller::AdmittanceAxisGains& g, const AdmittanceTuningOptions& o,
                                        GainScore* score) {
  const double detect_m = o.detect_m > 0.0 ? o.detect_m : data.current.horizontal_detect_m;
  const RefilterModel model = refilter_model(data, response);
  std::vector<double> r;
  std::vector<double> delays;
  const double n = static_cast<double>(std::max<std::size_t>(1, data.collisions.size()));
  int missed = 0;
  std::vector<int> ticks;
  for (const Collision& col : data.collisions) {
    const CollisionOutcome out = redetect_collision(col, g, model, detect_m);
    if (!out.detected) ++missed;
    if (score != nullptr) ticks.push_back(detection_tick(out));
    delays.push_back(out.delay_s);
    r.push_back(out.delay_s / o.detect_within_s / std::sqrt(n));
  }
  const double dev = free_swing_deviation_m(data.free, g, model);
  const double zeta = damping_ratio(g);
  const double tau_fast = fast_time_constant_s(g);
  // The sole follows the command of the tick before (d = 0) through the lag.
  const double follow = response.fitted ? response.time_constant_s.value + (response.delay_ticks + 1) * kH_s : 0.0;
  r.push_back(kPenaltyWeight * std::max(0.0, dev / (kBoundMargin * o.deviation_fraction * detect_m) - 1.0));
  // Among equally fast choices the one with the least free-swing deviation (the margin to a false detection).
  r.push_back(kTieBreakWeight * dev / (o.deviation_fraction * detect_m));
  r.push_back(kPenaltyWeight * std::max(0.0, o.min_damping_ratio - zeta) / o.min_damping_ratio);
  r.push_back(kPenaltyWeight * std::max(0.0, std::min(zeta, 1e6) - o.max_damping_ratio) / o.max_damping_ratio);
  r.push_back(kPenaltyWeight * std::max(0.0, follow / (kBoundMargin * tau_fast) - 1.0));
  // The foot's inertia fed back must leave no mode slower than the admittance's own slowest.
  RefilterModel alone = model;
  alone.foot_mass_kg = 0.0;
  const double rho_alone = feedback_spectral_radius(g, alone);
  const double rho = feedback_spectral_radius(g, model);
  r.push_back(10.0 * kPenaltyWeight * std::max(0.0, rho / (kBoundMargin * rho_alone + (1.0 - kBoundMargin)) - 1.0));
  if (score != nullptr) {
    GainScore& s = *score;
    s.gains = g;
    s.objective = 0.0;
    for (double v : r) s.objective += v * v;
    s.median_delay_s = quantile(delays, 0.5);
    s.p90_delay_s = quantile(delays, 0.9);
    s.max_delay_s = delays.empty() ? 0.0 : *std::max_element(delays.begin(), delays.end());
    s.missed = missed;
    s.deviation_m = dev;
    s.damping_ratio = zeta;
    s.fast_time_constant_s = tau_fast;
    s.deviation_ok = dev <= o.deviation_fraction * detect_m;
    s.damping_ok = zeta >= o.min_damping_ratio && zeta <= o.max_damping_ratio;
    s.follow_ok = follow <= tau_fast;
    s.feedback_radius = rho;
    s.alone_radius = rho_alone;
    s.stable_ok = rho <= rho_alone;
    s.delay_ok = missed == 0 && s.p90_delay_s <= o.detect_within_s;
    s.detection_ticks = std::move(ticks);
  }
  return r;
}

// (log M, log K, zeta) -> gains.
controller::AdmittanceAxisGains gains_of(const double* p, double force_gain) {
  const double m = std::exp(p[0]), k = std::exp(p[1]);
  return {m, 2.0 * p[2] * std::sqrt(m * k), k, force_gain};
}

struct GainObjective {
  GainObjective(const AdmittanceData* data, const FootResponseFit* response, const AdmittanceTuningOptions* o,
                double force_gain)
      : data_(data), response_(response), o_(o), force_gain_(force_gain) {}
  bool operator()(const double* p, double* r) const {
    const controller::AdmittanceAxisGains g = gains_of(p, force_gain_);
    const std::vector<double> v = objective_residuals(*data_, *response_, g, *o_, nullptr);
    std::copy(v.begin(), v.end(), r);
    return true;
  }
  const AdmittanceData* data_;
  const FootResponseFit* response_;
  const AdmittanceTuningOptions* o_;
  double force_gain_;
};

}  // namespace

GainScore score_gains(const AdmittanceData& data, const FootResponseFit& response,
                      const controller::AdmittanceAxisGains& gains, const AdmittanceTuningOptions& options) {
  GainScore s;
  objective_residuals(data, response, gains, options, &s);
  return s;
}

bool GainScore::as_fast_as(const GainScore& fastest) const {
  for (std::size_t i = 0; i < fastest.detection_ticks.size(); ++i) {
    const int f = fastest.detection_ticks[i], k = detection_ticks[i];
    if (f >= 0 && (k < 0 || k > f)) return false;
  }
  return true;
}

std::vector<controller::AdmittanceAxisGains> gain_grid(const GainGrid& g, const AdmittanceTuningOptions& o,
                                                       double force_gain) {
  const auto at = [](double lo, double hi, int i, int n) { return n > 1 ? lo * std::pow(hi / lo, i / (n - 1.0)) : lo; };
  std::vector<controller::AdmittanceAxisGains> out;
  for (int i = 0; i < g.masses; ++i) {
    const double m = at(g.mass_lo_kg, g.mass_hi_kg, i, g.masses);
    for (int j = 0; j < g.stiffnesses; ++j) {
      const double k = at(g.stiffness_lo_n_m, g.stiffness_hi_n_m, j, g.stiffnesses);
      for (int z = 0; z < g.damping_ratios; ++z) {
        const double zeta = at(o.min_damping_ratio, o.max_damping_ratio, z, g.damping_ratios);
        out.push_back({m, 2.0 * zeta * std::sqrt(m * k), k, force_gain});
      }
    }
  }
  return out;
}

AdmittanceTuning tune_admittance(const AdmittanceData& data, const AdmittanceTuningOptions& options) {
  options.validate();
  AdmittanceTuning t;
  t.options = options;
  t.data.logs = data.logs;
  t.data.current = data.current;
  t.data.stop_time_s = data.stop_time_s;
  t.data.refilter_error_m = data.refilter_error_m;
  t.data.foot_mass_kg = data.foot_mass_kg;
  t.warnings = data.warnings;
  t.response = fit_foot_response(data.free);
  if (!t.response.fitted) throw InputError("the foot's response to its command could not be fitted: " + t.response.problem);
  t.impact = fit_impact(data.collisions);
  if (!t.impact.fitted) throw InputError("the impact the admittance sees could not be fitted: " + t.impact.problem);
  const controller::AdmittanceAxisGains current = horizontal_gains(data.current);
  t.current = score_gains(data, t.response, current, options);
  // The re-filtered detection at the logs' own gains and threshold against the logged one.
  for (const Collision& col : data.collisions) {
    if (col.logged_detection_ticks < 0) continue;
    ++t.model_checked;
    const CollisionOutcome out =
        redetect_collision(col, current, refilter_model(data, t.response), data.current.horizontal_detect_m);
    if (detection_tick(out) != col.logged_detection_ticks) ++t.model_mismatched;
  }

  // Grid over (M, K, zeta), then Ceres from the best point.
  const double kf = current.force_gain;
  const std::array<double, 6> masses{0.25, 0.5, 1.0, 2.0, 4.0, 8.0};
  const std::array<double, 6> stiffnesses{250.0, 500.0, 1000.0, 2000.0, 4000.0, 8000.0};
  std::array<double, 4> zetas{};
  for (int i = 0; i < 4; ++i) {
    zetas[static_cast<std::size_t>(i)] =
        options.min_damping_ratio * std::pow(options.max_damping_ratio / options.min_damping_ratio, i / 3.0);
  }
  t.grid_best.objective = std::numeric_limits<double>::infinity();
  for (double m : masses) {
    for (double k : stiffnesses) {
      for (double z : zetas) {
        const controller::AdmittanceAxisGains g{m, 2.0 * z * std::sqrt(m * k), k, kf};
        const GainScore s = score_gains(data, t.response, g, options);
        if (s.objective < t.grid_best.objective) t.grid_best = s;
      }
    }
  }
  std::array<double, 3> p{std::log(t.grid_best.gains.mass_kg), std::log(t.grid_best.gains.stiffness_n_per_m),
                          t.grid_best.damping_ratio};
  {
    const int residual_count = static_cast<int>(data.collisions.size() + 6);
    ceres::NumericDiffOptions nd;
    nd.relative_step_size = 1e-3;
    auto* cost = new ceres::NumericDiffCostFunction<GainObjective, ceres::CENTRAL, ceres::DYNAMIC, 3>(
        new GainObjective(&data, &t.response, &options, kf), ceres::TAKE_OWNERSHIP, residual_count, nd);
    ceres::Problem problem;
    problem.AddResidualBlock(cost, nullptr, p.data());
    problem.SetParameterLowerBound(p.data(), 0, std::log(0.01));
    problem.SetParameterUpperBound(p.data(), 0, std::log(100.0));
    problem.SetParameterLowerBound(p.data(), 1, std::log(1.0));
    problem.SetParameterUpperBound(p.data(), 1, std::log(1e5));
    problem.SetParameterLowerBound(p.data(), 2, options.min_damping_ratio);  // the damping ratio's range is a bound
    problem.SetParameterUpperBound(p.data(), 2, options.max_damping_ratio);
    ceres::Solver::Options so = solver_options();
    so.linear_solver_type = ceres::DENSE_QR;
    so.max_num_iterations = 50;
    ceres::Solver::Summary summary;
    ceres::Solve(so, &problem, &summary);
  }
  const controller::AdmittanceAxisGains refined = gains_of(p.data(), kf);
  t.tuned = score_gains(data, t.response, refined, options);
  if (!(t.tuned.objective <= t.grid_best.objective) || (t.grid_best.meets_requirements() && !t.tuned.meets_requirements())) {
    t.warnings.push_back("the Ceres refinement did not improve on the grid's best point: the grid's is kept");
    t.tuned = t.grid_best;
  }
  t.fastest = t.tuned;
  // As fast on every collision's tick, the least deviation (step 5), on a denser grid than the start's.
  for (const controller::AdmittanceAxisGains& g : gain_grid(GainGrid{}, options, kf)) {
    const GainScore s = score_gains(data, t.response, g, options);
    if (s.meets_requirements() && s.deviation_m < t.tuned.deviation_m && s.as_fast_as(t.fastest)) t.tuned = s;
  }
  if (!t.tuned.meets_requirements()) {
    t.warnings.push_back("the tuned gains do not meet every requirement (see the table): loosen them or record more probes");
  }
  return t;
}

std::string admittance_report_markdown(const AdmittanceTuning& t, const std::string& figure_name) {
  std::ostringstream o;
  const double detect_m = t.options.detect_m > 0.0 ? t.options.detect_m : t.data.current.horizontal_detect_m;
  o << "# biped tune admittance\n\n";
  o << "Logs: " << t.data.logs.size() << "; free swings re-filtered at the logs' gains reproduce the logged x_c to "
    << fmt("%.2g", t.data.refilter_error_m * 1e3) << " mm.\n\n";
  o << "## Identified (Ceres, Huber loss; +- one standard error)\n\n";
  o << "| what | value | from |\n|---|---|---|\n";
  o << "| foot response to its command, time constant tau_f | " << fmt("%.1f", t.response.time_constant_s.value * 1e3)
    << " +- " << fmt("%.1f", t.response.time_constant_s.stderr_ * 1e3) << " ms, delay " << t.response.delay_ticks
    << " ticks (residual rms " << fmt("%.2f", t.response.residual_rms_m * 1e3) << " mm) | " << t.response.samples
    << " free-swing samples in " << t.response.segments << " swing axes |\n";
  o << "| the impact's effective mass m_i (impulse of the first contact burst J = m_i v) | "
    << fmt("%.2f", t.impact.impact_mass_kg.value) << " +- " << fmt("%.2f", t.impact.impact_mass_kg.stderr_)
    << " kg (residual rms " << fmt("%.2f", t.impact.residual_rms_ns) << " N s) | " << t.impact.collisions
    << " collisions; the burst lasts " << fmt("%.0f", t.impact.median_burst_ticks) << " ticks (median), its peak "
    << fmt("%.0f", t.impact.median_peak_force_n) << " N median, " << fmt("%.0f", t.impact.max_peak_force_n) << " N largest |\n\n";
  o << "The model takes each collision's logged force as given (a stiff leg on a stiff contact: the first burst's force "
       "is set by the impact, " << fmt("%.0f", t.impact.median_burst_ticks) << " ticks long here): the gains decide when "
       "it is detected, not how hard it is. Re-filtering the logged collisions at the logs' gains gives the logged "
       "detection tick in "
    << (t.model_checked - t.model_mismatched) << " of " << t.model_checked << " collisions the logs detected.\n\n";
  o << "## Gains (x and y; K_f = " << fmt("%g", t.current.gains.force_gain) << " kept)\n\n";
  o << "Requirements: detection within " << fmt("%.0f", t.options.detect_within_s * 1e3) << " ms (p90), free-swing |x_c| at most "
    << fmt("%.2f", t.options.deviation_fraction) << " x " << fmt("%.1f", detect_m * 1e3) << " mm, damping ratio in ["
    << fmt("%.2f", t.options.min_damping_ratio) << ", " << fmt("%.2f", t.options.max_damping_ratio)
    << "], fast pole no faster than tau_f + (delay + 1) ticks, and with the foot's "
    << fmt("%.2f", t.data.foot_mass_kg) << " kg below the sensor fed back (the force estimate sees its acceleration a tick "
       "late) no pole slower than the admittance's own (magnitudes per tick; above 1 unstable).\n\n";
  o << "| | M (kg) | D_T (N s/m) | K_T (N/m) | zeta | fast tau (ms) | slowest pole with the foot's inertia / alone | "
       "free-swing max |x_c| (mm) | delay median / p90 / max (ms) | missed | objective |\n"
       "|---|---|---|---|---|---|---|---|---|---|---|\n";
  const auto row = [&](const char* name, const GainScore& s) {
    const auto mark = [](bool ok) { return ok ? "" : " (!)"; };
    o << "| " << name << " | " << fmt("%.3g", s.gains.mass_kg) << " | " << fmt("%.4g", s.gains.damping_n_s_per_m) << " | "
      << fmt("%.4g", s.gains.stiffness_n_per_m) << " | " << fmt("%.2f", s.damping_ratio) << mark(s.damping_ok) << " | "
      << fmt("%.1f", s.fast_time_constant_s * 1e3) << mark(s.follow_ok) << " | " << fmt("%.3f", s.feedback_radius) << " / "
      << fmt("%.3f", s.alone_radius) << mark(s.stable_ok) << " | " << fmt("%.2f", s.deviation_m * 1e3)
      << mark(s.deviation_ok) << " | " << fmt("%.1f", s.median_delay_s * 1e3) << " / " << fmt("%.1f", s.p90_delay_s * 1e3)
      << " / " << fmt("%.1f", s.max_delay_s * 1e3) << mark(s.delay_ok) << " | " << s.missed << " | "
      << fmt("%.3g", s.objective) << " |\n";
  };
  row("current", t.current);
  row("grid best", t.grid_best);
  row("fastest", t.fastest);
  row("tuned", t.tuned);
  o << "\nfastest: the objective's minimum (grid, then Ceres); tuned: of the gains (a 16 x 16 x 6 grid over M 0.1-10 kg, "
       "K_T 100-1e5 N/m and the damping ratio's range) that meet the requirements and detect every collision on the "
       "fastest's tick or sooner, the one with the least free-swing deviation.\n";
  o << "\n(!): a requirement not met. Delays and deviations are the logged forces re-filtered, with the foot's inertia "
       "fed back; not modelled: the held foot and its release after a detection, and the z axis, which the same M, D_T, "
       "K_T drive while the foot descends (K_f = controller.reactive.landing_vertical_force_gain).\n";
  if (!figure_name.empty()) o << "\n![impact fit residuals](" << figure_name << ")\n";
  if (!t.warnings.empty()) {
    o << "\n## Warnings\n\n";
    for (const std::string& w : t.warnings) o << "- " << w << "\n";
  }
  o << "\nCheck the tuned gains in closed loop on fresh seeds: `biped tune validate tuned.yaml SUITE`.\n";
  return o.str();
}

std::string admittance_tuned_yaml(const AdmittanceTuning& t) {
  std::ostringstream o;
  o << "# biped tune admittance: the swing foot's admittance of eq. (17), x and y\n";
  o << "controller:\n  reactive:\n";
  o << "    swing_mass_kg: " << fmt("%.4g", t.tuned.gains.mass_kg) << "\n";
  o << "    swing_damping_ns_m: " << fmt("%.4g", t.tuned.gains.damping_n_s_per_m) << "\n";
  o << "    swing_stiffness_n_m: " << fmt("%.4g", t.tuned.gains.stiffness_n_per_m) << "\n";
  return o.str();
}

}  // namespace biped::calib
