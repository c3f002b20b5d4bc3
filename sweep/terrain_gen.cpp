#include "sweep/terrain_gen.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <algorithm>
#include <vector>

namespace biped::sweep {
namespace {

constexpr int kN = 624;
constexpr int kM = 397;

}  // namespace

PyRandom::PyRandom(std::uint64_t seed) {
  // init_genrand(19650218), then init_by_array(key) with key = the 32-bit words of the seed,
  // least significant first ([0] for seed 0): CPython's random_seed() for an int.
  std::vector<std::uint32_t> key;
  for (std::uint64_t n = seed; n != 0; n >>= 32) key.push_back(static_cast<std::uint32_t>(n & 0xffffffffu));
  if (key.empty()) key.push_back(0);
  mt_[0] = 19650218u;
  for (int i = 1; i < kN; ++i) {
    mt_[i] = 1812433253u * (mt_[i - 1] ^ (mt_[i - 1] >> 30)) + static_cast<std::uint32_t>(i);
  }
  int i = 1, j = 0;
  const int key_length = static_cast<int>(key.size());
  for (int k = kN > key_length ? kN : key_length; k > 0; --k) {
    mt_[i] = (mt_[i] ^ ((mt_[i - 1] ^ (mt_[i - 1] >> 30)) * 1664525u)) + key[static_cast<std::size_t>(j)] +
             static_cast<std::uint32_t>(j);
    ++i;
    ++j;
    if (i >= kN) {
      mt_[0] = mt_[kN - 1];
      i = 1;
    }
    if (j >= key_length) j = 0;
  }
  for (int k = kN - 1; k > 0; --k) {
    mt_[i] = (mt_[i] ^ ((mt_[i - 1] ^ (mt_[i - 1] >> 30)) * 1566083941u)) - static_cast<std::uint32_t>(i);
    ++i;
    if (i >= kN) {
      mt_[0] = mt_[kN - 1];
      i = 1;
    }
  }
  mt_[0] = 0x80000000u;
  index_ = kN;
}

std::uint32_t PyRandom::next_u32() {
  if (index_ >= kN) {
    for (int k = 0; k < kN; ++k) {
      const std::uint32_t y = (mt_[k] & 0x80000000u) | (mt_[(k + 1) % kN] & 0x7fffffffu);
      mt_[k] = mt_[(k + kM) % kN] ^ (y >> 1) ^ ((y & 1u) ? 0x9908b0dfu : 0u);
    }
    index_ = 0;
  }
  std::uint32_t y = mt_[index_++];
  y ^= y >> 11;
  y ^= (y << 7) & 0x9d2c5680u;
  y ^= (y << 15) & 0xefc60000u;
  y ^= y >> 18;
  return y;
}

double PyRandom::random() {
  const std::uint32_t a = next_u32() >> 5, b = next_u32() >> 6;
  return (a * 67108864.0 + b) * (1.0 / 9007199254740992.0);
}

double round_decimals(double value, int digits) {
  // glibc's printf rounds the exact binary value correctly (ties to even in the default
  // rounding mode), as Python's round() does through its correctly rounded dtoa.
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, value);
  return std::strtod(buf, nullptr);
}

const char* field_layout_name(FieldLayout layout) {
  switch (layout) {
    case FieldLayout::kIndependent: return "independent";
    case FieldLayout::kHeightMap: return "height_map";
    case FieldLayout::kFlatSteps: return "flat_steps";
  }
  return "?";
}

