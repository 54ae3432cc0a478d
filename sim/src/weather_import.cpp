#include "svs/sim/weather_import.h"
#include "svs/core/units.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <iterator>

namespace svs::sim {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kEarthKm = 6371.0;
constexpr double kDegKm = kPi / 180.0 * kEarthKm;  // km per degree of latitude (sphere)
constexpr std::size_t kDatagramBytes = 1400;

double rad(double deg) { return deg * kPi / 180.0; }

// v rounded to the nearest float (the message's f32). Through a volatile: GCC 12
// folds (double)(float)v back to v in C++ (excess-precision "fast").
double as_f32(double v) {
  volatile float f = static_cast<float>(v);
  return f;
}

// Great-circle range (km) and initial bearing (deg) from a to b.
void range_bearing(double lat1, double lon1, double lat2, double lon2, double& range_km, double& bearing_deg) {
  const double p1 = rad(lat1), p2 = rad(lat2), dl = rad(lon2 - lon1);
  const double a = std::sin((p2 - p1) / 2) * std::sin((p2 - p1) / 2) +
                   std::cos(p1) * std::cos(p2) * std::sin(dl / 2) * std::sin(dl / 2);
  range_km = 2.0 * kEarthKm * std::asin(std::min(1.0, std::sqrt(a)));
  bearing_deg = std::atan2(std::sin(dl) * std::cos(p2), std::cos(p1) * std::sin(p2) - std::sin(p1) * std::cos(p2) * std::cos(dl)) *
                180.0 / kPi;
  if (bearing_deg < 0.0) bearing_deg += 360.0;
}

// Beam centre height above the radar (m) at a slant range, 4/3-Earth refraction model.
double beam_height_m(double range_km, double elevation_deg) {
  const double ka = 4.0 / 3.0 * kEarthKm * 1000.0, r = range_km * 1000.0;
  return std::sqrt(r * r + ka * ka + 2.0 * r * ka * std::sin(rad(elevation_deg))) - ka;
}

std::size_t grid_payload_bytes(std::size_t cells, std::size_t layers) { return 30 + 4 * layers + 20 * cells; }

// Column maximum of reflectivity, per (row, col).
std::vector<float> column_max(const datalink::WeatherGrid& g) {
  const std::size_t n = static_cast<std::size_t>(g.nx) * g.ny;
  std::vector<float> out(n, kNoEchoDbz);
  for (std::size_t k = 0; k < g.layer_base_ft.size(); ++k) {
    for (std::size_t i = 0; i < n; ++i) out[i] = std::max(out[i], g.cells[k * n + i].reflectivity_dbz);
  }
  return out;
}

struct P2 {
  double lat, lon;
};
double cross(const P2& o, const P2& a, const P2& b) { return (a.lon - o.lon) * (b.lat - o.lat) - (a.lat - o.lat) * (b.lon - o.lon); }

// Andrew's monotone chain; counter-clockwise in (lon, lat).
std::vector<P2> convex_hull(std::vector<P2> p) {
  std::sort(p.begin(), p.end(), [](const P2& a, const P2& b) { return a.lon < b.lon || (a.lon == b.lon && a.lat < b.lat); });
  p.erase(std::unique(p.begin(), p.end(), [](const P2& a, const P2& b) { return a.lon == b.lon && a.lat == b.lat; }), p.end());
  if (p.size() < 3) return p;
  std::vector<P2> h(2 * p.size());
  std::size_t k = 0;
  for (const P2& q : p) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], q) <= 0) --k;
    h[k++] = q;
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  h.resize(k - 1);
  return h;
}

std::string utc(std::int64_t unix_s) {
  const std::time_t t = static_cast<std::time_t>(unix_s);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M:%SZ", &tm);
  return buf;
}

}  // namespace

float estimated_top_ft(std::uint8_t vip) {
  static constexpr float kTop[7] = {8000, 15000, 20000, 28000, 35000, 40000, 45000};
  return kTop[std::min<std::uint8_t>(vip, 6)];
}

