// bench_tune: wall time of `biped tune thresholds` work (calib::tune_thresholds: replaying every
// log for the detector's inputs, labels, fits, choice, curves and re-detection) over probe logs.
// Prints a RESULT line for bench/run_all.sh.
// Records 10 probe logs with app::run_walk (paper_2cm / paper_3cm with sensor noise, seeds
// 101-105, the detection observing only, /truth every tick) into a temporary folder unless --logs
// gives them, then times the tuning (best of N). Target: under 60 s for 10 logs.
//
//   bench_tune [--repeats 3] [--logs DIR]   (--logs: the .mcap files of DIR instead)
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "app/params.h"
#include "app/scenario.h"
#include "app/walk_loop.h"
#include "base/input_error.h"
#include "bench/bench_util.h"
#include "calib/threshold_tuning.h"
#include "robot/urdf_loader.h"

int main(int argc, char** argv) {
  using namespace biped;
  namespace fs = std::filesystem;
  int repeats = 3;
  std::string dir;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (std::strcmp(argv[i], "--repeats") == 0) repeats = std::max(1, std::atoi(argv[i + 1]));
    else if (std::strcmp(argv[i], "--logs") == 0) dir = argv[i + 1];
    else {
      std::fprintf(stderr, "usage: bench_tune [--repeats N] [--logs DIR]\n");
      return 2;
    }
  }
  try {
    std::vector<std::string> logs;
    bool temporary = false;
    if (dir.empty()) {
      dir = (fs::temp_directory_path() / ("biped_bench_tune_" + std::to_string(getpid()))).string();
      fs::create_directories(dir);
      temporary = true;
      const double t0 = bench::now_s();
      for (const char* scenario : {"paper_2cm", "paper_3cm"}) {
        for (int seed = 101; seed <= 105; ++seed) {
          std::vector<app::SetArg> sets = {app::parse_set_argument("controller.reactive.observe_only=true"),
                                           app::parse_set_argument("sim.sensor_noise=true"),
                                           app::parse_set_argument("seed=" + std::to_string(seed))};
          const app::Scenario sc = app::load_scenario(app::project_data_dir() + "/scenarios/" + scenario + ".yaml", sets);
          const app::ParamSet params = app::load_params_for(sc);
          const RobotModel model = load_urdf_file(sc.robot.urdf_path);
          app::WalkOptions o;
          o.log_path = dir + "/" + scenario + "_" + std::to_string(seed) + ".mcap";
          o.truth_period_ticks = 1;
          app::run_walk(sc, params, model, o);
          logs.push_back(o.log_path);
        }
      }
      std::printf("bench_tune: recorded %zu probe logs in %.1f s into %s\n", logs.size(), bench::now_s() - t0, dir.c_str());
    } else {
      for (const fs::directory_entry& e : fs::directory_iterator(dir)) {
        if (e.path().extension() == ".mcap") logs.push_back(e.path().string());
      }
      std::sort(logs.begin(), logs.end());
    }
    long long bytes = 0;
    for (const std::string& l : logs) bytes += bench::file_size_bytes(l);
    std::printf("bench_tune: tuning from %zu logs (%.1f MB), best of %d (load average %.2f)\n", logs.size(), bytes / 1e6,
                repeats, bench::load_average_1min());
    double best = 1e300, best_cpu = 1e300;
    calib::ThresholdTuning t;
    for (int r = 0; r < repeats; ++r) {
      const double w0 = bench::now_s(), c0 = bench::thread_cpu_s();
      t = calib::tune_thresholds(logs);
      const double wall = bench::now_s() - w0, cpu = bench::thread_cpu_s() - c0;
      best = std::min(best, wall);
      best_cpu = std::min(best_cpu, cpu);
      std::printf("  run %d: %.2f s wall, %.2f s CPU (%zu swings)\n", r + 1, wall, cpu, t.labels.swings);
    }
    std::printf("bench_tune: %.2f s wall (best), %.2f s CPU for %zu logs; target < 60 s for 10: %s\n", best, best_cpu,
                logs.size(), best < 60.0 ? "met" : "NOT met");
    std::printf("RESULT tune logs=%zu swings=%zu wall_s=%.2f cpu_s=%.2f\n", logs.size(), t.labels.swings, best, best_cpu);
    if (temporary) fs::remove_all(dir);
    return 0;
  } catch (const InputError& e) {
    std::fprintf(stderr, "bench_tune: %s\n", e.what());
    return 2;
  }
}
