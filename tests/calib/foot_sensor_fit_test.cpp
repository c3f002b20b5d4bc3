// The foot sensor fit on synthetic samples with a known mass and bias (random orientations and
// accelerations, Gaussian noise, 5% outliers of an unnoticed contact), its input checks, and the
// threshold rule against its documented formula.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>

#include "calib/foot_sensor_fit.h"
#include "base/input_error.h"

namespace biped::calib {
namespace {

constexpr double kG = 9.81;

struct Synthetic {
  std::vector<FootSample> samples;
  double mass_kg;
  Eigen::Vector3d bias_n;
};

// reading = R^T m (g - a) + bias + noise; every 20th sample (5%) with a contact of 30-80 N.
Synthetic make_samples(std::size_t n, double mass_kg, const Eigen::Vector3d& bias_n, double noise_n,
                       double outlier_fraction, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  Synthetic s{{}, mass_kg, bias_n};
  const std::size_t every = outlier_fraction > 0 ? static_cast<std::size_t>(std::lround(1.0 / outlier_fraction)) : 0;
  for (std::size_t i = 0; i < n; ++i) {
    FootSample x;
    // Orientations up to about 0.5 rad from upright; accelerations up to 8 m/s^2 per axis.
    const Eigen::Vector3d rv(0.5 * uni(rng), 0.5 * uni(rng), M_PI * uni(rng));
    x.R_world_sole = Eigen::AngleAxisd(rv.norm(), rv.normalized()).toRotationMatrix();
    x.accel_world_m_s2 = Eigen::Vector3d(8.0 * uni(rng), 8.0 * uni(rng), 8.0 * uni(rng));
    x.reading_sole_n = x.R_world_sole.transpose() * (mass_kg * (Eigen::Vector3d(0, 0, -kG) - x.accel_world_m_s2)) +
                       bias_n + noise_n * Eigen::Vector3d(gauss(rng), gauss(rng), gauss(rng));
    if (every > 0 && i % every == every / 2) {
      // An unnoticed contact: the ground pushes the sole up (and a little sideways).
      x.reading_sole_n += x.R_world_sole.transpose() * Eigen::Vector3d(10.0 * uni(rng), 10.0 * uni(rng), 55.0 + 25.0 * uni(rng));
    }
    s.samples.push_back(x);
  }
  return s;
}

TEST(FootSensorFit, RecoversMassAndBiasDespiteNoiseAndOutliers) {
  const Synthetic s = make_samples(600, 1.639, Eigen::Vector3d(1.5, -2.0, 3.0), 1.0, 0.05, 7);
  const FootSensorFit fit = fit_foot_sensor(s.samples);
  EXPECT_NEAR(fit.mass_kg, s.mass_kg, 0.02 * s.mass_kg);
  EXPECT_LT((fit.bias_sole_n - s.bias_n).cwiseAbs().maxCoeff(), 0.5) << fit.bias_sole_n.transpose();
  EXPECT_TRUE(fit.converged) << fit.termination;
  EXPECT_EQ(fit.termination, "CONVERGENCE");
  EXPECT_EQ(fit.sample_count, 600u);
  // The robust spread sees the Gaussian noise, not the outliers; the RMS and max see them.
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(fit.residual_spread_n[i], 1.0, 0.2) << i;
    EXPECT_GE(fit.residual_max_abs_n[i], fit.residual_rms_n[i]);
  }
  EXPECT_GT(fit.residual_max_abs_n.z(), 20.0);
}

TEST(FootSensorFit, HuberLossBeatsPlainLeastSquaresOnOutliers) {
  const Synthetic s = make_samples(600, 1.2, Eigen::Vector3d(0.0, 0.0, -4.0), 0.5, 0.05, 11);
  FootFitOptions plain;
  plain.huber_scale_n = 1e4;  // quadratic everywhere: plain least squares
  const double err_huber = std::fabs(fit_foot_sensor(s.samples).mass_kg - s.mass_kg);
  const double err_plain = std::fabs(fit_foot_sensor(s.samples, plain).mass_kg - s.mass_kg);
  EXPECT_LT(err_huber, err_plain);
}

TEST(FootSensorFit, ExactDataIsFittedExactly) {
  const Synthetic s = make_samples(80, 2.5, Eigen::Vector3d(-0.7, 0.3, 12.0), 0.0, 0.0, 3);
  const FootSensorFit fit = fit_foot_sensor(s.samples);
  EXPECT_NEAR(fit.mass_kg, 2.5, 1e-8);
  EXPECT_LT((fit.bias_sole_n - s.bias_n).norm(), 1e-7);
  EXPECT_LT(fit.residual_rms_n.maxCoeff(), 1e-7);
}

TEST(FootSensorFit, IsDeterministic) {
  const Synthetic s = make_samples(300, 1.639, Eigen::Vector3d(1, 2, 3), 1.0, 0.05, 5);
  const FootSensorFit a = fit_foot_sensor(s.samples), b = fit_foot_sensor(s.samples);
  EXPECT_EQ(a.mass_kg, b.mass_kg);
  EXPECT_EQ(a.bias_sole_n, b.bias_sole_n);
}

TEST(FootSensorFit, TooFewSamplesIsAnInputError) {
  const Synthetic s = make_samples(49, 1.639, Eigen::Vector3d::Zero(), 1.0, 0.0, 1);
  try {
    fit_foot_sensor(s.samples);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("49 free-swing samples, expected at least 50"), std::string::npos) << e.what();
  }
  EXPECT_THROW(fit_foot_sensor({}), InputError);
  FootFitOptions few;
  few.min_samples = 10;
  EXPECT_NO_THROW(fit_foot_sensor(s.samples, few));
}

