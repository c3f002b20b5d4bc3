// Subcommands that work on logs (replay, diff, export, info, recover, plot, calib), sweeps and
// the parameters, registered on the `biped` command line. Each sets `rc` to its exit code.
#pragma once

#include <string>

namespace CLI {
class App;
}

namespace biped::app {

/// Adds diff, export, info, recover (cmd_log.cpp), then replay, plot and calib.
void add_log_commands(CLI::App& cli, int& rc);

/// Adds `biped replay` (cmd_replay.cpp).
void add_replay_command(CLI::App& cli, int& rc);

/// Adds `biped calib` (cmd_calib.cpp).
void add_calib_command(CLI::App& cli, int& rc);

/// Adds `biped params` (cmd_params.cpp).
void add_params_command(CLI::App& cli, int& rc);

/// Adds `biped sweep` and its subcommands (cmd_sweep.cpp).
void add_sweep_command(CLI::App& cli, int& rc);

/// Adds `biped tune` and its subcommands (cmd_tune.cpp).
void add_tune_command(CLI::App& cli, int& rc);

/// Adds `biped plot` (cmd_plot.cpp).
void add_plot_command(CLI::App& cli, int& rc);

/// Renders the figures of a log into `out_dir` (after `biped walk`); prints what it skipped.
void plot_after_walk(const std::string& log_path, const std::string& out_dir);

}  // namespace biped::app
