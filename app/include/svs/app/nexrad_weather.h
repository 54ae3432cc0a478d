// svs/app/nexrad_weather.h — FIS-B NEXRAD on the display: the state store's
// mosaic of NEXRAD image blocks (products 63 regional / 64 CONUS, received as
// GDL90 uplinks or read from a dump978 capture) turned into the weather the
// display draws (svs/datalink/weather.h): a latitude/longitude grid of the
// blocks' intensity levels around the aircraft, and hazard cells from it.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "svs/core/result.h"
#include "svs/datalink/fisb.h"
#include "svs/datalink/weather.h"

namespace svs::app {

// FIS-B NEXRAD intensity level (0..7) to the reflectivity drawn: the middle of
// the level's band (DO-358: 0 below 5 dBZ, 1: 5-20, 2: 20-30, 3: 30-40, 4: 40-45,
// 5: 45-50, 6: 50-55, 7: 55 and above); level 0 is "no echo".
float nexrad_level_dbz(std::uint8_t level);

// The other way, a ground station's (`svs weather --fisb`): the level of a
// reflectivity, and a weather grid's column maximum as FIS-B regional NEXRAD
// blocks (product 63, 1x scale): every block the grid touches that has an
// echo, each bin the level of the grid cell under its centre.
std::uint8_t nexrad_level_of(double dbz);
std::vector<datalink::NexradBlock> nexrad_blocks_from_grid(const datalink::WeatherGrid& grid, std::uint8_t hours,
                                                           std::uint8_t minutes);
// The blocks as a dump978 capture: uplinks from a station at (lat, lon), one
// "+hex;t=SECONDS;" line each, a second apart.
std::string fisb_capture_text(const std::vector<datalink::NexradBlock>& blocks, double station_lat_deg,
                              double station_lon_deg);

// The latitude/longitude box the blocks cover (degrees); the blocks must not be empty.
struct NexradExtent {
  double south = 90, north = -90, west = 180, east = -180;
};
NexradExtent nexrad_extent(const std::map<std::uint32_t, datalink::NexradBlock>& blocks);

struct NexradGridOptions {
  std::optional<std::array<double, 2>> centre;  // (lat, lon); default: the middle of the blocks
  double radius_km = 150.0;                     // half side of the grid around the centre
  int max_cells_per_side = 400;                 // coarser cells beyond this
};

struct NexradWeather {
  std::shared_ptr<const datalink::WeatherGrid> grid;   // null: no block within the window
  std::shared_ptr<const datalink::HazardSet> hazards;
  std::size_t blocks_used = 0;
};

// The blocks inside the window, finest scale last (it overrides a coarser block
// of the same area), each bin's level as reflectivity in every layer up to the
// storm top estimated from it (a composite image has no echo tops), hazard cells
// where the column reaches 40 dBZ (sim::extract_hazard_cells).
NexradWeather nexrad_weather(const std::map<std::uint32_t, datalink::NexradBlock>& blocks, const NexradGridOptions& options);

// One line of a dump978 / Stratux capture as read: its number in the file, its
// time when it carries one (dump978-fa's ";t=SECONDS;" trailer, else a Stratux
// "TIME," prefix that is a number of seconds), and what it parsed to.
struct UatLine {
  std::uint64_t number = 0;
  std::optional<double> t_s;
  datalink::Decoded<datalink::Dump978Line> parsed;
};
struct UatLines {
  std::vector<UatLine> lines;     // blank lines and '#' comments left out
  std::uint64_t total_lines = 0;  // every line of the file
};
// Plain or gzip-compressed; only a read error fails it (a bad line is a line that did not parse).
Result<UatLines> read_uat_lines(const std::string& path);

// Every NEXRAD block of a dump978 capture (one '+' uplink per line, hex) or a
// Stratux log (the same lines after a "TIME," prefix); malformed lines are
// counted, not fatal. Later blocks replace earlier ones of the same key.
struct UatCapture {
  std::map<std::uint32_t, datalink::NexradBlock> blocks;
  std::uint64_t lines = 0, uplinks = 0, downlinks = 0, bad_lines = 0, nexrad_blocks = 0;
  std::string first_error;  // the first malformed line, "line N: why"
};
Result<UatCapture> read_uat_capture(const std::string& path);

}  // namespace svs::app
