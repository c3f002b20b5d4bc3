// bench_sim: simulation speed of the ODE model standing still (half-sitting posture, servos
// holding it), in simulated seconds per wall-clock second, at a 1 ms physics step on one core,
// for the locked and the full upper body and the three steppers. Best of N runs of T simulated s
// (the world is built outside the timed part; the timed run is bench/ode_standing.h, shared with
// bench_mujoco, which compares it with MuJoCo on the same model). Then one more run of each upper
// body with world_step and with tree_step and the simulator's step-part profile on, and the cost
// of each part of the step (servo commands, collision, contact joints or contacts, the solver,
// feedback, sensor sampling).
//
//   bench_sim [--seconds 10] [--repeats 3] [--upper-body locked|full] [--stepper world_step|tree_step|quick_step]
//   (run from the project root or anywhere; the filters are for profiling one case with perf)
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "app/config.h"
#include "bench/bench_util.h"
#include "bench/ode_standing.h"
#include "robot/urdf_loader.h"

using namespace biped;

int main(int argc, char** argv) {
  double seconds = 10.0;
  int repeats = 3;
  std::string only_upper_body, only_stepper;
  for (int i = 1; i < argc; i += 2) {
    if (i + 1 < argc && std::strcmp(argv[i], "--seconds") == 0) seconds = std::atof(argv[i + 1]);
    else if (i + 1 < argc && std::strcmp(argv[i], "--repeats") == 0) repeats = std::atoi(argv[i + 1]);
    else if (i + 1 < argc && std::strcmp(argv[i], "--upper-body") == 0) only_upper_body = argv[i + 1];
    else if (i + 1 < argc && std::strcmp(argv[i], "--stepper") == 0) only_stepper = argv[i + 1];
    else {
      std::fprintf(stderr, "usage: bench_sim [--seconds S] [--repeats N] [--upper-body locked|full] "
                           "[--stepper world_step|tree_step|quick_step]\n");
      return 2;
    }
  }
  if (!(seconds > 0.0) || repeats < 1 ||
      (!only_upper_body.empty() && only_upper_body != "locked" && only_upper_body != "full") ||
      (!only_stepper.empty() && only_stepper != "world_step" && only_stepper != "tree_step" &&
       only_stepper != "quick_step")) {
    std::fprintf(stderr, "bench_sim: --seconds must be > 0, --repeats >= 1, --upper-body locked or full, "
                         "--stepper world_step, tree_step or quick_step\n");
    return 2;
  }
  const RobotModel model = load_urdf_file(biped::app::project_data_dir() + "/hrp2/hrp2.urdf");
  std::printf("bench_sim: standing, half-sitting, servos holding; physics step 1 ms, one core;\n"
              "           %.1f s simulated, best of %d (load average %.2f)\n", seconds, repeats,
              bench::load_average_1min());
  std::printf("%-12s %-12s %14s %14s %s\n", "upper_body", "stepper", "best sim s/s", "sim s/CPU s",
              "all runs (wall)");
  const struct { sim::UpperBody mode; const char* name; } modes[] = {{sim::UpperBody::kLocked, "locked"},
                                                                     {sim::UpperBody::kFull, "full"}};
  for (const auto& m : modes) {
    if (!only_upper_body.empty() && only_upper_body != m.name) continue;
    for (const char* stepper : {"world_step", "tree_step", "quick_step"}) {
      if (!only_stepper.empty() && only_stepper != stepper) continue;
      double best = 0.0, best_cpu = 0.0;
      std::string all;
      for (int r = 0; r < repeats; ++r) {
        const bench::OdeStandingRun v = bench::ode_standing_run(model, m.mode, stepper, seconds);
        // A robot that fell would measure a different workload: say so.
        if (v.waist_height_m < bench::kFallenWaistHeight_m) std::fprintf(stderr, "warning: the robot fell\n");
        best = std::max(best, v.sim_per_wall);
        best_cpu = std::max(best_cpu, v.sim_per_cpu);
        char buf[32];
        std::snprintf(buf, sizeof buf, "%s%.2f", r ? " " : "", v.sim_per_wall);
        all += buf;
      }
      std::printf("%-12s %-12s %14.2f %14.2f %s\n", m.name, stepper, best, best_cpu, all.c_str());
      std::printf("RESULT sim_rtf upper_body=%s stepper=%s wall=%.2f cpu=%.2f\n", m.name, stepper, best, best_cpu);
    }
  }
  // The parts of the step, from one more run with the profile on (its clock reads cost a little,
  // so the speeds above come from runs without it).
  std::printf("\nparts of the step (one profiled run of %.1f s each; us per physics step):\n", seconds);
  std::printf("%-12s %-12s %9s %9s %9s %9s %9s %9s %9s %9s\n", "upper_body", "stepper", "servos", "collision",
              "contacts", "solver", "feedback", "sampling", "total", "points");
  for (const auto& m : modes) {
    if (!only_upper_body.empty() && only_upper_body != m.name) continue;
    for (const char* stepper : {"world_step", "tree_step"}) {
      if (!only_stepper.empty() && only_stepper != stepper) continue;
      sim::StepPartCost c;
      bench::ode_standing_run(model, m.mode, stepper, seconds, &c);
      const double n = static_cast<double>(c.physics_steps);
      const double us = 1e6 / n;
      const double total = c.servos_s + c.collision_s + c.contact_joints_s + c.solver_s + c.feedback_s + c.sampling_s;
      std::printf("%-12s %-12s %9.2f %9.2f %9.2f %9.2f %9.2f %9.2f %9.2f %9.1f\n", m.name, stepper, c.servos_s * us,
                  c.collision_s * us, c.contact_joints_s * us, c.solver_s * us, c.feedback_s * us, c.sampling_s * us,
                  total * us, static_cast<double>(c.contact_points) / n);
      std::printf("RESULT sim_parts upper_body=%s stepper=%s servos_us=%.2f collision_us=%.2f contact_joints_us=%.2f "
                  "solver_us=%.2f feedback_us=%.2f sampling_us=%.2f solver_share=%.3f contact_points=%.1f\n",
                  m.name, stepper, c.servos_s * us, c.collision_s * us, c.contact_joints_s * us, c.solver_s * us,
                  c.feedback_s * us, c.sampling_s * us, c.solver_s / total, static_cast<double>(c.contact_points) / n);
    }
  }
  std::printf("(load average at the end %.2f)\n", bench::load_average_1min());
  return 0;
}
