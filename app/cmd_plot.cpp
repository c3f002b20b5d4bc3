// `biped plot LOG [--out DIR] [--compare LOG2 ...]`: the figures of a walk log (cog_zmp.png,
// sole_xz.png, footprints.png, contact.png, snapshots.png), from the log alone; with --compare
// the same figures overlaid for all the logs, each labelled. A figure whose data the log lacks
// is skipped with a message naming the channel (exit 0); an unreadable log is an InputError
// (exit 2, handled by main).
#include <CLI/CLI.hpp>

#include <exception>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "app/commands.h"
#include "plot/walk_figures.h"

namespace biped::app {

namespace {

/// Default output folder: next to the (first) log; a `compare` subfolder when comparing, so
/// the single-run figures written by `biped walk` are not overwritten.
std::string default_out_dir(const std::string& log, bool compare) {
  std::filesystem::path dir = std::filesystem::path(log).parent_path();
  if (dir.empty()) dir = ".";
  return (compare ? dir / "compare" : dir).string();
}

}  // namespace

void add_plot_command(CLI::App& cli, int& rc) {
  static std::string log, out;
  static std::vector<std::string> compare;
  auto* cmd = cli.add_subcommand(
      "plot",
      "Write the figures of a walk log (cog_zmp, sole_xz, footprints, contact, snapshots .png); "
      "with --compare, the same figures overlaid for several logs");
  cmd->add_option("LOG", log, "MCAP log written by `biped walk`")->required();
  cmd->add_option("--out", out, "output folder (default: the log's folder; LOG's folder/compare with --compare)");
  cmd->add_option("--compare", compare, "further logs to overlay, each labelled by its folder name (repeatable)");
  cmd->callback([&rc] {
    std::vector<std::string> logs{log};
    logs.insert(logs.end(), compare.begin(), compare.end());
    const std::string dir = out.empty() ? default_out_dir(log, !compare.empty()) : out;
    std::cout << "plotting " << logs.size() << (logs.size() == 1 ? " log" : " logs") << " -> " << dir << "\n";
    plot::plot_walk_logs(logs, dir, &std::cout);
    rc = 0;
  });
}

void plot_after_walk(const std::string& log_path, const std::string& out_dir) {
  // A figure that fails must not hide the walk's own result: report it and go on.
  try {
    std::cout << "  plots:\n";
    plot::plot_walk_logs({log_path}, out_dir, &std::cout);
  } catch (const std::exception& e) {
    std::cerr << "biped walk: plots not written: " << e.what() << "\n";
  }
}

}  // namespace biped::app
