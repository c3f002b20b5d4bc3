#include "calib/foot_sensor_fit.h"

#include <ceres/ceres.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "base/input_error.h"

namespace biped::calib {
namespace {

// Range checks naming the key: lo_open excludes the lower bound.
void range(const std::string& key, double v, double lo, double hi, bool lo_open = false) {
  const bool ok = std::isfinite(v) && (lo_open ? v > lo : v >= lo) && v <= hi;
  if (ok) return;
  std::ostringstream os;
  os << key << " = " << v << ": expected a number in " << (lo_open ? "(" : "[") << lo << ", " << hi << "]";
  throw InputError(os.str());
}

// reading_S - (R_WS^T m (g - a_W) + bias_S) for one sample; parameters m (1) and bias (3).
struct FootResidual {
  FootResidual(const FootSample& s, double gravity_m_s2)
      : reading(s.reading_sole_n),
        // g - a in sole axes does not depend on the parameters: computed once.
        load_S(s.R_world_sole.transpose() * (Eigen::Vector3d(0.0, 0.0, -gravity_m_s2) - s.accel_world_m_s2)) {}

  template <class T>
  bool operator()(const T* const mass, const T* const bias, T* residual) const {
    for (int i = 0; i < 3; ++i) residual[i] = T(reading[i]) - (mass[0] * T(load_S[i]) + bias[i]);
    return true;
  }

  Eigen::Vector3d reading;
  Eigen::Vector3d load_S;
};

double median_of(std::vector<double>& v) {
  if (v.empty()) return 0.0;
  const std::size_t n = v.size();
  std::nth_element(v.begin(), v.begin() + static_cast<long>(n / 2), v.end());
  const double hi = v[n / 2];
  if (n % 2 == 1) return hi;
  const double lo = *std::max_element(v.begin(), v.begin() + static_cast<long>(n / 2));
  return 0.5 * (lo + hi);
}

bool finite(const Eigen::MatrixXd& m) { return m.allFinite(); }

}  // namespace

void FootFitOptions::validate() const {
  range("huber_scale_n", huber_scale_n, 0.0, 1e4, true);
  range("min_samples", static_cast<double>(min_samples), 4.0, 1e9);
  range("gravity_m_s2", gravity_m_s2, 0.0, 100.0, true);
  range("initial_mass_kg", initial_mass_kg, 0.0, 1e3);
  range("max_iterations", max_iterations, 1.0, 10000.0);
}

void ThresholdRule::validate() const {
  range("k_sigma", k_sigma, 0.0, 100.0, true);
  range("vertical_floor_n", vertical_floor_n, 0.0, 1e4);
  if (!(release_fraction > 0.0 && release_fraction < 1.0)) {
    std::ostringstream os;
    os << "release_fraction = " << release_fraction << ": expected a number in (0, 1)";
    throw InputError(os.str());
  }
  range("swing_stiffness_n_m", swing_stiffness_n_m, 0.0, 1e7, true);
  range("horizontal_margin", horizontal_margin, 1.0, 100.0);
  range("horizontal_floor_m", horizontal_floor_m, 0.0, 1.0);
}

double robust_spread(std::vector<double> values) {
  if (values.empty()) return 0.0;
  const double med = median_of(values);
  for (double& v : values) v = std::fabs(v - med);
  return 1.4826 * median_of(values);
}

FootSensorFit fit_foot_sensor(const std::vector<FootSample>& samples, const FootFitOptions& options) {
  options.validate();
  if (samples.size() < options.min_samples) {
    throw InputError("foot sensor fit: " + std::to_string(samples.size()) + " free-swing samples, expected at least " +
                     std::to_string(options.min_samples));
  }
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const FootSample& s = samples[i];
    if (!finite(s.reading_sole_n) || !finite(s.R_world_sole) || !finite(s.accel_world_m_s2)) {
      throw InputError("foot sensor fit: sample " + std::to_string(i) + " is not finite");
    }
  }

  double mass = options.initial_mass_kg;
  double bias[3] = {0.0, 0.0, 0.0};
  ceres::Problem::Options po;
  // The loss is shared by every residual block: the problem must not delete it per block.
  po.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  ceres::Problem problem(po);
  ceres::HuberLoss loss(options.huber_scale_n);
  for (const FootSample& s : samples) {
    problem.AddResidualBlock(new ceres::AutoDiffCostFunction<FootResidual, 3, 1, 3>(
                                 new FootResidual(s, options.gravity_m_s2)),
                             &loss, &mass, bias);
  }
  ceres::Solver::Options so;
  so.linear_solver_type = ceres::DENSE_QR;
  so.max_num_iterations = options.max_iterations;
  so.num_threads = 1;  // deterministic
  so.logging_type = ceres::SILENT;
  so.minimizer_progress_to_stdout = false;
  ceres::Solver::Summary summary;
  ceres::Solve(so, &problem, &summary);

  FootSensorFit fit;
  fit.mass_kg = mass;
  fit.bias_sole_n = Eigen::Vector3d(bias[0], bias[1], bias[2]);
  fit.sample_count = samples.size();
  fit.termination = ceres::TerminationTypeToString(summary.termination_type);
  fit.converged = summary.termination_type == ceres::CONVERGENCE;
  fit.iterations = static_cast<int>(summary.iterations.size()) - 1;

  std::vector<double> axis[3];
  for (auto& a : axis) a.reserve(samples.size());
  Eigen::Vector3d sq = Eigen::Vector3d::Zero();
  for (const FootSample& s : samples) {
    const FootResidual r(s, options.gravity_m_s2);
    const Eigen::Vector3d e = s.reading_sole_n - (fit.mass_kg * r.load_S + fit.bias_sole_n);
    for (int i = 0; i < 3; ++i) {
      axis[i].push_back(e[i]);
      sq[i] += e[i] * e[i];
      fit.residual_max_abs_n[i] = std::max(fit.residual_max_abs_n[i], std::fabs(e[i]));
    }
  }
  const double n = static_cast<double>(samples.size());
  for (int i = 0; i < 3; ++i) {
    fit.residual_rms_n[i] = std::sqrt(sq[i] / n);
    fit.residual_spread_n[i] = robust_spread(axis[i]);
    fit.residual_median_n[i] = median_of(axis[i]);
  }
  return fit;
}

DetectionThresholds recommend_thresholds(const FootSensorFit& fit, const ThresholdRule& rule) {
  rule.validate();
  DetectionThresholds t;
  t.vertical_detect_n = std::max(rule.vertical_floor_n, rule.k_sigma * fit.residual_spread_n.z());
  t.vertical_release_n = rule.release_fraction * t.vertical_detect_n;
  const double f_h = rule.k_sigma * std::max(fit.residual_spread_n.x(), fit.residual_spread_n.y());
  t.horizontal_detect_m = std::max(rule.horizontal_floor_m, rule.horizontal_margin * f_h / rule.swing_stiffness_n_m);
  t.horizontal_release_m = rule.release_fraction * t.horizontal_detect_m;
  return t;
}

}  // namespace biped::calib