std::vector<TerrainTile> random_field(const FieldParams& p, std::uint64_t seed) {
  PyRandom rng(seed);
  auto draw = [&] { return round_decimals(rng.uniform(p.min_height_m, p.max_height_m), 4); };
  std::vector<std::array<double, 3>> vertex;  // height map: 3 vertices across, rows + 1 along x
  if (p.layout == FieldLayout::kHeightMap) {
    vertex.resize(static_cast<std::size_t>(p.rows) + 1);
    for (auto& row : vertex) {
      for (double& h : row) h = draw();
    }
  }
  std::vector<TerrainTile> tiles;
  for (int i = 0; i < p.rows; ++i) {
    for (int j = 0; j < 2; ++j) {
      TerrainTile t;
      t.size_m = p.tile_size_m;
      t.center_xy_m = {round_decimals(p.first_row_x_m + p.tile_size_m * (i + 0.5), 4),
                       round_decimals(p.tile_size_m * (j == 0 ? -0.5 : 0.5), 4)};
      switch (p.layout) {
        case FieldLayout::kIndependent:
          for (double& h : t.corner_heights_m) h = draw();
          break;
        case FieldLayout::kFlatSteps: {
          const double h = draw();
          t.corner_heights_m = {h, h, h, h};
          break;
        }
        case FieldLayout::kHeightMap: {
          const auto a = static_cast<std::size_t>(i), b = static_cast<std::size_t>(j);
          t.corner_heights_m = {vertex[a][b], vertex[a + 1][b], vertex[a + 1][b + 1], vertex[a][b + 1]};
          break;
        }
      }
      tiles.push_back(t);
    }
  }
  return tiles;
}

const char* tile_shape_name(TileShape shape) {
  switch (shape) {
    case TileShape::kRisingForward: return "rising_forward";
    case TileShape::kFallingForward: return "falling_forward";
    case TileShape::kRisingLeft: return "rising_left";
    case TileShape::kRisingRight: return "rising_right";
    case TileShape::kValley: return "valley";
    case TileShape::kRidge: return "ridge";
  }
  return "?";
}

std::array<double, 4> tile_shape_corners(TileShape shape, double rise_m) {
  // Unit patterns at (-x,-y), (+x,-y), (+x,+y), (-x,+y).
  std::array<double, 4> u{};
  switch (shape) {
    case TileShape::kRisingForward: u = {0, 1, 1, 0}; break;
    case TileShape::kFallingForward: u = {1, 0, 0, 1}; break;
    case TileShape::kRisingLeft: u = {0, 0, 1, 1}; break;
    case TileShape::kRisingRight: u = {1, 1, 0, 0}; break;
    case TileShape::kValley: u = {0, 1, 0, 1}; break;
    case TileShape::kRidge: u = {1, 0, 1, 0}; break;
  }
  for (double& h : u) h *= rise_m;
  return u;
}

std::vector<TerrainTile> sustained_slope(SlopeKind kind, double rise_m, int rows, double tile_size_m, double first_row_x_m) {
  // Vertex (i along x, j = 0, 1, 2 from -y to +y).
  auto v = [&](int i, int j) {
    const double h = kind == SlopeKind::kSideways ? rise_m * j * std::min(i / 2.0, 1.0) : rise_m * std::min(i, rows - i);
    return round_decimals(h, 4);
  };
  std::vector<TerrainTile> tiles;
  for (int i = 0; i < rows; ++i) {
    for (int j = 0; j < 2; ++j) {
      TerrainTile t;
      t.size_m = tile_size_m;
      t.center_xy_m = {round_decimals(first_row_x_m + tile_size_m * (i + 0.5), 4),
                       round_decimals(tile_size_m * (j == 0 ? -0.5 : 0.5), 4)};
      t.corner_heights_m = {v(i, j), v(i + 1, j), v(i + 1, j + 1), v(i, j + 1)};
      tiles.push_back(t);
    }
  }
  return tiles;
}

int rows_to_cover(double first_row_x_m, double tile_size_m, double last_footprint_x_m) {
  // The toe of the last footprint and a few centimetres beyond it (0.2 m past the sole centre).
  const double span = last_footprint_x_m + 0.2 - first_row_x_m;
  return std::max(1, static_cast<int>(std::ceil(span / tile_size_m - 1e-9)));
}

}  // namespace biped::sweep
