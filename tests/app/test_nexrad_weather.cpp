// FIS-B NEXRAD on the display: image blocks -> the weather grid and hazard
// cells the display draws; the shared dump978 capture read as svs run reads it.
#include <gtest/gtest.h>

#include "svs/app/nexrad_weather.h"
#include "test_data.h"

namespace svs::app {
namespace {

datalink::NexradBlock block(double north, double west, std::uint8_t scale_code, double lat_size, double lon_size) {
  datalink::NexradBlock b;
  b.scale = scale_code;
  b.run_length = true;
  b.north_lat_deg = north;
  b.west_lon_deg = west;
  b.lat_size_deg = lat_size;
  b.lon_size_deg = lon_size;
  return b;
}

TEST(NexradWeather, BinsBecomeCellsAtTheirPlaceAndAHazardCell) {
  // A regional block (4 arc-min x 48 arc-min, bins 1 x 1.5 arc-min) with a
  // level-6 storm in row 1, columns 10..19.
  datalink::NexradBlock b = block(22.30, -159.70, 0, 4.0 / 60.0, 48.0 / 60.0);
  for (int c = 10; c < 20; ++c) b.bins[32 + c] = 6;
  std::map<std::uint32_t, datalink::NexradBlock> blocks{{b.key(), b}};
  const NexradWeather w = nexrad_weather(blocks, {.centre = std::array<double, 2>{22.28, -159.4}, .radius_km = 60.0});
  ASSERT_TRUE(w.grid);
  EXPECT_EQ(w.blocks_used, 1u);
  const datalink::WeatherGrid& g = *w.grid;
  EXPECT_NEAR(g.cell_lat_deg, 1.0 / 60.0, 1e-9);
  EXPECT_NEAR(g.cell_lon_deg, 1.5 / 60.0, 1e-9);
  const auto value_at = [&](double lat, double lon, std::size_t layer) {
    const auto col = static_cast<std::size_t>((lon - g.west_lon_deg) / g.cell_lon_deg);
    const auto row = static_cast<std::size_t>((lat - g.south_lat_deg) / g.cell_lat_deg);
    return g.at(col, row, layer).reflectivity_dbz;
  };
  // Row 1 spans 22.30 - 1' .. 22.30 - 2'; column 15 spans -159.70 + 15 x 1.5'.
  const double lat = 22.30 - 1.5 / 60.0, lon = -159.70 + 15.5 * 1.5 / 60.0;
  EXPECT_FLOAT_EQ(value_at(lat, lon, 0), 52.5f);
  EXPECT_FLOAT_EQ(value_at(lat, lon, g.layer_base_ft.size() - 1), 52.5f);  // a VIP 5 storm reaches 40,000 ft
  EXPECT_LT(value_at(lat - 2.0 / 60.0, lon, 0), 0.0f);                     // the row below: no echo
  EXPECT_LT(value_at(lat, -159.70 + 5.5 * 1.5 / 60.0, 0), 0.0f);           // column 5: no echo
  ASSERT_TRUE(w.hazards);
  ASSERT_EQ(w.hazards->cells.size(), 1u);
  EXPECT_EQ(w.hazards->cells[0].intensity, datalink::vip_level(52.5));
}

TEST(NexradWeather, AFinerBlockOverridesACoarserOneAndFarBlocksAreLeftOut) {
  datalink::NexradBlock coarse = block(22.40, -159.80, 1, 5 * 4.0 / 60.0, 5 * 48.0 / 60.0);
  coarse.bins.fill(3);
  datalink::NexradBlock fine = block(22.30, -159.70, 0, 4.0 / 60.0, 48.0 / 60.0);  // inside the coarse one, clear
  datalink::NexradBlock far = block(40.0, -120.0, 0, 4.0 / 60.0, 48.0 / 60.0);
  far.bins.fill(7);
  far.block_number = 99;
  std::map<std::uint32_t, datalink::NexradBlock> blocks{{coarse.key(), coarse}, {fine.key(), fine}, {far.key(), far}};
  const NexradWeather w = nexrad_weather(blocks, {.centre = std::array<double, 2>{22.28, -159.4}, .radius_km = 60.0});
  ASSERT_TRUE(w.grid);
  EXPECT_EQ(w.blocks_used, 2u);
  const datalink::WeatherGrid& g = *w.grid;
  const auto value_at = [&](double lat, double lon) {
    return g.at(static_cast<std::size_t>((lon - g.west_lon_deg) / g.cell_lon_deg),
                static_cast<std::size_t>((lat - g.south_lat_deg) / g.cell_lat_deg), 0).reflectivity_dbz;
  };
  EXPECT_LT(value_at(22.28, -159.5), 0.0f);          // the fine, clear block
  EXPECT_FLOAT_EQ(value_at(22.10, -159.5), 35.0f);   // the coarse block's level 3 around it
}

TEST(NexradWeather, TheSharedDump978CaptureIsReadWithItsEmptyBlocks) {
  SVS_REQUIRE_SHARED_FILE("weather/fisb/dump978_sample-data.txt.gz");
  auto cap = read_uat_capture(svs::test::shared_file("weather/fisb/dump978_sample-data.txt.gz"));
  ASSERT_TRUE(cap.ok()) << cap.error().message;
  EXPECT_EQ(cap->lines, 1143u);
  EXPECT_EQ(cap->uplinks, 704u);
  EXPECT_EQ(cap->downlinks, 439u);
  EXPECT_EQ(cap->bad_lines, 0u);
  EXPECT_EQ(cap->nexrad_blocks, 200u);  // as test_fisb counts them
  // The capture was taken in clear air: every block is an empty-block list, so
  // there is nothing to draw, and the display draws nothing.
  const NexradWeather w = nexrad_weather(cap->blocks, {});
  EXPECT_EQ(w.blocks_used, 0u);
  EXPECT_FALSE(w.grid);
}

}  // namespace
}  // namespace svs::app
