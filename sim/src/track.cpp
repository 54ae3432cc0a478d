// track.cpp — recorded tracks (svs/sim/track.h).
#include "svs/sim/track.h"
#include "svs/core/units.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <ctime>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>

namespace svs::sim {
namespace {
constexpr double kKtToMps = 0.514444;
constexpr double kG = 9.80665;
constexpr std::size_t kMaxErrors = 8;

std::string trim(std::string s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return {};
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, ',')) out.push_back(trim(field));
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

std::optional<double> number(const std::string& s) {
  if (s.empty()) return std::nullopt;
  double v = 0.0;
  const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || p != s.data() + s.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

// "2024-01-21" + "10:21:30" + "+00:00" -> seconds since the epoch (UTC).
std::optional<double> g1000_time(const std::string& date, const std::string& time, const std::string& offset) {
  int y = 0, mo = 0, d = 0, h = 0, mi = 0, s = 0, oh = 0, om = 0;
  char sign = '+';
  if (std::sscanf(date.c_str(), "%d-%d-%d", &y, &mo, &d) != 3) return std::nullopt;
  if (std::sscanf(time.c_str(), "%d:%d:%d", &h, &mi, &s) != 3) return std::nullopt;
  if (!offset.empty() && std::sscanf(offset.c_str(), "%c%d:%d", &sign, &oh, &om) != 3) return std::nullopt;
  std::tm tm{};
  tm.tm_year = y - 1900;
  tm.tm_mon = mo - 1;
  tm.tm_mday = d;
  tm.tm_hour = h;
  tm.tm_min = mi;
  tm.tm_sec = s;
  const double local = static_cast<double>(timegm(&tm));
  const double off = (sign == '-' ? -1.0 : 1.0) * (oh * 3600.0 + om * 60.0);
  return local - off;
}


double angle_lerp(double a_deg, double b_deg, double t) {
  double d = std::fmod(b_deg - a_deg + 540.0, 360.0) - 180.0;
  return wrap_360(a_deg + d * t);
}

std::optional<double> lerp(const std::optional<double>& a, const std::optional<double>& b, double t) {
  if (a && b) return *a + (*b - *a) * t;
  return a ? a : b;
}

// Fills gaps (nullopt) by linear interpolation in time between neighbours.
void fill_gaps(std::vector<std::optional<double>>& v, const std::vector<TrackSample>& s) {
  std::optional<std::size_t> last;
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (!v[i]) continue;
    if (last && i > *last + 1) {
      for (std::size_t j = *last + 1; j < i; ++j) {
        const double t = (s[j].t_s - s[*last].t_s) / (s[i].t_s - s[*last].t_s);
        v[j] = *v[*last] + (*v[i] - *v[*last]) * t;
      }
    }
    last = i;
  }
}

}  // namespace

std::size_t reject_altitude_outliers(std::vector<std::optional<double>>& alt, double limit_ft, std::size_t half_window) {
  const std::vector<std::optional<double>> original = alt;
  std::size_t rejected = 0;
  std::vector<double> window;
  for (std::size_t i = 0; i < original.size(); ++i) {
    if (!original[i]) continue;
    window.clear();
    const std::size_t lo = i >= half_window ? i - half_window : 0;
    const std::size_t hi = std::min(original.size() - 1, i + half_window);
    for (std::size_t j = lo; j <= hi; ++j) {
      if (original[j]) window.push_back(*original[j]);
    }
    std::nth_element(window.begin(), window.begin() + static_cast<std::ptrdiff_t>(window.size() / 2), window.end());
    const double median = window[window.size() / 2];
    if (std::abs(*original[i] - median) > limit_ft) {
      alt[i].reset();
      ++rejected;
    }
  }
  return rejected;
}

