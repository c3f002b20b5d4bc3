// The walk video from a synthetic log (events: right lift-off 1.0 s, right landing 2.0 s, left
// horizontal contact 2.5 s, left landing 3.0 s; /truth over [0, 3.995] s): the file read back
// with OpenCV has floor(3.995 * fps / speed) + 1 frames of the requested size; the frame at the
// contact shows the event's red marker where the side view maps the event's sole position and a
// frame long before does not; two renders give identical images; bad options and a log without
// what the video needs are InputErrors naming them.
#include "plot/walk_video.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>

#include "base/input_error.h"
#include "synthetic_log.h"

namespace biped::plot {
namespace {

namespace fs = std::filesystem;

std::string temp_path(const std::string& name) { return ::testing::TempDir() + "walk_video_test_" + name; }

WalkLog synthetic(const std::string& name, const testing::SyntheticLog& o = {}) {
  const std::string path = temp_path(name);
  testing::write_synthetic_log(path, o);
  WalkLog log = read_walk_log(path);
  log.label = "synthetic";
  return log;
}

/// Pixels within `r` of (cx, cy) that are clearly the red of a horizontal contact (190, 0, 0),
/// in an RGB image or a decoded BGR frame (tolerant of the codec's colour error).
int red_pixels(const std::uint8_t* rgb, int width, int height, bool bgr, double cx, double cy, int r) {
  int n = 0;
  for (int y = std::max(0, static_cast<int>(cy) - r); y <= std::min(height - 1, static_cast<int>(cy) + r); ++y) {
    for (int x = std::max(0, static_cast<int>(cx) - r); x <= std::min(width - 1, static_cast<int>(cx) + r); ++x) {
      const std::uint8_t* p = rgb + (static_cast<std::size_t>(y) * width + x) * 3;
      const int R = bgr ? p[2] : p[0], G = p[1], B = bgr ? p[0] : p[2];
      if (R > 140 && G < 70 && B < 70) ++n;
    }
  }
  return n;
}

TEST(WalkVideo, FrameCountAndTimes) {
  VideoOptions o;
  o.fps = 10;
  o.speed = 0.5;
  EXPECT_EQ(video_frame_count(0.0, 3.995, o), 80);  // floor(79.9) + 1
  EXPECT_EQ(video_frame_count(0.0, 4.0, o), 81);    // the last frame lands on t1
  EXPECT_EQ(video_frame_count(1.0, 1.0, o), 1);
  const WalkLog log = synthetic("times.mcap");
  const WalkVideo v(log, o);
  EXPECT_EQ(v.frame_count(), 80);
  EXPECT_DOUBLE_EQ(v.frame_time(50), 2.5);  // frame k at k * speed / fps
}

TEST(WalkVideo, FileReadBackHasTheFramesAndShowsTheEvent) {
  const WalkLog log = synthetic("file.mcap");
  VideoOptions o;
  o.fps = 10;
  o.speed = 0.5;
  o.width_px = 960;
  o.height_px = 540;
  const std::string path = temp_path("walk.mp4");
  fs::remove(path);
  const VideoReport rep = write_walk_video(log, path, o, nullptr);
  EXPECT_EQ(rep.frames, 80);
  const WalkVideo v(log, o);
  // The horizontal contact at 2.5 s is at the left sole (position_m x = 0.1 * 2.5, z = 0).
  const PixelPoint at = v.side_pixel(0.25, 0.0);
  cv::VideoCapture cap(path, cv::CAP_FFMPEG);
  ASSERT_TRUE(cap.isOpened());
  int n = 0, red_at_event = -1, red_before = -1;
  cv::Mat f;
  while (cap.read(f)) {
    ASSERT_EQ(f.cols, 960);
    ASSERT_EQ(f.rows, 540);
    ASSERT_EQ(f.type(), CV_8UC3);
    if (n == 50) red_at_event = red_pixels(f.data, f.cols, f.rows, true, at.x, at.y, 12);
    if (n == 10) red_before = red_pixels(f.data, f.cols, f.rows, true, at.x, at.y, 12);
    ++n;
  }
  EXPECT_EQ(n, 80);
  EXPECT_GT(red_at_event, 20) << "no contact marker at the event's frame";
  EXPECT_EQ(red_before, 0) << "a contact marker before the contact";
  // The same in the images before encoding.
  const Image e = v.frame(50), b = v.frame(10);
  EXPECT_GT(red_pixels(e.rgb.data(), e.width, e.height, false, at.x, at.y, 12), 20);
  EXPECT_EQ(red_pixels(b.rgb.data(), b.width, b.height, false, at.x, at.y, 12), 0);
  // Gone again once the event is older than event_hold_s (1 s): frame 75 is at 3.75 s.
  const Image g = v.frame(75);
  EXPECT_EQ(red_pixels(g.rgb.data(), g.width, g.height, false, at.x, at.y, 12), 0);
}

TEST(WalkVideo, DeterministicFrames) {
  const WalkLog log = synthetic("det.mcap");
  VideoOptions o;
  o.fps = 5;
  const WalkVideo a(log, o), b(log, o);
  for (int k : {0, 7, 12, a.frame_count() - 1}) {
    const Image ia = a.frame(k), ib = b.frame(k), ia2 = a.frame(k);
    EXPECT_EQ(ia.rgb, ib.rgb) << "frame " << k;
    EXPECT_EQ(ia.rgb, ia2.rgb) << "frame " << k;
  }
  EXPECT_NE(a.frame(0).rgb, a.frame(12).rgb);
}

// A log from before /tf (the link poses in /truth) gives the same frames (up to rounding at edge
// pixels, as the figures: at most 1 pixel in 10,000 differs).
TEST(WalkVideo, LegacyLogWithTruthLinkPosesGivesTheSameFrames) {
  testing::SyntheticLog legacy;
  legacy.legacy_link_poses = true;
  const WalkLog a = synthetic("tf.mcap"), b = synthetic("legacy.mcap", legacy);
  VideoOptions o;
  o.fps = 5;
  const WalkVideo va(a, o), vb(b, o);
  ASSERT_EQ(va.frame_count(), vb.frame_count());
  for (int k : {0, 12}) {
    const Image ia = va.frame(k), ib = vb.frame(k);
    ASSERT_EQ(ia.rgb.size(), ib.rgb.size());
    EXPECT_LE(testing::differing_pixels(ia, ib), ia.rgb.size() / 3 / 10000) << "frame " << k;
  }
}

TEST(WalkVideo, LogWithoutTruthIsNamed) {
  testing::SyntheticLog s;
  s.omit = {"/truth"};
  const WalkLog log = synthetic("no_truth.mcap", s);
  try {
    write_walk_video(log, temp_path("no_truth.mp4"), VideoOptions{}, nullptr);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("has no channel /truth"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(temp_path("no_truth.mp4")));
}

TEST(WalkVideo, BadInputIsNamed) {
  const WalkLog log = synthetic("bad.mcap");
  auto message = [&](const std::string& path, const VideoOptions& o) {
    try {
      write_walk_video(log, path, o, nullptr);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("/nonexistent_dir_h30v/walk.mp4", {}).find("/nonexistent_dir_h30v/walk.mp4"), std::string::npos);
  VideoOptions codec;
  codec.codec = "zz";
  EXPECT_NE(message(temp_path("c.mp4"), codec).find("codec 'zz'"), std::string::npos);
  codec.codec = "QQQQ";  // four characters, but no encoder has it
  EXPECT_NE(message(temp_path("q.mp4"), codec).find("codec 'QQQQ'"), std::string::npos);
  EXPECT_FALSE(fs::exists(temp_path("q.mp4")));
  VideoOptions odd;
  odd.width_px = 641;
  EXPECT_NE(message(temp_path("o.mp4"), odd).find("width_px"), std::string::npos);
  VideoOptions slow;
  slow.speed = 0.0;
  EXPECT_NE(message(temp_path("s.mp4"), slow).find("speed"), std::string::npos);
  testing::SyntheticLog nourdf;
  nourdf.urdf = false;
  const WalkLog l2 = synthetic("nourdf.mcap", nourdf);
  try {
    write_walk_video(l2, temp_path("nourdf.mp4"), {}, nullptr);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("attachment robot.urdf"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace biped::plot
