// Terrain tiles: the one description shared by scenarios (app), the simulator's geometry (sim)
// and the plots. The controller never sees it: it is blind to the terrain.
#pragma once

#include <array>
#include <vector>

namespace biped {

/// A square tile on the floor (z = 0), world frame, x forward, z up. The tile is a solid block
/// from the floor to its top surface; the top is the two triangles through its four corners,
/// split along the (-x,-y)-(+x,+y) diagonal.
struct TerrainTile {
  std::array<double, 2> center_xy_m{};  ///< centre of the tile in the world xy plane, m
  double size_m = 0.3;                  ///< side length, m, > 0
  /// Heights of the top corners at (-x,-y), (+x,-y), (+x,+y), (-x,+y), m, >= 0.
  std::array<double, 4> corner_heights_m{};

  /// All four corners at the same height (a box).
  bool is_flat() const;
  bool operator==(const TerrainTile& o) const {
    return center_xy_m == o.center_xy_m && size_m == o.size_m && corner_heights_m == o.corner_heights_m;
  }
};

/// Height of the terrain's top surface at (x, y), m: the highest tile covering the point (edges
/// included), 0 outside every tile.
double terrain_height_at(const std::vector<TerrainTile>& tiles, double x_m, double y_m);

}  // namespace biped
