#include "robot/terrain.h"

#include <algorithm>

namespace biped {

bool TerrainTile::is_flat() const {
  return corner_heights_m[0] == corner_heights_m[1] && corner_heights_m[1] == corner_heights_m[2] &&
         corner_heights_m[2] == corner_heights_m[3];
}

double terrain_height_at(const std::vector<TerrainTile>& tiles, double x_m, double y_m) {
  double top = 0.0;
  for (const TerrainTile& t : tiles) {
    const double half = 0.5 * t.size_m;
    const double dx = x_m - t.center_xy_m[0];
    const double dy = y_m - t.center_xy_m[1];
    if (dx < -half || dx > half || dy < -half || dy > half) continue;
    // Local coordinates in [0, 1]: u along +x, v along +y, from the (-x,-y) corner.
    const double u = (dx + half) / t.size_m;
    const double v = (dy + half) / t.size_m;
    const std::array<double, 4>& h = t.corner_heights_m;  // (-,-), (+,-), (+,+), (-,+)
    const double z = u >= v ? h[0] + u * (h[1] - h[0]) + v * (h[2] - h[1])   // triangle (-,-) (+,-) (+,+)
                            : h[0] + v * (h[3] - h[0]) + u * (h[2] - h[3]);  // triangle (-,-) (+,+) (-,+)
    top = std::max(top, z);
  }
  return top;
}

}  // namespace biped
