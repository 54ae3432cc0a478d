// FIS-B NEXRAD on the display: image blocks -> the weather grid and hazard
// cells the display draws; the shared dump978 capture read as svs run reads it.
#include <gtest/gtest.h>

#include <cstdio>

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

namespace svs::app {
namespace {

// svs weather --fisb: a weather grid's column maximum as FIS-B blocks in a
// dump978 capture, read back as `svs run --uat` reads it, draws the same
// levels at the same places.
TEST(NexradWeather, AWeatherGridWrittenAsAFisbCaptureReadsBackAtItsPlace) {
  datalink::WeatherGrid g;
  g.south_lat_deg = 21.8;
  g.west_lon_deg = -160.0;
  g.cell_lat_deg = g.cell_lon_deg = 0.01;
  g.nx = g.ny = 60;
  g.layer_base_ft = {0.0, 10000.0};
  g.cells.assign(static_cast<std::size_t>(g.nx) * g.ny * 2, datalink::WeatherCell{-32.0f, 0, 0, 0, 0});
  // A 47 dBZ core (level 5) of 10 x 10 cells round (22.05, -159.75), 25 dBZ (level 2) around it, only aloft.
  for (int row = 15; row < 35; ++row)
    for (int col = 15; col < 35; ++col) {
      const bool core = row >= 20 && row < 30 && col >= 20 && col < 30;
      g.cells[(1 * g.ny + static_cast<std::size_t>(row)) * g.nx + static_cast<std::size_t>(col)].reflectivity_dbz = core ? 47.0f : 25.0f;
    }
  EXPECT_EQ(nexrad_level_of(4.9), 0);
  EXPECT_EQ(nexrad_level_of(47.0), 5);
  EXPECT_EQ(nexrad_level_of(60.0), 7);
  const auto blocks = nexrad_blocks_from_grid(g, 7, 10);
  ASSERT_FALSE(blocks.empty());
  const std::string path = ::testing::TempDir() + "svs_fisb_capture.txt";
  {
    std::FILE* f = std::fopen(path.c_str(), "w");
    ASSERT_NE(f, nullptr);
    const std::string text = fisb_capture_text(blocks, 22.1, -159.7);
    ASSERT_EQ(std::fwrite(text.data(), 1, text.size(), f), text.size());
    ASSERT_EQ(std::fclose(f), 0);
  }
  auto cap = read_uat_capture(path);
  ASSERT_TRUE(cap.ok()) << cap.error().message;
  EXPECT_EQ(cap->bad_lines, 0u);
  EXPECT_EQ(cap->nexrad_blocks, blocks.size());
  const NexradWeather w = nexrad_weather(cap->blocks, {.centre = std::array<double, 2>{22.05, -159.75}, .radius_km = 40.0});
  ASSERT_TRUE(w.grid);
  const datalink::WeatherGrid& r = *w.grid;
  const auto dbz_at = [&](double lat, double lon) {
    const auto col = static_cast<std::size_t>((lon - r.west_lon_deg) / r.cell_lon_deg);
    const auto row = static_cast<std::size_t>((lat - r.south_lat_deg) / r.cell_lat_deg);
    return r.at(col, row, 0).reflectivity_dbz;
  };
  EXPECT_FLOAT_EQ(dbz_at(22.05, -159.75), nexrad_level_dbz(5));  // the core
  EXPECT_FLOAT_EQ(dbz_at(21.97, -159.83), nexrad_level_dbz(2));  // the ring
  EXPECT_LT(dbz_at(22.3, -159.5), 0.0f);                          // clear air
  ASSERT_TRUE(w.hazards);
  EXPECT_EQ(w.hazards->cells.size(), 1u);  // the 47 dBZ core is a hazard (>= 40)
  std::remove(path.c_str());
}

}  // namespace
}  // namespace svs::app
