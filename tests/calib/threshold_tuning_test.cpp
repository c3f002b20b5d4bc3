// Threshold tuning from probe logs (calib/threshold_tuning.h): the fits recover known parameters
// from synthetic signals, the threshold choice agrees with a brute-force search on the same model,
// re-detection on recorded walks (observe-only and acting) reproduces the logged detector tick for
// tick, and bad input (no /truth, no free swing, another robot, no logs) names the file.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <utility>

#include "app/log_schema.h"
#include "app/params.h"
#include "app/scenario.h"
#include "app/walk_loop.h"
#include "base/input_error.h"
#include "calib/threshold_tuning.h"
#include "recorder/mcap_reader.h"
#include "recorder/mcap_writer.h"
#include "robot/urdf_loader.h"
#include "tests/support/probe_walks.h"
#include "tests/support/run_biped.h"

namespace biped::calib {
namespace {

namespace fs = std::filesystem;

std::string scratch(const std::string& name) { return test_support::scratch_dir("threshold_tuning_test", name); }

using test_support::input_error_of;

// A short walk of `scenario` recorded as `biped tune record` records it (truth every tick), with
// the detection observing only unless `acting`.
std::string record(const std::string& name, const std::string& scenario, std::vector<std::string> sets, bool acting = false,
                   app::WalkSummary* summary = nullptr) {
  return test_support::record_probe(scratch(name), scenario, std::move(sets), acting, summary);
}

// paper_2cm for a few swings past the block (the right foot's second swing hits it), paper_3cm
// with sensor noise up to just past it (the noise makes every one of its swings its own).
const std::string& probe_2cm() {
  static const std::string log = record("probe_2cm", "paper_2cm.yaml", {"duration_s=9"});
  return log;
}
const std::string& probe_3cm() {
  static const std::string log =
      record("probe_3cm", "paper_3cm.yaml", {"duration_s=5", "sim.sensor_noise=true", "seed=103"});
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

// A draw of GEV(mu, sigma, xi) by inversion.
double gev_draw(double mu, double sigma, double xi, double u) {
  const double y = -std::log(u);
  return std::fabs(xi) < 1e-12 ? mu - sigma * std::log(y) : mu + sigma * (std::pow(y, -xi) - 1.0) / xi;
}

TEST(ThresholdTuningFits, TailFitRecoversAKnownExtremeValueLaw) {
  for (const double xi : {-0.2, 0.0, 0.3}) {
    SCOPED_TRACE(xi);
    const double mu = 4e-4, sigma = 1.5e-4;  // m: the fit works whatever the unit
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u01(1e-12, 1.0);
    std::vector<double> maxima;
    for (int i = 0; i < 3000; ++i) maxima.push_back(gev_draw(mu, sigma, xi, u01(rng)));
    const TailFit f = fit_tail(maxima, 1000, "synthetic");
    EXPECT_TRUE(f.converged);
    EXPECT_EQ(f.swings, 3000u);
    EXPECT_DOUBLE_EQ(f.watched_fraction, 0.75);
    // Tolerances: about three standard errors of the maximum-likelihood estimates at n = 3000.
    EXPECT_NEAR(f.location, mu, 0.03 * sigma * 3.0);
    EXPECT_NEAR(f.scale, sigma, 0.05 * sigma);
    EXPECT_NEAR(f.shape, xi, 0.05);
    // cdf and quantile are inverse to each other.
    for (double p : {0.01, 0.5, 0.99, 0.9999}) EXPECT_NEAR(f.cdf(f.quantile(p)), p, 1e-9);
  }
}

TEST(ThresholdTuningFits, TailFitPredictsTheExceedancesOfHeavyTailedNoise) {
  // Per swing 80 ticks of Student-t noise (3 degrees of freedom: a power-law tail, which a
  // Gaussian fit of the ticks puts orders of magnitude too low): the swing maxima's tail
  // predicts how many swings cross a threshold, on the fitted swings and on fresh ones.
  std::mt19937 rng(9);
  std::student_t_distribution<double> t3(3.0);
  auto swing_max = [&] {
    double m = -1e300;
    for (int k = 0; k < 80; ++k) m = std::max(m, 2.0 * t3(rng));  // N
    return m;
  };
  std::vector<double> fitted, fresh;
  for (int i = 0; i < 2000; ++i) fitted.push_back(swing_max());
  for (int i = 0; i < 20000; ++i) fresh.push_back(swing_max());
  const TailFit f = fit_tail(fitted, 0, "synthetic F_z");
  EXPECT_TRUE(f.converged);
  EXPECT_NEAR(f.shape, 1.0 / 3.0, 0.08);  // the Frechet shape of a t_3 maximum
  SignalModel m;
  m.tail = f;
  m.swing_maxima = fitted;
  for (const double p_true : {0.2, 0.05, 0.01}) {
    SCOPED_TRACE(p_true);
    std::vector<double> sorted(fresh);
    std::sort(sorted.begin(), sorted.end());
    const double theta = sorted[static_cast<std::size_t>((1.0 - p_true) * sorted.size())];
    const double predicted = predicted_false_per_1000(m, theta) / 1000.0;
    // On the fitted swings: within three binomial standard deviations of what they show.
    const double n = static_cast<double>(fitted.size());
    const double measured = empirical_false_per_1000(m, theta) / 1000.0;
    EXPECT_LE(std::fabs(measured - predicted), 3.0 * std::sqrt(predicted * (1.0 - predicted) / n)) << theta;
    // Against fresh swings (the truth): within 30 %.
    EXPECT_NEAR(predicted, p_true, 0.3 * p_true) << theta;
  }
}

TEST(ThresholdTuningFits, TheCensoredTailFitIsNotBentByAMixtureBelowIt) {
  // 30 % of the swings from walks without sensor noise (maxima about 0.45 N), 70 % from noisy ones
  // (GEV(5 N, 1 N, 0.2)): the probe suite's F_z. The tail above the median is the noisy walks'.
  const double mu = 5.0, sigma = 1.0, xi = 0.2;
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> u01(1e-12, 1.0);
  std::vector<double> maxima;
  for (int i = 0; i < 3000; ++i) maxima.push_back(u01(rng) < 0.3 ? 0.45 + 0.02 * u01(rng) : gev_draw(mu, sigma, xi, u01(rng)));
  TailFit truth;
  truth.location = mu;
  truth.scale = sigma;
  truth.shape = xi;
  truth.watched_fraction = 0.7;
  const TailFit censored = fit_tail(maxima, 0, "mixture");
  FitOptions all;
  all.censor_quantile = 0.0;
  const TailFit uncensored = fit_tail(maxima, 0, "mixture", all);
  EXPECT_EQ(censored.censored, 1500u);
  EXPECT_EQ(uncensored.censored, 0u);
  EXPECT_NEAR(censored.shape, xi, 0.08);
  for (const double theta : {8.0, 12.0, 20.0}) {  // true exceedances 6.4 %, 0.87 %, 0.068 %
    SCOPED_TRACE(theta);
    const double p_true = truth.false_probability(theta);
    EXPECT_NEAR(censored.false_probability(theta), p_true, 0.3 * p_true);
    // Fitted to all the maxima, the law is bent by the clean walks: far off in the tail.
    EXPECT_GT(std::fabs(uncensored.false_probability(theta) - p_true), 0.5 * p_true);
  }
}

TEST(ThresholdTuningFits, TailFitNeedsEnoughFiniteMaxima) {
  EXPECT_NE(input_error_of([] { fit_tail(std::vector<double>(5, 1.0), 0, "vertical F_z"); })
                .find("vertical F_z: 5 free-swing maxima"),
            std::string::npos);
  std::vector<double> bad(40, 1.0);
  bad[3] = std::nan("");
  EXPECT_NE(input_error_of([&] { fit_tail(bad, 0, "x"); }).find("maximum 3 is not finite"), std::string::npos);
}

TEST(ThresholdTuningFits, RiseFitRecoversJumpRateAndPlateau) {
  // The horizontal shape: a jump, a linear rise, the admittance's limit; Cauchy-robust.
  const double jump = 0.004, rate = 0.6, plateau = 0.040;  // m, m/s, m
  std::mt19937 rng(11);
  std::normal_distribution<double> n01(0.0, 1.0);
  std::vector<RiseSample> samples;
  for (int c = 0; c < 15; ++c) {
    for (int t = 0; t <= 20; ++t) {
      const double tau = 0.005 * t;
      samples.push_back({tau, std::min(jump + rate * tau, plateau) + 5e-4 * n01(rng), c});
    }
  }
  samples[5].rise += 0.03;  // one gross outlier
  const RiseFit f = fit_rise(samples, "synthetic");
  EXPECT_TRUE(f.converged);
  EXPECT_EQ(f.contacts, 15u);
  EXPECT_NEAR(f.jump, jump, 0.05 * jump);
  EXPECT_NEAR(f.rate_per_s, rate, 0.03 * rate);
  EXPECT_NEAR(f.plateau, plateau, 0.01 * plateau);
  ASSERT_EQ(f.residuals.size(), samples.size());
  EXPECT_GT(std::fabs(f.residuals[5]), 0.02);  // the outlier is left out, not fitted
}

TEST(ThresholdTuningFits, RiseFitOfAForceThatJumpsAndSaturatesAtOnce) {
  // The landing's F_z running maximum: the impact within one tick, nothing higher after it.
  std::mt19937 rng(13);
  std::normal_distribution<double> n01(0.0, 1.0);
  std::vector<RiseSample> samples;
  for (int c = 0; c < 20; ++c) {
    for (int t = 0; t <= 8; ++t) samples.push_back({0.005 * t, 400.0 + 5.0 * n01(rng), c});
  }
  const RiseFit f = fit_rise(samples, "synthetic F_z");
  EXPECT_NEAR(f.jump, 400.0, 3.0);
  EXPECT_NEAR(f.plateau, 400.0, 3.0);
  EXPECT_NEAR(f.rise(0.0), 400.0, 3.0);
  EXPECT_NEAR(f.rise(0.04), 400.0, 3.0);
}

TEST(ThresholdTuningFits, RiseFitNeedsAContact) {
  EXPECT_NE(input_error_of([] { fit_rise({}, "horizontal x_c after a collision"); })
                .find("horizontal x_c after a collision: 0 true contacts"),
            std::string::npos);
}

// ---- scoring on a hand-made swing -------------------------------------------------------------

// 40 ticks of one swing: airborne from tick 2, descending from tick 20, the truth free from tick
// `free_from` and in contact from tick 34, the horizontal signal `x` (m) and F_z `fz` (N).
Swing hand_made_swing(int free_from, const std::vector<double>& x, const std::vector<double>& fz) {
  Swing sw;
  sw.first_airborne = 2;
  sw.free_from = free_from;
  for (int i = 0; i < 40; ++i) {
    SwingTick t;
    t.tick = static_cast<std::uint64_t>(i);
    t.time_s = 0.005 * i;
    t.airborne = i >= 2;
    t.descending = i >= 20;
    t.horizontal_m = {i < static_cast<int>(x.size()) ? x[static_cast<std::size_t>(i)] : 0.0, 0.0};
    t.vertical_n = t.descending && i < static_cast<int>(fz.size()) ? fz[static_cast<std::size_t>(i)] : 0.0;
    t.truth = i < free_from || i >= 34 ? 1 : 0;
    t.clear_of_ground = true;
    sw.ticks.push_back(t);
  }
  sw.lift_off_contact = free_from > sw.first_airborne;  // as read_tuning_log finds it
  sw.contact.kind = ContactKind::kOnTimeLanding;
  sw.contact.tick_index = 34;
  sw.contact.last_free_index = 33;
  sw.contact.time_s = 0.17;
  return sw;
}

TEST(ThresholdTuningScoring, TheSwingMaximumIsWhatReDetectionCountsAsFalse) {
  std::mt19937 rng(17);
  std::normal_distribution<double> n01(0.0, 1.0);
  for (int trial = 0; trial < 40; ++trial) {
    std::vector<double> x(40), fz(40);
    for (int i = 0; i < 40; ++i) {
      x[static_cast<std::size_t>(i)] = 1e-3 * n01(rng);
      fz[static_cast<std::size_t>(i)] = i >= 34 ? 300.0 : 8.0 * n01(rng);
    }
    const Swing sw = hand_made_swing(2, x, fz);
    for (const int ticks : {1, 2}) {
      controller::ContactDetectorParams p;
      p.horizontal_detect_ticks = ticks;
      p.vertical_detect_ticks = ticks;

      const double hmax = free_swing_maximum(sw, Signal::kHorizontal, ticks);
      const double vmax = free_swing_maximum(sw, Signal::kVertical, ticks);
      for (double th = 2e-4; th < 4e-3; th += 1e-4) {
        p.horizontal_detect_m = th;
        p.horizontal_release_m = 0.5 * th;
        p.vertical_detect_n = th * 5e3;  // 1 .. 20 N
        p.vertical_release_n = 0.5 * p.vertical_detect_n;
        const Redetection r = redetect(sw, p);
        EXPECT_EQ(score(sw, r, Signal::kHorizontal).false_detection, hmax >= th) << trial << " " << ticks << " " << th;
        EXPECT_EQ(score(sw, r, Signal::kVertical).false_detection, vmax >= p.vertical_detect_n) << trial << " " << ticks;
      }
    }
  }
}

// The ground the sole still touches at lift-off is not an obstacle: a horizontal crossing there
// is a collision the controller would react to (measured in closed loop: thresholds that cross
// there stop every flat walk's swings), so it is false and the swing is scored, its maximum
// including it. On the probe's extension or after the log's cut a crossing is not scored.
TEST(ThresholdTuningScoring, AHorizontalCrossingAtLiftOffIsFalseOnTheExtensionOrAfterTheCutNot) {
  std::vector<double> x(40, 0.0), fz(40, 0.0);
  x[3] = 0.02;  // a contact at lift-off: the truth shows the foot touching until tick 6
  Swing sw = hand_made_swing(6, x, fz);
  EXPECT_TRUE(sw.lift_off_contact);
  controller::ContactDetectorParams p;
  const Redetection r = redetect(sw, p);
  ASSERT_EQ(r.horizontal_index, 3);
  SwingScore s = score(sw, r, Signal::kHorizontal);
  EXPECT_FALSE(s.crossing_in_contact);
  EXPECT_TRUE(s.false_detection);
  EXPECT_TRUE(s.has_free);
  EXPECT_EQ(free_swing_maximum(sw, Signal::kHorizontal, 1), 0.02);
  EXPECT_FALSE(score(sw, r, Signal::kVertical).has_free);  // the vertical test is not scored there

  // A crossing on a free tick after the log's cut: not scored; before it: false.
  x[3] = 0.0;
  x[25] = 0.02;
  sw = hand_made_swing(2, x, fz);
  EXPECT_TRUE(score(sw, redetect(sw, p), Signal::kHorizontal).false_detection);
  sw.cut_index = 24;
  s = score(sw, redetect(sw, p), Signal::kHorizontal);
  EXPECT_FALSE(s.false_detection);
  EXPECT_TRUE(s.crossing_after_cut);
  EXPECT_TRUE(s.has_free);
  EXPECT_LT(free_swing_maximum(sw, Signal::kHorizontal, 1), 0.02);

  // F_z on a free extension tick (the probe's own transition): not scored.
  sw = hand_made_swing(2, std::vector<double>(40, 0.0), fz);
  for (int i = 30; i < 40; ++i) {
    sw.ticks[static_cast<std::size_t>(i)].airborne = false;
    sw.ticks[static_cast<std::size_t>(i)].extension = true;
  }
  sw.ticks[31].vertical_n = 200.0;
  s = score(sw, redetect(sw, p), Signal::kVertical);
  EXPECT_TRUE(s.crossing_on_extension);
  EXPECT_FALSE(s.false_detection);
}

// ---- the choice against a brute-force search -------------------------------------------------

SignalModel synthetic_model(Signal signal) {
  SignalModel m;
  m.signal = signal;
  const bool h = signal == Signal::kHorizontal;
  m.tail.location = h ? 4e-4 : 3.5;
  m.tail.scale = h ? 2e-4 : 2.5;
  m.tail.shape = h ? -0.2 : 0.15;
  m.tail.watched_fraction = h ? 1.0 : 0.9;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> us(0.0, 1.0), ul(0.0, h ? 2e-3 : 10.0);
  for (int c = 0; c < 25; ++c) m.contacts.push_back({ul(rng), c % 5 == 0 ? 0.03 : 0.0});
  m.rise.jump = h ? 3e-3 : 350.0;
  m.rise.rate_per_s = h ? 0.7 : 100.0;
  m.rise.plateau = h ? 0.04 : 900.0;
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

// When the tail model misfits, the threshold comes from the re-detected curve: the smallest one
// from which on no swing is re-detected falsely (a false detection at a larger threshold rules
// out everything below it), rounded up, its release at the logs' ratio, the 95 % bound 3000 / n.
TEST(ThresholdTuningChoice, FromTheReDetectedCurveTheSmallestThresholdAboveEveryFalseDetection) {
  SignalTuning st;
  st.signal = Signal::kHorizontal;
  const std::vector<std::pair<double, int>> curve = {{0.001, 30}, {0.002, 0}, {0.004, 3}, {0.00612, 0}, {0.01, 0}, {0.02, 0}};
  for (const auto& [th, false_count] : curve) {
    CurvePoint p;
    p.threshold = th;
    p.measured.false_detections = false_count;
    p.measured.swings = 150;
    st.curve.push_back(p);
  }
  st.choice.detect = 0.04;
  controller::ContactDetectorParams current;
  current.horizontal_detect_m = 0.012;
  current.horizontal_release_m = 0.006;
  choose_from_curve(st, 1e4, current);  // rounded up to 0.1 mm
  EXPECT_TRUE(st.choice.from_curve);
  EXPECT_NEAR(st.choice.detect, 0.0062, 1e-12);
  EXPECT_NEAR(st.choice.release, 0.0031, 1e-12);
  EXPECT_NEAR(st.choice.false_bound_95_per_1000, 20.0, 1e-12);
  // A false detection at the largest threshold: nothing to choose, the choice is left.
  st.curve.back().measured.false_detections = 1;
  st.choice = ThresholdChoice{};
  st.choice.detect = 0.04;
  choose_from_curve(st, 1e4, current);
  EXPECT_FALSE(st.choice.from_curve);
  EXPECT_EQ(st.choice.detect, 0.04);
}

// The delay edge: the largest threshold at which every contact detected at `from` is detected
// on the same tick, against a brute-force scan of the same re-detection.
TEST(ThresholdTuningChoice, TheDelayEdgeMatchesABruteForceScanOfReDetection) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<Swing> made;
    for (int k = 0; k < 4; ++k) {
      std::vector<double> fz(40, 0.0);
      for (int i = 20; i < 34; ++i) fz[static_cast<std::size_t>(i)] = 10.0 * u(rng);
      // A landing at tick 34 rising over three ticks from a random first value.
      const double first = 30.0 + 200.0 * u(rng);
      for (int i = 34; i < 40; ++i) fz[static_cast<std::size_t>(i)] = first + 150.0 * (i - 34) * u(rng);
      made.push_back(hand_made_swing(2, std::vector<double>(40, 0.0), fz));
    }
    std::vector<const Swing*> swings;
    for (const Swing& sw : made) swings.push_back(&sw);
    controller::ContactDetectorParams base;
    base.vertical_release_n = 5.0;
    const double from = 20.0;
    const double edge = delay_edge(swings, base, Signal::kVertical, from, 500.0, 1e-4);
    // Brute force: the delays at `from`, then the last threshold of a fine scan keeping them all.
    auto delays = [&](double th) {
      controller::ContactDetectorParams p = base;
      p.vertical_detect_n = th;
      std::vector<double> d;
      for (const Swing* sw : swings) {
        const SwingScore s = score(*sw, redetect(*sw, p), Signal::kVertical);
        d.push_back(s.detected ? s.delay_s : -1.0);
      }
      return d;
    };
    const std::vector<double> at_from = delays(from);
    double brute = from;
    for (double th = from; th <= 500.0; th += 0.01) {
      if (delays(th) != at_from) break;
      brute = th;
    }
    EXPECT_NEAR(edge, brute, 0.011) << trial;
    EXPECT_EQ(delays(edge), at_from) << trial;
    EXPECT_NE(delays(edge + 0.02), at_from) << trial;  // not vacuous: just above, a contact is later
  }
}

TEST(ThresholdTuningChoice, PredictionsAreMonotoneInTheThreshold) {
  const SignalModel m = synthetic_model(Signal::kVertical);
  double last_false = 1e300, last_delay = -1.0;
  for (double th = 1.0; th < 1000.0; th += 0.7) {
    const double f = predicted_false_per_1000(m, th), d = predicted_mean_delay_s(m, th);
    EXPECT_LE(f, last_false);
    EXPECT_GE(d, last_delay);
    last_false = f;
    last_delay = d;
  }
  // Past the plateau the rise never gets there.
  EXPECT_TRUE(std::isinf(predicted_mean_delay_s(m, 1000.0)));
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
      // Between the edges, and as fast there as at the fastest within the bound.
      EXPECT_GE(s.choice.detect, s.choice.false_edge);
      EXPECT_LE(s.choice.detect, std::max(s.choice.false_edge, s.choice.delay_edge));
      EXPECT_GT(s.choice.false_edge, 0.0);
      // With no contact to keep, the edge is the end of the range.
      EXPECT_EQ(delay_edge({}, a.current, s.signal, 1.0, 2.0, 1e-3), 2.0);
    }
    EXPECT_LE(s.choice.release, s.choice.detect);
    EXPECT_GT(s.choice.release, 0.0);
    EXPECT_EQ(s.curve.size(), 41u);
    EXPECT_GE(s.model.rise.contacts, 1u);
    // Cross-check of the two counts: the share of the scored swings whose maximum reaches a
    // threshold is what re-detection with the controller's own detector counts as false there.
    for (const CurvePoint& c : s.curve) {
      EXPECT_EQ(c.measured.swings, s.model.swing_maxima.size());
      EXPECT_NEAR(empirical_false_per_1000(s.model, c.threshold), c.measured.false_per_1000, 1e-9) << c.threshold;
    }
    // Not vacuous: the curve starts where swings do cross (x_c; these noise-free walks' F_z stays
    // below the 1 N the search starts at).
    if (s.signal == Signal::kHorizontal) {
      EXPECT_GT(s.curve.front().measured.false_detections, 0u);
    }
  }
  for (const RedetectionCheck& c : a.checks) EXPECT_EQ(c.mismatched_ticks + c.mismatched_events, 0u) << c.first_mismatch;
  EXPECT_EQ(a.current.vertical_detect_n, 60.0);
  EXPECT_EQ(a.signals[0].current_detect, 0.012);
  EXPECT_NE(tuned_yaml(a).find("controller:\n  reactive:\n    horizontal_detect_m: "), std::string::npos);
}

