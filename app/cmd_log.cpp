// Log subcommands that only need the recorder: info, diff, export, recover.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <filesystem>

#include "app/commands.h"
#include "recorder/log_tools.h"
#include "robot/input_error.h"

namespace biped::app {

void add_log_commands(CLI::App& cli, int& rc) {
  static std::string log_a, log_b, csv_dir, rec_in, rec_out;

  auto* info = cli.add_subcommand("info", "Channels, message counts, duration, metadata, chunks and compression of a log");
  info->add_option("LOG", log_a, "MCAP log")->required();
  info->callback([&rc] {
    std::fputs(recorder::format_info(recorder::info(log_a)).c_str(), stdout);
    rc = 0;
  });

  auto* diff = cli.add_subcommand("diff", "Per channel and field: largest absolute difference and first time two logs differ");
  diff->add_option("A", log_a, "first MCAP log")->required();
  diff->add_option("B", log_b, "second MCAP log")->required();
  diff->callback([&rc] {
    const recorder::DiffReport r = recorder::diff(log_a, log_b);
    std::fputs(recorder::format_diff(r).c_str(), stdout);
    rc = r.identical ? 0 : 1;
  });

  auto* exp = cli.add_subcommand("export", "Export a log: one CSV per channel, one column per field, units in the header");
  exp->add_option("LOG", log_a, "MCAP log")->required();
  exp->add_option("--csv", csv_dir, "output folder")->required();
  exp->callback([&rc] {
    std::error_code ec;
    std::filesystem::create_directories(csv_dir, ec);
    if (ec) throw InputError(csv_dir + ": cannot create the output folder (" + ec.message() + ")");
    const recorder::ExportReport r = recorder::export_csv(log_a, csv_dir);
    for (const std::string& f : r.files) std::printf("wrote %s\n", f.c_str());
    rc = 0;
  });

  auto* rec = cli.add_subcommand("recover", "Rewrite a truncated log (killed run) as a complete one");
  rec->add_option("IN", rec_in, "truncated MCAP log")->required();
  rec->add_option("OUT", rec_out, "recovered MCAP log")->required();
  rec->callback([&rc] {
    std::fputs(recorder::format_recover(recorder::recover(rec_in, rec_out)).c_str(), stdout);
    rc = 0;
  });

  add_replay_command(cli, rc);
  add_plot_command(cli, rc);
  add_calib_command(cli, rc);
}

}  // namespace biped::app
