#include "svs/app/weather_command.h"

#include <cstdio>
#include <cstdlib>
#include <utility>
#include <memory>
#include <sstream>
#include <string>

#include "svs/app/nexrad_weather.h"
#include "svs/display/capture.h"
#include "svs/sim/weather_import.h"

namespace svs::app {
namespace {

struct WeatherArgs {
  sim::WeatherImportOptions import;
  std::string place_at;   // "LAT,LON"
  std::string centre;     // "LAT,LON"
  std::string layers_ft;  // "0,2000,..."
  std::string output;
  std::string fisb;       // also a dump978 capture of FIS-B NEXRAD blocks
};

// The scan's time of day from the summary's "... 2021-08-15 07:10:21Z" (FIS-B
// blocks carry hours and minutes); 00:00 when it has none.
std::pair<std::uint8_t, std::uint8_t> scan_hours_minutes(const std::string& radar) {
  const auto z = radar.rfind('Z');
  if (z == std::string::npos || z < 8 || radar[z - 3] != ':' || radar[z - 6] != ':') return {0, 0};
  const int h = std::atoi(radar.substr(z - 8, 2).c_str()), m = std::atoi(radar.substr(z - 5, 2).c_str());
  if (h < 0 || h > 23 || m < 0 || m > 59) return {0, 0};
  return {static_cast<std::uint8_t>(h), static_cast<std::uint8_t>(m)};
}

bool parse_numbers(const std::string& text, std::vector<double>& out) {
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    try {
      std::size_t used = 0;
      out.push_back(std::stod(item, &used));
      if (used != item.size()) return false;
    } catch (const std::exception&) {
      return false;
    }
  }
  return !out.empty();
}

int run_weather(WeatherArgs a) {
  if (!a.place_at.empty()) {
    std::vector<double> v;
    if (!parse_numbers(a.place_at, v) || v.size() != 2) {
      std::fprintf(stderr, "svs: error: --place-at: expected LAT,LON, got '%s'\n", a.place_at.c_str());
      return 2;
    }
    a.import.grid.place_at = std::array<double, 2>{v[0], v[1]};
  }
  if (!a.centre.empty()) {
    std::vector<double> v;
    if (!parse_numbers(a.centre, v) || v.size() != 2) {
      std::fprintf(stderr, "svs: error: --centre: expected LAT,LON, got '%s'\n", a.centre.c_str());
      return 2;
    }
    a.import.grid.centre = std::array<double, 2>{v[0], v[1]};
  }
  if (!a.layers_ft.empty()) {
    std::vector<double> v;
    if (!parse_numbers(a.layers_ft, v)) {
      std::fprintf(stderr, "svs: error: --layers-ft: expected ascending feet, e.g. 0,2000,4000, got '%s'\n", a.layers_ft.c_str());
      return 2;
    }
    a.import.grid.layer_base_ft.assign(v.begin(), v.end());
  }
  sim::WeatherImportSummary summary;
  auto wx = sim::import_weather(a.import, &summary);
  if (!wx) {
    std::fprintf(stderr, "svs: error: %s\n", wx.error().message.c_str());
    return 1;
  }
  if (Status s = sim::write_weather_file(a.output, *wx->grid, *wx->hazards); !s) {
    std::fprintf(stderr, "svs: error: %s\n", s.error().message.c_str());
    return 1;
  }
  const auto& g = *wx->grid;
  std::size_t growing = 0;
  for (const auto& c : wx->hazards->cells) growing += c.trend == datalink::HazardTrend::kGrowing;
  std::printf("svs weather: %s -> %s\n", summary.radar.c_str(), a.output.c_str());
  std::printf("svs weather: grid %ux%ux%zu cells of %.4f deg from %.4f,%.4f, max %.1f dBZ\n", g.nx, g.ny,
              g.layer_base_ft.size(), g.cell_lat_deg, g.south_lat_deg, g.west_lon_deg, summary.max_dbz);
  if (!a.import.grib_path.empty()) {
    std::printf("svs weather: winds in %zu of %zu cells (GRIB %s)\n", summary.wind_cells, g.cells.size(),
                summary.winds_valid.c_str());
  }
  std::printf("svs weather: %zu hazard cells >= %.0f dBZ (%zu growing)\n", wx->hazards->cells.size(),
              a.import.hazards.threshold_dbz, growing);
  if (!a.fisb.empty()) {
    const auto [hours, minutes] = scan_hours_minutes(summary.radar);
    const auto blocks = nexrad_blocks_from_grid(g, hours, minutes);
    const double lat = g.south_lat_deg + g.cell_lat_deg * g.ny / 2.0, lon = g.west_lon_deg + g.cell_lon_deg * g.nx / 2.0;
    const std::string text = fisb_capture_text(blocks, lat, lon);
    if (Status s = display::write_file_atomically(a.fisb, text.data(), text.size()); !s) {
      std::fprintf(stderr, "svs: error: --fisb: %s\n", s.error().message.c_str());
      return 1;
    }
    std::printf("svs weather: %zu FIS-B NEXRAD blocks with echoes (product 63, %02u:%02uZ) -> %s\n", blocks.size(),
                static_cast<unsigned>(hours), static_cast<unsigned>(minutes), a.fisb.c_str());
  }
  return 0;
}

}  // namespace

void add_weather_command(CLI::App& app) {
  auto a = std::make_shared<WeatherArgs>();
  CLI::App* cmd = app.add_subcommand(
      "weather", "turn NEXRAD Level III reflectivity (+ GRIB winds) into our weather messages (.svwx)");
  cmd->add_option("--nexrad", a->import.nexrad_path, "NEXRAD Level III base reflectivity product (94 or 153)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--grib", a->import.grib_path, "GRIB file with isobaric u/v winds")->check(CLI::ExistingFile);
  cmd->add_option("--previous", a->import.previous_nexrad_path, "an earlier scan of the same radar (hazard trends)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--place-at", a->place_at, "LAT,LON: place the radar image there (demo over other terrain)");
  cmd->add_option("--centre", a->centre, "LAT,LON: centre of the grid (default: the radar)");
  cmd->add_option("--cell-deg", a->import.grid.cell_deg, "grid cell size, degrees of latitude")->check(CLI::Range(0.001, 1.0));
  cmd->add_option("--radius-km", a->import.grid.radius_km, "half side of the grid")->check(CLI::Range(1.0, 1000.0));
  cmd->add_option("--layers-ft", a->layers_ft, "layer bases, feet MSL, ascending (default 0,2000,...,18000)");
  cmd->add_option("--threshold-dbz", a->import.hazards.threshold_dbz, "hazard cells at or above this (default 40)")
      ->check(CLI::Range(0.0, 90.0));
  cmd->add_option("-o,--output", a->output, "weather file to write (.svwx)")->required();
  cmd->add_option("--fisb", a->fisb,
                  "also write the column-max reflectivity as FIS-B NEXRAD regional blocks, a dump978 capture (.txt) for "
                  "svs run/render --uat");
  cmd->callback([a] { throw CLI::RuntimeError(run_weather(*a)); });
}

}  // namespace svs::app
