// `biped plot` (filled in by the plotting work).
#include <CLI/CLI.hpp>

#include "app/commands.h"

namespace biped::app {
void add_plot_command(CLI::App& /*cli*/, int& /*rc*/) {}
void plot_after_walk(const std::string& /*log_path*/, const std::string& /*out_dir*/) {}
}  // namespace biped::app
