// runways.cpp — OurAirports runways.csv reader (svs/terrain/runways.h).
#include "svs/terrain/runways.h"

#include <array>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>
#include <system_error>

#include "svs/core/limits.h"

namespace svs::terrain {
namespace {

constexpr std::size_t kMaxErrorsKept = 8;

// RFC 4180 fields of one line: quoted fields may hold commas and "" escapes.
std::vector<std::string> split_csv_line(std::string_view line) {
  std::vector<std::string> fields(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        fields.back() += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        fields.back() += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      fields.emplace_back();
    } else if (c != '\r') {
      fields.back() += c;
    }
  }
  return fields;
}

std::optional<double> parse_number(std::string_view s) {
  while (!s.empty() && s.front() == ' ') s.remove_prefix(1);
  while (!s.empty() && s.back() == ' ') s.remove_suffix(1);
  if (s.empty()) return std::nullopt;
  double v = 0.0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

// Initial true bearing from a to b on the sphere: good to well under 0.1° over a runway.
double bearing_deg(double lat1, double lon1, double lat2, double lon2) {
  constexpr double k = std::numbers::pi / 180.0;
  const double y = std::sin((lon2 - lon1) * k) * std::cos(lat2 * k);
  const double x = std::cos(lat1 * k) * std::sin(lat2 * k) - std::sin(lat1 * k) * std::cos(lat2 * k) * std::cos((lon2 - lon1) * k);
  return std::fmod(std::atan2(y, x) / k + 360.0, 360.0);
}

}  // namespace

std::optional<std::pair<Runway, RunwayEnd>> RunwayTable::find(std::string_view airport, std::string_view ident) const {
  for (const Runway& r : runways) {
    if (r.airport != airport) continue;
    if (r.le.ident == ident) return std::pair{r, r.le};
    if (r.he.ident == ident) return std::pair{r, r.he};
  }
  return std::nullopt;
}

Result<RunwayTable> parse_runways_csv(std::string_view text) {
  std::istringstream in{std::string(text)};
  std::string line;
  if (!std::getline(in, line)) return make_error(ErrorCode::kFormat, "runways CSV: empty file");
  const std::vector<std::string> header = split_csv_line(line);
  std::map<std::string, std::size_t> column;
  for (std::size_t i = 0; i < header.size(); ++i) column[header[i]] = i;
  static constexpr std::array kRequired = {"airport_ident", "le_ident", "le_latitude_deg", "le_longitude_deg",
                                           "he_ident", "he_latitude_deg", "he_longitude_deg"};
  for (const char* name : kRequired) {
    if (!column.contains(name)) {
      return make_error(ErrorCode::kFormat, std::string("runways CSV: header has no column \"") + name + "\"");
    }
  }
  RunwayTable table;
  std::size_t line_no = 1;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty() || line == "\r") continue;
    if (++table.rows > limits::kMaxRunwayRows) {
      return make_error(ErrorCode::kRange, "runways CSV: more than " + std::to_string(limits::kMaxRunwayRows) +
                                               " rows (the runway rows limit; OurAirports' whole world has about 47,000)");
    }
    const std::vector<std::string> f = split_csv_line(line);
    std::string why;
    const auto text_of = [&](const char* name) -> std::string {
      const auto it = column.find(name);
      return it != column.end() && it->second < f.size() ? f[it->second] : std::string();
    };
    const auto number_of = [&](const char* name, bool required) -> double {
      const std::string s = text_of(name);
      const auto v = parse_number(s);
      if (!v && (required || !s.empty()) && why.empty()) why = std::string(name) + ": not a number";
      return v.value_or(0.0);
    };
    if (f.size() != header.size()) {
      why = "has " + std::to_string(f.size()) + " fields, header has " + std::to_string(header.size());
    }
    Runway r;
    r.airport = text_of("airport_ident");
    r.length_ft = number_of("length_ft", false);
    r.width_ft = number_of("width_ft", false);
    r.surface = text_of("surface");
    r.lighted = text_of("lighted") == "1";
    r.closed = text_of("closed") == "1";
    const auto read_end = [&](const char* prefix) {
      const std::string p(prefix);
      RunwayEnd e;
      e.ident = text_of((p + "ident").c_str());
      e.lat_deg = number_of((p + "latitude_deg").c_str(), true);
      e.lon_deg = number_of((p + "longitude_deg").c_str(), true);
      e.elevation_ft = number_of((p + "elevation_ft").c_str(), false);
      e.heading_true_deg = number_of((p + "heading_degT").c_str(), false);
      e.displaced_threshold_ft = number_of((p + "displaced_threshold_ft").c_str(), false);
      return e;
    };
    r.le = read_end("le_");
    r.he = read_end("he_");
    if (why.empty() && (std::abs(r.le.lat_deg) > 90 || std::abs(r.he.lat_deg) > 90 || std::abs(r.le.lon_deg) > 180 ||
                        std::abs(r.he.lon_deg) > 180)) {
      why = "threshold outside -90..90 / -180..180";
    }
    if (why.empty() && r.airport.empty()) why = "airport_ident: empty";
    if (!why.empty()) {
      ++table.rejected;
      if (table.errors.size() < kMaxErrorsKept) table.errors.push_back("line " + std::to_string(line_no) + ": " + why);
      continue;
    }
    // Heading columns are often empty (e.g. PHLI 03/21's he end): use the geometry.
    if (text_of("le_heading_degT").empty()) r.le.heading_true_deg = bearing_deg(r.le.lat_deg, r.le.lon_deg, r.he.lat_deg, r.he.lon_deg);
    if (text_of("he_heading_degT").empty()) r.he.heading_true_deg = bearing_deg(r.he.lat_deg, r.he.lon_deg, r.le.lat_deg, r.le.lon_deg);
    table.runways.push_back(std::move(r));
  }
  return table;
}

Result<RunwayTable> read_runways_csv(const std::string& path) {
  std::error_code ec;
  const std::uintmax_t bytes = std::filesystem::file_size(path, ec);
  if (!ec && bytes > limits::kMaxRunwayFileBytes) {
    return make_error(ErrorCode::kRange, path + ": " + std::to_string(bytes) + " bytes is over the runways file limit of " +
                                             std::to_string(limits::kMaxRunwayFileBytes) + " bytes");
  }
  std::ifstream file(path, std::ios::binary);
  if (!file) return make_error(ErrorCode::kIo, "cannot open runways file " + path);
  std::ostringstream text;
  text << file.rdbuf();
  auto table = parse_runways_csv(text.str());
  if (!table) return make_error(table.error().code, path + ": " + table.error().message);
  return table;
}

}  // namespace svs::terrain
