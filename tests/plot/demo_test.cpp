// The demo figure: deterministic bytes, sensible size, written for a human to look at.
#include "plot/demo.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace biped::plot {
namespace {

std::vector<std::uint8_t> read_file(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

TEST(PlotDemo, TwoRendersWriteByteIdenticalFiles) {
  const std::string dir = ::testing::TempDir();
  const std::string a = dir + "/plot_demo_a.png", b = dir + "/plot_demo_b.png";
  demo_figure().save_png(a);
  demo_figure().save_png(b);
  const auto fa = read_file(a), fb = read_file(b);
  ASSERT_GT(fa.size(), 1000u);
  const std::vector<std::uint8_t> sig{0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  EXPECT_TRUE(std::equal(sig.begin(), sig.end(), fa.begin()));
  EXPECT_EQ(fa, fb);
  // A PNG tIME chunk would make renders differ over time: there must be none.
  const std::string s(fa.begin(), fa.end());
  EXPECT_EQ(s.find("tIME"), std::string::npos);
}

TEST(PlotDemo, DifferentDataGivesDifferentBytes) {
  EXPECT_NE(demo_figure(0.0).encode_png(), demo_figure(0.5).encode_png());
}

TEST(PlotDemo, DefaultSizeIsAtLeast1280x720) {
  const Image im = demo_figure().render();
  EXPECT_GE(im.width, 1280);
  EXPECT_GE(im.height, 720);
  EXPECT_EQ(im.rgb.size(), static_cast<std::size_t>(im.width) * im.height * 3);
}

TEST(PlotDemo, WritesDemoWhereAsked) {
  // BIPED_PLOT_DEMO_OUT=/tmp/plot_demo.png writes the demo for a human to look at.
  const char* out = std::getenv("BIPED_PLOT_DEMO_OUT");
  if (out == nullptr) GTEST_SKIP() << "set BIPED_PLOT_DEMO_OUT to write the demo figure";
  demo_figure().save_png(out);
  EXPECT_FALSE(read_file(out).empty());
}

}  // namespace
}  // namespace biped::plot