Result<datalink::WeatherGrid> radar_to_grid(const Level3Product& product, const RadarGridOptions& o) {
  if (!product.value(2)) {
    return make_error(ErrorCode::kUnsupported, "level III product " + std::to_string(product.product_code) +
                                                   " has no reflectivity scale (want 94 or 153)");
  }
  if (!(o.cell_deg > 0.0 && o.cell_deg <= 1.0) || !(o.radius_km >= 1.0 && o.radius_km <= 1000.0)) {
    return make_error(ErrorCode::kRange, "grid cell " + std::to_string(o.cell_deg) + " deg, radius " + std::to_string(o.radius_km) + " km");
  }
  if (o.layer_base_ft.empty() || !std::is_sorted(o.layer_base_ft.begin(), o.layer_base_ft.end()) ||
      std::adjacent_find(o.layer_base_ft.begin(), o.layer_base_ft.end()) != o.layer_base_ft.end()) {
    return make_error(ErrorCode::kRange, "layer bases must be strictly ascending");
  }
  const double clat = o.place_at ? (*o.place_at)[0] : product.radar_lat_deg;
  const double clon = o.place_at ? (*o.place_at)[1] : product.radar_lon_deg;
  if (std::abs(clat) > 80.0 || std::abs(clon) > 180.0) return make_error(ErrorCode::kRange, "radar placed at latitude beyond 80 deg");
  const double glat = o.centre ? (*o.centre)[0] : clat, glon = o.centre ? (*o.centre)[1] : clon;
  if (std::abs(glat) > 80.0 || std::abs(glon) > 180.0) return make_error(ErrorCode::kRange, "grid centre at latitude beyond 80 deg");
  datalink::WeatherGrid g;
  g.sequence = o.sequence;
  // The message carries cell sizes as f32: use exactly those values here too.
  g.cell_lat_deg = as_f32(o.cell_deg);
  g.cell_lon_deg = as_f32(o.cell_deg / std::cos(rad(glat)));
  const double cell_km = g.cell_lat_deg * kDegKm;
  const long half = std::lround(std::ceil(o.radius_km / cell_km));
  g.ny = static_cast<std::uint16_t>(2 * half);
  g.nx = static_cast<std::uint16_t>(2 * half);
  g.south_lat_deg = glat - static_cast<double>(half) * g.cell_lat_deg;
  g.west_lon_deg = glon - static_cast<double>(half) * g.cell_lon_deg;
  g.layer_base_ft = o.layer_base_ft;
  const std::size_t nz = g.layer_base_ft.size();
  const std::size_t plane = static_cast<std::size_t>(g.nx) * g.ny;
  const std::size_t chunks = (grid_payload_bytes(plane * nz, nz) + kDatagramBytes - 17) / (kDatagramBytes - 16);
  if (half > 16000 || plane * nz > datalink::kWeatherMaxCells || chunks > datalink::kWeatherMaxChunks) {
    return make_error(ErrorCode::kRange, "grid of " + std::to_string(2 * half) + "x" + std::to_string(2 * half) + "x" +
                                             std::to_string(nz) + " cells is too large for one weather product (at most " +
                                             std::to_string(datalink::kWeatherMaxChunks) + " datagrams); use a larger cell or radius");
  }
  g.cells.assign(plane * nz, datalink::WeatherCell{kNoEchoDbz, 0, 0, 0, 0});
  const double radar_ft = product.radar_height_ft;
  const double max_range = product.bin_centre_km(product.bin_count - 1) + product.bin_km * 0.5;
  for (std::size_t row = 0; row < g.ny; ++row) {
    for (std::size_t col = 0; col < g.nx; ++col) {
      float best = kNoEchoDbz;
      double best_range = 0.0;
      for (int sy = 0; sy < 3; ++sy) {
        for (int sx = 0; sx < 3; ++sx) {
          const double lat = g.south_lat_deg + (static_cast<double>(row) + (sy + 0.5) / 3.0) * g.cell_lat_deg;
          const double lon = g.west_lon_deg + (static_cast<double>(col) + (sx + 0.5) / 3.0) * g.cell_lon_deg;
          double range_km = 0, bearing = 0;
          range_bearing(clat, clon, lat, lon, range_km, bearing);
          if (range_km >= max_range) continue;
          const Level3Radial* radial = product.radial_at(bearing);
          if (radial == nullptr) continue;
          const int bin = static_cast<int>(std::floor(range_km / product.bin_km)) - product.first_bin;
          if (bin < 0 || bin >= static_cast<int>(radial->levels.size())) continue;
          const auto v = product.value(radial->levels[static_cast<std::size_t>(bin)]);
          if (v && *v > best) {
            best = static_cast<float>(*v);
            best_range = range_km;
          }
        }
      }
      if (best <= kNoEchoDbz) continue;
      const double beam_ft = radar_ft + beam_height_m(best_range, product.elevation_deg) / units::kFeetToMetres;
      for (std::size_t k = 0; k < nz; ++k) {
        if (k > 0 && g.layer_base_ft[k] > beam_ft) break;  // above the beam: unseen
        g.cells[(k * g.ny + row) * g.nx + col].reflectivity_dbz = best;
      }
    }
  }
  return g;
}

