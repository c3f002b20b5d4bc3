// The random field generator: CPython's Mersenne Twister draw for draw, Python's round(), and
// the 20 fields of tests/app/data/random_fields (written by the earlier results script) out of
// it for their seeds.
#include "sweep/terrain_gen.h"

#include <gtest/gtest.h>

#include <string>

#include "app/scenario.h"

namespace biped::sweep {
namespace {

TEST(PyRandom, DrawsWhatCPythonDraws) {
  // python3 -c "import random; r = random.Random(1); print([r.random() for _ in range(3)])"
  PyRandom r1(1);
  EXPECT_EQ(r1.random(), 0.13436424411240122);
  EXPECT_EQ(r1.random(), 0.8474337369372327);
  EXPECT_EQ(r1.random(), 0.763774618976614);
  EXPECT_EQ(PyRandom(0).random(), 0.8444218515250481);
  // A seed above 2^32 is two key words.
  EXPECT_EQ(PyRandom(4294967303ull).random(), 0.22550888929893187);
  EXPECT_EQ(PyRandom(1).uniform(0.0, 0.03), 0.004030927323372037);
}

TEST(RoundDecimals, RoundsAsPythonRound) {
  EXPECT_EQ(round_decimals(0.004030927323372037, 4), 0.004);
  EXPECT_EQ(round_decimals(0.03125, 4), 0.0312);  // a tie: to even, as round(0.03125, 4)
  EXPECT_EQ(round_decimals(2.675, 2), 2.67);      // 2.675 is below the tie in binary
  EXPECT_EQ(round_decimals(0.00015, 4), 0.0001);
}

TEST(RandomField, TheTwentyFieldsOfTheEarlierScriptComeOutForTheirSeeds) {
  FieldParams p;  // the defaults are the script's: 0-3 cm, 0.3 m tiles from x = 0.4 m, 11 rows
  for (int seed = 1; seed <= 20; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const app::Scenario file = app::load_scenario(std::string(BIPED_SOURCE_DIR) + "/tests/app/data/random_fields/random_" +
                                                  std::to_string(seed) + ".yaml");
    EXPECT_EQ(random_field(p, static_cast<std::uint64_t>(seed)), file.terrain.tiles);
  }
}

TEST(RandomField, HeightMapTilesShareTheirCornersAndStepsAreFlat) {
  FieldParams p;
  p.layout = FieldLayout::kHeightMap;
  const auto t = random_field(p, 5);
  ASSERT_EQ(t.size(), 22u);
  // Tile (row 0, right) and (row 0, left) share the edge x in [0.4, 0.7] at y = 0; the next row
  // shares the edge at x = 0.7.
  EXPECT_EQ(t[0].corner_heights_m[2], t[1].corner_heights_m[1]);
  EXPECT_EQ(t[0].corner_heights_m[3], t[1].corner_heights_m[0]);
  EXPECT_EQ(t[0].corner_heights_m[1], t[2].corner_heights_m[0]);
  p.layout = FieldLayout::kFlatSteps;
  p.max_height_m = 0.01;
  for (const TerrainTile& tile : random_field(p, 5)) {
    EXPECT_TRUE(tile.is_flat());
    EXPECT_LE(tile.corner_heights_m[0], 0.01);
  }
}

TEST(TileShapes, RampsAndFolds) {
  using A = std::array<double, 4>;
  EXPECT_EQ(tile_shape_corners(TileShape::kRisingForward, 0.02), (A{0, 0.02, 0.02, 0}));
  EXPECT_EQ(tile_shape_corners(TileShape::kRisingLeft, 0.01), (A{0, 0, 0.01, 0.01}));
  EXPECT_EQ(tile_shape_corners(TileShape::kValley, 0.03), (A{0, 0.03, 0, 0.03}));  // the (-x,-y)-(+x,+y) diagonal low
  EXPECT_EQ(tile_shape_corners(TileShape::kRidge, 0.03), (A{0.03, 0, 0.03, 0}));
}

TEST(SustainedSlope, SidewaysFadesInAndHillGoesUpAndDown) {
  using A = std::array<double, 4>;
  const auto side = sustained_slope(SlopeKind::kSideways, 0.01);
  ASSERT_EQ(side.size(), 24u);
  EXPECT_EQ(side[0].corner_heights_m, (A{0, 0, 0.005, 0}));           // row 0, right: faded in
  EXPECT_EQ(side[5].corner_heights_m, (A{0.01, 0.01, 0.02, 0.02}));   // row 2, left: full slope
  EXPECT_EQ(side[4].corner_heights_m[3], side[5].corner_heights_m[0]);  // shared vertices
  const auto hill = sustained_slope(SlopeKind::kHill, 0.01);
  EXPECT_EQ(hill[0].corner_heights_m, (A{0, 0.01, 0.01, 0}));
  EXPECT_EQ(hill[11].corner_heights_m, (A{0.05, 0.06, 0.06, 0.05}));  // row 5: the top
  EXPECT_EQ(hill[23].corner_heights_m, (A{0.01, 0, 0, 0.01}));        // row 11: back to the floor
}

TEST(RandomField, RowsCoverTheLastFootprint) {
  EXPECT_EQ(rows_to_cover(0.4, 0.3, 3.5), 11);  // 12 steps of 0.25, 0.25, 0.3...: the script's 11 rows
  EXPECT_EQ(rows_to_cover(0.4, 0.3, 0.5), 1);
  EXPECT_EQ(rows_to_cover(0.4, 0.2, 1.0), 4);
}

}  // namespace
}  // namespace biped::sweep
