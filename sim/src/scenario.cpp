// scenario.cpp — TOML scenario files (svs/sim/scenario.h, docs/scenarios.md).
#include "svs/sim/scenario.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>
#include <set>
#include <sstream>

#include <toml++/toml.h>

#include "default_scenario.h"  // generated: sim/scenarios/default.toml
#include "svs/terrain/procedural.h"
#include "svs/terrain/runways.h"
#include "svs/core/limits.h"
#include "svs/core/units.h"

namespace svs::sim {
namespace {

std::string where(const toml::node& n, const std::string& origin) {
  const auto& s = n.source().begin;
  return origin + ":" + std::to_string(s.line);
}

class Reader {
 public:
  explicit Reader(std::string origin) : origin_(std::move(origin)) {}

  // Every key of `t` must be one of `allowed` (a typo is an error, not ignored).
  Status check_keys(const toml::table& t, const std::string& table, std::initializer_list<std::string_view> allowed) const {
    for (const auto& [k, v] : t) {
      if (std::find(allowed.begin(), allowed.end(), k.str()) == allowed.end()) {
        return make_error(ErrorCode::kConfig, where(v, origin_) + ": unknown key " +
                                                  (table.empty() ? "" : table + ".") + std::string(k.str()));
      }
    }
    return {};
  }
  Status number(const toml::table& t, std::string_view key, double& out, const std::string& table) const {
    const toml::node* n = t.get(key);
    if (!n) return {};
    if (auto v = n->value<double>()) {
      if (!std::isfinite(*v)) return make_error(ErrorCode::kConfig, where(*n, origin_) + ": " + name(table, key) + " is not finite");
      out = *v;
      return {};
    }
    return make_error(ErrorCode::kConfig, where(*n, origin_) + ": " + name(table, key) + " must be a number");
  }
  Status text(const toml::table& t, std::string_view key, std::string& out, const std::string& table) const {
    const toml::node* n = t.get(key);
    if (!n) return {};
    if (auto v = n->value<std::string>()) {
      out = *v;
      return {};
    }
    return make_error(ErrorCode::kConfig, where(*n, origin_) + ": " + name(table, key) + " must be a string");
  }
  Status boolean(const toml::table& t, std::string_view key, bool& out, const std::string& table) const {
    const toml::node* n = t.get(key);
    if (!n) return {};
    if (auto v = n->value<bool>()) {
      out = *v;
      return {};
    }
    return make_error(ErrorCode::kConfig, where(*n, origin_) + ": " + name(table, key) + " must be true or false");
  }
  Error range(const toml::table& t, std::string_view key, const std::string& table, const std::string& why) const {
    const toml::node* n = t.get(key);
    return make_error(ErrorCode::kConfig, (n ? where(*n, origin_) : origin_) + ": " + name(table, key) + " " + why);
  }
  const std::string& origin() const { return origin_; }

