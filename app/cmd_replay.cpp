// `biped replay` (filled in by the replay work).
#include <CLI/CLI.hpp>

#include "app/commands.h"

namespace biped::app {
void add_replay_command(CLI::App& /*cli*/, int& /*rc*/) {}
}  // namespace biped::app