Result<RecordedTrack> parse_track(const std::string& text, TrackFormat format, const std::string& origin) {
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line)) return make_error(ErrorCode::kFormat, origin + ": empty track file");
  const std::vector<std::string> header = split(line);
  std::map<std::string, std::size_t> col;
  for (std::size_t i = 0; i < header.size(); ++i) col[header[i]] = i;
  if (format == TrackFormat::kAuto) {
    if (col.contains("latitude_deg") && col.contains("epoch_s")) format = TrackFormat::kOpenSky;
    else if (col.contains("Latitude") && col.contains("Lcl Time")) format = TrackFormat::kG1000;
    else return make_error(ErrorCode::kFormat, origin + ": not a track CSV we know (need OpenSky columns epoch_s, latitude_deg, ... or a G1000 data log)");
  }
  const std::vector<std::string> required =
      format == TrackFormat::kOpenSky
          ? std::vector<std::string>{"epoch_s", "latitude_deg", "longitude_deg"}
          : std::vector<std::string>{"Lcl Date", "Lcl Time", "UTCOfst", "Latitude", "Longitude"};
  for (const std::string& c : required) {
    if (!col.contains(c)) return make_error(ErrorCode::kFormat, origin + ": header has no column \"" + c + "\"");
  }
  RecordedTrack track;
  track.format = format;
  track.has_attitude = format == TrackFormat::kG1000;
  std::optional<double> t0;
  std::size_t line_no = 1;
  while (std::getline(in, line)) {
    ++line_no;
    if (trim(line).empty()) continue;
    ++track.stats.rows;
    const std::vector<std::string> f = split(line);
    const auto get = [&](const char* name) -> std::string {
      const auto it = col.find(name);
      return it != col.end() && it->second < f.size() ? f[it->second] : std::string();
    };
    TrackSample s;
    std::optional<double> t;
    std::string why;
    if (format == TrackFormat::kOpenSky) {
      t = number(get("epoch_s"));
      s.baro_altitude_ft = number(get("baro_altitude_ft"));
      s.geo_altitude_ft = number(get("geo_altitude_ft"));
      s.ground_speed_kt = number(get("groundspeed_kt"));
      s.track_deg = number(get("track_deg"));
      s.vertical_rate_fpm = number(get("vertical_rate_fpm"));
      const auto lat = number(get("latitude_deg")), lon = number(get("longitude_deg"));
      if (lat && lon) { s.lat_deg = *lat; s.lon_deg = *lon; } else why = "no latitude/longitude";
    } else {
      t = g1000_time(get("Lcl Date"), get("Lcl Time"), get("UTCOfst"));
      s.baro_altitude_ft = number(get("AltB"));
      s.msl_altitude_ft = number(get("AltMSL"));
      s.geo_altitude_ft = number(get("AltGPS"));
      s.ground_speed_kt = number(get("GndSpd"));
      s.track_deg = number(get("TRK"));
      s.vertical_rate_fpm = number(get("VSpd"));
      s.pitch_deg = number(get("Pitch"));
      s.roll_deg = number(get("Roll"));
      s.heading_deg = number(get("HDG"));
      s.ias_kt = number(get("IAS"));
      if (const auto inhg = number(get("BaroA"))) s.baro_hpa = *inhg * 33.8639;
      const auto lat = number(get("Latitude")), lon = number(get("Longitude"));
      if (lat && lon) { s.lat_deg = *lat; s.lon_deg = *lon; } else why = "no latitude/longitude";
    }
    if (!t && why.empty()) why = "no usable time";
    if (why.empty() && (std::abs(s.lat_deg) > 90.0 || std::abs(s.lon_deg) > 180.0)) why = "latitude/longitude out of range";
    if (why.empty() && !t0) t0 = t;
    if (why.empty() && !track.samples.empty() && *t - *t0 < track.samples.back().t_s) why = "time goes backwards";
    if (!why.empty()) {
      ++track.stats.rejected_rows;
      if (track.stats.errors.size() < kMaxErrors) track.stats.errors.push_back(origin + ":" + std::to_string(line_no) + ": " + why);
      continue;
    }
    s.t_s = *t - *t0;
    if (!track.samples.empty() && s.t_s == track.samples.back().t_s) {
      // The G1000 writes some seconds twice; keep the later row.
      ++track.stats.duplicate_times;
      track.samples.back() = s;
      continue;
    }
    track.samples.push_back(s);
  }
  if (track.samples.size() < 2) return make_error(ErrorCode::kFormat, origin + ": fewer than two usable rows");
  // Outliers in each altitude channel, then interpolate over the holes.
  const auto channel = [&](std::optional<double> TrackSample::*m, std::size_t& counter) {
    std::vector<std::optional<double>> v;
    for (const TrackSample& s : track.samples) v.push_back(s.*m);
    counter += reject_altitude_outliers(v);
    fill_gaps(v, track.samples);
    for (std::size_t i = 0; i < v.size(); ++i) track.samples[i].*m = v[i];
  };
  channel(&TrackSample::baro_altitude_ft, track.stats.baro_outliers);
  channel(&TrackSample::geo_altitude_ft, track.stats.geo_outliers);
  channel(&TrackSample::msl_altitude_ft, track.stats.geo_outliers);
  return track;
}

Result<RecordedTrack> read_track(const std::string& path, TrackFormat format) {
  std::ifstream file(path, std::ios::binary);
  if (!file) return make_error(ErrorCode::kIo, "cannot open track " + path);
  std::ostringstream text;
  text << file.rdbuf();
  return parse_track(text.str(), format, path);
}

TrackPlayer::TrackPlayer(const RecordedTrack& track, const terrain::LocalFrame& frame, TerrainHeight terrain)
    : track_(track), frame_(frame), terrain_(std::move(terrain)) {}

