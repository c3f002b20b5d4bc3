// `biped tune`: tuning the detection thresholds and the gains from recorded walks (issue 27).
// `biped tune record` walks a suite through the sweep engine with every case's log kept and the
// detection in observe-only mode (controller.reactive.observe_only): the logged admittance
// displacements and foot forces around each impact are free of the reaction they would trigger,
// and /truth (every tick in these logs) says when and where each foot really touched something.
// `biped tune thresholds LOGS...` tunes the detection thresholds of eqs. (22)-(23) from such logs
// (calib/threshold_tuning.h) and writes the report, its figures (plot/tuning_figures.h: OpenCV
// stays in plot/) and the YAML snippet. `biped tune validate TUNED SUITE` walks a suite with the
// tuned values and with the current ones, same cases, and reports them paired.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <CLI/CLI.hpp>

#include "app/config.h"
#include "base/input_error.h"
#include "base/input_file.h"
#include "calib/admittance_tuning.h"
#include "calib/damping_tuning.h"
#include "calib/solver_log.h"
#include "calib/threshold_tuning.h"
#include "cli/commands.h"
#include "plot/tuning_figures.h"
#include "sweep/report.h"
#include "sweep/runner.h"
#include "sweep/suite.h"

namespace biped::app {
namespace {

namespace fs = std::filesystem;

// LOGS as given: a folder stands for its *.mcap files, in name order.
std::vector<std::string> expand_logs(const std::vector<std::string>& args) {
  std::vector<std::string> out;
  for (const std::string& a : args) {
    std::error_code ec;
    if (fs::is_directory(a, ec)) {
      std::vector<std::string> in_dir;
      for (const fs::directory_entry& e : fs::directory_iterator(a, ec)) {
        if (e.path().extension() == ".mcap") in_dir.push_back(e.path().string());
      }
      if (in_dir.empty()) throw InputError(a + ": a folder without .mcap logs (expected probe logs of `biped tune record`)");
      std::sort(in_dir.begin(), in_dir.end());
      out.insert(out.end(), in_dir.begin(), in_dir.end());
    } else {
      out.push_back(a);
    }
  }
  return out;
}

// The --report folder, made if missing; InputError naming it when it cannot be.
void make_report_folder(const std::string& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw InputError(dir + ": cannot create the report folder (" + ec.message() + ")");
}

void write_text(const std::string& path, const std::string& text) {
  std::ofstream f(path);
  f << text;
  f.close();
  if (!f) throw InputError(path + ": cannot write");
}

// The tuned parameters of a YAML file (as `tune thresholds --out` writes it), as `--set`s whose
// source names the file: a bad key or value is reported with it when the suite's cases are
// checked.
std::vector<SetArg> tuned_sets(const std::string& path) {
  require_regular_input_file(path, "tuned parameter file");
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  if (!in) throw InputError(path + ": cannot read the tuned parameter file");
  const ParamSet tuned = parse_param_text(text.str(), path);
  if (tuned.size() == 0) throw InputError(path + ": no parameters (expected e.g. controller: reactive: {horizontal_detect_m: ...})");
  std::vector<SetArg> sets;
  for (const ParamEntry& e : tuned.entries()) sets.push_back({e.key, e.value_text, e.source + " (tuned)"});
  return sets;
}

plot::ThresholdCurve curve_of(const calib::SignalTuning& s, double bound) {
  const bool h = s.signal == calib::Signal::kHorizontal;
  const double k = h ? 1e3 : 1.0;  // mm on the axis
  plot::ThresholdCurve c;
  c.title = (h ? "horizontal collision (eq. 22): " : "vertical contact (eq. 23): ") + s.key_detect;
  c.axis_label = s.key_detect.substr(s.key_detect.rfind('.') + 1);
  c.axis_unit = h ? "mm" : "N";
  for (const calib::CurvePoint& p : s.curve) {
    c.threshold.push_back(k * p.threshold);
    c.predicted_false_per_1000.push_back(p.predicted_false_per_1000);
    c.measured_false_per_1000.push_back(p.measured.false_per_1000);
    c.predicted_mean_delay_ms.push_back(p.predicted_mean_delay_ms);
    c.measured_median_delay_ms.push_back(p.measured.delay_median_ms);
    c.measured_p90_delay_ms.push_back(p.measured.delay_p90_ms);
  }
  c.current = k * s.current_detect;
  c.tuned = k * s.choice.detect;
  c.bound_per_1000 = bound;
  return c;
}

std::vector<std::string> write_figures(const calib::ThresholdTuning& t, const std::string& dir) {
  std::vector<std::string> names;
  for (const calib::SignalTuning& s : t.signals) {
    const std::string name = s.signal == calib::Signal::kHorizontal ? "horizontal_curve.png" : "vertical_curve.png";
    plot::Figure f = plot::threshold_curve_figure(curve_of(s, t.max_false_per_1000));
    f.save_png(dir + "/" + name);
    names.push_back(name);
  }
  std::vector<plot::ResidualPanel> panels;
  for (const calib::SignalTuning& s : t.signals) {
    const bool h = s.signal == calib::Signal::kHorizontal;
    const double k = h ? 1e3 : 1.0;  // mm on the axes
    plot::ResidualPanel free;
    free.title = std::string(h ? "largest abs x_c" : "largest F_z") +
                 " per free swing: observed minus the tail model's quantile (GEV, plotting positions (i - 0.5) / n)";
    free.xlabel = "model quantile";
    free.xunit = h ? "mm" : "N";
    free.ylabel = "observed - model";
    free.yunit = free.xunit;
    for (const auto& q : s.tail_quantiles) {
      free.x.push_back(k * q[0]);
      free.y.push_back(k * (q[1] - q[0]));
    }
    plot::ResidualPanel rise;
    rise.title = std::string(h ? "x_c after a collision" : "F_z after a landing") +
                 ": residual of the rise model (running maximum, min(jump + rate t, plateau))";
    rise.xlabel = "time after the true contact";
    rise.xunit = "ms";
    rise.ylabel = "residual";
    rise.yunit = h ? "mm" : "N";
    for (const auto& r : s.rise_residuals) {
      rise.x.push_back(r[0]);
      rise.y.push_back(k * r[1]);
    }
    panels.push_back(free);
    panels.push_back(rise);
  }
  plot::Figure f = plot::residual_figure(panels, "biped tune thresholds: fit residuals");
  f.save_png(dir + "/fit_residuals.png");
  names.push_back("fit_residuals.png");
  return names;
}

void add_tune_damping(CLI::App& tune, int& rc) {
  static std::vector<std::string> logs;
  static calib::DampingTuningOptions options;
  static std::string yaml_out, report_dir;
  auto* cmd = tune.add_subcommand(
      "damping",
      "Identify, from the sensors of recorded walks, the sole-ground rotational stiffness (single supports) and the feet's "
      "vertical stiffness (double supports) that the foot damping (eq. (18)) and the force difference control act on "
      "(Ceres, standard errors from its covariance), and set D_R and D_z by pole placement for the given time constants");
  cmd->add_option("LOGS", logs, "walk logs (files, or folders of .mcap files), on flat ground")->required();
  cmd->add_option("--damping-time-constant-s", options.damping_time_constant_s,
                  "closed-loop time constant of the stiffer axis' foot damping loop, s (0: keep D_R)");
  cmd->add_option("--damping-return-time-constant-s", options.damping_return_time_constant_s,
                  "return time constant T of eq. (18), s (default: the logs')");
  cmd->add_option("--force-difference-time-constant-s", options.force_difference_time_constant_s,
                  "closed-loop time constant of the force difference control, s (0: keep D_z)");
  cmd->add_option("--force-difference-return-time-constant-s", options.force_difference_return_time_constant_s,
                  "its return time constant T_z, s (default: the logs')");
  cmd->add_option("--out", yaml_out, "write the tuned controller.stabilizer gains to this YAML file");
  cmd->add_option("--report", report_dir, "write report.md and fit_residuals.png into this folder");
  cmd->callback([&rc] {
    calib::quiet_solver_log();
    options.validate();
    std::vector<calib::DampingLog> read;
    for (const std::string& p : expand_logs(logs)) read.push_back(calib::read_damping_log(p));
    const calib::DampingTuning t = calib::tune_damping(read, options);
    const std::string figure = report_dir.empty() ? "" : "fit_residuals.png";
    const std::string md = calib::damping_report_markdown(t, figure);
    std::fputs(md.c_str(), stdout);
    if (!report_dir.empty()) {
      make_report_folder(report_dir);
      std::vector<plot::ResidualPanel> panels;
      const auto panel = [&](const calib::StiffnessFit& f, const char* title, const char* xunit, double yk, const char* yunit) {
        plot::ResidualPanel p;
        p.title = title;
        p.xlabel = "load";
        p.xunit = xunit;
        p.ylabel = "residual";
        p.yunit = yunit;
        for (const auto& r : f.residuals) {
          p.x.push_back(r[0]);
          p.y.push_back(yk * r[1]);
        }
        panels.push_back(p);
      };
      panel(t.roll, "sole roll against the roll torque, single supports: residual of offset - torque / K_roll", "N m", 1e3, "mrad");
      panel(t.pitch, "sole pitch against the pitch torque, single supports: residual of offset - torque / K_pitch", "N m", 1e3, "mrad");
      panel(t.vertical, "left minus right sole height against f_L - f_R, double supports: residual of offset - df / k_z", "N", 1e3, "mm");
      plot::Figure f = plot::residual_figure(panels, "biped tune damping: fit residuals");
      f.save_png(report_dir + "/" + figure);
      write_text(report_dir + "/report.md", md);
      std::printf("wrote %s/report.md and %s\n", report_dir.c_str(), figure.c_str());
    }
    if (!yaml_out.empty()) {
      const std::string yaml = calib::damping_tuned_yaml(t);
      if (yaml.empty()) throw InputError("--out " + yaml_out + ": no gain tuned (give --damping-time-constant-s or --force-difference-time-constant-s)");
      write_text(yaml_out, yaml);
      std::printf("wrote %s\n", yaml_out.c_str());
    }
    rc = 0;
  });
}

void add_tune_admittance(CLI::App& tune, int& rc) {
  static std::vector<std::string> logs;
  static calib::AdmittanceTuningOptions options;
  static double detect_within_ms = options.detect_within_s * 1e3;
  static std::string yaml_out, report_dir;
  auto* cmd = tune.add_subcommand(
      "admittance",
      "Identify from probe logs the swing foot's response to its command (free swing) and the impact the admittance "
      "sees at a collision (Ceres, standard errors from its covariance), and choose the admittance of eq. (17) "
      "(M, D_T, K_T) on the logged forces re-filtered: the fastest detection with the free-swing deviation below a "
      "fraction of the threshold, the damping ratio in a range and the fast pole no faster than the foot follows");
  cmd->add_option("LOGS", logs, "probe logs of `biped tune record` with collisions (files, or folders of .mcap files)")->required();
  cmd->add_option("--detect-within-ms", detect_within_ms, "detection delay target (p90 over the collisions), ms (default 10)");
  cmd->add_option("--deviation-fraction", options.deviation_fraction,
                  "free-swing |x_c| at most this times the detection threshold, (0, 1] (default 0.25)");
  cmd->add_option("--min-damping-ratio", options.min_damping_ratio, "lowest damping ratio (default 0.7)");
  cmd->add_option("--max-damping-ratio", options.max_damping_ratio, "highest damping ratio (default 2)");
  cmd->add_option("--horizontal-detect-m", options.detect_m,
                  "the detection threshold x_contact the gains are chosen for, m (default: the logs')");
  cmd->add_option("--out", yaml_out, "write the tuned controller.reactive admittance gains to this YAML file");
  cmd->add_option("--report", report_dir, "write report.md and impact_fit.png into this folder");
  cmd->callback([&rc] {
    calib::quiet_solver_log();
    options.detect_within_s = detect_within_ms * 1e-3;
    options.validate();
    std::vector<calib::TuningLog> read;
    for (const std::string& p : expand_logs(logs)) read.push_back(calib::read_tuning_log(p));
    const calib::AdmittanceData data = calib::admittance_data(read);
    const calib::AdmittanceTuning t = calib::tune_admittance(data, options);
    const std::string figure = report_dir.empty() ? "" : "impact_fit.png";
    const std::string md = calib::admittance_report_markdown(t, figure);
    std::fputs(md.c_str(), stdout);
    if (!report_dir.empty()) {
      make_report_folder(report_dir);
      plot::ResidualPanel p;
      p.title = "impulse of each collision's first contact burst: residual of J = m_i v";
      p.xlabel = "planned speed into the obstacle";
      p.xunit = "m/s";
      p.ylabel = "residual";
      p.yunit = "N s";
      for (const auto& r : t.impact.residuals) {
        p.x.push_back(r[0]);
        p.y.push_back(r[1]);
      }
      plot::Figure f = plot::residual_figure({p}, "biped tune admittance: impact fit residuals");
      f.save_png(report_dir + "/" + figure);
      write_text(report_dir + "/report.md", md);
      std::printf("wrote %s/report.md and %s\n", report_dir.c_str(), figure.c_str());
    }
    if (!yaml_out.empty()) {
      write_text(yaml_out, calib::admittance_tuned_yaml(t));
      std::printf("wrote %s\n", yaml_out.c_str());
    }
    rc = 0;
  });
}

void add_tune_validate(CLI::App& tune, int& rc) {
  static std::string tuned_path, suite_path, out;
  static std::vector<std::string> sets;
  static int jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  static bool resume = false;
  auto* cmd = tune.add_subcommand(
      "validate",
      "Walk a suite with the tuned values and with the current ones (the suite's first variant, every case both ways) and "
      "compare them paired: rates with Wilson intervals, exact McNemar; give it a suite of fresh seeds");
  cmd->add_option("TUNED", tuned_path, "tuned parameters (YAML, as `biped tune thresholds --out` writes them)")->required();
  cmd->add_option("SUITE", suite_path, "suite YAML whose cases nobody tuned on (fresh seeds)")->required();
  cmd->add_option("--out", out, "results folder: results.jsonl, report.md, rates.png")->required();
  cmd->add_option("--jobs", jobs, "cases at once (default: all cores)")->check(CLI::Range(1, 1024));
  cmd->add_option("--set", sets, "override key=value for every case, both ways (repeatable)");
  cmd->add_flag("--resume", resume, "keep the folder's walks and walk only the cases without one");
  cmd->callback([&rc] {
    const std::vector<SetArg> tuned = tuned_sets(tuned_path);
    const std::vector<SetArg> overrides = parse_set_arguments(sets);
    std::string base_name;
    const sweep::Suite s = sweep::load_suite(suite_path, overrides, [&](const std::vector<sweep::Variant>& vs) {
      base_name = vs.front().name;
      sweep::Variant current{"current", vs.front().sets};
      sweep::Variant with{"tuned", vs.front().sets};
      with.sets.insert(with.sets.end(), tuned.begin(), tuned.end());
      return std::vector<sweep::Variant>{current, with};
    });
    sweep::SweepOptions o;
    o.jobs = jobs;
    o.out_dir = out;
    o.resume = resume;
    std::printf("tune validate %s on %s (variant %s): %zu walks, current and tuned, %d at once -> %s\n",
                tuned_path.c_str(), s.name.c_str(), base_name.c_str(), s.cases.size(), jobs, out.c_str());
    for (const SetArg& t : tuned) std::printf("  tuned: %s = %s\n", t.key.c_str(), t.value_text.c_str());
    std::fflush(stdout);
    const sweep::SweepRun r = sweep::run_sweep(s, o);
    const sweep::ReportInput in = sweep::read_report_input(out);
    const std::vector<std::string> figures = sweep::write_report_figures(in, out);
    const std::string md = sweep::report_markdown(in, nullptr, figures);
    write_text(out + "/report.md", md);
    std::fputs(md.c_str(), stdout);
    std::printf("wrote %s/report.md\n", out.c_str());
    rc = r.error > 0 ? 1 : 0;
  });
}

}  // namespace

void add_tune_command(CLI::App& cli, int& rc) {
  static std::string suite_path, out;
  static std::vector<std::string> sets;
  static int jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  static bool resume = false;
  auto* cmd = cli.add_subcommand("tune",
                                 "Tune detection thresholds and gains from recorded walks (subcommands: record, thresholds, damping, admittance, validate)");
  cmd->require_subcommand(1);
  add_tune_validate(*cmd, rc);
  add_tune_damping(*cmd, rc);
  add_tune_admittance(*cmd, rc);
  auto* record = cmd->add_subcommand(
      "record", "Walk a suite with every case's log kept (DIR/logs) and the detection observing only, not acting");
  record->add_option("SUITE", suite_path, "suite YAML (data/suites/*.yaml)")->required();
  record->add_option("--out", out, "folder of the probe walks: results.jsonl and logs/")->required();
  record->add_option("--jobs", jobs, "cases at once (default: all cores)")->check(CLI::Range(1, 1024));
  record->add_option("--set", sets, "override key=value for every case (repeatable)");
  record->add_flag("--resume", resume, "keep the folder's walks and walk only the cases without one");
  record->callback([&rc] {
    std::vector<SetArg> overrides = parse_set_arguments(sets);
    overrides.push_back(parse_set_argument("controller.reactive.observe_only=true"));
    const sweep::Suite s = sweep::load_suite(suite_path, overrides);
    sweep::SweepOptions o;
    o.jobs = jobs;
    o.out_dir = out;
    o.resume = resume;
    o.log_dir = out + "/logs";
    o.truth_period_ticks = 1;  // the true contact times to the control tick
    std::printf("tune record %s: %zu probe walks (detection observing only), %d at once -> %s/logs\n", s.name.c_str(),
                s.cases.size(), jobs, out.c_str());
    std::fflush(stdout);
    const sweep::SweepRun r = sweep::run_sweep(s, o);
    std::printf("  %d walks: %d already done, %d walked, %d fell, %d time ran out, %d errors; logs %s/logs\n", r.total,
                r.skipped, r.walked, r.fell, r.timeout, r.error, out.c_str());
    rc = r.error > 0 ? 1 : 0;
  });

  static std::vector<std::string> logs;
  static double max_false = calib::TuningOptions{}.max_false_per_1000;
  static std::string yaml_out, report_dir;
  auto* thr = cmd->add_subcommand(
      "thresholds",
      "Tune controller.reactive's detection thresholds (eqs. (22)-(23)) from probe logs: true contacts from /truth, "
      "Ceres fits of the free-swing tail (extreme values of each swing) and of the rise after a contact, the fastest thresholds within a false-detection "
      "bound, checked by re-running the controller's detector on the logged signals");
  thr->add_option("LOGS", logs, "probe logs of `biped tune record` (files, or folders of .mcap files)")->required();
  thr->add_option("--max-false-per-1000-swings", max_false,
                  "bound on the predicted false detections per 1000 swings, [0, 1000] (default 1)");
  thr->add_option("--out", yaml_out, "write the tuned controller.reactive thresholds to this YAML file");
  thr->add_option("--report", report_dir, "write report.md and its figures (PNG) into this folder");
  thr->callback([&rc] {
    calib::quiet_solver_log();
    calib::TuningOptions o;
    o.max_false_per_1000 = max_false;
    if (!std::isfinite(max_false) || max_false < 0.0 || max_false > 1000.0) {
      throw InputError("--max-false-per-1000-swings " + std::to_string(max_false) + ": expected a number in [0, 1000]");
    }
    const std::vector<std::string> paths = expand_logs(logs);
    const calib::ThresholdTuning t = calib::tune_thresholds(paths, o);
    std::fputs(calib::format_tuning(t).c_str(), stdout);
    if (!report_dir.empty()) {
      make_report_folder(report_dir);
      const std::vector<std::string> figures = write_figures(t, report_dir);
      write_text(report_dir + "/report.md", calib::tuning_report_markdown(t, figures));
      std::printf("wrote %s/report.md and %zu figures\n", report_dir.c_str(), figures.size());
    }
    if (!yaml_out.empty()) {
      write_text(yaml_out, calib::tuned_yaml(t));
      std::printf("wrote %s\n", yaml_out.c_str());
    }
    rc = 0;
  });
}

}  // namespace biped::app
