// The svs program end to end on real terrain (issue 15): a command given only
// a DEM looks at it (not at the built-in pose in the Alps), and a corrupt
// pyramid is a non-zero exit with a one-line count, not an empty view.
#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "svs/app/config.h"
#include "svs/app/terrain_pose.h"
#include "svs/core/units.h"
#include "svs/display/capture.h"
#include "svs/terrain/pyramid.h"
#include "temp_dir.h"
#include "test_data.h"

namespace svs::app {
namespace {

struct SvsRun {
  int rc = -1;
  std::string output;  // stdout and stderr
};

SvsRun run_svs(const std::string& args) {
  SvsRun r;
  const std::string cmd = std::string("'") + SVS_PROGRAM + "' " + args + " 2>&1";
  std::FILE* p = ::popen(cmd.c_str(), "r");
  if (p == nullptr) return r;
  std::array<char, 4096> buf{};
  while (std::fgets(buf.data(), static_cast<int>(buf.size()), p) != nullptr) r.output += buf.data();
  const int status = ::pclose(p);
  r.rc = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return r;
}

std::array<int, 3> pixel(const display::Image& im, int x, int y) {
  const std::size_t i =
      (static_cast<std::size_t>(y) * static_cast<std::size_t>(im.width) + static_cast<std::size_t>(x)) * 4;
  return {im.rgba[i], im.rgba[i + 1], im.rgba[i + 2]};
}

int distance(const std::array<int, 3>& a, const std::array<int, 3>& b) {
  return std::abs(a[0] - b[0]) + std::abs(a[1] - b[1]) + std::abs(a[2] - b[2]);
}

// Terrain in view, not an empty sky or sea: many distinct colours, a third of
// the frame unlike its top row (sky), and the centre (where the summit is
// aimed) unlike the sky too.
void expect_terrain_picture(const std::string& path, bool centre_is_terrain) {
  SCOPED_TRACE(path);
  auto image = display::read_image_rgba(path);
  ASSERT_TRUE(image.ok()) << image.error().message;
  const display::Image& im = *image;
  ASSERT_GT(im.width, 0);
  const std::array<int, 3> sky = pixel(im, im.width / 2, 0);
  std::set<int> colours;
  std::size_t unlike_sky = 0;
  for (int y = 0; y < im.height; ++y) {
    for (int x = 0; x < im.width; ++x) {
      const auto c = pixel(im, x, y);
      colours.insert((c[0] << 16) | (c[1] << 8) | c[2]);
      unlike_sky += distance(c, sky) > 30 ? 1 : 0;
    }
  }
  EXPECT_GT(colours.size(), 1000u) << "an almost uniform image";
  EXPECT_GT(unlike_sky, static_cast<std::size_t>(im.width) * static_cast<std::size_t>(im.height) / 3);
  if (centre_is_terrain) {
    EXPECT_GT(distance(pixel(im, im.width / 2, im.height / 2), sky), 30);
  }
}

TEST(TerrainPose, LooksAtTheSummitFromAbove) {
  // Kauai's tile and its highest sample (SOURCES.md).
  const TerrainSummit kauai{22.058, -159.498, 1579.0, 23.0, 22.0, -160.0, -159.0};
  const display::AircraftPose pose = pose_looking_at(kauai);
  EXPECT_TRUE(pose.lat_deg < 23.0 && pose.lat_deg > 22.0 && pose.lon_deg > -160.0 && pose.lon_deg < -159.0)
      << "the camera is over the DEM: " << pose.lat_deg << ", " << pose.lon_deg;
  // Towards the middle of the tile (north of the summit), 10 km away, looking back south at it.
  EXPECT_NEAR(pose.lat_deg, 22.058 + kPoseDistanceM / 110700.0, 0.002);
  EXPECT_NEAR(pose.lon_deg, -159.498, 0.002);
  EXPECT_NEAR(pose.heading_deg, 180.0, 0.5);
  EXPECT_NEAR(pose.altitude_ft_msl * units::kFeetToMetres, 1579.0 + kPoseHeightAboveM, 0.01);
  EXPECT_NEAR(pose.pitch_deg, -std::atan2(kPoseHeightAboveM, kPoseDistanceM) * 180.0 / 3.14159265358979, 0.1);
  EXPECT_DOUBLE_EQ(pose.roll_deg, 0.0);
  // A DEM smaller than the distance: the camera still ends up over it.
  const TerrainSummit small{47.01, 8.01, 2000.0, 47.05, 47.0, 8.0, 8.05};
  const display::AircraftPose near = pose_looking_at(small);
  EXPECT_TRUE(near.lat_deg <= 47.05 && near.lat_deg >= 47.0 && near.lon_deg >= 8.0 && near.lon_deg <= 8.05)
      << near.lat_deg << ", " << near.lon_deg;
}

TEST(TerrainPose, GivenPositionOrNoTerrainLeavesTheConfiguredPose) {
  Config none;
  ASSERT_TRUE(choose_pose_on_terrain(none).ok());
  EXPECT_DOUBLE_EQ(none.camera.lat_deg, Config{}.camera.lat_deg);  // procedural terrain: the default pose
  Config given;
  ASSERT_TRUE(set_config_value(given, "dem", "/nonexistent/N00E000.hgt").ok());
  ASSERT_TRUE(set_config_value(given, "lat", "22.2").ok());
  EXPECT_TRUE(given.given("camera.lat_deg"));
  EXPECT_FALSE(given.given("camera.lon_deg"));
  ASSERT_TRUE(choose_pose_on_terrain(given).ok()) << "a given position: the DEM is not even read";
  EXPECT_DOUBLE_EQ(given.camera.lat_deg, 22.2);
  Config missing;
  ASSERT_TRUE(set_config_value(missing, "dem", "/nonexistent/N00E000.hgt").ok());
  const Status s = choose_pose_on_terrain(missing);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message.find("/nonexistent/N00E000.hgt"), std::string::npos) << s.error().message;
}

// `svs <command> --dem <shared dem> --size 320x240 <output flag> <dir>/<name>`: must succeed.
std::string run_on_dem_only(const std::string& command, const std::string& dem, const std::string& output_flag,
                            const std::string& output) {
  const SvsRun r = run_svs(command + " --dem '" + test::shared_file(dem) + "' --size 320x240 " + output_flag + " '" +
                        output + "'");
  EXPECT_EQ(r.rc, 0) << r.output;
  EXPECT_EQ(r.output.find("does not overlap"), std::string::npos) << r.output;
  return r.output;
}

TEST(SvsProgram, GalleryGivenOnlyADemLooksAtIt) {
  SVS_REQUIRE_SHARED_FILE("dem/N22W160.hgt");
  test::TempDir dir;
  const std::string out = dir.file("g");
  run_on_dem_only("gallery", "dem/N22W160.hgt", "--out", out);
  for (const char* name : {"illumination_ao_shadows", "colour_natural", "distance_grid"}) {
    expect_terrain_picture((std::filesystem::path(out) / (std::string(name) + ".png")).string(), true);
  }
}

TEST(SvsProgram, RenderGivenOnlyADemLooksAtIt) {
  SVS_REQUIRE_SHARED_FILE("dem/mt_fuji_90m.tif");
  test::TempDir dir;
  const std::string png = dir.file("fuji.png");
  const std::string output = run_on_dem_only("render", "dem/mt_fuji_90m.tif", "-o", png);
  EXPECT_NE(output.find("svs render: " + png), std::string::npos) << output;
  expect_terrain_picture(png, false);  // the PFD symbology sits at the centre
}

// Kauai and Fuji prepped into one pyramid of two regions: svs render draws
// either, by pose; with no pose it looks at the higher summit (Fuji).
TEST(SvsProgram, RenderDrawsEachRegionOfATwoRegionPyramid) {
  SVS_REQUIRE_SHARED_FILE("dem/N22W160.hgt");
  SVS_REQUIRE_SHARED_FILE("dem/mt_fuji_90m.tif");
  test::TempDir dir;
  const std::string pyramid = dir.file("kauai_fuji.svsp");
  const SvsRun prep = run_svs("prep -q '" + test::shared_file("dem/N22W160.hgt") + "' '" +
                              test::shared_file("dem/mt_fuji_90m.tif") + "' -o '" + pyramid + "' --threads 2");
  ASSERT_EQ(prep.rc, 0) << prep.output;
  EXPECT_NE(prep.output.find("prep: 2 regions (N22W160.hgt, mt_fuji_90m.tif); estimated peak memory "),
            std::string::npos)
      << prep.output;
  // The pose chosen without --lat/--lon is over Fuji's region (35–36°N, 138–139°E).
  const SvsRun config = run_svs("config --pyramid '" + pyramid + "'");
  ASSERT_EQ(config.rc, 0) << config.output;
  const std::size_t lat_at = config.output.find("\nlat_deg = "), lon_at = config.output.find("\nlon_deg = ");
  ASSERT_TRUE(lat_at != std::string::npos && lon_at != std::string::npos) << config.output;
  const double lat = std::atof(config.output.c_str() + lat_at + 11);
  const double lon = std::atof(config.output.c_str() + lon_at + 11);
  EXPECT_TRUE(lat > 35.0 && lat < 36.0 && lon > 138.0 && lon < 139.0) << lat << ", " << lon;
  const std::string fuji = dir.file("fuji.png"), kauai = dir.file("kauai.png");
  const SvsRun r1 = run_svs("render --pyramid '" + pyramid + "' --size 320x240 -o '" + fuji + "'");
  ASSERT_EQ(r1.rc, 0) << r1.output;
  expect_terrain_picture(fuji, false);
  const SvsRun r2 = run_svs("render --pyramid '" + pyramid +
                            "' --lat 22.15 --lon -159.50 --alt-ft 7150 --heading 180 --pitch -3.4 --size 320x240 -o '" +
                            kauai + "'");
  ASSERT_EQ(r2.rc, 0) << r2.output;
  expect_terrain_picture(kauai, false);
  // Two different places, not the same picture twice.
  auto a = display::read_image_rgba(fuji), b = display::read_image_rgba(kauai);
  ASSERT_TRUE(a.ok() && b.ok());
  std::size_t differ = 0;
  for (std::size_t i = 0; i + 3 < a->rgba.size() && i + 3 < b->rgba.size(); i += 4) {
    differ += distance({a->rgba[i], a->rgba[i + 1], a->rgba[i + 2]}, {b->rgba[i], b->rgba[i + 1], b->rgba[i + 2]}) > 30 ? 1 : 0;
  }
  EXPECT_GT(differ, a->rgba.size() / 4 / 4);
}

// Flips two bytes inside every tile blob: every CRC fails, header and index stay valid.
void corrupt_every_tile(const std::string& path) {
  auto pyramid = terrain::Pyramid::open(path);
  ASSERT_TRUE(pyramid.ok()) << pyramid.error().message;
  std::FILE* f = std::fopen(path.c_str(), "r+b");
  ASSERT_NE(f, nullptr);
  for (const terrain::TileIndexEntry& e : pyramid->index()) {
    ASSERT_EQ(std::fseek(f, static_cast<long>(e.offset + e.stored_bytes / 2), SEEK_SET), 0);
    ASSERT_NE(std::fputc(0xA5, f), EOF);
    ASSERT_NE(std::fputc(0x5A, f), EOF);
  }
  ASSERT_EQ(std::fclose(f), 0);
}

TEST(SvsProgram, RenderAndGalleryOfACorruptPyramidFailWithTheCount) {
  SVS_REQUIRE_SHARED_FILE("dem/N22W160.hgt");
  test::TempDir dir;
  const std::string good = dir.file("kauai.svsp"), bad = dir.file("corrupt.svsp");
  const SvsRun prep = run_svs("prep -q '" + test::shared_file("dem/N22W160.hgt") + "' -o '" + good + "' --threads 2");
  ASSERT_EQ(prep.rc, 0) << prep.output;
  std::filesystem::copy_file(good, bad);
  corrupt_every_tile(bad);

  const SvsRun ok = run_svs("render --pyramid '" + good + "' --size 320x240 -o '" + dir.file("good.png") + "'");
  ASSERT_EQ(ok.rc, 0) << "the intact pyramid renders: " << ok.output;

  const SvsRun r = run_svs("render --pyramid '" + bad + "' --size 320x240 -o '" + dir.file("bad.png") + "'");
  EXPECT_EQ(r.rc, 1) << r.output;
  const std::string summary = "terrain tile";
  const std::size_t at = r.output.rfind("svs: error: ");
  ASSERT_NE(at, std::string::npos) << r.output;
  std::string last = r.output.substr(at);
  // LeakSanitizer (the debug-asan preset) appends its suppression summary at exit, after the program's output.
  if (const std::size_t lsan = last.find("\n-----"); lsan != std::string::npos) last = last.substr(0, lsan + 1);
  EXPECT_EQ(std::count(last.begin(), last.end(), '\n'), 1) << "one line, and the last: " << last;
  const int count = std::atoi(last.c_str() + std::string("svs: error: ").size());
  EXPECT_GE(count, 1) << last;
  EXPECT_NE(last.find(" of pyramid " + bad + " failed to load"), std::string::npos) << last;
  EXPECT_EQ(r.output.find("svs render: "), std::string::npos) << "no success line: " << r.output;

  const SvsRun g = run_svs("gallery --pyramid '" + bad + "' --size 320x240 --out '" + dir.file("g") + "'");
  EXPECT_EQ(g.rc, 1) << g.output;
  EXPECT_NE(g.output.find(" of pyramid " + bad + " failed to load"), std::string::npos) << g.output;

  // svs run keeps running on it: the failures logged and counted, the view partial.
  const SvsRun run = run_svs("run --pyramid '" + bad + "' --size 320x240 --frames 20 --out-dir '" + dir.file("run") + "'");
  EXPECT_EQ(run.rc, 0) << run.output;
  EXPECT_NE(run.output.find("terrain tiles failed to load"), std::string::npos) << run.output;
  std::ifstream timing(dir.file("run") + "/timing.json");
  const std::string json((std::istreambuf_iterator<char>(timing)), std::istreambuf_iterator<char>());
  const std::size_t field = json.find("\"tile_failures\": ");
  ASSERT_NE(field, std::string::npos) << json;
  EXPECT_GE(std::atoi(json.c_str() + field + std::string("\"tile_failures\": ").size()), 1) << json;
}

}  // namespace
}  // namespace svs::app