TEST(FootSensorFit, BadSamplesAndOptionsAreInputErrors) {
  Synthetic s = make_samples(60, 1.639, Eigen::Vector3d::Zero(), 1.0, 0.0, 1);
  s.samples[17].accel_world_m_s2.x() = std::nan("");
  EXPECT_THROW(fit_foot_sensor(s.samples), InputError);
  FootFitOptions bad;
  bad.huber_scale_n = 0.0;
  try {
    fit_foot_sensor(make_samples(60, 1.0, Eigen::Vector3d::Zero(), 1.0, 0.0, 1).samples, bad);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("huber_scale_n = 0"), std::string::npos) << e.what();
  }
}

TEST(RecommendThresholds, FollowTheDocumentedRule) {
  FootSensorFit fit;
  fit.residual_spread_n = Eigen::Vector3d(2.0, 3.0, 5.0);
  ThresholdRule rule;  // k 6, floor 20 N, release 0.5, K_T 1500, margin 2, floor 4 mm
  DetectionThresholds t = recommend_thresholds(fit, rule);
  EXPECT_DOUBLE_EQ(t.vertical_detect_n, 30.0);           // 6 * 5 N above the 20 N floor
  EXPECT_DOUBLE_EQ(t.vertical_release_n, 15.0);
  EXPECT_DOUBLE_EQ(t.horizontal_detect_m, 2.0 * 6.0 * 3.0 / 1500.0);  // 24 mm, y is the larger spread
  EXPECT_DOUBLE_EQ(t.horizontal_release_m, 0.5 * t.horizontal_detect_m);

  // A quiet sensor: both floors.
  fit.residual_spread_n = Eigen::Vector3d(0.1, 0.1, 0.1);
  t = recommend_thresholds(fit, rule);
  EXPECT_DOUBLE_EQ(t.vertical_detect_n, 20.0);
  EXPECT_DOUBLE_EQ(t.vertical_release_n, 10.0);
  EXPECT_DOUBLE_EQ(t.horizontal_detect_m, 0.004);
  EXPECT_DOUBLE_EQ(t.horizontal_release_m, 0.002);

  // A stiffer admittance moves less for the same force.
  fit.residual_spread_n = Eigen::Vector3d(3.0, 1.0, 1.0);
  rule.swing_stiffness_n_m = 3000.0;
  rule.k_sigma = 4.0;
  t = recommend_thresholds(fit, rule);
  EXPECT_DOUBLE_EQ(t.horizontal_detect_m, 2.0 * 4.0 * 3.0 / 3000.0);

  rule.release_fraction = 1.0;
  EXPECT_THROW(recommend_thresholds(fit, rule), InputError);
}

TEST(RobustSpread, IsTheGaussianSigmaAndIgnoresOutliers) {
  std::mt19937 rng(2);
  std::normal_distribution<double> g(3.0, 2.0);
  std::vector<double> v;
  for (int i = 0; i < 4000; ++i) v.push_back(i % 20 == 0 ? 1e3 : g(rng));
  EXPECT_NEAR(robust_spread(v), 2.0, 0.15);
  EXPECT_EQ(robust_spread({}), 0.0);
  EXPECT_EQ(robust_spread({1.0, 1.0, 1.0}), 0.0);
}

}  // namespace
}  // namespace biped::calib
