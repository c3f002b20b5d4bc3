// Terrain generators of the sweep suites: seeded random tile fields along the walk and the
// collision phase map's block. Pure functions of their parameters: no file, no clock, no global.
//
// The random fields draw their numbers with the Mersenne Twister exactly as Python's
// `random.Random(seed)` does (init_by_array seeding, 53-bit `random()`, `uniform(a, b)`), and
// round heights to 0.1 mm as `round(x, 4)` does, so a field of a given seed is the same field
// that the earlier results script wrote (tests/app/data/random_fields are its seeds 1-20).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "robot/terrain.h"

namespace biped::sweep {

/// MT19937 seeded as CPython's random.Random(seed) for a non-negative integer seed.
class PyRandom {
 public:
  explicit PyRandom(std::uint64_t seed);
  /// Next 32-bit output of the generator.
  std::uint32_t next_u32();
  /// Python's random(): a double in [0, 1) from two outputs (53 bits).
  double random();
  /// Python's uniform(a, b): a + (b - a) * random().
  double uniform(double a, double b) { return a + (b - a) * random(); }

 private:
  std::array<std::uint32_t, 624> mt_{};
  int index_ = 624;
};

/// `value` rounded to `digits` decimals as Python's round(value, digits) (correctly rounded,
/// ties to even), returned as the nearest double.
double round_decimals(double value, int digits);

/// How the tiles of a random field get their corner heights.
enum class FieldLayout {
  kIndependent,  ///< every tile draws its own four corners: slopes, folds and steps between tiles
  kHeightMap,    ///< heights at the vertices of the tile grid, shared by neighbouring tiles
  kFlatSteps,    ///< every tile flat at its own height: steps between tiles
};

/// "independent" | "height_map" | "flat_steps".
const char* field_layout_name(FieldLayout layout);

/// A random tile field: two columns of square tiles (one per foot, the walking line between
/// them) in rows from first_row_x_m to past the last footprint.
struct FieldParams {
  FieldLayout layout = FieldLayout::kIndependent;
  double min_height_m = 0.0;   ///< corner heights are drawn uniformly in [min, max], m, >= 0
  double max_height_m = 0.03;
  double tile_size_m = 0.3;    ///< side of each tile, m
  double first_row_x_m = 0.4;  ///< rear edge of the first row (where the right foot's second swing meets it)
  int rows = 11;               ///< rows of tiles along x
};

/// The tiles of the field of `seed`, in row order, right column (y < 0) first in each row.
std::vector<TerrainTile> random_field(const FieldParams& params, std::uint64_t seed);

/// Shapes of one tile (`tile` generator): a ramp rising in one direction, or a tile folded along
/// its (-x,-y)-(+x,+y) diagonal (a valley: that diagonal low, the other two corners high; a ridge:
/// the reverse), which no planar sole angle fits.
enum class TileShape { kRisingForward, kFallingForward, kRisingLeft, kRisingRight, kValley, kRidge };

/// "rising_forward", "falling_forward", "rising_left", "rising_right", "valley", "ridge".
const char* tile_shape_name(TileShape shape);

/// Corner heights of a tile of that shape whose high corners are `rise_m` up, in the order of
/// TerrainTile::corner_heights_m.
std::array<double, 4> tile_shape_corners(TileShape shape, double rise_m);

/// A sustained slope under the whole walk (`slope` generator): rows of two tiles from
/// first_row_x_m whose vertices are shared. kSideways: the ground falls rise_m per tile to the
/// right (-y), faded in from the floor over the first two rows; kHill: it rises rise_m per row for
/// half the rows, then falls back to the floor.
enum class SlopeKind { kSideways, kHill };
std::vector<TerrainTile> sustained_slope(SlopeKind kind, double rise_m, int rows = 12, double tile_size_m = 0.3,
                                         double first_row_x_m = 0.4);

/// Rows of `tile_size_m` from `first_row_x_m` needed to cover every footprint of a walk whose
/// footprints reach `last_footprint_x_m` (sole centres), with the sole's toe on the field.
int rows_to_cover(double first_row_x_m, double tile_size_m, double last_footprint_x_m);

}  // namespace biped::sweep
