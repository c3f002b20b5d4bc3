// bench_controller: cost of the walking controller and of the whole closed loop.
//  1. Controller tick time (median, 99th percentile, max; one core): a closed-loop flat walk
//     (data/scenarios/flat.yaml) is run tick by tick like the walk loop, and only the
//     WalkingController::step calls are timed (std::chrono::steady_clock; also the thread's CPU
//     time, which excludes the time other processes took the core). The run with the lowest
//     99th percentile of N is printed.
//  2. Closed-loop real-time factor of flat.yaml through app::run_walk, without recording and
//     with recording to a temporary MCAP file, in both upper-body modes (best of N runs of each,
//     alternated in this one process): the recorder overhead in % of the recording run's wall
//     time and thread CPU time, and the log size per simulated second (what `biped walk` writes
//     without --no-record).
//
//   bench_controller [--repeats 3] [--set key=value ...]   (--set as for `biped walk`)
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "app/params.h"
#include "app/scenario.h"
#include "app/walk_loop.h"
#include "bench/bench_util.h"
#include "controller/walking_controller.h"
#include "base/input_error.h"
#include "robot/urdf_loader.h"
#include "sim/simulation.h"

namespace {

using namespace biped;

struct TickStats {
  std::size_t ticks = 0;
  double median_us = 0, p99_us = 0, max_us = 0, mean_us = 0;
  double cpu_median_us = 0, cpu_p99_us = 0;  ///< the same from the thread's CPU time
  bool fell = false;
};

// The walk loop of app::run_walk without recording or bookkeeping, timing the controller only.
TickStats time_ticks(const app::Scenario& sc, const app::ParamSet& params, const RobotModel& model) {
  const sim::SimParams sp = app::bind_sim_params(params);
  const controller::ControllerParams cp = app::bind_controller_params(params);
  const controller::WalkPlanParams plan = app::walk_plan(sc);
  sim::Simulation sim(model, app::sim_setup(sc, sp));
  controller::WalkingController ctrl(model, cp, plan);
  const auto ticks = static_cast<std::size_t>(std::llround(sc.duration_s / kControlPeriod_s));
  std::vector<double> us, cpu_us;
  us.reserve(ticks);
  cpu_us.reserve(ticks);
  TickStats st;
  for (std::size_t k = 0; k < ticks; ++k) {
    const SensorFrame frame = sim.sensors();
    const double c0 = bench::thread_cpu_s();
    const auto t0 = std::chrono::steady_clock::now();
    const controller::ControllerOutput& out = ctrl.step(frame);
    const auto t1 = std::chrono::steady_clock::now();
    const double c1 = bench::thread_cpu_s();
    us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
    cpu_us.push_back(1e6 * (c1 - c0));
    sim.step(out.command);
    const sim::GroundTruth& t = sim.truth();
    if (t.X_W_waist.linear()(2, 2) < std::cos(app::kFallTilt_deg * M_PI / 180.0) ||
        t.X_W_waist.translation().z() < app::kFallWaistHeight_m) {
      st.fell = true;
      break;
    }
  }
  st.ticks = us.size();
  double sum = 0;
  for (double v : us) sum += v;
  st.mean_us = us.empty() ? 0 : sum / static_cast<double>(us.size());
  std::sort(us.begin(), us.end());
  std::sort(cpu_us.begin(), cpu_us.end());
  st.median_us = bench::quantile_sorted(us, 0.5);
  st.p99_us = bench::quantile_sorted(us, 0.99);
  st.max_us = bench::quantile_sorted(us, 1.0);
  st.cpu_median_us = bench::quantile_sorted(cpu_us, 0.5);
  st.cpu_p99_us = bench::quantile_sorted(cpu_us, 0.99);
  return st;
}

}  // namespace

