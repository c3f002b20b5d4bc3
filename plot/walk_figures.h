// The figures of a walk log (issue 6, after the paper's Figs. 3 and 8-12), built from the log
// alone: COG/ZMP against time with the support polygon, sole x-z paths over the terrain, a top
// view of the footprints, ankle forces and admittance displacements with the detection
// thresholds, and snapshots of the robot drawn from its logged link poses. With several runs
// every figure overlays them, each labelled (WalkLog::label).
//
// Each builder throws MissingData naming the channel / field / attachment the figure needs and
// the log lacks; write_walk_figures() turns that into "skipped" and writes the others.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "plot/figure.h"
#include "plot/walk_log.h"

namespace biped::plot {

/// Size and fonts of the walk figures.
struct WalkFigureOptions {
  int width_px = 1600;       ///< image width, [1280, 10000]
  double font_scale = 1.15;  ///< text size factor, [0.5, 4]
  /// Throws biped::InputError naming the bad field.
  void validate() const;
};

/// The figure files, in the order they are written: cog_zmp.png, sole_xz.png, footprints.png,
/// contact.png, snapshots.png.
const std::vector<std::string>& walk_figure_files();

/// COG and ZMP (ideal, reference, measured, desired; true ZMP when /truth exists) in x and y
/// against time, support-polygon bounds as a band, single support phases shaded per swing foot.
/// Needs /controller.
Figure cog_zmp_figure(const std::vector<WalkLog>& runs, const WalkFigureOptions& options = {});

/// Right and left sole paths in the x-z plane (truth, planned target, IK command) over the
/// terrain profile under each foot, planned / updated / actual landing points, horizontal
/// contacts. Needs /truth, /controller, /events.
Figure sole_xz_figure(const std::vector<WalkLog>& runs, const WalkFigureOptions& options = {});

/// Top view: terrain tiles coloured by height, planned footprints (lift-off landing targets)
/// and actual ones (true sole poses at landing), COG and ZMP paths. Needs /truth, /controller,
/// /events.
Figure footprints_figure(const std::vector<WalkLog>& runs, const WalkFigureOptions& options = {});

/// Vertical and horizontal ankle forces and admittance displacements against time, detection
/// thresholds from the params metadata (controller.reactive.*; the legend says when they are
/// missing), contact events marked, horizontal contact flags shaded. Needs /sensors,
/// /controller, /events.
Figure contact_figure(const std::vector<WalkLog>& runs, const WalkFigureOptions& options = {});

/// Side views of the robot (its collision boxes at the logged link poses): one strip per run
/// at regular intervals over the terrain, then close-ups at the first run's contact events
/// (all runs overlaid). Parts are stacked top to bottom in the image. Needs /truth and the
/// robot.urdf attachment.
std::vector<Figure> snapshot_figures(const std::vector<WalkLog>& runs, const WalkFigureOptions& options = {});

/// Renders figure `file` (one of walk_figure_files()) of the runs; throws MissingData.
Image render_walk_figure(const std::string& file, const std::vector<WalkLog>& runs,
                         const WalkFigureOptions& options = {});

/// What happened to one figure.
struct FigureReport {
  std::string file;     ///< e.g. "contact.png"
  std::string path;     ///< where it was written ("" when skipped)
  bool written = false;  ///< false: skipped
  std::string missing;  ///< what the log lacks (skipped figures), e.g. "channel /sensors"
};

/// Writes every figure of the runs into out_dir (created if needed); a figure whose data is
/// missing is skipped. Prints one line per figure to `out` when given ("wrote PATH" or
/// "skipped FILE: the log LABEL has no ..."). Throws biped::InputError when out_dir cannot be
/// created or a file cannot be written.
std::vector<FigureReport> write_walk_figures(const std::vector<WalkLog>& runs, const std::string& out_dir,
                                             std::ostream* out, const WalkFigureOptions& options = {});

/// Reads the logs (labels from default_run_labels) and writes their figures: `biped plot`.
/// Throws biped::InputError for an unreadable log.
std::vector<FigureReport> plot_walk_logs(const std::vector<std::string>& log_paths, const std::string& out_dir,
                                         std::ostream* out, const WalkFigureOptions& options = {});

}  // namespace biped::plot
