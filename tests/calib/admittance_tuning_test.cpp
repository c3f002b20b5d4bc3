// Admittance tuning from probe logs (calib/admittance_tuning.h): the fits recover known parameters
// from synthetic signals (the foot's lag and delay, the impact's mass), re-filtering is the
// controller's own admittance, the choice is no worse than a brute-force search on the same data,
// on a recorded probe of paper_2cm the logged x_c and detection tick are reproduced exactly, and
// bad input (no collisions, no logs, a bad option) gets a clear message.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <random>
#include <string>
#include <utility>

#include "app/walk_loop.h"
#include "calib/admittance_tuning.h"
#include "controller/telemetry.h"
#include "robot/sensor_frame.h"
#include "tests/support/probe_walks.h"
#include "tests/support/run_biped.h"

namespace biped::calib {
namespace {

namespace fs = std::filesystem;

std::string scratch(const std::string& name) { return test_support::scratch_dir("admittance_tuning_test", name); }

using test_support::input_error_of;

std::string record(const std::string& name, const std::string& scenario, std::vector<std::string> sets) {
  return test_support::record_probe(scratch(name), scenario, std::move(sets));
}

const std::string& probe_2cm() {
  static const std::string log = record("probe_2cm", "paper_2cm.yaml", {"duration_s=9"});
  return log;
}

// paper_2cm and paper_3cm, clean and with sensor noise: one collision each (the block).
const std::vector<std::string>& probes() {
  static const std::vector<std::string> logs = [] {
    std::vector<std::string> v{probe_2cm()};
    v.push_back(record("probe_2cm_n1", "paper_2cm.yaml", {"duration_s=9", "sim.sensor_noise=true", "seed=101"}));
    v.push_back(record("probe_3cm", "paper_3cm.yaml", {"duration_s=6"}));
    v.push_back(record("probe_3cm_n1", "paper_3cm.yaml", {"duration_s=6", "sim.sensor_noise=true", "seed=101"}));
    return v;
  }();
  return logs;
}

std::string quoted(const std::vector<std::string>& v) {
  std::string s;
  for (const std::string& x : v) s += " '" + x + "'";
  return s;
}

TEST(FootResponse, RecoversLagAndDelayFromSyntheticSwings) {
  // sole(k) = lag_tau(command(k - 1 - d)) + offset + noise, tau 15 ms, d = 1.
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 5e-5);
  const double tau = 0.015, a = 1.0 - std::exp(-kControlPeriod_s / tau);
  std::vector<FreeSwing> free;
  for (int s = 0; s < 20; ++s) {
    FreeSwing fs;
    const double offset = 0.001 * (s % 5) - 0.002;
    Eigen::Vector2d x(0.1 * s, 0.05);
    std::vector<Eigen::Vector2d> cmd;
    for (int k = 0; k < 120; ++k) {
      const double t = k * kControlPeriod_s;
      cmd.push_back(Eigen::Vector2d(0.1 * s + 0.3 * (1.0 - std::cos(3.0 * t)) / 2.0, 0.05 + 0.01 * std::sin(5.0 * t + s)));
    }
    x = cmd[0];
    for (int k = 0; k < 120; ++k) {
      if (k > 0) x += a * (cmd[static_cast<std::size_t>(std::max(0, k - 2))] - x);
      for (std::size_t a = 0; a < 2; ++a) {
        fs.command_m[a].push_back(cmd[static_cast<std::size_t>(k)][static_cast<Eigen::Index>(a)]);
        fs.sole_m[a].push_back(x[static_cast<Eigen::Index>(a)] + offset + noise(rng));
        fs.force_n[a].push_back(0.0);
        fs.logged_x_c[a].push_back(0.0);
      }
    }
    free.push_back(fs);
  }
  const FootResponseFit f = fit_foot_response(free);
  ASSERT_TRUE(f.fitted) << f.problem;
  EXPECT_EQ(f.delay_ticks, 1);
  EXPECT_NEAR(f.time_constant_s.value, tau, 0.05 * tau);
  EXPECT_GT(f.time_constant_s.stderr_, 0.0);
  EXPECT_LT(f.time_constant_s.stderr_, 0.05 * tau);
}

TEST(ImpactFit, RecoversTheImpactMassAndStandsOutliers) {
  // Bursts of two ticks whose impulse is 6.5 kg times the speed, 5 % noise, one gross outlier.
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, 0.05);
  std::vector<Collision> cols;
  for (int i = 0; i < 30; ++i) {
    Collision c;
    c.speed_m_s = 0.2 + 0.03 * i;
    c.contact_index = 5;
    const double j = 6.5 * c.speed_m_s * (1.0 + noise(rng)) * (i == 7 ? 3.0 : 1.0);
    for (int k = 0; k < 12; ++k) {
      const bool burst = k == 5 || k == 6;
      c.force_n.push_back(burst ? j / (2.0 * kControlPeriod_s) : 0.0);
      c.in_contact.push_back(burst || k == 9);  // a second touch later is not the first burst
      c.command_m.push_back(0.0);
      c.x_c_m.push_back(0.0);
    }
    cols.push_back(c);
  }
  const ImpactFit f = fit_impact(cols);
  ASSERT_TRUE(f.fitted) << f.problem;
  EXPECT_NEAR(f.impact_mass_kg.value, 6.5, 0.15);
  EXPECT_GT(f.impact_mass_kg.stderr_, 0.0);
  EXPECT_LT(f.impact_mass_kg.stderr_, 0.3);
  EXPECT_EQ(f.median_burst_ticks, 2.0);
  EXPECT_EQ(f.collisions, 30);
  const ImpactFit none = fit_impact({});
  EXPECT_FALSE(none.fitted);
  EXPECT_NE(none.problem.find("collisions"), std::string::npos);
}

