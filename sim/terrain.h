// Static terrain geometry for the simulator: the floor plane plus square tiles.
#pragma once

#include <ode/ode.h>

#include <array>
#include <vector>

#include "robot/terrain.h"

namespace biped::sim {

/// The shared tile description (robot/terrain.h).
using TerrainTile = biped::TerrainTile;
using biped::terrain_height_at;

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
