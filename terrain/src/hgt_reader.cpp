// hgt_reader.cpp — SRTM .hgt tiles.
//
// The format has no header: the file length says the resolution (1201² or
// 3601² big-endian int16), the file name says the south-west corner. Both are
// checked before anything is allocated, so a bogus file costs nothing.
#include <cctype>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <system_error>
#include <vector>

#include "svs/terrain/dem_readers.h"

namespace svs::terrain {
namespace {

constexpr std::int16_t kHgtVoid = -32768;

struct Corner {
  int lat_south_deg;
  int lon_west_deg;
};

// "N22W160", "s05e010.hgt", "N22W160v2.3a.hgt" (srtm.py's naming) -> corner.
Result<Corner> corner_from_name(const std::string& path) {
  const std::string name = std::filesystem::path(path).filename().string();
  const auto bad = [&](const std::string& why) {
    return make_error(ErrorCode::kFormat,
                      "SRTM tile " + path + ": file name " + why +
                          " (expected like N22W160.hgt: south-west corner)");
  };
  if (name.size() < 7) return bad("too short");
  const char ns = static_cast<char>(std::toupper(static_cast<unsigned char>(name[0])));
  const char ew = static_cast<char>(std::toupper(static_cast<unsigned char>(name[3])));
  const auto digits = [&](std::size_t from, std::size_t count, int& out) {
    out = 0;
    for (std::size_t i = from; i < from + count; ++i) {
      if (!std::isdigit(static_cast<unsigned char>(name[i]))) return false;
      out = out * 10 + (name[i] - '0');
    }
    return true;
  };
  int lat = 0;
  int lon = 0;
  if ((ns != 'N' && ns != 'S') || (ew != 'E' && ew != 'W') || !digits(1, 2, lat) ||
      !digits(4, 3, lon)) {
    return bad("has no [NS]dd[EW]ddd corner");
  }
  if (name.size() > 7 && std::isdigit(static_cast<unsigned char>(name[7]))) {
    return bad("has too many digits");
  }
  if (ns == 'S') lat = -lat;
  if (ew == 'W') lon = -lon;
  if (lat < -90 || lat > 89 || lon < -180 || lon > 179) {
    return make_error(ErrorCode::kRange, "SRTM tile " + path + ": corner " + std::to_string(lat) +
                                             ", " + std::to_string(lon) + " is not on the globe");
  }
  return Corner{lat, lon};
}

struct FileCloser {
  void operator()(std::FILE* f) const noexcept { std::fclose(f); }
};

}  // namespace

Result<DemGrid> read_hgt(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) {
    return make_error(ErrorCode::kIo, "SRTM tile " + path + ": not found or not a regular file");
  }
  const std::uintmax_t size_bytes = fs::file_size(path, ec);
  if (ec) return make_error(ErrorCode::kIo, "SRTM tile " + path + ": " + ec.message());

  Result<Corner> corner = corner_from_name(path);
  if (!corner) return corner.error();

  int side = 0;
  for (const int candidate : {1201, 3601}) {
    if (size_bytes == 2u * static_cast<std::uintmax_t>(candidate) * static_cast<std::uintmax_t>(candidate)) {
      side = candidate;
    }
  }
  if (side == 0) {
    return make_error(ErrorCode::kFormat,
                      "SRTM tile " + path + ": " + std::to_string(size_bytes) +
                          " bytes is neither SRTM3 (1201x1201x2 = 2884802) nor SRTM1 "
                          "(3601x3601x2 = 25934402); truncated or not an .hgt file");
  }

  const std::size_t cells = static_cast<std::size_t>(side) * static_cast<std::size_t>(side);
  std::vector<unsigned char> raw(cells * 2u);
  {
    std::unique_ptr<std::FILE, FileCloser> file(std::fopen(path.c_str(), "rb"));
    if (!file) return make_error(ErrorCode::kIo, "SRTM tile " + path + ": cannot open");
    if (std::fread(raw.data(), 1, raw.size(), file.get()) != raw.size()) {
      return make_error(ErrorCode::kIo, "SRTM tile " + path + ": short read");
    }
  }

  DemGrid grid;
  grid.width = side;
  grid.height = side;
  grid.lat_south_deg = corner->lat_south_deg;
  grid.lat_north_deg = corner->lat_south_deg + 1.0;
  grid.lon_west_deg = corner->lon_west_deg;
  grid.lon_east_deg = corner->lon_west_deg + 1.0;
  grid.source = path;
  grid.heights_m.resize(cells);
  grid.void_mask.assign(cells, 0);
  for (std::size_t i = 0; i < cells; ++i) {
    const auto value = static_cast<std::int16_t>(
        static_cast<std::uint16_t>((static_cast<unsigned>(raw[2 * i]) << 8) | raw[2 * i + 1]));
    if (value == kHgtVoid) {
      grid.void_mask[i] = 1;
    } else {
      grid.heights_m[i] = value;
    }
  }
  if (Status s = check_height_range(grid, "SRTM tile " + path); !s) return s.error();
  fill_voids(grid);
  return grid;
}

}  // namespace svs::terrain
