// The `biped` command: one executable with subcommands (sim, walk, replay, diff, export, info,
// doctor, recover, plot, calib, sweep, params). Bad input is an InputError caught here: message on
// stderr, exit code 2.
#include <CLI/CLI.hpp>

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "cli/commands.h"
#include "app/params.h"
#include "app/scenario.h"
#include "app/walk_loop.h"
#include "base/input_error.h"
#include "robot/urdf_loader.h"
#include "sim/simulation.h"

namespace biped::app {
namespace {

// The names of `cli`'s subcommands, comma separated.
std::string subcommand_list(const CLI::App& cli) {
  std::string names;
  for (const CLI::App* c : cli.get_subcommands([](const CLI::App*) { return true; })) {
    names += (names.empty() ? "" : ", ") + c->get_name();
  }
  return names;
}

std::string default_scenario() {
  const std::string paper = project_data_dir() + "/scenarios/paper_2cm.yaml";
  if (std::filesystem::exists(paper)) return paper;
  return project_data_dir() + "/scenarios/flat.yaml";
}

// biped sim: stand the robot at its initial posture with the servos holding it.
// --duration S: a finite number of seconds in (0, 3600] (the scenario's duration_s range).
double parse_duration_option(const std::string& text) {
  char* end = nullptr;
  const double d = std::strtod(text.c_str(), &end);
  if (text.empty() || end == text.c_str() || *end != '\0' || !std::isfinite(d) || d <= 0.0 || d > 3600.0) {
    throw InputError("--duration " + text + ": expected a number of simulated seconds in (0, 3600]");
  }
  return d;
}

// `duration_text` is --duration's text when it was given (checked here), nullptr otherwise.
int run_sim(const std::string& scenario_path, const std::string* duration_text, const std::vector<std::string>& raw_sets) {
  std::vector<SetArg> sets = parse_set_arguments(raw_sets);
  if (duration_text != nullptr) {
    sets.push_back(parse_set_argument("duration_s=" + format_double(parse_duration_option(*duration_text))));
  }
  const Scenario sc = load_scenario(scenario_path, sets);
  ParamSet params = load_params_for(sc);
  const sim::SimParams sp = bind_sim_params(params);
  (void)bind_controller_params(params);
  check_all_used(params);
  const RobotModel model = load_urdf_file(sc.robot.urdf_path);
  sim::Simulation sim(model, sim_setup(sc, sp));
  JointCommand hold;
  hold.q_des_rad = half_sitting_posture();
  const Eigen::Vector3d w0 = sim.truth().X_W_waist.translation();
  const auto sole0 = sim.truth().X_W_sole;
  const auto ticks = static_cast<std::uint64_t>(std::llround(sc.duration_s / kControlPeriod_s));
  double max_tilt = 0, max_drift = 0, max_slip = 0;
  const auto wall0 = std::chrono::steady_clock::now();
  for (std::uint64_t k = 0; k < ticks; ++k) {
    sim.step(hold);
    const sim::GroundTruth& t = sim.truth();
    max_tilt = std::max(max_tilt, std::acos(std::clamp(t.X_W_waist.linear()(2, 2), -1.0, 1.0)) * 180 / M_PI);
    max_drift = std::max(max_drift, std::fabs(t.X_W_waist.translation().z() - w0.z()));
    for (int f = 0; f < 2; ++f) {
      max_slip = std::max(max_slip, (t.X_W_sole[static_cast<std::size_t>(f)].translation() -
                                     sole0[static_cast<std::size_t>(f)].translation()).head<2>().norm());
    }
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  const SensorFrame& s = sim.sensors();
  std::printf("scenario %s: stood %.2f s (%s upper body)\n", sc.name.c_str(), sim.time_s(),
              upper_body_name(sc.robot.upper_body));
  std::printf("  waist height drift   %.2f mm (start %.4f m)\n", max_drift * 1e3, w0.z());
  std::printf("  max torso tilt       %.3f deg\n", max_tilt);
  std::printf("  max foot slip        %.3f mm\n", max_slip * 1e3);
  std::printf("  ankle forces z       right %.1f N, left %.1f N (sum %.1f N)\n", s.ankle_ft[0].force_n[2],
              s.ankle_ft[1].force_n[2], s.ankle_ft[0].force_n[2] + s.ankle_ft[1].force_n[2]);
  std::printf("  accelerometer        %.3f %.3f %.3f m/s^2\n", s.imu.accel_m_s2[0], s.imu.accel_m_s2[1],
              s.imu.accel_m_s2[2]);
  std::printf("  speed                %.1fx real time (%.2f s wall)\n", sim.time_s() / wall, wall);
  return 0;
}

int run_walk_command(const std::string& scenario_path, const std::string& out_dir_arg,
                     const std::vector<std::string>& raw_sets, bool no_record, bool no_plots) {
  const Scenario sc = load_scenario(scenario_path.empty() ? default_scenario() : scenario_path, parse_set_arguments(raw_sets));
  const ParamSet params = load_params_for(sc);
  const RobotModel model = load_urdf_file(sc.robot.urdf_path);
  const std::string out_dir = out_dir_arg.empty() ? "runs/" + sc.name : out_dir_arg;
  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  if (ec) throw InputError(out_dir + ": cannot create the output folder (" + ec.message() + ")");
  WalkOptions opt;
  opt.progress = isatty(fileno(stderr)) != 0;
  if (!no_record) opt.log_path = out_dir + "/walk.mcap";
  std::printf("walking %s (%s) -> %s\n", sc.name.c_str(), sc.source_path.c_str(), out_dir.c_str());
  const WalkSummary s = run_walk(sc, params, model, opt);
  {
    std::ofstream out(out_dir + "/summary.json");
    out << summary_json(s);
    if (!out) throw InputError(out_dir + "/summary.json: cannot write");
  }
  std::printf("  %s after %.2f s: %d of %d steps, waist travelled %.3f m (planned %.3f m), max tilt %.2f deg\n",
              s.fell ? "FELL" : (s.walk_completed ? "walk completed" : "time up before the walk completed"),
              s.sim_time_s, s.steps_completed, s.steps_planned, s.distance_m, s.planned_distance_m, s.max_tilt_deg);
  std::printf("  %.1fx real time (%.2f s wall); summary %s/summary.json%s\n", s.realtime_factor, s.wall_time_s,
              out_dir.c_str(), no_record ? "" : (", log " + out_dir + "/walk.mcap").c_str());
  if (s.solver_messages > 0) {
    std::printf("  warning: the physics engine printed %llu solver messages (above): those steps' contact forces are not "
                "a solution\n", static_cast<unsigned long long>(s.solver_messages));
  }
  if (!no_record && !no_plots) plot_after_walk(out_dir + "/walk.mcap", out_dir);
  if (s.fell) return 3;
  return s.walk_completed ? 0 : 1;
}

}  // namespace
}  // namespace biped::app

int main(int argc, char** argv) {
  using namespace biped;
  using namespace biped::app;
  CLI::App cli{"biped: reactive biped walking control of an HRP-2-like robot in ODE, with recording, replay and plots"};
  cli.require_subcommand(1);
  int rc = 0;

  std::string scenario;
  std::string duration;
  std::vector<std::string> sets;
  auto* sim = cli.add_subcommand("sim", "Stand the robot at its initial posture, servos holding it; print a summary");
  sim->add_option("--scenario", scenario, "scenario YAML")->required();
  sim->add_option("--duration", duration, "simulated seconds in (0, 3600] (overrides duration_s)");
  sim->add_option("--set", sets, "override key=value (repeatable)");
  sim->callback([&] { rc = run_sim(scenario, sim->count("--duration") > 0 ? &duration : nullptr, sets); });

  std::string out_dir;
  bool no_record = false, no_plots = false;
  auto* walk = cli.add_subcommand("walk", "Walk a scenario closed loop; writes DIR/summary.json, DIR/walk.mcap and plots");
  walk->add_option("--scenario", scenario, "scenario YAML (default: data/scenarios/paper_2cm.yaml, else flat.yaml)");
  walk->add_option("--out", out_dir, "output folder (default: runs/<scenario name>)");
  walk->add_option("--set", sets, "override key=value (repeatable)");
  walk->add_flag("--no-record", no_record, "do not write walk.mcap");
  walk->add_flag("--no-plots", no_plots, "do not render the plots");
  walk->callback([&] { rc = run_walk_command(scenario, out_dir, sets, no_record, no_plots); });

  add_log_commands(cli, rc);
  add_sweep_command(cli, rc);
  add_tune_command(cli, rc);
  add_params_command(cli, rc);

  // An unknown first word is named, with the commands there are (CLI11 would only say that an
  // argument was not expected).
  if (argc > 1 && argv[1][0] != '-') {
    const std::string word = argv[1];
    bool known = false;
    for (const CLI::App* c : cli.get_subcommands([](const CLI::App*) { return true; })) known = known || c->check_name(word);
    if (!known) {
      std::fprintf(stderr, "biped: error: unknown command '%s' (commands: %s; biped --help)\n", word.c_str(),
                   subcommand_list(cli).c_str());
      return 2;
    }
  }
  try {
    cli.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return cli.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return cli.exit(e);
  } catch (const CLI::ParseError& e) {
    cli.exit(e);
    return 2;
  } catch (const InputError& e) {
    std::fprintf(stderr, "biped: error: %s\n", e.what());
    return 2;
  }
  return rc;
}