AircraftState TrackPlayer::at(double t_s) const {
  const auto& v = track_.samples;
  t_s = std::clamp(t_s, 0.0, track_.duration_s());
  const auto it = std::upper_bound(v.begin(), v.end(), t_s, [](double t, const TrackSample& s) { return t < s.t_s; });
  const std::size_t i1 = std::clamp<std::size_t>(static_cast<std::size_t>(it - v.begin()), 1, v.size() - 1);
  const TrackSample& a = v[i1 - 1];
  const TrackSample& b = v[i1];
  const double t = std::clamp((t_s - a.t_s) / std::max(1e-9, b.t_s - a.t_s), 0.0, 1.0);

  AircraftState s;
  s.t_s = t_s;
  s.position.lat_deg = a.lat_deg + (b.lat_deg - a.lat_deg) * t;
  s.position.lon_deg = a.lon_deg + (b.lon_deg - a.lon_deg) * t;
  // Position altitude: the log's MSL altitude, else geometric (ADS-B), else baro.
  const auto msl = lerp(a.msl_altitude_ft, b.msl_altitude_ft, t);
  const auto geo = lerp(a.geo_altitude_ft, b.geo_altitude_ft, t);
  const auto baro = lerp(a.baro_altitude_ft, b.baro_altitude_ft, t);
  s.position.altitude_ft_msl = msl ? *msl : geo ? *geo : baro.value_or(0.0);
  s.height_ellipsoid_ft = geo.value_or(s.position.altitude_ft_msl);
  s.pressure_altitude_ft = baro.value_or(s.position.altitude_ft_msl);
  s.baro_hpa = lerp(a.baro_hpa, b.baro_hpa, t).value_or(1013.25);
  s.enu = frame_.to_enu({s.position.lat_deg, s.position.lon_deg, 0.0});
  s.enu.z = s.position.altitude_ft_msl * units::kFeetToMetres;

  // Ground track and speed from the positions when the log lacks them.
  const glm::dvec3 pa = frame_.to_enu({a.lat_deg, a.lon_deg, 0.0});
  const glm::dvec3 pb = frame_.to_enu({b.lat_deg, b.lon_deg, 0.0});
  const double dt = std::max(1e-3, b.t_s - a.t_s);
  const double path_track = wrap_360(std::atan2(pb.x - pa.x, pb.y - pa.y) / units::kDeg);
  const double path_speed_kt = std::hypot(pb.x - pa.x, pb.y - pa.y) / dt / kKtToMps;
  s.ground_speed_kt = lerp(a.ground_speed_kt, b.ground_speed_kt, t).value_or(path_speed_kt);
  s.track_deg = a.track_deg && b.track_deg ? angle_lerp(*a.track_deg, *b.track_deg, t) : path_track;
  const double alt_a = a.msl_altitude_ft ? *a.msl_altitude_ft : a.geo_altitude_ft.value_or(a.baro_altitude_ft.value_or(0.0));
  const double alt_b = b.msl_altitude_ft ? *b.msl_altitude_ft : b.geo_altitude_ft.value_or(b.baro_altitude_ft.value_or(0.0));
  s.vs_fpm = lerp(a.vertical_rate_fpm, b.vertical_rate_fpm, t).value_or((alt_b - alt_a) / dt * 60.0);
  const double gs_mps = std::max(1.0, s.ground_speed_kt * kKtToMps);
  s.fpa_deg = std::atan2(s.vs_fpm * units::kFeetToMetres / 60.0, gs_mps) / units::kDeg;
  s.ias_kt = lerp(a.ias_kt, b.ias_kt, t).value_or(s.ground_speed_kt);
  s.tas_kt = s.ias_kt * (1.0 + 0.02 * s.position.altitude_ft_msl / 1000.0);

  if (a.pitch_deg && b.pitch_deg && a.roll_deg && b.roll_deg && a.heading_deg && b.heading_deg) {
    s.pitch_deg = *a.pitch_deg + (*b.pitch_deg - *a.pitch_deg) * t;
    s.roll_deg = *a.roll_deg + (*b.roll_deg - *a.roll_deg) * t;
    s.heading_deg = angle_lerp(*a.heading_deg, *b.heading_deg, t);
  } else {
    // Derived: bank from the turn rate over +-2 samples (coordinated turn), pitch from the path.
    const std::size_t lo = i1 >= 3 ? i1 - 3 : 0;
    const std::size_t hi = std::min(v.size() - 1, i1 + 2);
    const auto track_of = [&](std::size_t i) {
      if (v[i].track_deg) return *v[i].track_deg;
      const std::size_t j = std::min(i + 1, v.size() - 1), k = j == i ? i - 1 : i;
      const glm::dvec3 p0 = frame_.to_enu({v[k].lat_deg, v[k].lon_deg, 0.0});
      const glm::dvec3 p1 = frame_.to_enu({v[j].lat_deg, v[j].lon_deg, 0.0});
      return wrap_360(std::atan2(p1.x - p0.x, p1.y - p0.y) / units::kDeg);
    };
    const double turn = std::fmod(track_of(hi) - track_of(lo) + 540.0, 360.0) - 180.0;
    const double rate = turn * units::kDeg / std::max(1e-3, v[hi].t_s - v[lo].t_s);
    s.roll_deg = std::clamp(std::atan(gs_mps * rate / kG) / units::kDeg, -45.0, 45.0);
    const double ias = std::max(50.0, s.ias_kt);
    s.aoa_deg = 4.0 * (130.0 / ias) * (130.0 / ias);
    s.pitch_deg = s.fpa_deg + s.aoa_deg;
    s.heading_deg = s.track_deg;
  }
  if (terrain_) {
    if (const auto h = terrain_(s.position.lat_deg, s.position.lon_deg)) s.radio_height_ft = s.position.altitude_ft_msl - *h / units::kFeetToMetres;
  }
  return s;
}

}  // namespace svs::sim