TEST(Redetection, IsTheControllersAdmittanceSteppedOverTheLoggedForce) {
  Collision c;
  c.contact_index = 10;
  for (int k = 0; k < 40; ++k) {
    c.force_n.push_back(k < 10 ? 1.0 : (k < 12 ? 400.0 : 0.0));
    c.in_contact.push_back(k == 10 || k == 11);
  }
  const controller::AdmittanceAxisGains g{1.5, 150.0, 1500.0, 1.0};
  const double detect = 0.006;
  controller::AdmittanceAxis ax(kControlPeriod_s, 0.04);
  ax.set_gains(g);
  int first = -1;
  for (int k = 0; k < 40 && first < 0; ++k) {
    if (std::fabs(ax.step(-c.force_n[static_cast<std::size_t>(k)])) >= detect && k >= c.contact_index) first = k;
  }
  ASSERT_GT(first, c.contact_index);
  RefilterModel rigid;  // no foot mass: the logged force as it is
  const CollisionOutcome out = redetect_collision(c, g, rigid, detect);
  ASSERT_TRUE(out.detected);
  // The crossing lies within the tick before the detecting one.
  EXPECT_GT(out.delay_s, (first - c.contact_index - 1) * kControlPeriod_s);
  EXPECT_LE(out.delay_s, (first - c.contact_index) * kControlPeriod_s + 1e-12);
  // A threshold the force never reaches: not detected, the delay is the collision's span.
  const CollisionOutcome miss = redetect_collision(c, g, rigid, 0.039);
  EXPECT_FALSE(miss.detected);
  EXPECT_DOUBLE_EQ(miss.delay_s, 30 * kControlPeriod_s);
}

// The force estimate sees the foot's own acceleration from x_c a tick late: a virtual mass well
// below the foot's (here under half of it) makes that loop grow tick by tick; above it the same
// kick dies out.
TEST(Refilter, AVirtualMassBelowTheFootsIsUnstable) {
  std::vector<double> input(200, 0.0), logged(200, 0.0);
  input[5] = 20.0;  // one tick of 20 N in an otherwise free swing
  RefilterModel m;
  m.foot_mass_kg = 1.0;
  const auto peak = [&](double mass_kg) {
    double p = 0.0;
    for (double v : refilter(input, logged, 0, {mass_kg, 40.0, 1000.0, 1.0}, m)) p = std::max(p, std::fabs(v));
    return p;
  };
  EXPECT_LT(peak(2.0), 0.002);
  EXPECT_GE(peak(0.3), m.max_displacement_m);  // runs into the displacement limit
  // At the logged gains (logged = what they gave) the feedback is zero: the plain admittance.
  const controller::AdmittanceAxisGains g{1.5, 150.0, 1500.0, 1.0};
  const std::vector<double> plain = refilter(input, logged, 0, g, RefilterModel{});
  const std::vector<double> again = refilter(input, plain, 0, g, m);
  for (std::size_t k = 0; k < plain.size(); ++k) EXPECT_EQ(again[k], plain[k]) << k;
}