std::size_t add_grib_winds(datalink::WeatherGrid& g, const GribWinds& winds) {
  std::size_t set = 0;
  const std::size_t nz = g.layer_base_ft.size();
  for (std::size_t k = 0; k < nz; ++k) {
    const double top_ft = k + 1 < nz ? g.layer_base_ft[k + 1] : g.layer_base_ft[k] + 2000.0;
    const double mid_m = 0.5 * (g.layer_base_ft[k] + top_ft) * units::kFeetToMetres;
    for (std::size_t row = 0; row < g.ny; ++row) {
      const double lat = g.south_lat_deg + (static_cast<double>(row) + 0.5) * g.cell_lat_deg;
      for (std::size_t col = 0; col < g.nx; ++col) {
        const double lon = g.west_lon_deg + (static_cast<double>(col) + 0.5) * g.cell_lon_deg;
        const GribWinds::Sample s = winds.sample(lat, lon, mid_m);
        if (!s.inside) continue;
        auto& c = g.cells[(k * g.ny + row) * g.nx + col];
        c.wind_u_mps = static_cast<float>(s.u_mps);
        c.wind_v_mps = static_cast<float>(s.v_mps);
        c.wind_w_mps = static_cast<float>(s.w_mps);
        ++set;
      }
    }
  }
  return set;
}

