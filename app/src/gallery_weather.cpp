// The weather entries of the gallery (svs/app/gallery.h): intrinsic
// colour (two blend modes), wind arrows, storm cells, hazard highlighting,
// the lens and the legend. They need weather data: `svs gallery --weather
// FILE` (docs/rendering.md "Weather" says how the pictures' file is made).
#include "svs/app/gallery.h"

namespace svs::app {

// Moved from display/ with the program: the renderer's vocabulary unqualified.
using namespace svs::display;  // NOLINT(google-build-using-namespace)
namespace {

// Shaded terrain (AO, shadows), no lines, no haze, every weather layer off:
// each entry switches on what it shows.
RenderSettings weather_base(const RenderSettings& base) {
  RenderSettings s = methods_off(base, /*ao_and_shadows=*/true);
  s.weather = WeatherSettings{};
  s.weather.enabled = true;
  s.weather.intrinsic = false;
  s.weather.wind_glyphs = false;
  s.weather.cells = false;
  s.weather.highlight = false;
  s.weather.lens = false;
  s.weather.legend = false;
  return s;
}

}  // namespace

std::vector<GalleryEntry> weather_gallery_entries(const AircraftPose& base_pose, const RenderSettings& base_settings) {
  std::vector<GalleryEntry> g;
  // Higher and steeper than the other entries: the data lies on the ground, an overview shows it.
  AircraftPose pose = base_pose;
  pose.altitude_ft_msl = 11000.0;
  pose.pitch_deg = -14.0;
  auto add = [&](std::string name, std::string description, RenderSettings s) {
    g.push_back({std::move(name), std::move(description), std::move(s), pose});
  };
  const RenderSettings base = weather_base(base_settings);

  RenderSettings intrinsic = base;
  intrinsic.weather.intrinsic = true;
  add("weather_intrinsic", "reflectivity (column maximum) coloured into the terrain under its own light (blend = shaded)",
      intrinsic);
  RenderSettings mix = intrinsic;
  mix.weather.blend = WeatherBlend::kMix;
  add("weather_intrinsic_mix", "the same with blend = mix: the data colour laid over the shading, which it flattens", mix);

  RenderSettings glyphs = base;
  glyphs.weather.wind_glyphs = true;
  add("weather_wind_glyphs", "wind arrows (GFS): direction by the head, speed by length and colour, 4 km apart in every layer", glyphs);

  RenderSettings cells = intrinsic;
  cells.weather.cells = true;
  add("weather_cells", "storm cells (>= 40 dBZ areas) as translucent volumes from base to top, over the reflectivity",
      cells);

  RenderSettings hazards = cells;
  hazards.weather.wind_glyphs = true;
  hazards.weather.highlight = true;
  add("weather_hazards", "hazard highlighting: >= 40 dBZ, wind >= 50 kt and growing cells in magenta, the rest greyed",
      hazards);

  RenderSettings lens = cells;
  lens.weather.wind_glyphs = true;
  lens.weather.lens = true;
  lens.weather.lens_x = 0.56;  // over the storm core on the far ridge
  lens.weather.lens_y = 0.40;
  lens.weather.lens_radius = 0.17;
  add("weather_lens", "magnifying lens (zoom 2.5) over a storm: focus and context in one view", lens);

  RenderSettings legend = hazards;
  legend.weather.highlight = false;
  legend.weather.legend = true;
  add("weather_legend", "a legend per active colour scale: reflectivity on the terrain, wind speed of the arrows", legend);
  return g;
}

}  // namespace svs::app
