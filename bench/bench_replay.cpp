// bench_replay: replay speed (simulated s per wall s) of a recorded flat walk: records
// data/scenarios/flat.yaml (locked upper body) to a temporary MCAP log with app::run_walk, then
// times replay::replay_log on it (best of N): the whole call (reading, decoding, controller,
// comparison) and the replay loop alone as replay_log reports it.
//
//   bench_replay [--repeats 3] [--log FILE]   (--log: replay that log instead of recording one)
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>

#include "app/params.h"
#include "app/scenario.h"
#include "app/walk_loop.h"
#include "bench/bench_util.h"
#include "replay/replay.h"
#include "base/input_error.h"
#include "robot/urdf_loader.h"

int main(int argc, char** argv) {
  using namespace biped;
  int repeats = 3;
  std::string given_log;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (std::strcmp(argv[i], "--repeats") == 0) repeats = std::atoi(argv[i + 1]);
    else if (std::strcmp(argv[i], "--log") == 0) given_log = argv[i + 1];
    else {
      std::fprintf(stderr, "usage: bench_replay [--repeats N] [--log FILE]\n");
      return 2;
    }
  }
  try {
    std::string log_path = given_log;
    if (log_path.empty()) {
      log_path = (std::filesystem::temp_directory_path() /
                  ("biped_bench_replay_" + std::to_string(getpid()) + ".mcap")).string();
      const app::Scenario sc = app::load_scenario(app::project_data_dir() + "/scenarios/flat.yaml");
      const app::ParamSet params = app::load_params_for(sc);
      const RobotModel model = load_urdf_file(sc.robot.urdf_path);
      app::WalkOptions opt;
      opt.log_path = log_path;
      const app::WalkSummary s = app::run_walk(sc, params, model, opt);
      std::printf("bench_replay: recorded flat.yaml (%.1f s simulated, %.2fx real time, %s) to %s\n",
                  s.sim_time_s, s.realtime_factor, s.fell ? "FELL" : "no fall", log_path.c_str());
    }
    std::printf("bench_replay: replaying %s (%.1f MB), best of %d (load average %.2f)\n", log_path.c_str(),
                bench::file_size_bytes(log_path) / 1e6, repeats, bench::load_average_1min());
    double best_call = 0, best_loop = 0;
    replay::ReplayResult last;
    for (int r = 0; r < repeats; ++r) {
      replay::ReplayOptions ro;
      ro.log_path = log_path;
      const double t0 = bench::now_s();
      last = replay::replay_log(ro);
      const double wall = bench::now_s() - t0;
      best_call = std::max(best_call, last.simulated_s / wall);
      best_loop = std::max(best_loop, last.speed);
      std::printf("  run %d: %.2f s wall for %.1f s simulated (%s, %llu ticks)\n", r + 1, wall, last.simulated_s,
                  last.identical ? "bit-identical" : "DIVERGED", static_cast<unsigned long long>(last.ticks));
    }
    std::printf("  replay speed, whole replay_log call   %.1f simulated s per wall s\n", best_call);
    std::printf("  replay speed, replay loop (its own)   %.1f simulated s per wall s\n", best_loop);
    std::printf("  peak RSS (VmHWM)                      %.1f MB\n", bench::proc_status_kb("VmHWM") / 1024.0);
    std::printf("RESULT replay speed_call=%.1f speed_loop=%.1f identical=%d\n", best_call, best_loop,
                last.identical ? 1 : 0);
    if (given_log.empty()) std::filesystem::remove(log_path);
  } catch (const biped::InputError& e) {
    std::fprintf(stderr, "bench_replay: error: %s\n", e.what());
    return 2;
  }
  return 0;
}