TEST(ThresholdTuningLogs, TheSameSwingInTwoLogsCountsOnce) {
  // paper_2cm and paper_3cm without noise are one walk until the block: their first swings are
  // the same swing, and a log given twice adds nothing (the noisy 3 cm walk for enough swings).
  const TuningLog a = read_tuning_log(probe_2cm()), b = read_tuning_log(record("clean_3cm", "paper_3cm.yaml", {"duration_s=5"}));
  const TuningLog noisy = read_tuning_log(probe_3cm());
  const ThresholdTuning both = tune_thresholds(std::vector<TuningLog>{a, b, noisy});
  EXPECT_GT(both.labels.duplicates, 0u);
  EXPECT_LT(both.labels.duplicates, b.swings.size());  // the block's swing differs
  EXPECT_EQ(both.labels.swings + both.labels.duplicates, a.swings.size() + b.swings.size() + noisy.swings.size());
  const ThresholdTuning twice = tune_thresholds(std::vector<TuningLog>{a, b, noisy, b});
  EXPECT_EQ(twice.labels.swings, both.labels.swings);
  EXPECT_EQ(twice.labels.duplicates, both.labels.duplicates + b.swings.size());
  EXPECT_EQ(twice.tuned.horizontal_detect_m, both.tuned.horizontal_detect_m);
  EXPECT_EQ(twice.tuned.vertical_detect_n, both.tuned.vertical_detect_n);
  EXPECT_EQ(twice.signals[0].tuned_score.swings, both.signals[0].tuned_score.swings);
}

