// The walk figures from synthetic logs: every figure written, byte-identical on a second render,
// a missing channel skips exactly the figures that need it (with a message naming it), an
// unreadable log is an InputError, and known data lands on the pixels the axes say.
#include "plot/walk_figures.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

#include "base/input_error.h"
#include "synthetic_log.h"

namespace biped::plot {
namespace {

namespace fs = std::filesystem;

std::string temp_path(const std::string& name) { return ::testing::TempDir() + "walk_figures_test_" + name; }

std::vector<char> bytes_of(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  return std::vector<char>(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
}

std::vector<WalkLog> one_run(const std::string& path) {
  std::vector<WalkLog> runs{read_walk_log(path)};
  runs[0].label = "synthetic";
  return runs;
}

TEST(WalkFigures, AllWrittenAndByteIdentical) {
  const std::string log = temp_path("det.mcap");
  testing::write_synthetic_log(log);
  const std::string d1 = temp_path("det_out1"), d2 = temp_path("det_out2");
  std::ostringstream out;
  const auto r1 = plot_walk_logs({log}, d1, &out);
  const auto r2 = plot_walk_logs({log}, d2, nullptr);
  ASSERT_EQ(r1.size(), walk_figure_files().size());
  for (std::size_t i = 0; i < r1.size(); ++i) {
    ASSERT_TRUE(r1[i].written) << r1[i].file << ": " << r1[i].missing;
    ASSERT_TRUE(r2[i].written);
    const std::vector<char> a = bytes_of(r1[i].path), b = bytes_of(r2[i].path);
    EXPECT_GT(a.size(), 1000u) << r1[i].file;
    EXPECT_EQ(a, b) << r1[i].file << " differs between two renders";
    EXPECT_NE(out.str().find("wrote " + r1[i].path), std::string::npos);
  }
  // Size: at least 1280 x 720 for each figure.
  for (const std::string& f : walk_figure_files()) {
    const Image im = render_walk_figure(f, one_run(log));
    EXPECT_GE(im.width, 1280) << f;
    EXPECT_GE(im.height, 720) << f;
  }
}

// A log from before /tf (the link poses in /truth) gives the same figures as one with /tf: the
// link poses chained from /tf equal the legacy ones up to rounding, which moves the antialiasing
// of an edge pixel now and then (at most 1 pixel in 10,000 differs).
TEST(WalkFigures, LegacyLogWithTruthLinkPosesGivesTheSameFigures) {
  const std::string log = temp_path("tf.mcap"), legacy = temp_path("legacy.mcap");
  testing::write_synthetic_log(log);
  testing::SyntheticLog o;
  o.legacy_link_poses = true;
  testing::write_synthetic_log(legacy, o);
  for (const std::string& f : walk_figure_files()) {
    const Image ia = render_walk_figure(f, one_run(log)), ib = render_walk_figure(f, one_run(legacy));
    ASSERT_EQ(ia.rgb.size(), ib.rgb.size()) << f;
    EXPECT_LE(testing::differing_pixels(ia, ib), ia.rgb.size() / 3 / 10000) << f;
  }
}

TEST(WalkFigures, MissingSensorsSkipsOnlyContact) {
  const std::string log = temp_path("no_sensors.mcap");
  testing::SyntheticLog o;
  o.omit = {"/sensors"};
  testing::write_synthetic_log(log, o);
  std::ostringstream out;
  const auto reps = plot_walk_logs({log}, temp_path("no_sensors_out"), &out);
  for (const FigureReport& r : reps) {
    if (r.file == "contact.png") {
      EXPECT_FALSE(r.written);
      EXPECT_EQ(r.missing, "channel /sensors");
      EXPECT_FALSE(fs::exists(temp_path("no_sensors_out") + "/contact.png"));
    } else {
      EXPECT_TRUE(r.written) << r.file << ": " << r.missing;
    }
  }
  EXPECT_NE(out.str().find("skipped contact.png: the log " + fs::path(log).stem().string() + " has no channel /sensors"), std::string::npos)
      << out.str();
}

TEST(WalkFigures, MissingTruthSkipsTheFiguresThatNeedIt) {
  const std::string log = temp_path("no_truth.mcap");
  testing::SyntheticLog o;
  o.omit = {"/truth"};
  testing::write_synthetic_log(log, o);
  std::ostringstream out;
  const auto reps = plot_walk_logs({log}, temp_path("no_truth_out"), &out);
  for (const FigureReport& r : reps) {
    const bool needs_truth = r.file == "sole_xz.png" || r.file == "footprints.png" || r.file == "snapshots.png";
    EXPECT_EQ(r.written, !needs_truth) << r.file;
    if (needs_truth) {
      EXPECT_EQ(r.missing, "channel /truth");
    }
  }
  // Without the URDF attachment only the snapshots go.
  const std::string log2 = temp_path("no_urdf.mcap");
  testing::SyntheticLog o2;
  o2.urdf = false;
  testing::write_synthetic_log(log2, o2);
  for (const FigureReport& r : plot_walk_logs({log2}, temp_path("no_urdf_out"), nullptr)) {
    EXPECT_EQ(r.written, r.file != "snapshots.png") << r.file;
    if (r.file == "snapshots.png") {
      EXPECT_EQ(r.missing, "attachment robot.urdf");
    }
  }
}

TEST(WalkFigures, UnreadableLogIsInputError) {
  const std::string text = temp_path("text.mcap");
  std::ofstream(text) << "not a log";
  EXPECT_THROW(plot_walk_logs({text}, temp_path("text_out"), nullptr), InputError);
  EXPECT_THROW(plot_walk_logs({temp_path("absent.mcap")}, temp_path("absent_out"), nullptr), InputError);
}

bool near_colour(const Color& a, const Color& b, int tol) {
  return std::abs(a.r - b.r) <= tol && std::abs(a.g - b.g) <= tol && std::abs(a.b - b.b) <= tol;
}

/// The tick at `value`, whose label must read as that value ("0.1", "0.10", "2", "2.0", ...).
std::size_t tick_index(const Ticks& t, double value) {
  for (std::size_t i = 0; i < t.values.size(); ++i) {
    if (std::abs(t.values[i] - value) < 1e-9) {
      EXPECT_DOUBLE_EQ(std::stod(t.labels[i]), value) << t.labels[i];
      return i;
    }
  }
  ADD_FAILURE() << "no tick at " << value;
  return 0;
}

TEST(WalkFigures, CogLineLandsOnTheRowOfItsTick) {
  const std::string log = temp_path("pixels.mcap");
  testing::write_synthetic_log(log);  // every COG y = 0.2, every ZMP y = -0.2
  Figure fig = cog_zmp_figure(one_run(log));
  const Image im = fig.render();
  Axes& ay = fig.axes(1, 0);
  const Ticks& yt = ay.y_ticks();
  const double y01 = yt.values[tick_index(yt, 0.2)];
  const Ticks& xt = ay.x_ticks();
  const double t_probe = xt.values[tick_index(xt, 2.0)] + 0.13;  // away from the grid line
  const PixelPoint p = ay.to_pixel(t_probe, y01);
  const int row = static_cast<int>(std::lround(p.y)), col = static_cast<int>(std::lround(p.x));
  const Color cog{31, 58, 147};
  bool found = false;
  for (int dr = -1; dr <= 1; ++dr) found = found || near_colour(im.at(col, row + dr), cog, 40);
  EXPECT_TRUE(found) << "no COG colour at row " << row;
  // Nothing COG-coloured 30 px above or below (the line is where the data says, not elsewhere).
  EXPECT_FALSE(near_colour(im.at(col, row - 30), cog, 40));
  EXPECT_FALSE(near_colour(im.at(col, row + 30), cog, 40));
}

TEST(WalkFigures, EventMarkerLandsOnTheColumnOfItsTick) {
  const std::string log = temp_path("event.mcap");
  testing::write_synthetic_log(log);  // right landing (black dashed marker) at t = 2 s
  Figure fig = contact_figure(one_run(log));
  const Image im = fig.render();
  Axes& az = fig.axes(0, 0);
  const Ticks& xt = az.x_ticks();
  const double t2 = xt.values[tick_index(xt, 2.0)];
  const int col = static_cast<int>(std::lround(az.to_pixel(t2, 0.0).x));
  const PixelRect b = az.box();
  auto dark_rows = [&](int c) {
    int n = 0;
    for (int r = b.y + 2; r < b.y + b.height - 2; ++r) {
      const Color k = im.at(c, r);
      if (k.r < 70 && k.g < 70 && k.b < 70) ++n;
    }
    return n;
  };
  EXPECT_GT(dark_rows(col), b.height / 4) << "no event line at the column of tick 2";
  EXPECT_LT(dark_rows(col + 12), 10) << "dark pixels where no event is";
}

TEST(WalkFigures, ThresholdsFromParamsAreDrawnAtTheirValue) {
  const std::string log = temp_path("thresholds.mcap");
  testing::SyntheticLog o;
  o.reactive_params = true;  // controller.reactive.vertical_detect_n = 50
  testing::write_synthetic_log(log, o);
  Figure fig = contact_figure(one_run(log));
  const Image im = fig.render();
  Axes& az = fig.axes(0, 0);
  const PixelRect b = az.box();
  const int row = static_cast<int>(std::lround(az.to_pixel(0.0, 50.0).y));
  int red = 0;
  for (int c = b.x + 2; c < b.x + b.width - 2; ++c) {
    for (int dr = -1; dr <= 1; ++dr) {
      const Color k = im.at(c, row + dr);
      if (k.r > 150 && k.g < 90 && k.b < 90) {
        ++red;
        break;
      }
    }
  }
  EXPECT_GT(red, b.width / 4) << "threshold line not on the row of 50 N";
}

TEST(WalkFigures, CompareOverlaysEveryFigure) {
  const std::string a = temp_path("cmp_a.mcap"), b = temp_path("cmp_b.mcap");
  testing::write_synthetic_log(a);
  testing::SyntheticLog o;
  o.cog_y_m = 0.1;
  o.speed_m_s = 0.12;
  testing::write_synthetic_log(b, o);
  const auto reps = plot_walk_logs({a, b}, temp_path("cmp_out"), nullptr);
  for (const FigureReport& r : reps) EXPECT_TRUE(r.written) << r.file << ": " << r.missing;
  // The overlay differs from the first run alone.
  const std::vector<char> single = [&] {
    plot_walk_logs({a}, temp_path("cmp_single"), nullptr);
    return bytes_of(temp_path("cmp_single") + "/cog_zmp.png");
  }();
  EXPECT_NE(single, bytes_of(temp_path("cmp_out") + "/cog_zmp.png"));
  // A run lacking a channel is named in the skip.
  const std::string c = temp_path("cmp_c.mcap");
  testing::SyntheticLog oc;
  oc.omit = {"/sensors"};
  testing::write_synthetic_log(c, oc);
  std::ostringstream out;
  plot_walk_logs({a, c}, temp_path("cmp_out2"), &out);
  EXPECT_NE(out.str().find("skipped contact.png: the log " + fs::path(c).stem().string() + " has no channel /sensors"), std::string::npos)
      << out.str();
}

TEST(WalkFigures, OptionsAreValidated) {
  WalkFigureOptions o;
  o.width_px = 800;
  EXPECT_THROW(o.validate(), InputError);
  o = {};
  o.font_scale = 0.1;
  EXPECT_THROW(o.validate(), InputError);
}

}  // namespace
}  // namespace biped::plot
