// Malformed DEM files: every one is an Error with the right code and the
// file's path in the message; none crashes or prints.
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "svs/terrain/dem_readers.h"
#include "temp_dir.h"
#include "test_data.h"
#include "tiff_writer.h"

namespace svs::terrain {
namespace {

constexpr std::size_t kSrtm3Bytes = 1201u * 1201u * 2u;

void expect_error(const Result<DemGrid>& result, ErrorCode code, const std::string& path) {
  ASSERT_FALSE(result.ok()) << path << " was accepted";
  EXPECT_EQ(result.error().code, code) << to_string(result.error().code) << ": " << result.error().message;
  EXPECT_NE(result.error().message.find(path), std::string::npos) << result.error().message;
}

std::vector<unsigned char> random_bytes(std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::vector<unsigned char> out(n);
  for (auto& b : out) b = static_cast<unsigned char>(rng());
  return out;
}

TEST(MalformedHgt, TruncatedTileIsFormatError) {
  test::TempDir dir;
  const std::string path = dir.file("N22W160.hgt");
  test::write_file(path, std::vector<unsigned char>(kSrtm3Bytes - 2, 0));
  expect_error(read_hgt(path), ErrorCode::kFormat, path);
}

TEST(MalformedHgt, TruncatedRealTileIsFormatError) {
  SVS_REQUIRE_SHARED_FILE("dem/N22W160.hgt");
  test::TempDir dir;
  const std::string path = dir.file("N22W160.hgt");
  std::ifstream in(test::shared_file("dem/N22W160.hgt"), std::ios::binary);
  std::vector<unsigned char> half(kSrtm3Bytes / 2);
  in.read(reinterpret_cast<char*>(half.data()), static_cast<std::streamsize>(half.size()));
  test::write_file(path, half);
  expect_error(read_hgt(path), ErrorCode::kFormat, path);
}

TEST(MalformedHgt, WrongSizeIsFormatError) {
  test::TempDir dir;
  const std::string path = dir.file("N22W160.hgt");
  test::write_file(path, std::vector<unsigned char>(1000u * 1000u * 2u, 0));
  expect_error(read_hgt(path), ErrorCode::kFormat, path);
  test::write_file(path, std::vector<unsigned char>(kSrtm3Bytes + 1, 0));
  expect_error(read_hgt(path), ErrorCode::kFormat, path);
}

TEST(MalformedHgt, BadFileNameIsFormatErrorAndOffGlobeCornerIsRangeError) {
  test::TempDir dir;
  for (const char* name : {"kauai.hgt", "22N160W.hgt", "N2xW160.hgt", "X22W160.hgt", "N22W1600.hgt", ".hgt"}) {
    const std::string path = dir.file(name);
    test::write_file(path, std::vector<unsigned char>(kSrtm3Bytes, 0));
    expect_error(read_hgt(path), ErrorCode::kFormat, path);
  }
  for (const char* name : {"N90W160.hgt", "S91E000.hgt", "N00E180.hgt", "N00W181.hgt"}) {
    const std::string path = dir.file(name);
    test::write_file(path, std::vector<unsigned char>(kSrtm3Bytes, 0));
    expect_error(read_hgt(path), ErrorCode::kRange, path);
  }
}

TEST(MalformedHgt, EmptyFileIsFormatError) {
  test::TempDir dir;
  const std::string path = dir.file("N22W160.hgt");
  test::write_file(path, {});
  expect_error(read_hgt(path), ErrorCode::kFormat, path);
}

TEST(MalformedHgt, MissingPathAndDirectoryAreIoErrors) {
  test::TempDir dir;
  const std::string missing = dir.file("N10E010.hgt");
  expect_error(read_hgt(missing), ErrorCode::kIo, missing);
  expect_error(read_dem(missing), ErrorCode::kIo, missing);
  const std::string folder = dir.file("N11E010.hgt");
  std::filesystem::create_directory(folder);
  expect_error(read_hgt(folder), ErrorCode::kIo, folder);
}

TEST(MalformedTiff, RandomBytesAreFormatError) {
  test::TempDir dir;
  for (unsigned seed = 1; seed <= 20; ++seed) {
    const std::string path = dir.file("random" + std::to_string(seed) + ".tif");
    test::write_file(path, random_bytes(4096 + seed * 77, seed));
    expect_error(read_geotiff(path), ErrorCode::kFormat, path);
  }
}

TEST(MalformedTiff, EmptyFileIsFormatError) {
  test::TempDir dir;
  const std::string path = dir.file("empty.tif");
  test::write_file(path, {});
  expect_error(read_geotiff(path), ErrorCode::kFormat, path);
}

TEST(MalformedTiff, HeaderOnlyIsFormatError) {
  test::TempDir dir;
  const std::string path = dir.file("header.tif");
  test::write_file(path, {'I', 'I', 42, 0, 8, 0, 0, 0});
  expect_error(read_geotiff(path), ErrorCode::kFormat, path);
}

TEST(MalformedTiff, TruncatedRealTileIsFormatError) {
  SVS_REQUIRE_SHARED_FILE("dem/mt_fuji_90m.tif");
  test::TempDir dir;
  std::ifstream in(test::shared_file("dem/mt_fuji_90m.tif"), std::ios::binary);
  std::vector<unsigned char> all((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_EQ(all.size(), 3277899u);
  // The directory sits at the end of this file: cutting it loses everything.
  for (const std::size_t keep : {std::size_t{8}, std::size_t{100000}, all.size() - 200}) {
    const std::string path = dir.file("fuji_" + std::to_string(keep) + ".tif");
    test::write_file(path, std::vector<unsigned char>(all.begin(), all.begin() + static_cast<std::ptrdiff_t>(keep)));
    expect_error(read_geotiff(path), ErrorCode::kFormat, path);
  }
}

TEST(MalformedTiff, TruncatedImageDataIsFormatError) {
  // Directory intact at the front, samples cut short.
  test::TempDir dir;
  test::GeoTiffSpec s;
  s.width = 64;
  s.height = 64;
  s.samples.assign(64u * 64u * 2u, 7);
  s.rows_per_strip = 8;
  std::vector<unsigned char> bytes = test::make_geotiff(s);
  ASSERT_GT(bytes.size(), 3000u);
  bytes.erase(bytes.end() - 3000, bytes.end());
  const std::string path = dir.file("cut.tif");
  test::write_file(path, bytes);
  expect_error(read_geotiff(path), ErrorCode::kFormat, path);
}

TEST(MalformedTiff, HugeClaimedSizeIsRefusedBeforeAllocating) {
  test::TempDir dir;
  test::GeoTiffSpec s;
  s.width = 9000;  // 81 M samples claimed in a file of a few hundred bytes
  s.height = 9000;
  s.pixel_scale[0] = s.pixel_scale[1] = 1.0 / 9000.0;
  s.rows_per_strip = 9000;
  const std::string path = dir.file("huge.tif");
  test::write_file(path, test::make_geotiff(s));
  expect_error(read_geotiff(path), ErrorCode::kFormat, path);
  s.width = 60000;
  s.height = 60000;
  s.rows_per_strip = 60000;
  test::write_file(path, test::make_geotiff(s));
  expect_error(read_geotiff(path), ErrorCode::kRange, path);
}

TEST(MalformedTiff, MissingPathIsIoError) {
  const std::string path = "/nonexistent/terrain/fuji.tif";
  expect_error(read_geotiff(path), ErrorCode::kIo, path);
  expect_error(read_dem(path), ErrorCode::kIo, path);
}

TEST(MalformedTiff, GarbageProducesNoStderrOutput) {
  test::TempDir dir;
  const std::string path = dir.file("noise.tif");
  std::vector<unsigned char> bytes = random_bytes(2048, 99);
  bytes[0] = 'I'; bytes[1] = 'I'; bytes[2] = 42; bytes[3] = 0;  // valid magic, garbage IFD
  test::write_file(path, bytes);
  ::testing::internal::CaptureStderr();
  Result<DemGrid> r = read_geotiff(path);
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(err, "");
}

}  // namespace
}  // namespace svs::terrain