TEST(ThresholdTuningLogs, AFallIsFoundWhereTheWalkFoundItAndTheSwingsAfterItsTiltLeftOut) {
  // paper_3cm with sensor noise, the detection observing only: the block tips the robot over.
  app::WalkSummary walk;
  const std::string log_path =
      record("fall_3cm", "paper_3cm.yaml", {"sim.sensor_noise=true", "seed=101", "duration_s=8"}, false, &walk);
  ASSERT_TRUE(walk.fell);
  ASSERT_GE(walk.first_large_tilt.t_s, 0.0);
  const TuningLog log = read_tuning_log(log_path);
  // /truth holds each tick's state before its step: the fall tick itself is not logged, the log
  // ends one tick before it; the tilt's start is the same sample.
  EXPECT_NEAR(log.fall_s, walk.fall_time_s, 0.0051);
  EXPECT_NEAR(log.first_large_tilt_s, walk.first_large_tilt.t_s, 0.0051);
  EXPECT_NEAR(log.fall_start_s, walk.fall.start.t_s, 0.0051);
  EXPECT_DOUBLE_EQ(log.cut_s, log.first_large_tilt_s);
  ASSERT_FALSE(log.swings.empty());
  for (const Swing& sw : log.swings) {
    EXPECT_LT(sw.ticks[static_cast<std::size_t>(std::max(sw.first_airborne, 0))].time_s, log.cut_s) << sw.number;
    if (sw.cut_index >= 0) {
      EXPECT_GE(sw.ticks[static_cast<std::size_t>(sw.cut_index)].time_s, log.cut_s - 1e-9);
      EXPECT_LT(sw.ticks[static_cast<std::size_t>(sw.cut_index - 1)].time_s, log.cut_s);
    }
  }
  // The walk without the fall (a shorter one of the same seed) keeps every swing.
  const TuningLog short_walk = read_tuning_log(
      record("fall_3cm_short", "paper_3cm.yaml", {"sim.sensor_noise=true", "seed=101", "duration_s=3"}));
  EXPECT_LT(short_walk.fall_s, 0.0);
  EXPECT_EQ(short_walk.swings_cut, 0u);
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