 private:
  static std::string name(const std::string& table, std::string_view key) {
    return table.empty() ? std::string(key) : table + "." + std::string(key);
  }
  std::string origin_;
};

#define SVS_TRY(expr)                       \
  do {                                      \
    if (Status s_ = (expr); !s_) return s_.error(); \
  } while (0)

// Tables of tables ([[speeds]]) as a list; a plain table is an error.
Result<std::vector<const toml::table*>> table_array(const toml::table& root, std::string_view key, const Reader& r) {
  std::vector<const toml::table*> out;
  const toml::node* n = root.get(key);
  if (!n) return out;
  const toml::array* a = n->as_array();
  if (!a) return make_error(ErrorCode::kConfig, where(*n, r.origin()) + ": " + std::string(key) + " must be an array of tables ([[" + std::string(key) + "]])");
  for (const auto& e : *a) {
    const toml::table* t = e.as_table();
    if (!t) return make_error(ErrorCode::kConfig, where(e, r.origin()) + ": " + std::string(key) + " entries must be tables");
    out.push_back(t);
  }
  return out;
}

const toml::table* sub_table(const toml::table& root, std::string_view key) {
  const toml::node* n = root.get(key);
  return n ? n->as_table() : nullptr;
}

std::optional<FailureKind> failure_from_name(std::string_view s) {
  if (s == "attitude") return FailureKind::kAttitude;
  if (s == "heading") return FailureKind::kHeading;
  if (s == "altitude") return FailureKind::kAltitude;
  if (s == "gps_stale") return FailureKind::kGpsStale;
  if (s == "can_silent") return FailureKind::kCanSilent;
  if (s == "garbage") return FailureKind::kGarbage;
  return std::nullopt;
}

std::optional<StreamGroup> group_from_name(std::string_view s) {
  if (s == "attitude") return StreamGroup::kAttitude;
  if (s == "air_data") return StreamGroup::kAirData;
  if (s == "gps") return StreamGroup::kGps;
  if (s == "all") return StreamGroup::kAll;
  if (s == "heartbeat") return StreamGroup::kHeartbeat;
  if (s == "ownship") return StreamGroup::kOwnship;
  if (s == "ahrs") return StreamGroup::kAhrs;
  if (s == "weather") return StreamGroup::kWeather;
  return std::nullopt;
}

// Which groups each protocol can carry (what its encoder in transmitter.cpp sends).
bool protocol_carries(datalink::Protocol p, StreamGroup g) {
  using datalink::Protocol;
  switch (p) {
    case Protocol::kCanAerospace:
    case Protocol::kCanFix: return g == StreamGroup::kAttitude || g == StreamGroup::kAirData || g == StreamGroup::kGps;
    case Protocol::kXPlane:
    case Protocol::kFlightGear:
    case Protocol::kFlightGearNative: return g == StreamGroup::kAll;
    case Protocol::kGdl90: return g == StreamGroup::kHeartbeat || g == StreamGroup::kOwnship || g == StreamGroup::kAhrs;
    case Protocol::kWeather: return g == StreamGroup::kWeather;
    case Protocol::kXPlaneRref: return false;  // sent on subscription only, which a scenario's streams do not model
  }
  return false;
}

Status parse_runway(const toml::table& t, Scenario& sc, const Reader& r) {
  const std::string T = "runway";
  SVS_TRY(r.check_keys(t, T, {"csv", "airport", "ident", "lat_deg", "lon_deg", "elevation_ft", "heading_true_deg",
                              "length_m", "width_m", "procedural_site"}));
  RunwaySpec& rw = sc.runway;
  std::string csv;
  bool procedural_site = false;
  SVS_TRY(r.text(t, "csv", csv, T));
  SVS_TRY(r.text(t, "airport", rw.airport, T));
  SVS_TRY(r.text(t, "ident", rw.ident, T));
  SVS_TRY(r.boolean(t, "procedural_site", procedural_site, T));
  SVS_TRY(r.number(t, "length_m", rw.length_m, T));
  SVS_TRY(r.number(t, "width_m", rw.width_m, T));
  const bool inline_position = t.contains("lat_deg") || t.contains("lon_deg");
  if (static_cast<int>(!csv.empty()) + static_cast<int>(procedural_site) + static_cast<int>(inline_position) != 1) {
    return make_error(ErrorCode::kConfig, r.origin() + ": [runway] needs exactly one of csv (+ airport, ident), "
                                                       "procedural_site = true, or lat_deg/lon_deg/elevation_ft/heading_true_deg");
  }
  if (!csv.empty()) {
    auto table = terrain::read_runways_csv(sc.resolve(csv).string());
    if (!table) return table.error();
    auto found = table->find(rw.airport, rw.ident);
    if (!found) return make_error(ErrorCode::kConfig, r.origin() + ": runway " + rw.airport + " " + rw.ident + " is not in " + csv);
    const auto& [runway, end] = *found;
    rw.lat_deg = end.lat_deg;
    rw.lon_deg = end.lon_deg;
    rw.elevation_ft = end.elevation_ft;
    rw.heading_true_deg = end.heading_true_deg;
    if (!t.contains("length_m") && runway.length_ft > 0) rw.length_m = runway.length_ft / units::kMetresToFeet;
    if (!t.contains("width_m") && runway.width_ft > 0) rw.width_m = runway.width_ft / units::kMetresToFeet;
  } else if (procedural_site) {
    if (!sc.terrain.procedural()) return make_error(ErrorCode::kConfig, r.origin() + ": runway.procedural_site needs terrain.dem = \"procedural\"");
    terrain::ProceduralParams p;
    p.seed = sc.terrain.procedural_seed;
    p.lat_center_deg = sc.terrain.procedural_lat_deg;
    p.lon_center_deg = sc.terrain.procedural_lon_deg;
    const terrain::ProceduralRunwaySite site = terrain::procedural_runway_site(p);
    // The site is the runway's centre; the landing threshold is half a length before it.
    rw.heading_true_deg = site.heading_true_deg;
    RunwaySpec centre = rw;
    centre.lat_deg = site.lat_deg;
    centre.lon_deg = site.lon_deg;
    std::tie(rw.lat_deg, rw.lon_deg) = offset_from_threshold(centre, rw.length_m / 2.0, 0.0);
    rw.elevation_ft = site.elevation_m * units::kMetresToFeet;
  } else {
    for (const char* key : {"lat_deg", "lon_deg", "elevation_ft", "heading_true_deg"}) {
      if (!t.contains(key)) return make_error(ErrorCode::kConfig, r.origin() + ": runway." + key + " is required with an inline runway");
    }
    SVS_TRY(r.number(t, "lat_deg", rw.lat_deg, T));
    SVS_TRY(r.number(t, "lon_deg", rw.lon_deg, T));
    SVS_TRY(r.number(t, "elevation_ft", rw.elevation_ft, T));
    SVS_TRY(r.number(t, "heading_true_deg", rw.heading_true_deg, T));
    if (std::abs(rw.lat_deg) > 89.0) return r.range(t, "lat_deg", T, "must be within -89..89");
    if (std::abs(rw.lon_deg) > 180.0) return r.range(t, "lon_deg", T, "must be within -180..180");
    if (rw.heading_true_deg < 0.0 || rw.heading_true_deg >= 360.0) return r.range(t, "heading_true_deg", T, "must be within 0..360");
  }
  if (rw.length_m <= 0.0 || rw.width_m <= 0.0) return r.range(t, "length_m", T, "and width_m must be positive");
  return {};
}

Status parse_approach(const toml::table& t, Scenario& sc, const Reader& r) {
  const std::string T = "approach";
  SVS_TRY(r.check_keys(t, T, {"kind", "glideslope_deg", "threshold_crossing_height_ft", "final_nm", "intermediate_nm",
                              "intercept_deg", "turn_bank_deg", "track_file", "track_format", "track_start_s"}));
  ApproachSpec& a = sc.approach;
  std::string kind = "straight_in", format = "auto";
  SVS_TRY(r.text(t, "kind", kind, T));
  if (kind == "straight_in") a.kind = ApproachKind::kStraightIn;
  else if (kind == "track") a.kind = ApproachKind::kTrack;
  else return r.range(t, "kind", T, "must be \"straight_in\" or \"track\"");
  SVS_TRY(r.number(t, "glideslope_deg", a.glideslope_deg, T));
  SVS_TRY(r.number(t, "threshold_crossing_height_ft", a.threshold_crossing_height_ft, T));
  SVS_TRY(r.number(t, "final_nm", a.final_nm, T));
  SVS_TRY(r.number(t, "intermediate_nm", a.intermediate_nm, T));
  SVS_TRY(r.number(t, "intercept_deg", a.intercept_deg, T));
  SVS_TRY(r.number(t, "turn_bank_deg", a.turn_bank_deg, T));
  SVS_TRY(r.text(t, "track_file", a.track_file, T));
  SVS_TRY(r.text(t, "track_format", format, T));
  SVS_TRY(r.number(t, "track_start_s", a.track_start_s, T));
  if (format == "auto") a.track_format = TrackFormat::kAuto;
  else if (format == "opensky") a.track_format = TrackFormat::kOpenSky;
  else if (format == "g1000") a.track_format = TrackFormat::kG1000;
  else return r.range(t, "track_format", T, "must be \"auto\", \"opensky\" or \"g1000\"");
  if (a.glideslope_deg < 1.0 || a.glideslope_deg > 8.0) return r.range(t, "glideslope_deg", T, "must be within 1..8");
  if (a.final_nm < 0.5 || a.final_nm > 30.0) return r.range(t, "final_nm", T, "must be within 0.5..30");
  if (a.intermediate_nm < 0.0 || a.intermediate_nm > 30.0) return r.range(t, "intermediate_nm", T, "must be within 0..30");
  if (std::abs(a.intercept_deg) > 120.0) return r.range(t, "intercept_deg", T, "must be within -120..120");
  if (a.turn_bank_deg < 5.0 || a.turn_bank_deg > 35.0) return r.range(t, "turn_bank_deg", T, "must be within 5..35");
  if (a.kind == ApproachKind::kTrack && a.track_file.empty()) return r.range(t, "track_file", T, "is required when kind = \"track\"");
  return {};
}

}  // namespace

const char* to_string(FailureKind k) {
  switch (k) {
    case FailureKind::kAttitude: return "attitude";
    case FailureKind::kHeading: return "heading";
    case FailureKind::kAltitude: return "altitude";
    case FailureKind::kGpsStale: return "gps_stale";
    case FailureKind::kCanSilent: return "can_silent";
    case FailureKind::kGarbage: return "garbage";
  }
  return "?";
}

const char* to_string(StreamGroup g) {
  switch (g) {
    case StreamGroup::kAttitude: return "attitude";
    case StreamGroup::kAirData: return "air_data";
    case StreamGroup::kGps: return "gps";
    case StreamGroup::kAll: return "all";
    case StreamGroup::kHeartbeat: return "heartbeat";
    case StreamGroup::kOwnship: return "ownship";
    case StreamGroup::kAhrs: return "ahrs";
    case StreamGroup::kWeather: return "weather";
  }
  return "?";
}

Result<std::vector<StreamSpec>> datalink_profile(std::string_view name, double weather_period_s) {
  using datalink::Protocol;
  std::vector<StreamSpec> s;
  if (name == "can" || name == "canfix") {
    const Protocol p = name == "can" ? Protocol::kCanAerospace : Protocol::kCanFix;
    s = {{p, StreamGroup::kAttitude, 50.0}, {p, StreamGroup::kAirData, 20.0}, {p, StreamGroup::kGps, 5.0}};
  } else if (name == "udp") {
    s = {{Protocol::kXPlane, StreamGroup::kAll, 20.0}};
  } else {
    return make_error(ErrorCode::kConfig, "datalink.profile must be \"udp\", \"can\" or \"canfix\", not \"" + std::string(name) + "\"");
  }
  s.push_back({Protocol::kGdl90, StreamGroup::kHeartbeat, 1.0});
  s.push_back({Protocol::kGdl90, StreamGroup::kOwnship, 1.0});
  s.push_back({Protocol::kGdl90, StreamGroup::kAhrs, 5.0});
  s.push_back({Protocol::kWeather, StreamGroup::kWeather, 1.0 / weather_period_s});
  return s;
}

std::pair<double, double> offset_from_threshold(const RunwaySpec& rw, double along_m, double right_m) {
  const double k = std::numbers::pi / 180.0;
  const double c = rw.heading_true_deg * k;
  // Back along the course is -(sin c, cos c); right of the course (facing the runway) is (cos c, -sin c).
  const double east = -along_m * std::sin(c) + right_m * std::cos(c);
  const double north = -along_m * std::cos(c) - right_m * std::sin(c);
  return {rw.lat_deg + north / 111132.954, rw.lon_deg + east / (111319.49 * std::cos(rw.lat_deg * k))};
}

std::filesystem::path Scenario::resolve(const std::string& relative) const {
  const std::filesystem::path p(relative);
  return p.is_absolute() || base_dir.empty() ? p : base_dir / p;
}

std::string_view default_scenario_toml() { return kDefaultScenarioToml; }

Result<Scenario> parse_scenario(std::string_view toml_text, const std::filesystem::path& base_dir, const std::string& origin) {
  toml::table root;
  try {
    root = toml::parse(toml_text, origin);
  } catch (const toml::parse_error& e) {
    return make_error(ErrorCode::kConfig, origin + ":" + std::to_string(e.source().begin.line) + ": " + std::string(e.description()));
  }
  const Reader r(origin);
  Scenario sc;
  sc.base_dir = base_dir;
  SVS_TRY(r.check_keys(root, "", {"name", "description", "duration_s", "seed", "frame_rate_hz", "width_px", "height_px",
                                  "terrain", "runway", "approach", "speeds", "wind", "weather", "failures", "datalink",
                                  "capture", "checks"}));
  SVS_TRY(r.text(root, "name", sc.name, ""));
  SVS_TRY(r.text(root, "description", sc.description, ""));
  SVS_TRY(r.number(root, "duration_s", sc.duration_s, ""));
  SVS_TRY(r.number(root, "frame_rate_hz", sc.frame_rate_hz, ""));
  double seed = 1, width = sc.width_px, height = sc.height_px;
  SVS_TRY(r.number(root, "seed", seed, ""));
  SVS_TRY(r.number(root, "width_px", width, ""));
  SVS_TRY(r.number(root, "height_px", height, ""));
  if (seed < 0 || seed != std::floor(seed)) return r.range(root, "seed", "", "must be a whole number >= 0");
  sc.seed = static_cast<std::uint64_t>(seed);
  if (width < 64 || width > 8192 || height < 64 || height > 8192) return r.range(root, "width_px", "", "and height_px must be within 64..8192");
  if (width * height > static_cast<double>(limits::kMaxImagePixels)) {
    return r.range(root, "width_px", "", "x height_px must be at most " + std::to_string(limits::kMaxImagePixels) +
                                             " pixels (the image size limit, e.g. 4096x4096)");
  }
  sc.width_px = static_cast<int>(width);
  sc.height_px = static_cast<int>(height);
  if (sc.duration_s < 0.0 || sc.duration_s > 3600.0) return r.range(root, "duration_s", "", "must be within 0..3600");
  if (sc.frame_rate_hz < 1.0 || sc.frame_rate_hz > 240.0) return r.range(root, "frame_rate_hz", "", "must be within 1..240");
  if (sc.name.empty()) sc.name = origin;

  const toml::table* terrain = sub_table(root, "terrain");
  if (!terrain) return make_error(ErrorCode::kConfig, origin + ": [terrain] is required (dem = \"path\" or \"procedural\")");
  SVS_TRY(r.check_keys(*terrain, "terrain", {"dem", "procedural_seed", "procedural_lat_deg", "procedural_lon_deg"}));
  SVS_TRY(r.text(*terrain, "dem", sc.terrain.dem, "terrain"));
  double pseed = 1;
  SVS_TRY(r.number(*terrain, "procedural_seed", pseed, "terrain"));
  SVS_TRY(r.number(*terrain, "procedural_lat_deg", sc.terrain.procedural_lat_deg, "terrain"));
  SVS_TRY(r.number(*terrain, "procedural_lon_deg", sc.terrain.procedural_lon_deg, "terrain"));
  sc.terrain.procedural_seed = static_cast<std::uint32_t>(std::clamp(pseed, 0.0, 4294967295.0));
  if (sc.terrain.dem.empty()) return r.range(*terrain, "dem", "terrain", "is required");
  if (!sc.terrain.procedural()) sc.terrain.dem = sc.resolve(sc.terrain.dem).string();

  const toml::table* runway = sub_table(root, "runway");
  if (!runway) return make_error(ErrorCode::kConfig, origin + ": [runway] is required");
  SVS_TRY(parse_runway(*runway, sc, r));
  if (const toml::table* a = sub_table(root, "approach")) SVS_TRY(parse_approach(*a, sc, r));
  if (!sc.approach.track_file.empty()) sc.approach.track_file = sc.resolve(sc.approach.track_file).string();

  auto speeds = table_array(root, "speeds", r);
  if (!speeds) return speeds.error();
  for (const toml::table* t : *speeds) {
    SVS_TRY(r.check_keys(*t, "speeds", {"distance_nm", "ias_kt"}));
    SpeedPoint p;
    SVS_TRY(r.number(*t, "distance_nm", p.distance_nm, "speeds"));
    SVS_TRY(r.number(*t, "ias_kt", p.ias_kt, "speeds"));
    if (p.ias_kt < 40.0 || p.ias_kt > 400.0) return r.range(*t, "ias_kt", "speeds", "must be within 40..400");
    sc.speeds.push_back(p);
  }
  if (sc.speeds.empty()) sc.speeds = {{0.0, 130.0}};
  std::sort(sc.speeds.begin(), sc.speeds.end(), [](const SpeedPoint& a, const SpeedPoint& b) { return a.distance_nm < b.distance_nm; });

  if (const toml::table* w = sub_table(root, "wind")) {
    SVS_TRY(r.check_keys(*w, "wind", {"from_deg", "speed_kt", "turbulence_mps", "layers"}));
    SVS_TRY(r.number(*w, "from_deg", sc.wind.from_deg, "wind"));
    SVS_TRY(r.number(*w, "speed_kt", sc.wind.speed_kt, "wind"));
    SVS_TRY(r.number(*w, "turbulence_mps", sc.wind.turbulence_mps, "wind"));
    auto layers = table_array(*w, "layers", r);
    if (!layers) return layers.error();
    for (const toml::table* t : *layers) {
      SVS_TRY(r.check_keys(*t, "wind.layers", {"altitude_ft", "from_deg", "speed_kt"}));
      WindLayer l;
      SVS_TRY(r.number(*t, "altitude_ft", l.altitude_ft, "wind.layers"));
      SVS_TRY(r.number(*t, "from_deg", l.from_deg, "wind.layers"));
      SVS_TRY(r.number(*t, "speed_kt", l.speed_kt, "wind.layers"));
      if (l.speed_kt < 0.0 || l.speed_kt > 200.0) return r.range(*t, "speed_kt", "wind.layers", "must be within 0..200");
      sc.wind.layers.push_back(l);
    }
    std::sort(sc.wind.layers.begin(), sc.wind.layers.end(),
              [](const WindLayer& a, const WindLayer& b) { return a.altitude_ft < b.altitude_ft; });
    if (sc.wind.speed_kt < 0.0 || sc.wind.speed_kt > 200.0) return r.range(*w, "speed_kt", "wind", "must be within 0..200");
    if (sc.wind.turbulence_mps < 0.0 || sc.wind.turbulence_mps > 15.0) return r.range(*w, "turbulence_mps", "wind", "must be within 0..15");
  }

  if (const toml::table* w = sub_table(root, "weather")) {
    SVS_TRY(r.check_keys(*w, "weather", {"period_s", "cells"}));
    SVS_TRY(r.number(*w, "period_s", sc.weather_period_s, "weather"));
    if (sc.weather_period_s < 0.5 || sc.weather_period_s > 600.0) return r.range(*w, "period_s", "weather", "must be within 0.5..600");
    auto cells = table_array(*w, "cells", r);
    if (!cells) return cells.error();
    if (cells->size() > limits::kMaxWeatherCells) {
      return make_error(ErrorCode::kConfig, origin + ": weather.cells: " + std::to_string(cells->size()) +
                                                " cells is over the limit of " + std::to_string(limits::kMaxWeatherCells) +
                                                " weather cells a scenario may have");
    }
    for (const toml::table* t : *cells) {
      const std::string T = "weather.cells";
      SVS_TRY(r.check_keys(*t, T, {"name", "lat_deg", "lon_deg", "along_nm", "right_nm", "radius_nm", "peak_dbz",
                                   "growth_dbz_per_min", "motion_from_deg", "motion_kt", "base_ft", "top_ft"}));
      WeatherCellSpec c;
      SVS_TRY(r.text(*t, "name", c.name, T));
      const bool absolute = t->contains("lat_deg") || t->contains("lon_deg");
      const bool relative = t->contains("along_nm") || t->contains("right_nm");
      if (absolute == relative) return make_error(ErrorCode::kConfig, where(*t, origin) + ": a weather cell needs lat_deg/lon_deg or along_nm/right_nm");
      if (absolute) {
        SVS_TRY(r.number(*t, "lat_deg", c.lat_deg, T));
        SVS_TRY(r.number(*t, "lon_deg", c.lon_deg, T));
      } else {
        double along = 0, right = 0;
        SVS_TRY(r.number(*t, "along_nm", along, T));
        SVS_TRY(r.number(*t, "right_nm", right, T));
        std::tie(c.lat_deg, c.lon_deg) = offset_from_threshold(sc.runway, along * units::kMetresPerNm, right * units::kMetresPerNm);
      }
      SVS_TRY(r.number(*t, "radius_nm", c.radius_nm, T));
      SVS_TRY(r.number(*t, "peak_dbz", c.peak_dbz, T));
      SVS_TRY(r.number(*t, "growth_dbz_per_min", c.growth_dbz_per_min, T));
      SVS_TRY(r.number(*t, "motion_from_deg", c.motion_from_deg, T));
      SVS_TRY(r.number(*t, "motion_kt", c.motion_kt, T));
      SVS_TRY(r.number(*t, "base_ft", c.base_ft, T));
      SVS_TRY(r.number(*t, "top_ft", c.top_ft, T));
      if (c.radius_nm <= 0.05 || c.radius_nm > 50.0) return r.range(*t, "radius_nm", T, "must be within 0.05..50");
      if (c.peak_dbz < 0.0 || c.peak_dbz > 80.0) return r.range(*t, "peak_dbz", T, "must be within 0..80");
      if (c.top_ft <= c.base_ft) return r.range(*t, "top_ft", T, "must be above base_ft");
      sc.weather_cells.push_back(c);
    }
  }

  auto failures = table_array(root, "failures", r);
  if (!failures) return failures.error();
  for (const toml::table* t : *failures) {
    const std::string T = "failures";
    SVS_TRY(r.check_keys(*t, T, {"kind", "at_s", "duration_s", "rate_hz", "protocol"}));
    FailureSpec f;
    std::string kind, protocol;
    SVS_TRY(r.text(*t, "kind", kind, T));
    const auto k = failure_from_name(kind);
    if (!k) return r.range(*t, "kind", T, "must be attitude, heading, altitude, gps_stale, can_silent or garbage");
    f.kind = *k;
    SVS_TRY(r.number(*t, "at_s", f.at_s, T));
    SVS_TRY(r.number(*t, "duration_s", f.duration_s, T));
    SVS_TRY(r.number(*t, "rate_hz", f.rate_hz, T));
    SVS_TRY(r.text(*t, "protocol", protocol, T));
    if (!protocol.empty()) {
      f.protocol = datalink::protocol_from_name(protocol);
      if (!f.protocol) return r.range(*t, "protocol", T, "is not a protocol we send (" + datalink::protocol_name_list(false) + ", " + datalink::protocol_name_list(true) + ")");
    }
    if (f.at_s < 0.0) return r.range(*t, "at_s", T, "must be >= 0");
    if (f.duration_s <= 0.0) return r.range(*t, "duration_s", T, "must be > 0");
    if (f.rate_hz <= 0.0 || f.rate_hz > 1000.0) return r.range(*t, "rate_hz", T, "must be within 0..1000");
    sc.failures.push_back(f);
  }

  std::string profile = "udp";
  const toml::table* dl = sub_table(root, "datalink");
  if (dl) {
    SVS_TRY(r.check_keys(*dl, "datalink", {"profile", "node_id", "streams"}));
    SVS_TRY(r.text(*dl, "profile", profile, "datalink"));
    double node = 1;
    SVS_TRY(r.number(*dl, "node_id", node, "datalink"));
    if (node < 1 || node > 255) return r.range(*dl, "node_id", "datalink", "must be within 1..255");
    sc.datalink.node_id = static_cast<std::uint8_t>(node);
  }
  auto streams = dl ? table_array(*dl, "streams", r) : Result<std::vector<const toml::table*>>(std::vector<const toml::table*>{});
  if (!streams) return streams.error();
  if (streams->empty()) {
    auto p = datalink_profile(profile, sc.weather_period_s);
    if (!p) return make_error(ErrorCode::kConfig, origin + ": " + p.error().message);
    sc.datalink.streams = std::move(*p);
  }
  for (const toml::table* t : *streams) {
    const std::string T = "datalink.streams";
    SVS_TRY(r.check_keys(*t, T, {"protocol", "group", "rate_hz"}));
    std::string protocol, group;
    StreamSpec s;
    SVS_TRY(r.text(*t, "protocol", protocol, T));
    SVS_TRY(r.text(*t, "group", group, T));
    SVS_TRY(r.number(*t, "rate_hz", s.rate_hz, T));
    const auto p = datalink::protocol_from_name(protocol);
    if (!p) return r.range(*t, "protocol", T, "is not a protocol we send");
    const auto g = group_from_name(group);
    if (!g) return r.range(*t, "group", T, "must be attitude, air_data, gps, all, heartbeat, ownship, ahrs or weather");
    if (!protocol_carries(*p, *g)) return r.range(*t, "group", T, std::string("\"") + group + "\" is not something " + protocol + " carries");
    if (s.rate_hz <= 0.0 || s.rate_hz > 1000.0) return r.range(*t, "rate_hz", T, "must be within 0..1000");
    s.protocol = *p;
    s.group = *g;
    sc.datalink.streams.push_back(s);
  }

  if (const toml::table* c = sub_table(root, "capture")) {
    SVS_TRY(r.check_keys(*c, "capture", {"at_s", "every_s", "contact_sheet_frames"}));
    SVS_TRY(r.number(*c, "every_s", sc.capture.every_s, "capture"));
    double n = sc.capture.contact_sheet_frames;
    SVS_TRY(r.number(*c, "contact_sheet_frames", n, "capture"));
    if (n < 1 || n > 64) return r.range(*c, "contact_sheet_frames", "capture", "must be within 1..64");
    sc.capture.contact_sheet_frames = static_cast<int>(n);
    if (const toml::node* at = c->get("at_s")) {
      const toml::array* a = at->as_array();
      if (!a) return r.range(*c, "at_s", "capture", "must be an array of seconds");
      for (const auto& e : *a) {
        const auto v = e.value<double>();
        if (!v || *v < 0.0) return r.range(*c, "at_s", "capture", "entries must be numbers >= 0");
        sc.capture.at_s.push_back(*v);
      }
    }
    if (sc.capture.every_s < 0.0) return r.range(*c, "every_s", "capture", "must be >= 0");
  }
  if (const toml::table* c = sub_table(root, "checks")) {
    SVS_TRY(r.check_keys(*c, "checks", {"max_latency_ms"}));
    SVS_TRY(r.number(*c, "max_latency_ms", sc.checks.max_latency_ms, "checks"));
  }
  return sc;
}

Result<Scenario> load_scenario(const std::string& path_or_name) {
  if (path_or_name == "default") return parse_scenario(kDefaultScenarioToml, {}, "default");
  std::ifstream file(path_or_name, std::ios::binary);
  if (!file) return make_error(ErrorCode::kIo, "cannot open scenario " + path_or_name);
  std::ostringstream text;
  text << file.rdbuf();
  return parse_scenario(text.str(), std::filesystem::path(path_or_name).parent_path(), path_or_name);
}

}  // namespace svs::sim
