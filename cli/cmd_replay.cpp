// `biped replay LOG [--set key=value ...] [--out NEW.mcap]`: bit-exact replay of a walk log
// (exit 0 when bit-identical, 4 at the first divergence, 5 when the log has a gap or is
// truncated: replayed up to there) or, with --set, a what-if replay
// (open loop) that writes the new outputs and summarises what changed (exit 0).
#include <CLI/CLI.hpp>

#include <cstdio>
#include <string>
#include <vector>

#include "cli/commands.h"
#include "app/config.h"
#include "replay/replay.h"

namespace biped::app {

void add_replay_command(CLI::App& cli, int& rc) {
  static std::string log, out;
  static std::vector<std::string> raw_sets;
  auto* cmd = cli.add_subcommand(
      "replay",
      "Re-feed a log's sensors to a controller rebuilt from the log and compare every output bit for bit "
      "(exit 0 identical, 4 diverged, 5 damaged log (gap, truncated): replayed up to the damage); with --set: what-if replay (open loop) and a summary of what changed");
  cmd->add_option("LOG", log, "MCAP log written by `biped walk`")->required();
  cmd->add_option("--set", raw_sets, "what-if: override key=value (repeatable; parameter or walk.* keys)");
  cmd->add_option("--out", out, "write the replayed outputs (sensors copied) to this new MCAP log");
  cmd->callback([&rc] {
    replay::ReplayOptions o;
    o.log_path = log;
    o.out_path = out;
    o.sets = parse_set_arguments(raw_sets);
    // A plain check stops at the first divergence; with --out every tick must be written.
    o.stop_at_first_divergence = o.sets.empty() && o.out_path.empty();
    const replay::ReplayResult r = replay::replay_log(o);
    std::fputs(replay::format_replay(r).c_str(), stdout);
    rc = replay::replay_exit_code(r);
  });
}

}  // namespace biped::app