datalink::HazardSet extract_hazard_cells(const datalink::WeatherGrid& g, const HazardOptions& o,
                                         const datalink::WeatherGrid* previous) {
  datalink::HazardSet set;
  set.sequence = g.sequence;
  const std::size_t nx = g.nx, ny = g.ny;
  const std::vector<float> cmax = column_max(g);
  const bool have_previous = previous != nullptr && previous->nx == g.nx && previous->ny == g.ny &&
                             previous->cells.size() >= static_cast<std::size_t>(nx) * ny &&
                             std::abs(previous->south_lat_deg - g.south_lat_deg) < 1e-9 &&
                             std::abs(previous->west_lon_deg - g.west_lon_deg) < 1e-9;
  const std::vector<float> pmax = have_previous ? column_max(*previous) : std::vector<float>();
  std::vector<int> label(nx * ny, 0);
  std::vector<std::size_t> stack, members;
  const float base_ft = g.layer_base_ft.empty() ? 0.0f : g.layer_base_ft.front();
  for (std::size_t start = 0; start < nx * ny; ++start) {
    if (label[start] != 0 || cmax[start] < o.threshold_dbz) continue;
    // Flood fill one 8-connected area.
    members.clear();
    stack.assign(1, start);
    label[start] = -1;
    while (!stack.empty()) {
      const std::size_t i = stack.back();
      stack.pop_back();
      members.push_back(i);
      const long r = static_cast<long>(i / nx), c = static_cast<long>(i % nx);
      for (long dr = -1; dr <= 1; ++dr) {
        for (long dc = -1; dc <= 1; ++dc) {
          const long rr = r + dr, cc = c + dc;
          if (rr < 0 || cc < 0 || rr >= static_cast<long>(ny) || cc >= static_cast<long>(nx)) continue;
          const std::size_t j = static_cast<std::size_t>(rr) * nx + static_cast<std::size_t>(cc);
          if (label[j] != 0 || cmax[j] < o.threshold_dbz) continue;
          label[j] = -1;
          stack.push_back(j);
        }
      }
    }
    if (members.size() < o.min_cells) continue;
    datalink::HazardCell cell;
    cell.id = static_cast<std::uint32_t>(set.cells.size() + 1);
    float strongest = kNoEchoDbz;
    std::vector<P2> corners;
    corners.reserve(members.size() * 4);
    for (std::size_t i : members) {
      strongest = std::max(strongest, cmax[i]);
      const double lat = g.south_lat_deg + static_cast<double>(i / nx) * g.cell_lat_deg;
      const double lon = g.west_lon_deg + static_cast<double>(i % nx) * g.cell_lon_deg;
      corners.insert(corners.end(), {{lat, lon}, {lat + g.cell_lat_deg, lon}, {lat, lon + g.cell_lon_deg},
                                     {lat + g.cell_lat_deg, lon + g.cell_lon_deg}});
    }
    std::vector<P2> hull = convex_hull(std::move(corners));
    if (hull.size() < 3) continue;
    // At most 255 vertices: keep an evenly spaced subset (still convex, slightly smaller).
    if (hull.size() > 255) {
      std::vector<P2> fewer;
      for (std::size_t k = 0; k < 255; ++k) fewer.push_back(hull[k * hull.size() / 255]);
      hull = std::move(fewer);
    }
    for (const P2& p : hull) cell.polygon.push_back({p.lat, p.lon});
    cell.intensity = datalink::vip_level(strongest);
    cell.base_ft = base_ft;
    cell.top_ft = std::max(base_ft, estimated_top_ft(cell.intensity));
    if (have_previous) {
      float then_max = kNoEchoDbz;
      std::size_t then_area = 0;
      for (std::size_t i : members) {
        then_max = std::max(then_max, pmax[i]);
        if (pmax[i] >= o.threshold_dbz) ++then_area;
      }
      const double area_change = then_area > 0 ? static_cast<double>(members.size()) / static_cast<double>(then_area) - 1.0 : 1.0;
      if (strongest - then_max >= o.growth_dbz || area_change >= o.growth_area) cell.trend = datalink::HazardTrend::kGrowing;
      else if (then_max - strongest >= o.growth_dbz || area_change <= -o.growth_area) cell.trend = datalink::HazardTrend::kDecaying;
    }
    set.cells.push_back(std::move(cell));
    if (set.cells.size() == 65535) break;
  }
  return set;
}

Result<WeatherProducts> import_weather(const WeatherImportOptions& o, WeatherImportSummary* summary) {
  auto product = read_level3_file(o.nexrad_path);
  if (!product) return product.error();
  auto grid = radar_to_grid(*product, o.grid);
  if (!grid) return make_error(grid.error().code, o.nexrad_path + ": " + grid.error().message);
  WeatherImportSummary s;
  const std::string station = product->wmo_header.size() >= 11 ? product->wmo_header.substr(7, 4) : "radar";
  char buf[160];
  std::snprintf(buf, sizeof buf, "%s %.3f%c %.3f%c product %d %s", station.c_str(), std::abs(product->radar_lat_deg),
                product->radar_lat_deg >= 0 ? 'N' : 'S', std::abs(product->radar_lon_deg),
                product->radar_lon_deg >= 0 ? 'E' : 'W', product->product_code,
                utc(product->volume_scan_time_unix_s).c_str());
  s.radar = buf;
  if (!o.grib_path.empty()) {
    auto winds = read_grib_winds(o.grib_path);
    if (!winds) return winds.error();
    s.wind_cells = add_grib_winds(*grid, *winds);
    s.winds_valid = winds->valid_time;
  }
  std::optional<datalink::WeatherGrid> previous;
  if (!o.previous_nexrad_path.empty()) {
    auto before = read_level3_file(o.previous_nexrad_path);
    if (!before) return before.error();
    auto before_grid = radar_to_grid(*before, o.grid);
    if (!before_grid) return make_error(before_grid.error().code, o.previous_nexrad_path + ": " + before_grid.error().message);
    previous = std::move(*before_grid);
  }
  for (const auto& c : grid->cells) s.max_dbz = std::max(s.max_dbz, c.reflectivity_dbz);
  datalink::HazardSet hazards = extract_hazard_cells(*grid, o.hazards, previous ? &*previous : nullptr);
  if (summary != nullptr) *summary = s;
  return WeatherProducts{std::make_shared<const datalink::WeatherGrid>(std::move(*grid)),
                         std::make_shared<const datalink::HazardSet>(std::move(hazards))};
}

