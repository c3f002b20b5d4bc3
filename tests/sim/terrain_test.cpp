// Terrain tiles: height function and the ODE geometry that a body actually rests on.
#include "sim/terrain.h"

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>

namespace biped::sim {
namespace {

TEST(TerrainHeight, FlatSteppedAndBothTrianglesOfASlopedTile) {
  std::vector<TerrainTile> tiles;
  EXPECT_EQ(terrain_height_at(tiles, 0.3, 0.1), 0.0);
  tiles.push_back({{0.0, 0.0}, 1.0, {0.0, 0.1, 0.3, 0.0}});
  // Corners.
  EXPECT_NEAR(terrain_height_at(tiles, -0.5, -0.5), 0.0, 1e-12);
  EXPECT_NEAR(terrain_height_at(tiles, 0.5, -0.5), 0.1, 1e-12);
  EXPECT_NEAR(terrain_height_at(tiles, 0.5, 0.5), 0.3, 1e-12);
  EXPECT_NEAR(terrain_height_at(tiles, -0.5, 0.5), 0.0, 1e-12);
  // Below the diagonal (+x,-y side): plane through c0, c1, c2.
  EXPECT_NEAR(terrain_height_at(tiles, 0.25, -0.25), 0.75 * 0.1 + 0.25 * 0.2, 1e-12);
  // Above it: plane through c0, c2, c3.
  EXPECT_NEAR(terrain_height_at(tiles, -0.25, 0.25), 0.25 * 0.3, 1e-12);
  EXPECT_EQ(terrain_height_at(tiles, 0.6, 0.0), 0.0);
}

// Drops a box on the terrain in a world of its own and returns its resting pose.
struct Rest {
  Eigen::Vector3d up;     // the box's z axis in world
  Eigen::Vector3d centre;
};

Rest drop_box(const std::vector<TerrainTile>& tiles, double x, double y) {
  dInitODE2(0);
  dAllocateODEDataForThread(dAllocateMaskAll);
  dWorldID w = dWorldCreate();
  dWorldSetGravity(w, 0, 0, -9.81);
  dSpaceID space = dSimpleSpaceCreate(nullptr);
  dJointGroupID group = dJointGroupCreate(0);
  Rest r;
  {
    Terrain terrain(space, tiles);
    dBodyID b = dBodyCreate(w);
    dMass m;
    dMassSetBoxTotal(&m, 1.6, 0.2, 0.12, 0.03);
    dBodySetMass(b, &m);
    dGeomID g = dCreateBox(nullptr, 0.2, 0.12, 0.03);
    dGeomSetBody(g, b);
    dBodySetPosition(b, x, y, 0.2);
    struct Ctx { dWorldID w; dJointGroupID g; dGeomID box; } ctx{w, group, g};
    for (int k = 0; k < 3000; ++k) {
      dSpaceCollide2(g, reinterpret_cast<dGeomID>(space), &ctx, [](void* d, dGeomID o1, dGeomID o2) {
        auto* c = static_cast<Ctx*>(d);
        dContactGeom cg[8];
        const int n = dCollide(o1, o2, 8, cg, sizeof(dContactGeom));
        for (int i = 0; i < n; ++i) {
          dContact ct{};
          ct.surface.mode = dContactApprox1;
          ct.surface.mu = 2.0;
          ct.geom = cg[i];
          dJointAttach(dJointCreateContact(c->w, c->g, &ct), dGeomGetBody(o1), dGeomGetBody(o2));
        }
      });
      dWorldStep(w, 0.001);
      dJointGroupEmpty(group);
    }
    const dReal* R = dBodyGetRotation(b);
    r.up = Eigen::Vector3d(R[2], R[6], R[10]);
    const dReal* p = dBodyGetPosition(b);
    r.centre = Eigen::Vector3d(p[0], p[1], p[2]);
    dGeomDestroy(g);
  }
  dJointGroupDestroy(group);
  dSpaceDestroy(space);
  dWorldDestroy(w);
  return r;
}

TEST(TerrainGeometry, ABoxOnATwoCentimetreTileRestsTwoCentimetresHigher) {
  const Rest floor = drop_box({}, 0.0, 0.0);
  const Rest tile = drop_box({{{0.0, 0.0}, 0.3, {0.02, 0.02, 0.02, 0.02}}}, 0.0, 0.0);
  EXPECT_NEAR(tile.centre.z() - floor.centre.z(), 0.02, 5e-4);
  EXPECT_NEAR(tile.up.z(), 1.0, 1e-6);
}

TEST(TerrainGeometry, ABoxOnASlopedTileTiltsAsGiven) {
  // A 1 m tile rising 0.1 m toward +x (both triangles coplanar): slope atan(0.1).
  const std::vector<TerrainTile> ramp = {{{0.0, 0.0}, 1.0, {0.0, 0.1, 0.1, 0.0}}};
  const Rest r = drop_box(ramp, 0.0, 0.0);
  const Eigen::Vector3d n = Eigen::Vector3d(-0.1, 0.0, 1.0).normalized();
  EXPECT_NEAR(std::acos(std::clamp(r.up.dot(n), -1.0, 1.0)) * 180 / M_PI, 0.0, 0.2);
  EXPECT_NEAR(r.centre.z(), terrain_height_at(ramp, r.centre.x(), r.centre.y()) + 0.015 / n.z(), 2e-3);
}

TEST(TerrainGeometry, EachTriangleOfAWarpedTileHasItsOwnSlope) {
  // Only corner (+x,+y) is raised: the triangle (c0,c1,c2) slopes along y at x = +0.3, the
  // triangle (c0,c2,c3) along x at y = +0.3, each by the interpolated corner height.
  const std::vector<TerrainTile> warp = {{{0.0, 0.0}, 2.0, {0.0, 0.0, 0.2, 0.0}}};
  const Rest a = drop_box(warp, 0.5, -0.3);  // below the diagonal: z = 0.1 (v) -> normal (0, -0.1, 1)
  const Eigen::Vector3d na = Eigen::Vector3d(0.0, -0.1, 1.0).normalized();
  EXPECT_NEAR(std::acos(std::clamp(a.up.dot(na), -1.0, 1.0)) * 180 / M_PI, 0.0, 0.3);
  const Rest b = drop_box(warp, -0.3, 0.5);  // above it: z = 0.1 (u) -> normal (-0.1, 0, 1)
  const Eigen::Vector3d nb = Eigen::Vector3d(-0.1, 0.0, 1.0).normalized();
  EXPECT_NEAR(std::acos(std::clamp(b.up.dot(nb), -1.0, 1.0)) * 180 / M_PI, 0.0, 0.3);
}

}  // namespace
}  // namespace biped::sim
