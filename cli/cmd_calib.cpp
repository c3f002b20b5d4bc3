// `biped calib LOG [LOG...] [--out FILE.yaml]`: fits the mass below each ankle force sensor and
// its force bias to the free-swing ticks of walk logs (calib/log_calibration.h) and recommends
// contact-detection thresholds from the remaining noise; prints them next to the logs' current
// ones, and with --out writes them as a `controller: reactive:` YAML snippet. Bad input is an
// InputError (exit 2, handled by main).
#include <CLI/CLI.hpp>

#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "cli/commands.h"
#include "calib/log_calibration.h"
#include "calib/solver_log.h"
#include "base/input_error.h"

namespace biped::app {

void add_calib_command(CLI::App& cli, int& rc) {
  static std::vector<std::string> logs;
  static std::string out;
  static int stencil = calib::LogCalibrationOptions{}.accel_stencil_ticks;
  auto* cmd = cli.add_subcommand(
      "calib",
      "Fit each foot's mass below the ankle sensor and the sensor's force bias to the free-swing ticks of walk "
      "logs; recommend contact-detection thresholds from the remaining noise (--out: as a YAML snippet)");
  cmd->add_option("LOG", logs, "MCAP logs written by `biped walk` (one or more)")->required();
  cmd->add_option("--out", out, "write the recommended controller.reactive thresholds to this YAML file");
  cmd->add_option("--stencil-ticks", stencil,
                  "half-width of the acceleration's central difference, control ticks [1, 20] (default 4)");
  cmd->callback([&rc] {
    calib::quiet_solver_log();
    calib::LogCalibrationOptions o;
    o.accel_stencil_ticks = stencil;
    const calib::LogCalibration c = calib::calibrate_from_logs(logs, o);
    std::fputs(calib::format_calibration(c).c_str(), stdout);
    if (!out.empty()) {
      std::ofstream f(out);
      f << calib::thresholds_yaml(c);
      f.close();
      if (!f) throw InputError(out + ": cannot write the thresholds file");
      std::printf("wrote %s\n", out.c_str());
    }
    rc = 0;
  });
}

}  // namespace biped::app