TEST(PoleHelpers, DampingRatioAndFastTimeConstant) {
  const controller::AdmittanceAxisGains g{1.5, 150.0, 1500.0, 1.0};
  EXPECT_NEAR(damping_ratio(g), 150.0 / (2.0 * std::sqrt(1.5 * 1500.0)), 1e-12);
  // Poles of 1.5 s^2 + 150 s + 1500: (-150 -+ sqrt(150^2 - 4 * 1.5 * 1500)) / 3.
  const double fast = (150.0 + std::sqrt(150.0 * 150.0 - 4.0 * 1.5 * 1500.0)) / 3.0;
  EXPECT_NEAR(fast_time_constant_s(g), 1.0 / fast, 1e-12);
  EXPECT_TRUE(std::isinf(damping_ratio({1.0, 10.0, 0.0, 1.0})));
}

// ---- a recorded probe ---------------------------------------------------------------------------

const AdmittanceData& probe_data() {
  static const AdmittanceData d = [] {
    std::vector<TuningLog> logs;
    for (const std::string& p : probes()) logs.push_back(read_tuning_log(p));
    return admittance_data(logs);
  }();
  return d;
}

TEST(RecordedProbe, ReFilteringReproducesTheLoggedAdmittanceAndDetection) {
  const AdmittanceData& d = probe_data();
  ASSERT_FALSE(d.free.empty());
  ASSERT_GE(d.collisions.size(), 3u) << "the paper cases' block is a horizontal collision";
  EXPECT_EQ(d.refilter_error_m, 0.0);  // the controller's own admittance, bit for bit
  const controller::AdmittanceAxisGains g = d.current.swing_gains().axis[0];
  int checked = 0;
  for (const Collision& c : d.collisions) {
    // The logged x_c along the collision's direction, re-filtered from the first watched tick.
    controller::AdmittanceAxis ax(kControlPeriod_s, d.current.max_displacement_m);
    ax.set_gains(g);
    for (std::size_t k = static_cast<std::size_t>(c.watch_index); k < c.force_n.size(); ++k) {
      EXPECT_EQ(ax.step(-c.force_n[k]), c.x_c_m[k]) << k;
    }
    if (c.logged_detection_ticks < 0) continue;
    const RefilterModel model{d.current.max_displacement_m, d.foot_mass_kg, 0};
    const CollisionOutcome out = redetect_collision(c, g, model, d.current.horizontal_detect_m);
    ASSERT_TRUE(out.detected);
    EXPECT_EQ(static_cast<int>(std::ceil(out.delay_s / kControlPeriod_s - 1e-9)), c.logged_detection_ticks);
    ++checked;
  }
  EXPECT_GT(checked, 0);
}

TEST(RecordedProbe, TheChoiceIsNoWorseThanABruteForceSearch) {
  const AdmittanceData& d = probe_data();
  AdmittanceTuningOptions o;
  const AdmittanceTuning t = tune_admittance(d, o);
  EXPECT_TRUE(t.response.fitted);
  EXPECT_TRUE(t.impact.fitted);
  EXPECT_EQ(t.model_mismatched, 0);
  EXPECT_LE(t.fastest.objective, t.grid_best.objective);
  EXPECT_TRUE(t.tuned.meets_requirements());
  // The tuned gains detect every collision on the fastest's tick or sooner, with no more deviation.
  const std::vector<int>& fast = t.fastest.detection_ticks;
  const std::vector<int>& tuned = t.tuned.detection_ticks;
  ASSERT_EQ(fast.size(), d.collisions.size());
  ASSERT_EQ(fast.size(), tuned.size());
  for (std::size_t i = 0; i < fast.size(); ++i) {
    if (fast[i] >= 0) {
      EXPECT_GE(tuned[i], 0) << i;
      EXPECT_LE(tuned[i], fast[i]) << i;
    }
  }
  EXPECT_LE(t.tuned.deviation_m, t.fastest.deviation_m);
  // A virtual mass well below the foot's (an eighth of it): with the foot's inertia fed back its
  // free swing runs away past the threshold (such gains make false detections on flat ground in
  // closed loop), and the stability requirement rejects it; the current gains' stays well inside.
  EXPECT_GT(d.foot_mass_kg, 0.1);
  const RefilterModel model{d.current.max_displacement_m, d.foot_mass_kg, t.response.delay_ticks};
  const controller::AdmittanceAxisGains light{d.foot_mass_kg / 8.0, 30.0, 2000.0, 1.0};
  EXPECT_GT(free_swing_deviation_m(d.free, light, model), d.current.horizontal_detect_m);
  EXPECT_FALSE(score_gains(d, t.response, light, o).stable_ok);
  EXPECT_LT(free_swing_deviation_m(d.free, d.current.swing_gains().axis[0], model), 0.25 * d.current.horizontal_detect_m);
  // A search over other points of the same ranges finds nothing clearly better: neither a lower
  // objective than the fastest, nor, as fast on every tick and meeting the requirements, a
  // clearly smaller deviation than the tuned.
  double brute = std::numeric_limits<double>::infinity(), brute_deviation = brute;
  const std::vector<controller::AdmittanceAxisGains> other = gain_grid({12, 0.12, 9.6, 12, 130.0, 91000.0, 5}, o, 1.0);
  EXPECT_EQ(other.size(), 12u * 12u * 5u);
  for (const controller::AdmittanceAxisGains& g : other) {
    const GainScore s = score_gains(d, t.response, g, o);
    brute = std::min(brute, s.objective);
    if (!s.meets_requirements()) continue;
    // As fast on every tick, counted here apart from GainScore::as_fast_as.
    bool as_fast = true;
    for (std::size_t q = 0; q < fast.size(); ++q) {
      const int k = s.detection_ticks[q];
      as_fast = as_fast && (fast[q] < 0 || (k >= 0 && k <= fast[q]));
    }
    if (as_fast) brute_deviation = std::min(brute_deviation, s.deviation_m);
  }
  EXPECT_LE(t.fastest.objective, 1.05 * brute);
  EXPECT_LE(t.tuned.deviation_m, 1.1 * brute_deviation);
  const std::string yaml = admittance_tuned_yaml(t);
  EXPECT_NE(yaml.find("swing_mass_kg:"), std::string::npos);
  const std::string md = admittance_report_markdown(t, "impact_fit.png");
  EXPECT_NE(md.find("impact's effective mass"), std::string::npos);
  EXPECT_NE(md.find("| tuned |"), std::string::npos);
}

