// bench_memory: peak resident memory (VmHWM of /proc/self/status) of recording a 10-minute
// walk: data/scenarios/flat.yaml with walk.steps=600 (about 9.5 min of walking) and
// duration_s=600, recorded to a temporary MCAP file. Takes a few minutes.
//
//   bench_memory [--keep] [--set key=value ...]   (extra --set after the defaults; --keep
//                                                 leaves the log and prints its path)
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
#include "base/input_error.h"
#include "robot/urdf_loader.h"

int main(int argc, char** argv) {
  using namespace biped;
  bool keep = false;
  try {
    std::vector<app::SetArg> sets = {app::parse_set_argument("walk.steps=600"),
                                     app::parse_set_argument("duration_s=600")};
    for (int i = 1; i < argc; ++i) {
      if (std::strcmp(argv[i], "--keep") == 0) keep = true;
      else if (std::strcmp(argv[i], "--set") == 0 && i + 1 < argc) sets.push_back(app::parse_set_argument(argv[++i]));
      else {
        std::fprintf(stderr, "usage: bench_memory [--keep] [--set key=value ...]\n");
        return 2;
      }
    }
    const app::Scenario sc = app::load_scenario(app::project_data_dir() + "/scenarios/flat.yaml", sets);
    const app::ParamSet params = app::load_params_for(sc);
    const RobotModel model = load_urdf_file(sc.robot.urdf_path);
    const std::string log_path = (std::filesystem::temp_directory_path() /
                                  ("biped_bench_memory_" + std::to_string(getpid()) + ".mcap")).string();
    const long long before_kb = bench::proc_status_kb("VmHWM");
    std::printf("bench_memory: flat.yaml, %d steps, %.0f s simulated, %s upper body, recording to %s "
                "(load average %.2f)\n", sc.walk ? sc.walk->steps : 0, sc.duration_s,
                app::upper_body_name(sc.robot.upper_body), log_path.c_str(), bench::load_average_1min());
    app::WalkOptions opt;
    opt.log_path = log_path;
    const app::WalkSummary s = app::run_walk(sc, params, model, opt);
    const long long peak_kb = bench::proc_status_kb("VmHWM");
    const long long bytes = bench::file_size_bytes(log_path);
    std::printf("  outcome            %s after %.1f s simulated, %d of %d steps\n",
                s.fell ? "FELL" : (s.walk_completed ? "walk completed" : "not completed"), s.sim_time_s,
                s.steps_completed, s.steps_planned);
    std::printf("  wall time          %.1f s (%.2fx real time)\n", s.wall_time_s, s.realtime_factor);
    std::printf("  peak RSS (VmHWM)   %.1f MB (%.1f MB before the walk)\n", peak_kb / 1024.0, before_kb / 1024.0);
    std::printf("  log size           %.1f MB (%.1f kB per simulated s)\n", bytes / 1e6, bytes / 1e3 / s.sim_time_s);
    std::printf("RESULT memory peak_rss_MB=%.1f log_MB=%.1f sim_s=%.1f\n", peak_kb / 1024.0, bytes / 1e6, s.sim_time_s);
    if (keep) std::printf("  log kept at %s\n", log_path.c_str());
    else std::filesystem::remove(log_path);
  } catch (const biped::InputError& e) {
    std::fprintf(stderr, "bench_memory: error: %s\n", e.what());
    return 2;
  }
  return 0;
}
