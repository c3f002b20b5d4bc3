// Static terrain geometry for the simulator: the floor plane plus square tiles.
#pragma once

#include <ode/ode.h>

#include <array>
#include <vector>

namespace biped::sim {

/// A square tile on the floor (z = 0), world frame, x forward, z up. The tile is a solid block
/// from the floor to its top surface; the top is the two triangles through its four corners,
/// split along the (-x,-y)-(+x,+y) diagonal.
struct TerrainTile {
  std::array<double, 2> center_xy_m{};
  double size_m = 0.3;  ///< side length
  /// Heights of the top corners at (-x,-y), (+x,-y), (+x,+y), (-x,+y).
  std::array<double, 4> corner_heights_m{};

  bool is_flat() const;
};

/// Height of the terrain's top surface at (x, y): the highest tile covering the point, or 0.
double terrain_height_at(const std::vector<TerrainTile>& tiles, double x_m, double y_m);

/// Owns the ODE geometry of the terrain (plane and tiles) in `space`. Flat tiles are boxes;
/// sloped ones are closed triangle meshes. Geoms are created in tile order, so the collision
/// order, and with it the simulation, is reproducible.
class Terrain {
 public:
  Terrain(dSpaceID space, const std::vector<TerrainTile>& tiles);
  ~Terrain();
  Terrain(const Terrain&) = delete;
  Terrain& operator=(const Terrain&) = delete;

  const std::vector<TerrainTile>& tiles() const { return tiles_; }

 private:
  struct Mesh {
    std::array<dReal, 8 * 3> vertices{};
    std::array<dTriIndex, 12 * 3> indices{};
    dTriMeshDataID data = nullptr;
  };
  std::vector<TerrainTile> tiles_;
  std::vector<dGeomID> geoms_;
  std::vector<Mesh*> meshes_;
};

}  // namespace biped::sim