Status write_weather_file(const std::string& path, const datalink::WeatherGrid& grid, const datalink::HazardSet& hazards) {
  auto datagrams = datalink::weather_encode_grid(grid, kDatagramBytes);
  if (datagrams.size() > datalink::kWeatherMaxChunks) {
    return make_error(ErrorCode::kRange, "weather grid needs " + std::to_string(datagrams.size()) + " datagrams, at most " +
                                             std::to_string(datalink::kWeatherMaxChunks));
  }
  auto more = datalink::weather_encode_hazards(hazards, kDatagramBytes);
  datagrams.insert(datagrams.end(), std::make_move_iterator(more.begin()), std::make_move_iterator(more.end()));
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) return make_error(ErrorCode::kIo, "cannot write " + path);
  for (const auto& d : datagrams) out.write(reinterpret_cast<const char*>(d.data()), static_cast<std::streamsize>(d.size()));
  if (!out) return make_error(ErrorCode::kIo, "short write to " + path);
  return {};
}

Result<WeatherProducts> read_weather_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return make_error(ErrorCode::kIo, "cannot read " + path);
  const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  datalink::WeatherReassembler reassembler(4);
  WeatherProducts out;
  std::size_t pos = 0;
  while (pos < bytes.size()) {
    if (bytes.size() - pos < datalink::kWeatherHeaderBytes) {
      return make_error(ErrorCode::kFormat, path + ": " + std::to_string(bytes.size() - pos) + " stray bytes at the end");
    }
    const std::size_t length = (static_cast<std::size_t>(bytes[pos + 12]) << 8) | bytes[pos + 13];
    const std::size_t size = datalink::kWeatherHeaderBytes + length;
    if (size > bytes.size() - pos) return make_error(ErrorCode::kFormat, path + ": datagram at byte " + std::to_string(pos) + " cut short");
    const std::span<const std::uint8_t> datagram(bytes.data() + pos, size);
    auto chunk = datalink::weather_decode_chunk(datagram);
    if (!chunk) return make_error(ErrorCode::kFormat, path + ": byte " + std::to_string(pos) + ": " + chunk.error().detail);
    auto done = reassembler.add(*chunk);
    if (!done) return make_error(ErrorCode::kFormat, path + ": byte " + std::to_string(pos) + ": " + done.error().detail);
    if (done->has_value()) {
      const auto& product = **done;
      if (product.kind == datalink::WeatherKind::kGrid) {
        auto grid = datalink::weather_decode_grid(product.payload, product.sequence);
        if (!grid) return make_error(ErrorCode::kFormat, path + ": grid: " + grid.error().detail);
        out.grid = std::make_shared<const datalink::WeatherGrid>(std::move(grid).value());
      } else {
        auto hazards = datalink::weather_decode_hazards(product.payload, product.sequence);
        if (!hazards) return make_error(ErrorCode::kFormat, path + ": hazard cells: " + hazards.error().detail);
        out.hazards = std::make_shared<const datalink::HazardSet>(std::move(hazards).value());
      }
    }
    pos += size;
  }
  if (!out.grid && !out.hazards) return make_error(ErrorCode::kFormat, path + ": no complete weather product");
  return out;
}

}  // namespace svs::sim