int main(int argc, char** argv) {
  int repeats = 3;
  std::vector<app::SetArg> base_sets;
  try {
    for (int i = 1; i < argc; ++i) {
      if (std::strcmp(argv[i], "--repeats") == 0 && i + 1 < argc) repeats = std::atoi(argv[++i]);
      else if (std::strcmp(argv[i], "--set") == 0 && i + 1 < argc) base_sets.push_back(app::parse_set_argument(argv[++i]));
      else {
        std::fprintf(stderr, "usage: bench_controller [--repeats N] [--set key=value ...]\n");
        return 2;
      }
    }
    const std::string flat = app::project_data_dir() + "/scenarios/flat.yaml";
    const std::string log_path = (std::filesystem::temp_directory_path() /
                                  ("biped_bench_controller_" + std::to_string(getpid()) + ".mcap")).string();
    std::printf("bench_controller: %s, one core, best of %d (load average %.2f)\n", flat.c_str(), repeats,
                bench::load_average_1min());
    std::printf("\n%-8s %7s %11s %9s %9s %9s %15s %12s\n", "model", "ticks", "median us", "p99 us", "max us",
                "mean us", "CPU median us", "CPU p99 us");
    for (const char* mode : {"locked", "full"}) {
      std::vector<app::SetArg> sets = base_sets;
      sets.push_back(app::parse_set_argument(std::string("robot.upper_body=") + mode));
      const app::Scenario sc = app::load_scenario(flat, sets);
      const app::ParamSet params = app::load_params_for(sc);
      const RobotModel model = load_urdf_file(sc.robot.urdf_path);
      TickStats best;
      for (int r = 0; r < repeats; ++r) {
        const TickStats st = time_ticks(sc, params, model);
        if (r == 0 || st.p99_us < best.p99_us) best = st;  // the run least disturbed by other processes
      }
      std::printf("%-8s %7zu %11.1f %9.1f %9.1f %9.1f %15.1f %12.1f%s\n", mode, best.ticks, best.median_us,
                  best.p99_us, best.max_us, best.mean_us, best.cpu_median_us, best.cpu_p99_us,
                  best.fell ? "  (FELL)" : "");
      std::printf("RESULT tick_us model=%s median=%.1f p99=%.1f cpu_median=%.1f cpu_p99=%.1f\n", mode,
                  best.median_us, best.p99_us, best.cpu_median_us, best.cpu_p99_us);
    }

    std::printf("\n%-8s %12s %12s %11s %13s %12s %s\n", "model", "RTF no log", "RTF log", "overhead %",
                "log MB", "log kB/sim s", "outcome");
    for (const char* mode : {"locked", "full"}) {
      std::vector<app::SetArg> sets = base_sets;
      sets.push_back(app::parse_set_argument(std::string("robot.upper_body=") + mode));
      const app::Scenario sc = app::load_scenario(flat, sets);
      const app::ParamSet params = app::load_params_for(sc);
      const RobotModel model = load_urdf_file(sc.robot.urdf_path);
      double wall_plain = 1e300, wall_log = 1e300, cpu_plain = 1e300, cpu_log = 1e300, sim_s = 0;
      long long log_bytes = -1;
      app::WalkSummary last;
      for (int r = 0; r < repeats; ++r) {
        app::WalkOptions plain;
        double c0 = bench::thread_cpu_s();
        last = app::run_walk(sc, params, model, plain);
        cpu_plain = std::min(cpu_plain, bench::thread_cpu_s() - c0);
        wall_plain = std::min(wall_plain, last.wall_time_s);
        sim_s = last.sim_time_s;
        app::WalkOptions rec;
        rec.log_path = log_path;
        c0 = bench::thread_cpu_s();
        const app::WalkSummary s = app::run_walk(sc, params, model, rec);
        cpu_log = std::min(cpu_log, bench::thread_cpu_s() - c0);
        wall_log = std::min(wall_log, s.wall_time_s);
        log_bytes = bench::file_size_bytes(log_path);
        std::filesystem::remove(log_path);
      }
      const double overhead = 100.0 * (wall_log - wall_plain) / wall_log;
      const double overhead_cpu = 100.0 * (cpu_log - cpu_plain) / cpu_log;
      std::printf("%-8s %12.2f %12.2f %11.1f %13.2f %12.1f %s\n", mode, sim_s / wall_plain, sim_s / wall_log,
                  overhead, static_cast<double>(log_bytes) / 1e6, static_cast<double>(log_bytes) / 1e3 / sim_s,
                  last.fell ? "FELL" : (last.walk_completed ? "walk completed" : "not completed"));
      std::printf("%-8s %12.2f %12.2f %11.1f   (per CPU s of the thread, recording included in the run's)\n", "  cpu",
                  sim_s / cpu_plain, sim_s / cpu_log, overhead_cpu);
      std::printf("RESULT walk_rtf model=%s no_log=%.2f log=%.2f cpu_no_log=%.2f cpu_log=%.2f\n", mode,
                  sim_s / wall_plain, sim_s / wall_log, sim_s / cpu_plain, sim_s / cpu_log);
      std::printf("RESULT recorder model=%s log_kB_per_sim_s=%.1f overhead_pct=%.1f cpu_overhead_pct=%.1f\n", mode,
                  static_cast<double>(log_bytes) / 1e3 / sim_s, overhead, overhead_cpu);
    }
    std::printf("(load average at the end %.2f)\n", bench::load_average_1min());
  } catch (const biped::InputError& e) {
    std::fprintf(stderr, "bench_controller: error: %s\n", e.what());
    return 2;
  }
  return 0;
}
