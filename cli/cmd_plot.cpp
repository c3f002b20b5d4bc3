// `biped plot LOG [--out DIR] [--compare LOG2 ...]`: the figures of a walk log (cog_zmp.png,
// sole_xz.png, footprints.png, contact.png, snapshots.png), from the log alone; with --compare
// the same figures overlaid for all the logs, each labelled. A figure whose data the log lacks
// is skipped with a message naming the channel (exit 0); an unreadable log is an InputError
// (exit 2, handled by main).
//
// `biped plot LOG --video FILE.mp4 [--speed S] [--fps F] [--codec C] [--frame-png F.png
// --frame-time T]`: the video of the walk instead of the figures (plot/walk_video.h). A log
// without what the video needs, an unwritable path or a codec the writer does not open is an
// InputError (exit 2).
#include <CLI/CLI.hpp>

#include <exception>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "cli/commands.h"
#include "plot/walk_figures.h"
#include "plot/walk_video.h"
#include "base/input_error.h"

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
  static std::string video, frame_png;
  static plot::VideoOptions vopt;
  static double frame_time = -1.0;
  cmd->add_option("--video", video, "write a video of the walk (side and top view) to this file, e.g. walk.mp4, "
                                    "instead of the figures");
  cmd->add_option("--speed", vopt.speed, "video: simulated seconds per second of video (0.5: half real time)")
      ->capture_default_str();
  cmd->add_option("--fps", vopt.fps, "video: frames per second of the file")->capture_default_str();
  cmd->add_option("--codec", vopt.codec, "video: FourCC of OpenCV's video writer (mp4v for .mp4, MJPG for .avi)")
      ->capture_default_str();
  cmd->add_option("--frame-png", frame_png, "also (or only) write one video frame as a PNG (with --frame-time)");
  cmd->add_option("--frame-time", frame_time, "simulated time of the --frame-png frame, s (default: the first event "
                                              "that is not a lift-off or landing, else the middle of the log)");
  cmd->callback([&rc] {
    if (!video.empty() || !frame_png.empty()) {
      if (!compare.empty()) throw InputError("biped plot: --video and --frame-png take one log, not --compare");
      if (!out.empty()) throw InputError("biped plot: --out is for the figures; --video and --frame-png name their files");
      vopt.validate();
      plot::WalkLog wl = plot::read_walk_log(log);
      wl.label = plot::default_run_labels({log})[0];
      if (!video.empty()) {
        std::cout << "video of " << log << " -> " << video << "\n";
        plot::write_walk_video(wl, video, vopt, &std::cout);
      }
      if (!frame_png.empty()) {
        double t = frame_time;
        if (t < 0.0) {
          t = wl.has_channel("/truth") ? 0.5 * (wl.channel("/truth").t_s.front() + wl.channel("/truth").t_s.back()) : 0.0;
          if (wl.channels.count("/events") != 0) {
            for (const plot::LoggedEvent& e : wl.events()) {
              if (e.kind != 0 && e.kind != 1) {
                t = e.t_s;
                break;
              }
            }
          }
        }
        plot::write_walk_video_frame(wl, t, frame_png, vopt, &std::cout);
      }
      rc = 0;
      return;
    }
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
