#include "controller/support_polygon.h"

#include <gtest/gtest.h>

#include <cmath>

namespace biped::controller {
namespace {

// Brute-force nearest boundary point by dense sampling of every edge.
Eigen::Vector2d brute_nearest(const ConvexPolygon& poly, const Eigen::Vector2d& p) {
  Eigen::Vector2d best = poly.vertex(0);
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Eigen::Vector2d a = poly.vertex(i);
    const Eigen::Vector2d b = poly.vertex((i + 1) % poly.size());
    for (int k = 0; k <= 20000; ++k) {
      const Eigen::Vector2d q = a + (b - a) * (k / 20000.0);
      if ((q - p).norm() < (best - p).norm()) best = q;
    }
  }
  return best;
}

TEST(SupportPolygon, RectangleIsCounterClockwiseWithFourCorners) {
  const ConvexPolygon r = ConvexPolygon::rectangle({1.0, 2.0}, 0.115, 0.065);
  ASSERT_EQ(r.size(), 4u);
  double area2 = 0.0;
  for (std::size_t i = 0; i < 4; ++i) {
    const Eigen::Vector2d& a = r.vertex(i);
    const Eigen::Vector2d& b = r.vertex((i + 1) % 4);
    area2 += a.x() * b.y() - a.y() * b.x();
  }
  EXPECT_NEAR(area2 / 2.0, 0.23 * 0.13, 1e-12);  // positive: counter-clockwise
  EXPECT_TRUE(r.contains({1.1, 2.06}));
  EXPECT_FALSE(r.contains({1.12, 2.0}));
  EXPECT_FALSE(r.contains({1.0, 1.93}));
}

TEST(SupportPolygon, RotatedRectangleContainsItsRotatedCorners) {
  const double yaw = 0.4;
  const ConvexPolygon r = ConvexPolygon::rectangle({0.0, 0.0}, 0.1, 0.05, yaw);
  const Eigen::Vector2d along(std::cos(yaw), std::sin(yaw));
  EXPECT_TRUE(r.contains(0.099 * along));
  EXPECT_FALSE(r.contains(0.101 * along));
  EXPECT_FALSE(r.contains({0.099, 0.0}) && r.contains({0.0, 0.099}));
}

TEST(SupportPolygon, HullOfTwoSolesIsTheDoubleSupportPolygon) {
  const ConvexPolygon right = ConvexPolygon::rectangle({0.0, -0.095}, 0.115, 0.065);
  const ConvexPolygon left = ConvexPolygon::rectangle({0.3, 0.095}, 0.115, 0.065);
  const ConvexPolygon ds = ConvexPolygon::hull_of(right, left);
  EXPECT_EQ(ds.size(), 6u);  // two corners of each sole are hidden inside the hull
  // Every sole corner is inside; the midpoint between the soles too; far points are not.
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_TRUE(ds.contains(right.vertex(i), 1e-12));
    EXPECT_TRUE(ds.contains(left.vertex(i), 1e-12));
  }
  EXPECT_TRUE(ds.contains({0.15, 0.0}));
  EXPECT_FALSE(ds.contains({0.3, -0.1}));  // in front of the right sole, beside the left one
}

TEST(SupportPolygon, ClampIsIdentityInsideAndNearestPointOutside) {
  const ConvexPolygon ds = ConvexPolygon::hull_of(
      ConvexPolygon::rectangle({0.0, -0.095}, 0.115, 0.065),
      ConvexPolygon::rectangle({0.3, 0.095}, 0.115, 0.065));
  const Eigen::Vector2d inside(0.12, 0.01);
  EXPECT_EQ(ds.clamp(inside), inside);
  for (int k = 0; k < 24; ++k) {
    const double a = 2.0 * M_PI * k / 24.0;
    const Eigen::Vector2d p(0.15 + 0.5 * std::cos(a), 0.4 * std::sin(a));
    ASSERT_FALSE(ds.contains(p));
    const Eigen::Vector2d c = ds.clamp(p);
    EXPECT_TRUE(ds.contains(c, 1e-12)) << k;
    EXPECT_NEAR((c - p).norm(), (brute_nearest(ds, p) - p).norm(), 1e-5) << k;
    EXPECT_NEAR(ds.distance(p), (c - p).norm(), 1e-15);
  }
}

TEST(SupportPolygon, DegenerateInputs) {
  const ConvexPolygon empty;
  EXPECT_TRUE(empty.contains({5.0, 5.0}));
  EXPECT_EQ(empty.clamp({5.0, 5.0}), Eigen::Vector2d(5.0, 5.0));

  const std::array<Eigen::Vector2d, 3> line = {Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 0),
                                               Eigen::Vector2d(0.5, 0)};
  const ConvexPolygon seg = ConvexPolygon::hull(line.data(), line.size());
  ASSERT_EQ(seg.size(), 2u);
  EXPECT_NEAR((seg.clamp({0.3, 1.0}) - Eigen::Vector2d(0.3, 0.0)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((seg.clamp({2.0, 1.0}) - Eigen::Vector2d(1.0, 0.0)).norm(), 0.0, 1e-15);

  const std::array<Eigen::Vector2d, 2> same = {Eigen::Vector2d(1, 1), Eigen::Vector2d(1, 1)};
  const ConvexPolygon point = ConvexPolygon::hull(same.data(), same.size());
  ASSERT_EQ(point.size(), 1u);
  EXPECT_EQ(point.clamp({3.0, -2.0}), Eigen::Vector2d(1.0, 1.0));
}

// The enclosed area: a sole rectangle's length x width, a right triangle's half product of its
// legs (from a hull of four points, one inside), and 0 for a point, a segment or no vertex.
TEST(SupportPolygon, AreaOfRectanglesTrianglesAndDegeneratePolygons) {
  EXPECT_NEAR(ConvexPolygon::rectangle({1.0, 2.0}, 0.115, 0.065, 0.3).area_m2(), 0.23 * 0.13, 1e-12);
  const Eigen::Vector2d tri[4] = {{0.0, 0.0}, {0.2, 0.0}, {0.0, 0.1}, {0.05, 0.02}};
  EXPECT_NEAR(ConvexPolygon::hull(tri, 4).area_m2(), 0.5 * 0.2 * 0.1, 1e-12);
  const Eigen::Vector2d seg[2] = {{0.0, 0.0}, {0.2, 0.1}};
  EXPECT_EQ(ConvexPolygon::hull(seg, 2).area_m2(), 0.0);
  EXPECT_EQ(ConvexPolygon::hull(seg, 1).area_m2(), 0.0);
  EXPECT_EQ(ConvexPolygon().area_m2(), 0.0);
}

}  // namespace
}  // namespace biped::controller
