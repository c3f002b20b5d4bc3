// Threshold tuning from probe logs (calib/threshold_tuning.h): the fits recover known parameters
// from synthetic signals, the threshold choice agrees with a brute-force search on the same model,
// re-detection on recorded walks (observe-only and acting) reproduces the logged detector tick for
// tick, and bad input (no /truth, no free swing, another robot, no logs) names the file.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include "app/log_schema.h"
#include "app/params.h"
#include "app/scenario.h"
#include "app/walk_loop.h"
#include "base/input_error.h"
#include "calib/threshold_tuning.h"
#include "recorder/mcap_reader.h"
#include "recorder/mcap_writer.h"
#include "robot/urdf_loader.h"
#include "tests/support/run_biped.h"

namespace biped::calib {
namespace {

namespace fs = std::filesystem;

std::string scratch(const std::string& name) {
  const std::string dir = ::testing::TempDir() + "/threshold_tuning_test/" + name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

template <class F>
std::string input_error_of(F f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no InputError)";
}

// A short walk of `scenario` recorded as `biped tune record` records it (truth every tick), with
// the detection observing only unless `acting`.
std::string record(const std::string& name, const std::string& scenario, std::vector<std::string> sets, bool acting = false) {
  const std::string dir = scratch(name);
  if (!acting) sets.push_back("controller.reactive.observe_only=true");
  std::vector<app::SetArg> s;
  for (const std::string& x : sets) s.push_back(app::parse_set_argument(x));
  const app::Scenario sc = app::load_scenario(std::string(BIPED_SOURCE_DIR) + "/data/scenarios/" + scenario, s);
  const app::ParamSet params = app::load_params_for(sc);
  const RobotModel model = load_urdf_file(sc.robot.urdf_path);
  app::WalkOptions o;
  o.log_path = dir + "/walk.mcap";
  o.truth_period_ticks = 1;
  app::run_walk(sc, params, model, o);
  return o.log_path;
}

// paper_2cm and paper_3cm up to just past the block (the right foot's second swing hits it).
const std::string& probe_2cm() {
  static const std::string log = record("probe_2cm", "paper_2cm.yaml", {"duration_s=5"});
  return log;
}
const std::string& probe_3cm() {
  static const std::string log = record("probe_3cm", "paper_3cm.yaml", {"duration_s=5"});
  return log;
}

// Copies a log, leaving out `drop_topic` and replacing `from` by `to` in the URDF attachment.
void copy_log(const std::string& in, const std::string& out, const std::string& drop_topic, const std::string& from = "",
              const std::string& to = "") {
  recorder::McapReader r;
  r.open(in);
  recorder::McapWriter w;
  w.open(out);
  std::map<std::uint16_t, std::uint16_t> ids;
  for (const auto& [id, ch] : r.channels()) {
    if (ch.topic == drop_topic) continue;
    std::uint16_t schema = 0;
    if (const recorder::SchemaInfo* s = r.schema_of(id)) schema = w.add_schema(s->name, s->encoding, s->data);
    ids[id] = w.add_channel(schema, ch.topic, ch.message_encoding, ch.metadata);
  }
  for (const recorder::MetadataRecord& m : r.metadata()) w.add_metadata(m.name, m.values);
  for (const recorder::AttachmentRecord& a : r.attachments()) {
    std::string text(a.data.begin(), a.data.end());
    if (!from.empty()) {
      const std::size_t p = text.find(from);
      if (p != std::string::npos) text.replace(p, from.size(), to);
    }
    w.add_attachment(a.name, a.media_type, std::vector<std::uint8_t>(text.begin(), text.end()), a.log_time_ns,
                     a.create_time_ns);
  }
  r.read_messages([&](const recorder::MessageView& m) {
    const auto it = ids.find(m.channel_id);
    if (it != ids.end()) w.write(it->second, m.log_time_ns, m.publish_time_ns, m.data, m.size);
  });
  w.close();
}

// ---- fits on synthetic signals ---------------------------------------------------------------

TEST(ThresholdTuningFits, NoiseFitRecoversMeanSpreadAndCorrelation) {
  // value = b0 + b_a a + b_v v + (s0 + s_a |a|) e, e an AR(1) unit-variance sequence per run,
  // plus 0.5 % gross outliers that the robust losses must not follow.
  const double b0 = 0.002, b_a = 5e-4, b_v = -1e-3, s0 = 3e-4, s_a = 1e-4, rho = 0.6;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> ua(-5.0, 5.0), uv(-0.5, 0.5), u01(0.0, 1.0);
  std::normal_distribution<double> n01(0.0, 1.0);
  std::vector<NoiseSample> samples;
  for (int run = 0; run < 60; ++run) {
    double e = n01(rng);
    for (int k = 0; k < 100; ++k) {
      e = rho * e + std::sqrt(1.0 - rho * rho) * n01(rng);
      const double a = ua(rng), v = uv(rng);
      double value = b0 + b_a * a + b_v * v + (s0 + s_a * std::fabs(a)) * e;
      if (u01(rng) < 0.005) value += 0.05;  // about 100 sigma
      samples.push_back({value, a, v, run});
    }
  }
  const NoiseFit f = fit_noise(samples, "synthetic");
  EXPECT_TRUE(f.converged);
  EXPECT_EQ(f.samples, samples.size());
  EXPECT_EQ(f.runs, 60u);
  EXPECT_NEAR(f.mean_offset, b0, 2e-5);
  EXPECT_NEAR(f.mean_per_accel, b_a, 0.03 * b_a);
  EXPECT_NEAR(f.mean_per_velocity, b_v, 0.05 * std::fabs(b_v));
  EXPECT_NEAR(f.sigma_floor, s0, 0.10 * s0);
  EXPECT_NEAR(f.sigma_per_accel, s_a, 0.10 * s_a);
  EXPECT_NEAR(f.lag1_correlation, rho, 0.05);
}

TEST(ThresholdTuningFits, NoiseFitNeedsEnoughFiniteSamples) {
  std::vector<NoiseSample> few(10, NoiseSample{1.0, 0.0, 0.0, 0});
  EXPECT_NE(input_error_of([&] { fit_noise(few, "vertical F_z"); }).find("vertical F_z: 10 free-swing samples"),
            std::string::npos);
  std::vector<NoiseSample> bad(40, NoiseSample{1.0, 0.0, 0.0, 0});
  bad[3].value = std::nan("");
  EXPECT_NE(input_error_of([&] { fit_noise(bad, "x"); }).find("sample 3 is not finite"), std::string::npos);
}

TEST(ThresholdTuningFits, RiseFitRecoversJumpAndRatePerImpactSpeed) {
  const double j = 40.0, k = 9000.0;  // N per m/s, N per s per m/s
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> uv(0.05, 0.3);
  std::normal_distribution<double> n01(0.0, 1.0);
  std::vector<RiseSample> samples;
  for (int c = 0; c < 12; ++c) {
    const double v = uv(rng);
    for (int t = 0; t <= 6; ++t) {
      const double tau = 0.005 * t;
      samples.push_back({tau, v * (j + k * tau) + 0.5 * n01(rng), v, c});
    }
  }
  samples[5].rise += 200.0;  // one gross outlier
  const RiseFit f = fit_rise(samples, "synthetic");
  EXPECT_TRUE(f.converged);
  EXPECT_EQ(f.contacts, 12u);
  EXPECT_NEAR(f.jump_per_speed, j, 0.05 * j);
  EXPECT_NEAR(f.rate_per_speed, k, 0.03 * k);
  ASSERT_EQ(f.residuals.size(), samples.size());
  EXPECT_GT(std::fabs(f.residuals[5]), 150.0);  // the outlier is left out, not fitted
}

TEST(ThresholdTuningFits, RiseFitNeedsAContact) {
  EXPECT_NE(input_error_of([] { fit_rise({}, "horizontal x_c after a collision"); })
                .find("horizontal x_c after a collision: 0 true contacts"),
            std::string::npos);
}

// ---- the choice against a brute-force search -------------------------------------------------

SignalModel synthetic_model(Signal signal) {
  SignalModel m;
  m.signal = signal;
  const bool h = signal == Signal::kHorizontal;
  for (int j = 0; j < 2; ++j) {
    NoiseFit& n = m.noise[static_cast<std::size_t>(j)];
    n.mean_offset = h ? 2e-4 * (j == 0 ? 1.0 : -1.0) : 3.0;
    n.mean_per_accel = h ? 1e-4 : 0.8;
    n.mean_per_velocity = h ? -5e-4 : 2.0;
    n.sigma_floor = h ? 4e-4 : 2.5;
    n.sigma_per_accel = h ? 5e-5 : 0.3;
    n.lag1_correlation = h ? 0.9 : 0.3;
  }
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> ua(-6.0, 6.0), uv(-0.6, 0.6), us(0.05, 0.4), ul(0.0, h ? 2e-3 : 10.0);
  for (int s = 0; s < 20; ++s) {
    std::vector<FreeTick> ticks(60);
    for (FreeTick& t : ticks) t = {{ua(rng), ua(rng)}, {uv(rng), uv(rng)}};
    m.free_swings.push_back(ticks);
  }
  for (int c = 0; c < 25; ++c) m.contacts.push_back({ul(rng), us(rng), c % 5 == 0 ? 0.03 : 0.0});
  m.rise.jump_per_speed = h ? 5e-3 : 60.0;
  m.rise.rate_per_speed = h ? 0.6 : 8000.0;
  return m;
}

void expect_choice_matches_brute_force(Signal signal, double bound) {
  SCOPED_TRACE(signal == Signal::kHorizontal ? "horizontal" : "vertical");
  const SignalModel m = synthetic_model(signal);
  ChoiceOptions o;
  o.max_false_per_1000 = bound;
  o.search_min = signal == Signal::kHorizontal ? 1e-4 : 1.0;
  o.search_max = signal == Signal::kHorizontal ? 0.04 : 500.0;
  o.tolerance = (o.search_max - o.search_min) * 1e-7;
  const ThresholdChoice c = choose_threshold(m, o);
  ASSERT_TRUE(c.feasible);
  // Brute force: every grid threshold, its predicted false rate and delay; the feasible one with
  // the least delay (the smallest such threshold among equal delays).
  const int n = 1000;
  const double step = (o.search_max - o.search_min) / n;
  double best = std::nan(""), best_delay = std::numeric_limits<double>::infinity();
  for (int i = 0; i <= n; ++i) {
    const double th = o.search_min + step * i;
    if (predicted_false_per_1000(m, th) > bound) continue;
    const double d = predicted_mean_delay_s(m, th);
    if (d < best_delay) {
      best_delay = d;
      best = th;
    }
  }
  ASSERT_TRUE(std::isfinite(best));
  // The bisection's threshold is within one grid step above the first feasible grid point ...
  EXPECT_LE(c.detect, best + o.tolerance);
  EXPECT_GE(c.detect, best - step - o.tolerance);
  EXPECT_LE(c.predicted_false_per_1000, bound);
  // ... and no feasible grid threshold is faster.
  EXPECT_LE(c.predicted_mean_delay_s, best_delay + 1e-12);
  // Just below it the bound is broken (it is the smallest feasible threshold).
  EXPECT_GT(predicted_false_per_1000(m, c.detect - 2.0 * o.tolerance), bound);
  EXPECT_LE(c.release, o.release_max_fraction * c.detect + 1e-15);
  EXPECT_GE(c.release, o.release_min_fraction * c.detect - 1e-15);
}

TEST(ThresholdTuningChoice, MatchesABruteForceSearchOnTheSameModel) {
  for (double bound : {0.1, 1.0, 10.0}) {
    SCOPED_TRACE(bound);
    expect_choice_matches_brute_force(Signal::kHorizontal, bound);
    expect_choice_matches_brute_force(Signal::kVertical, bound);
  }
}

TEST(ThresholdTuningChoice, PredictionsAreMonotoneInTheThreshold) {
  const SignalModel m = synthetic_model(Signal::kVertical);
  double last_false = 1e300, last_delay = -1.0;
  for (double th = 1.0; th < 100.0; th += 0.7) {
    const double f = predicted_false_per_1000(m, th), d = predicted_mean_delay_s(m, th);
    EXPECT_LE(f, last_false);
    EXPECT_GE(d, last_delay);
    last_false = f;
    last_delay = d;
  }
}

// ---- recorded walks ---------------------------------------------------------------------------

TEST(ThresholdTuningLogs, RedetectionMatchesTheLoggedDetectorTickForTick) {
  const TuningLog log = read_tuning_log(probe_2cm());
  EXPECT_TRUE(log.observe_only);
  EXPECT_EQ(log.replay_mismatch_ticks, 0u);
  EXPECT_DOUBLE_EQ(log.truth_period_s, 0.005);
  ASSERT_GE(log.swings.size(), 4u);
  const RedetectionCheck c = check_redetection(log);
  EXPECT_EQ(c.mismatched_ticks, 0u) << c.first_mismatch;
  EXPECT_EQ(c.mismatched_events, 0u) << c.first_mismatch;
  EXPECT_GT(c.ticks, 300u);
  // Not a vacuous match: the block is detected (a horizontal event, a set flag), the landings too.
  std::size_t events = 0, set_flags = 0;
  for (const Swing& sw : log.swings) {
    events += sw.logged_events.size();
    for (const SwingTick& t : sw.ticks) set_flags += t.logged_state[0] + t.logged_state[1] + t.logged_state[2];
    // The log's own release reproduces the start of the watch (the kLiftOff -> kSwing test).
    EXPECT_FALSE(redetect(sw, log.current).watch_start_moved) << sw.number;
  }
  EXPECT_GE(events, 1u);
  EXPECT_GT(set_flags, 10u);
  // A different threshold changes the first crossings: a very high one detects nothing.
  controller::ContactDetectorParams high = log.current;
  high.horizontal_detect_m = 0.5;
  high.vertical_detect_n = 1e5;
  high.vertical_release_n = log.current.vertical_release_n;
  for (const Swing& sw : log.swings) {
    const Redetection r = redetect(sw, high);
    EXPECT_EQ(r.horizontal_index, -1);
    EXPECT_EQ(r.vertical_index, -1);
  }
}

TEST(ThresholdTuningLogs, RedetectionMatchesAWalkThatActsOnItsDetections) {
  const std::string acting = record("acting_2cm", "paper_2cm.yaml", {"duration_s=5"}, true);
  const TuningLog log = read_tuning_log(acting);
  EXPECT_FALSE(log.observe_only);
  const RedetectionCheck c = check_redetection(log);
  EXPECT_EQ(c.mismatched_ticks, 0u) << c.first_mismatch;
  EXPECT_GT(c.ticks, 200u);
  // It is no probe log: tuning refuses it, naming the key.
  const std::string e = input_error_of([&] { tune_thresholds(std::vector<std::string>{acting}); });
  EXPECT_NE(e.find(acting), std::string::npos) << e;
  EXPECT_NE(e.find("controller.reactive.observe_only = false"), std::string::npos) << e;
}

TEST(ThresholdTuningLogs, TheBlockIsLabelledACollisionAndTheFlatLandingsOnTime) {
  const TuningLog log = read_tuning_log(probe_2cm());
  int collisions = 0, on_time = 0;
  for (const Swing& sw : log.swings) {
    if (sw.contact.kind == ContactKind::kCollision) {
      ++collisions;
      EXPECT_EQ(sw.foot, 0);  // the right foot's swing hits the block
      EXPECT_LT(sw.contact.time_s, sw.planned_landing_s - 0.1);
      EXPECT_GT(sw.contact.impact_speed_m_s, 0.05);
      EXPECT_GE(sw.contact.tick_index, 0);
    }
    if (sw.contact.kind == ContactKind::kOnTimeLanding) ++on_time;
  }
  EXPECT_EQ(collisions, 1);
  EXPECT_GE(on_time, 2);
}

TEST(ThresholdTuningLogs, TuningIsDeterministicAndWithinItsBound) {
  const std::vector<std::string> logs = {probe_2cm(), probe_3cm()};
  const ThresholdTuning a = tune_thresholds(logs);
  const ThresholdTuning b = tune_thresholds(logs);
  EXPECT_EQ(tuned_yaml(a), tuned_yaml(b));
  EXPECT_EQ(tuning_report_markdown(a, {}), tuning_report_markdown(b, {}));
  for (const SignalTuning& s : a.signals) {
    SCOPED_TRACE(s.key_detect);
    if (s.choice.feasible) {
      EXPECT_LE(s.choice.predicted_false_per_1000, a.max_false_per_1000);
    }
    EXPECT_LE(s.choice.release, s.choice.detect);
    EXPECT_GT(s.choice.release, 0.0);
    EXPECT_EQ(s.curve.size(), 41u);
    EXPECT_GE(s.model.rise.contacts, 1u);
  }
  for (const RedetectionCheck& c : a.checks) EXPECT_EQ(c.mismatched_ticks + c.mismatched_events, 0u) << c.first_mismatch;
  EXPECT_EQ(a.current.vertical_detect_n, 60.0);
  EXPECT_EQ(a.signals[0].current_detect, 0.012);
  EXPECT_NE(tuned_yaml(a).find("controller:\n  reactive:\n    horizontal_detect_m: "), std::string::npos);
}

TEST(ThresholdTuningLogs, BadInputNamesTheFileAndWhatIsMissing) {
  const std::string dir = scratch("bad");
  EXPECT_NE(input_error_of([] { tune_thresholds(std::vector<std::string>{}); }).find("no logs given"), std::string::npos);

  const std::string no_truth = dir + "/no_truth.mcap";
  copy_log(probe_2cm(), no_truth, app::Topics::kTruth);
  std::string e = input_error_of([&] { read_tuning_log(no_truth); });
  EXPECT_NE(e.find(no_truth + ": no /truth messages"), std::string::npos) << e;

  const std::string other_robot = dir + "/other_robot.mcap";
  copy_log(probe_2cm(), other_robot, "", "name=\"hrp2", "name=\"other");
  e = input_error_of([&] { tune_thresholds(std::vector<std::string>{probe_2cm(), other_robot}); });
  EXPECT_NE(e.find(other_robot + ": robot 'other"), std::string::npos) << e;

  const std::string stand = record("stand", "flat.yaml", {"walk.steps=0", "duration_s=1.5"});
  e = input_error_of([&] { tune_thresholds(std::vector<std::string>{stand}); });
  EXPECT_NE(e.find(stand + ": no free-swing samples"), std::string::npos) << e;

  const std::string missing = dir + "/missing.mcap";
  EXPECT_NE(input_error_of([&] { read_tuning_log(missing); }).find(missing), std::string::npos);
}

TEST(ThresholdTuningLogs, CommandLine) {
  const std::string dir = scratch("cli");
  const std::string logs = "'" + probe_2cm() + "' '" + probe_3cm() + "'";
  for (const char* run : {"a", "b"}) {
    const std::string out = dir + "/" + run;
    const auto r = test_support::run_biped("tune thresholds " + logs + " --report '" + out + "' --out '" + out +
                                           "/tuned.yaml' --max-false-per-1000-swings 2");
    ASSERT_EQ(r.code, 0) << r.output;
    EXPECT_NE(r.output.find("matches the logged detector"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("controller.reactive.horizontal_detect_m: current 12.0 mm -> tuned"), std::string::npos) << r.output;
  }
  for (const char* f : {"report.md", "tuned.yaml", "horizontal_curve.png", "vertical_curve.png", "fit_residuals.png"}) {
    SCOPED_TRACE(f);
    std::ifstream a(dir + "/a/" + f, std::ios::binary), b(dir + "/b/" + f, std::ios::binary);
    const std::string sa((std::istreambuf_iterator<char>(a)), {}), sb((std::istreambuf_iterator<char>(b)), {});
    EXPECT_GT(sa.size(), 100u);
    EXPECT_EQ(sa, sb);  // same logs, same bits
  }
  // The snippet goes under a scenario's `params:` as it is, and sets the thresholds it names.
  {
    std::ifstream y(dir + "/a/tuned.yaml");
    std::string text = "name: stand\nduration_s: 1.0\nparams:\n", line;
    while (std::getline(y, line)) text += "  " + line + "\n";
    const app::Scenario sc = app::scenario_from_text(text, "tuned.yaml under params:");
    const controller::ControllerParams cp = app::bind_controller_params(app::load_params_for(sc));
    TuningOptions o;
    o.max_false_per_1000 = 2.0;  // as given above
    const ThresholdTuning t = tune_thresholds(std::vector<std::string>{probe_2cm(), probe_3cm()}, o);
    EXPECT_EQ(cp.reactive.horizontal_detect_m, t.tuned.horizontal_detect_m);
    EXPECT_EQ(cp.reactive.horizontal_release_m, t.tuned.horizontal_release_m);
    EXPECT_EQ(cp.reactive.vertical_detect_n, t.tuned.vertical_detect_n);
    EXPECT_EQ(cp.reactive.vertical_release_n, t.tuned.vertical_release_n);
  }

  // Bad input: exit 2 naming the file.
  const std::string no_truth = dir + "/no_truth.mcap";
  copy_log(probe_2cm(), no_truth, app::Topics::kTruth);
  auto r = test_support::run_biped("tune thresholds '" + no_truth + "'");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find(no_truth + ": no /truth messages"), std::string::npos) << r.output;
  fs::create_directories(dir + "/empty");
  r = test_support::run_biped("tune thresholds '" + dir + "/empty'");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find(dir + "/empty: a folder without .mcap logs"), std::string::npos) << r.output;
  r = test_support::run_biped("tune thresholds '" + probe_2cm() + "' --max-false-per-1000-swings -1");
  EXPECT_EQ(r.code, 2) << r.output;
}

}  // namespace
}  // namespace biped::calib