// The tuned gains in closed loop: a flat walk with sensor noise, no false detection, no fall.
TEST(RecordedProbe, TheTunedGainsWalkFlatGroundWithoutAFalseDetection) {
  const AdmittanceTuning t = tune_admittance(probe_data(), {});
  const controller::AdmittanceAxisGains& g = t.tuned.gains;
  app::WalkSummary walk;
  test_support::record_probe(scratch("tuned_flat"), "flat.yaml",
                             {"sim.sensor_noise=true", "seed=11", "controller.reactive.swing_mass_kg=" + std::to_string(g.mass_kg),
                              "controller.reactive.swing_damping_ns_m=" + std::to_string(g.damping_n_s_per_m),
                              "controller.reactive.swing_stiffness_n_m=" + std::to_string(g.stiffness_n_per_m)},
                             true, &walk);
  EXPECT_FALSE(walk.fell);
  for (const auto& e : walk.events) EXPECT_NE(e.kind, static_cast<int>(controller::EventKind::kHorizontalContact)) << e.t_s;
}

TEST(BadInput, NoLogsNoCollisionsBadOptions) {
  EXPECT_NE(input_error_of([] { admittance_data({}); }).find("no probe logs"), std::string::npos);
  // A flat probe walk has free swings but nothing to collide with.
  const std::string flat = record("flat", "flat.yaml", {"duration_s=4"});
  const AdmittanceData d = admittance_data({read_tuning_log(flat)});
  EXPECT_TRUE(d.collisions.empty());
  EXPECT_NE(input_error_of([&] { tune_admittance(d, {}); }).find("collisions"), std::string::npos);
  AdmittanceTuningOptions o;
  o.deviation_fraction = 0.0;
  EXPECT_NE(input_error_of([&] { o.validate(); }).find("--deviation-fraction"), std::string::npos);
  o = {};
  o.min_damping_ratio = 3.0;
  EXPECT_NE(input_error_of([&] { o.validate(); }).find("--min-damping-ratio"), std::string::npos);
  // Through the command: exit 2 and the file named.
  auto r = test_support::run_biped("tune admittance '" + flat + "'");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("collisions"), std::string::npos) << r.output;
  r = test_support::run_biped("tune admittance '" + probe_2cm() + "' --deviation-fraction 2");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("--deviation-fraction"), std::string::npos) << r.output;
  r = test_support::run_biped("tune admittance /nonexistent/probe.mcap");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("/nonexistent/probe.mcap"), std::string::npos) << r.output;
}

TEST(Command, WritesTheReportTheFigureAndTheYaml) {
  const std::string out = scratch("cli");
  const auto r = test_support::run_biped("tune admittance" + quoted(probes()) + " --report '" + out + "' --out '" + out +
                                         "/tuned.yaml'");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(fs::exists(out + "/report.md"));
  EXPECT_GT(fs::file_size(out + "/impact_fit.png"), 1000u);
  EXPECT_TRUE(fs::exists(out + "/tuned.yaml"));
  EXPECT_NE(r.output.find("| current |"), std::string::npos);
}

}  // namespace
}  // namespace biped::calib
