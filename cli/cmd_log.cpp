// Log subcommands that only need the recorder: info, doctor, diff, export, recover.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <filesystem>

#include "cli/commands.h"
#include "app/log_input.h"
#include "app/scene_messages.h"
#include "recorder/log_tools.h"
#include "recorder/mcap_doctor.h"
#include "base/input_error.h"

namespace biped::app {

void add_log_commands(CLI::App& cli, int& rc) {
  static std::string log_a, log_b, csv_dir, rec_in, rec_out;

  auto* info = cli.add_subcommand("info", "Channels, message counts, duration, metadata, chunks and compression of a log");
  info->add_option("LOG", log_a, "MCAP log")->required();
  info->callback([&rc] {
    std::fputs(recorder::format_info(recorder::info(log_a)).c_str(), stdout);
    rc = 0;
  });

  auto* doc = cli.add_subcommand(
      "doctor",
      "Check every record, CRC, index, the summary, time order and tick sequence of a log, and what replay needs "
      "(exit 0 clean, 1 problems found, 2 unreadable)");
  doc->add_option("LOG", log_a, "MCAP log")->required();
  doc->callback([&rc] {
    recorder::DoctorOptions o;
    o.required_metadata = {MetadataNames::kParams, MetadataNames::kScenario};
    o.required_attachments = {MetadataNames::kUrdfAttachment};
    o.required_topics = {Topics::kSensors, Topics::kCommand, Topics::kController};
    // Written at a fixed period (the control tick; /truth and /tf every few ticks); /events and the
    // 3D scene's markers are written when things happen.
    o.periodic_topics = {Topics::kSensors, Topics::kCommand, Topics::kController, Topics::kTruth, SceneTopics::kTf};
    const recorder::DoctorReport r = recorder::doctor(log_a, o);
    std::fputs(recorder::format_doctor(r).c_str(), stdout);
    rc = r.clean() ? 0 : 1;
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
    for (const std::string& f : r.skipped) std::printf("skipped %s\n", f.c_str());
    rc = 0;
  });

  auto* rec = cli.add_subcommand("recover", "Rewrite a truncated log (killed run) as a complete one");
  rec->add_option("IN", rec_in, "truncated MCAP log")->required();
  rec->add_option("OUT", rec_out, "recovered MCAP log")->required();
  rec->callback([&rc] {
    const recorder::RecoverReport r = recorder::recover(rec_in, rec_out);
    std::fputs(recorder::format_recover(r).c_str(), stdout);
    std::vector<std::string> missing;
    if (r.messages > 0) {
      recorder::McapReader reader;
      reader.open(rec_out);
      missing = missing_for_replay(reader);
    }
    if (!missing.empty()) {
      std::string text;
      for (const std::string& m : missing) text += (text.empty() ? "" : ", ") + m;
      std::printf("error: %s cannot be replayed: it lacks %s\n", rec_out.c_str(), text.c_str());
    }
    // 0: a complete, replayable log; 1: written, but without messages or not replayable.
    rc = r.messages == 0 || !missing.empty() ? 1 : 0;
  });

  add_replay_command(cli, rc);
  add_plot_command(cli, rc);
  add_calib_command(cli, rc);
}

}  // namespace biped::app
