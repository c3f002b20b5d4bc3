// Tests of controller/foot_geometry: the constants the controller takes from the model (ankle
// sensor and ankle joint in the sole frame, sole size, IMU, masses), checked against the
// numbers of data/hrp2/hrp2.urdf worked out by hand, and the sole polygon.
#include "controller/foot_geometry.h"

#include <gtest/gtest.h>

#include "tests/controller/component_inputs.h"

namespace biped::controller {
namespace {

using test::hrp2;

TEST(FootGeometry, SensorAndAnkleInTheSoleFrameFromTheUrdf) {
  const FootGeometry g = FootGeometry::of(hrp2());
  // In the ankle roll link: R_SOLE at (0.0153, -0.01, -0.105), R_ANKLE_FT at (0, 0, -0.035);
  // the left foot mirrors y. Every frame is parallel to the link.
  for (int f = 0; f < 2; ++f) {
    const double side = f == kRight ? 1.0 : -1.0;
    const Eigen::Isometry3d& X = g.X_sole_ft[static_cast<std::size_t>(f)];
    EXPECT_TRUE(X.linear().isIdentity(1e-15)) << f;
    EXPECT_TRUE(X.translation().isApprox(Eigen::Vector3d(-0.0153, side * 0.01, 0.07), 1e-12)) << f;
    EXPECT_TRUE(g.ankle_in_sole_m[static_cast<std::size_t>(f)].isApprox(
        Eigen::Vector3d(-0.0153, side * 0.01, 0.105), 1e-12))
        << f;
  }
  EXPECT_TRUE(g.X_BI.translation().isApprox(Eigen::Vector3d(0.0, 0.0, 0.1), 1e-12));
  EXPECT_TRUE(g.X_BI.linear().isIdentity(1e-15));
  // The sole link below the ankle sensor is the ankle roll link, 1.639 kg; the whole robot 56.858 kg.
  EXPECT_NEAR(g.foot_mass_kg, 1.639, 1e-12);
  EXPECT_NEAR(g.total_mass_kg, 56.858, 1e-3);
  EXPECT_DOUBLE_EQ(g.total_mass_kg, hrp2().total_mass_kg());
}

TEST(FootGeometry, SoleSizeComesFromTheSoleLinksBox) {
  // The box 0.2172 m x 0.138 m; the struct's defaults happen to be the same numbers, so a model
  // with another box shows that the size is read, not defaulted.
  const FootGeometry g = FootGeometry::of(hrp2());
  EXPECT_NEAR(g.sole_half_length_m, 0.1086, 1e-12);
  EXPECT_NEAR(g.sole_half_width_m, 0.069, 1e-12);

  RobotModel m = hrp2();
  for (const char* sole : {FrameNames::kRightSole, FrameNames::kLeftSole}) {
    for (Geometry& c : m.links[static_cast<std::size_t>(m.frame(sole).link)].collisions) {
      if (c.type == Geometry::Type::kBox) c.box_size_m = Eigen::Vector3d(0.25, 0.15, 0.03);
    }
  }
  const FootGeometry h = FootGeometry::of(m);
  EXPECT_NEAR(h.sole_half_length_m, 0.125, 1e-12);
  EXPECT_NEAR(h.sole_half_width_m, 0.075, 1e-12);
}

TEST(FootGeometry, SolePolygonIsTheSoleRectangleShrunkByTheMargin) {
  const FootGeometry g = FootGeometry::of(hrp2());
  const Eigen::Vector3d sole(0.3, -0.1, 0.02);
  const ConvexPolygon p = g.sole_polygon(sole, 0.01);
  const double hl = 0.1086 - 0.01, hw = 0.069 - 0.01;
  EXPECT_NEAR(p.area_m2(), 4.0 * hl * hw, 1e-12);
  EXPECT_TRUE(p.contains(Eigen::Vector2d(0.3 + hl - 1e-9, -0.1 + hw - 1e-9)));
  EXPECT_TRUE(p.contains(Eigen::Vector2d(0.3 - hl + 1e-9, -0.1 - hw + 1e-9)));
  EXPECT_FALSE(p.contains(Eigen::Vector2d(0.3 + hl + 1e-6, -0.1), 0.0));
  EXPECT_FALSE(p.contains(Eigen::Vector2d(0.3, -0.1 - hw - 1e-6), 0.0));
  // A point ahead of the toe comes back onto the shrunk front edge.
  const Eigen::Vector2d c = p.clamp(Eigen::Vector2d(0.6, -0.1));
  EXPECT_NEAR(c.x(), 0.3 + hl, 1e-12);
  EXPECT_NEAR(c.y(), -0.1, 1e-12);
}

}  // namespace
}  // namespace biped::controller
