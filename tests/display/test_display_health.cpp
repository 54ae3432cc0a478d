// The display's own health and the terrain-gap summary: pure logic.
#include <gtest/gtest.h>

#include "svs/display/display_health.h"
#include "svs/display/terrain_coverage.h"

using namespace svs::display;

TEST(DisplayHealth, CautionAfterNMissedDeadlinesInARowOnly) {
  DisplayHealth h({3, 5});
  EXPECT_FALSE(h.record(false));
  EXPECT_FALSE(h.record(false));
  EXPECT_FALSE(h.record(true));  // the run is broken: count starts again
  EXPECT_FALSE(h.record(false));
  EXPECT_FALSE(h.record(false));
  EXPECT_TRUE(h.record(false));  // third in a row
  EXPECT_EQ(h.cautions_raised(), 1u);
}

TEST(DisplayHealth, ClearsOnlyAfterARunOfMetDeadlines) {
  DisplayHealth h({2, 4});
  h.record(false);
  ASSERT_TRUE(h.record(false));
  for (int i = 0; i < 3; ++i) EXPECT_TRUE(h.record(true)) << i;
  EXPECT_TRUE(h.record(false));  // a miss restarts the clearing run
  for (int i = 0; i < 3; ++i) EXPECT_TRUE(h.record(true)) << i;
  EXPECT_FALSE(h.record(true));  // fourth met in a row
  EXPECT_FALSE(h.caution());
  h.record(false);
  EXPECT_TRUE(h.record(false));
  EXPECT_EQ(h.cautions_raised(), 2u);
}

TEST(DisplayHealth, SkippedSlotsCountAsMissedDeadlinesInARow) {
  DisplayHealth h({3, 5});
  EXPECT_FALSE(h.record(false));      // the overrunning frame
  EXPECT_TRUE(h.record_skipped(2));   // the two slots it ran over: third miss in a row
  EXPECT_EQ(h.cautions_raised(), 1u);
  DisplayHealth fresh({3, 5});
  EXPECT_FALSE(fresh.record_skipped(0));  // nothing skipped: nothing recorded
  EXPECT_FALSE(fresh.record(false));
  EXPECT_FALSE(fresh.record(false));
  EXPECT_TRUE(fresh.record(false));
}

TEST(TerrainCoverage, NoVoidNoGap) {
  const TerrainCoverage c = summarise_terrain_coverage(std::vector<float>(32 * 24, 0.0f), 1024, 768);
  EXPECT_FALSE(c.gap);
  EXPECT_EQ(c.void_fraction, 0.0);
}

TEST(TerrainCoverage, GapCentreIsTheVoidWeightedCentreOfGapCells) {
  std::vector<float> cells(32 * 24, 0.0f);
  cells[10 * 32 + 4] = 1.0f;   // cell centre (144, 336) at 1024x768
  cells[10 * 32 + 5] = 1.0f;   // (176, 336)
  cells[20 * 32 + 30] = 0.4f;  // speckle below the gap threshold: counted in the fraction, not a gap
  const TerrainCoverage c = summarise_terrain_coverage(cells, 1024, 768);
  ASSERT_TRUE(c.gap);
  EXPECT_DOUBLE_EQ(c.gap_x_px, 160.0);
  EXPECT_DOUBLE_EQ(c.gap_y_px, 336.0);
  EXPECT_NEAR(c.void_fraction, 2.4 / (32 * 24), 1e-6);
}

TEST(TerrainCoverage, SpeckleOrASingleCellIsNoGap) {
  std::vector<float> cells(32 * 24, 0.4f);
  EXPECT_FALSE(summarise_terrain_coverage(cells, 640, 480).gap);
  cells[0] = static_cast<float>(TerrainCoverage::kGapCellShare);
  EXPECT_FALSE(summarise_terrain_coverage(cells, 640, 480).gap);  // one cell: a small void
  cells[1] = static_cast<float>(TerrainCoverage::kGapCellShare);
  EXPECT_TRUE(summarise_terrain_coverage(cells, 640, 480).gap);
}

TEST(TerrainCoverage, WrongCellCountIsNoGap) {
  EXPECT_FALSE(summarise_terrain_coverage(std::vector<float>(5, 1.0f), 640, 480).gap);
}
