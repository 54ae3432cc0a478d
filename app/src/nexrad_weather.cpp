#include "svs/app/nexrad_weather.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cerrno>
#include <cstring>
#include <string_view>

#include <zlib.h>

#include "svs/core/units.h"
#include "svs/sim/weather_import.h"

namespace svs::app {

float nexrad_level_dbz(std::uint8_t level) {
  static constexpr float kDbz[8] = {sim::kNoEchoDbz, 12.5f, 25.0f, 35.0f, 42.5f, 47.5f, 52.5f, 57.5f};
  return kDbz[std::min<std::uint8_t>(level, 7)];
}

NexradExtent nexrad_extent(const std::map<std::uint32_t, datalink::NexradBlock>& blocks) {
  NexradExtent x;
  for (const auto& [key, b] : blocks) {
    x.north = std::max(x.north, b.north_lat_deg);
    x.south = std::min(x.south, b.north_lat_deg - b.lat_size_deg);
    x.west = std::min(x.west, b.west_lon_deg);
    x.east = std::max(x.east, b.west_lon_deg + b.lon_size_deg);
  }
  return x;
}

NexradWeather nexrad_weather(const std::map<std::uint32_t, datalink::NexradBlock>& blocks, const NexradGridOptions& o) {
  NexradWeather out;
  if (blocks.empty()) return out;
  // Centre: given, or the middle of all blocks.
  double lat0 = 0.0, lon0 = 0.0;
  if (o.centre) {
    lat0 = (*o.centre)[0];
    lon0 = (*o.centre)[1];
  } else {
    const NexradExtent x = nexrad_extent(blocks);
    lat0 = 0.5 * (x.north + x.south);
    lon0 = 0.5 * (x.west + x.east);
  }
  const double half_lat = o.radius_km * 1000.0 / units::metres_per_deg_lat(lat0);
  const double half_lon = o.radius_km * 1000.0 / units::metres_per_deg_lon(lat0);
  const double south = lat0 - half_lat, north = lat0 + half_lat, west = lon0 - half_lon, east = lon0 + half_lon;
  // The blocks in the window, coarse first; the grid's cell is the finest bin among them.
  std::vector<const datalink::NexradBlock*> used;
  double cell_lat = 1e9, cell_lon = 1e9;
  for (const auto& [key, b] : blocks) {
    if (!b.run_length) continue;  // empty-block lists: nothing to draw
    const double bs = b.north_lat_deg - b.lat_size_deg, be = b.west_lon_deg + b.lon_size_deg;
    if (b.north_lat_deg < south || bs > north || be < west || b.west_lon_deg > east) continue;
    used.push_back(&b);
    cell_lat = std::min(cell_lat, b.lat_size_deg / 4.0);
    cell_lon = std::min(cell_lon, b.lon_size_deg / 32.0);
  }
  out.blocks_used = used.size();
  if (used.empty()) return out;
  std::stable_sort(used.begin(), used.end(), [](const auto* a, const auto* b) { return a->scale > b->scale; });
  const int side = std::max(1, o.max_cells_per_side);
  cell_lat = std::max(cell_lat, (north - south) / side);
  cell_lon = std::max(cell_lon, (east - west) / side);
  auto g = std::make_shared<datalink::WeatherGrid>();
  g->south_lat_deg = south;
  g->west_lon_deg = west;
  g->cell_lat_deg = cell_lat;
  g->cell_lon_deg = cell_lon;
  g->nx = static_cast<std::uint16_t>(std::ceil((east - west) / cell_lon));
  g->ny = static_cast<std::uint16_t>(std::ceil((north - south) / cell_lat));
  g->layer_base_ft = sim::RadarGridOptions{}.layer_base_ft;
  const std::size_t plane = static_cast<std::size_t>(g->nx) * g->ny;
  std::vector<std::uint8_t> level(plane, 0);
  std::vector<bool> set(plane, false);
  for (const datalink::NexradBlock* b : used) {
    const double bin_lat = b->lat_size_deg / 4.0, bin_lon = b->lon_size_deg / 32.0;
    for (int r = 0; r < 4; ++r) {
      for (int c = 0; c < 32; ++c) {
        // The cells whose centres fall inside this bin.
        const double bn = b->north_lat_deg - r * bin_lat, bw = b->west_lon_deg + c * bin_lon;
        const int row0 = static_cast<int>(std::ceil((bn - bin_lat - south) / cell_lat - 0.5));
        const int row1 = static_cast<int>(std::floor((bn - south) / cell_lat - 0.5));
        const int col0 = static_cast<int>(std::ceil((bw - west) / cell_lon - 0.5));
        const int col1 = static_cast<int>(std::floor((bw + bin_lon - west) / cell_lon - 0.5));
        const std::uint8_t v = b->bins[static_cast<std::size_t>(r) * 32 + static_cast<std::size_t>(c)];
        for (int row = std::max(0, row0); row <= std::min<int>(g->ny - 1, row1); ++row) {
          for (int col = std::max(0, col0); col <= std::min<int>(g->nx - 1, col1); ++col) {
            const std::size_t i = static_cast<std::size_t>(row) * g->nx + static_cast<std::size_t>(col);
            level[i] = v;  // finer blocks come later and override
            set[i] = true;
          }
        }
      }
    }
  }
  g->cells.assign(plane * g->layer_base_ft.size(), datalink::WeatherCell{sim::kNoEchoDbz, 0, 0, 0, 0});
  for (std::size_t i = 0; i < plane; ++i) {
    if (!set[i] || level[i] == 0) continue;
    const float dbz = nexrad_level_dbz(level[i]);
    const float top = sim::estimated_top_ft(datalink::vip_level(dbz));
    for (std::size_t k = 0; k < g->layer_base_ft.size() && g->layer_base_ft[k] < top; ++k) g->cells[k * plane + i].reflectivity_dbz = dbz;
  }
  out.hazards = std::make_shared<datalink::HazardSet>(sim::extract_hazard_cells(*g, sim::HazardOptions{}));
  out.grid = std::move(g);
  return out;
}

std::uint8_t nexrad_level_of(double dbz) {
  static constexpr double kFloor[] = {5.0, 20.0, 30.0, 40.0, 45.0, 50.0, 55.0};  // levels 1..7 start here
  std::uint8_t level = 0;
  for (double f : kFloor) level = static_cast<std::uint8_t>(level + (dbz >= f));
  return level;
}

std::vector<datalink::NexradBlock> nexrad_blocks_from_grid(const datalink::WeatherGrid& g, std::uint8_t hours,
                                                           std::uint8_t minutes) {
  std::vector<datalink::NexradBlock> out;
  if (g.nx == 0 || g.ny == 0 || g.cells.empty()) return out;
  const std::size_t plane = static_cast<std::size_t>(g.nx) * g.ny;
  std::vector<std::uint8_t> column(plane, 0);
  for (std::size_t k = 0; k < g.layer_base_ft.size(); ++k)
    for (std::size_t i = 0; i < plane; ++i) column[i] = std::max(column[i], nexrad_level_of(g.cells[k * plane + i].reflectivity_dbz));
  const double south = g.south_lat_deg, north = south + g.cell_lat_deg * g.ny;
  const double west = g.west_lon_deg, east = west + g.cell_lon_deg * g.nx;
  const auto first = datalink::nexrad_block_at(std::max(0.0, south), west);
  if (!first) return out;
  const double bh = first->lat_size_deg, bw = first->lon_size_deg;
  for (double lat = first->north_lat_deg - bh; lat < north; lat += bh) {
    for (double lon = first->west_lon_deg; lon < east; lon += bw) {
      auto b = datalink::nexrad_block_at(lat + bh / 2.0, lon + bw / 2.0);
      if (!b) continue;
      b->hours = hours;
      b->minutes = minutes;
      bool echo = false;
      for (int r = 0; r < 4; ++r) {
        for (int c = 0; c < 32; ++c) {
          const double y = b->north_lat_deg - (r + 0.5) * bh / 4.0, x = b->west_lon_deg + (c + 0.5) * bw / 32.0;
          const auto row = static_cast<long>(std::floor((y - south) / g.cell_lat_deg));
          const auto col = static_cast<long>(std::floor((x - west) / g.cell_lon_deg));
          if (row < 0 || col < 0 || row >= g.ny || col >= g.nx) continue;
          const std::uint8_t v = column[static_cast<std::size_t>(row) * g.nx + static_cast<std::size_t>(col)];
          b->bins[static_cast<std::size_t>(r * 32 + c)] = v;
          echo |= v > 0;
        }
      }
      if (echo) out.push_back(*b);
    }
  }
  return out;
}

std::string fisb_capture_text(const std::vector<datalink::NexradBlock>& blocks, double lat, double lon) {
  std::vector<std::vector<std::uint8_t>> apdus;
  apdus.reserve(blocks.size());
  for (const auto& b : blocks) apdus.push_back(datalink::nexrad_encode_apdu(b));
  std::string text = "# FIS-B NEXRAD regional blocks written by svs weather --fisb (dump978 text, one uplink a line)\n";
  double t = 0.0;
  for (const auto& payload : datalink::uat_encode_uplinks(lat, lon, apdus)) {
    text += datalink::dump978_format_line(payload, t) + "\n";
    t += 1.0;
  }
  return text;
}

namespace {

// dump978-fa's ";t=1614459123.456;" reception time (Unix seconds).
std::optional<double> trailer_time(std::string_view line) {
  for (std::size_t at = line.find(";t="); at != std::string_view::npos; at = line.find(";t=", at + 1)) {
    const std::string_view rest = line.substr(at + 3);
    double t = 0.0;
    const auto r = std::from_chars(rest.data(), rest.data() + rest.size(), t);
    if (r.ec == std::errc() && (r.ptr == rest.data() + rest.size() || *r.ptr == ';') && std::isfinite(t)) return t;
  }
  return std::nullopt;
}

}  // namespace

Result<UatLines> read_uat_lines(const std::string& path) {
  // zlib reads plain and gzip-compressed captures alike (dump978 samples come as .txt.gz).
  gzFile f = gzopen(path.c_str(), "rb");
  if (!f) return make_error(ErrorCode::kIo, "--uat: cannot read " + path + ": " + std::strerror(errno));
  UatLines out;
  std::vector<char> buf(1 << 16);
  while (gzgets(f, buf.data(), static_cast<int>(buf.size())) != nullptr) {
    ++out.total_lines;
    std::string_view v(buf.data());
    while (!v.empty() && (v.back() == '\n' || v.back() == '\r' || v.back() == ' ')) v.remove_suffix(1);
    if (v.empty() || v.front() == '#') continue;
    std::optional<double> t = trailer_time(v);
    // A Stratux log puts "TIME," before the dump978 line.
    if (v.front() != '+' && v.front() != '-') {
      const auto comma = v.find(',');
      if (comma != std::string_view::npos) {
        double prefix = 0.0;
        const auto r = std::from_chars(v.data(), v.data() + comma, prefix);
        if (!t && r.ec == std::errc() && r.ptr == v.data() + comma && std::isfinite(prefix)) t = prefix;
        v.remove_prefix(comma + 1);
      }
    }
    out.lines.push_back(UatLine{out.total_lines, t, datalink::dump978_parse_line(v)});
  }
  int err = Z_OK;
  const char* msg = gzerror(f, &err);
  const std::string why = msg ? msg : "";
  gzclose(f);
  if (err != Z_OK && err != Z_STREAM_END) return make_error(ErrorCode::kIo, "--uat: read error in " + path + ": " + why);
  return out;
}

Result<UatCapture> read_uat_capture(const std::string& path) {
  auto lines = read_uat_lines(path);
  if (!lines) return lines.error();
  UatCapture cap;
  cap.lines = lines->total_lines;
  for (const UatLine& line : lines->lines) {
    const auto bad = [&](const std::string& why) {
      if (cap.bad_lines++ == 0) cap.first_error = "line " + std::to_string(line.number) + ": " + why;
    };
    if (!line.parsed) {
      bad(line.parsed.error().detail);
      continue;
    }
    if (!line.parsed->uplink) {
      ++cap.downlinks;
      continue;
    }
    ++cap.uplinks;
    auto nexrad = datalink::uat_uplink_nexrad(line.parsed->bytes);
    if (!nexrad) {
      bad(nexrad.error().detail);
      continue;
    }
    for (const datalink::NexradBlock& b : nexrad->blocks) {
      cap.blocks[b.key()] = b;
      ++cap.nexrad_blocks;
    }
  }
  return cap;
}

}  // namespace svs::app
