// A video of a walk log (issue 30): every frame a side view (x-z, the robot's right side) over a
// top view (x-y) on one x scale: the robot at its logged link poses (or, without them, the
// forward kinematics of the logged joint angles at the true waist pose), the terrain, COG and ZMP
// (reference and measured) with their recent paths, the swing foot's path and planned landing,
// the footprints so far, contact events labelled for a while after they happen, and the
// simulated time. Written with OpenCV's video writer (FFmpeg backend, codec 'mp4v' by default).
//
// Frame k shows simulated time t0 + k * speed / fps (t0: the first /truth message, 0 for a walk),
// so speed 0.5 is half real time. Frames depend on the log and the options only (no clock):
// the same log gives the same images.
#pragma once

#include <iosfwd>
#include <memory>
#include <string>

#include "plot/figure.h"
#include "plot/walk_log.h"

namespace biped::plot {

/// Playback, frame size and look of the video.
struct VideoOptions {
  double speed = 1.0;         ///< simulated seconds per second of video, [0.01, 100]
  double fps = 30.0;          ///< frames per second of the file, [1, 240]
  int width_px = 1280;        ///< frame width, even, [640, 3840]
  int height_px = 720;        ///< frame height, even, [360, 2160]
  std::string codec = "mp4v";  ///< FourCC of the video writer: four characters [A-Za-z0-9 ]
  double event_hold_s = 1.0;  ///< simulated seconds an event stays drawn after it happens, [0, 10]
  double trail_s = 1.5;       ///< simulated seconds of the recent COG / ZMP paths, [0, 60]
  /// Throws biped::InputError naming the bad field and its range.
  void validate() const;
};

/// Number of frames of a log spanning [t0, t1] s: floor((t1 - t0) * fps / speed) + 1 (the
/// first frame at t0, the last at or before t1; 1e-9 of slack against rounding).
int video_frame_count(double t0_s, double t1_s, const VideoOptions& options);

/// A log prepared for rendering frames (robot model, terrain, camera, series): build once,
/// render any frame.
class WalkVideo {
 public:
  /// Throws MissingData naming what the log lacks (channel /truth or /controller or /events,
  /// the link poses and the joint angles, the robot.urdf attachment) and biped::InputError for
  /// bad options or an attachment that does not parse.
  WalkVideo(const WalkLog& log, const VideoOptions& options);
  ~WalkVideo();
  WalkVideo(const WalkVideo&) = delete;
  WalkVideo& operator=(const WalkVideo&) = delete;

  /// Frames of the whole log (video_frame_count over the /truth time range).
  int frame_count() const;
  /// Simulated time of frame k, s.
  double frame_time(int k) const;
  /// First and last /truth time, s.
  double t0_s() const;
  double t1_s() const;
  /// Frame k (0 <= k < frame_count()), width_px x height_px.
  Image frame(int k) const;
  /// The frame at simulated time t_s (clamped to the log).
  Image render_at(double t_s) const;
  /// Pixel of world point (x, z) m in the side view of every frame (the camera is fixed).
  PixelPoint side_pixel(double x_m, double z_m) const;
  /// Pixel of world point (x, y) m in the top view of every frame.
  PixelPoint top_pixel(double x_m, double y_m) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// What write_walk_video wrote.
struct VideoReport {
  std::string path;        ///< the file
  int frames = 0;          ///< frames written
  double t0_s = 0.0;       ///< simulated time of the first frame, s
  double t1_s = 0.0;       ///< of the last frame, s
  int width_px = 0;        ///< frame size
  int height_px = 0;
};

/// Renders every frame of the log into `path` with cv::VideoWriter (FFmpeg backend, the
/// options' codec); prints "wrote PATH (N frames, ...)" to `out` when given. Throws
/// biped::InputError naming the path when the folder does not exist or the writer does not
/// open (unwritable path, a codec or container FFmpeg does not know), naming the log and what
/// it lacks when a channel the video needs is missing; a partly written file is removed.
VideoReport write_walk_video(const WalkLog& log, const std::string& path, const VideoOptions& options,
                             std::ostream* out);

/// Writes the frame at simulated time t_s as a PNG (for documentation); same errors as above.
void write_walk_video_frame(const WalkLog& log, double t_s, const std::string& png_path, const VideoOptions& options,
                            std::ostream* out);

}  // namespace biped::plot
