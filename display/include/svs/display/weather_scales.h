// svs/display/weather_scales.h — the weather layers' colour scales (one
// table each: the shaders sample them as a lookup texture, the legend draws
// them) and the legend itself: a 2D overlay (B612 text) with one bar per
// active scale, to be appended to the frame's symbology overlay.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "svs/display/render_settings.h"
#include "svs/symbology/overlay.h"
#include "svs/symbology/text.h"

namespace svs::display {

struct ColourStop {
  double value = 0.0;
  Rgb rgb{};
  float alpha = 1.0f;
};

struct ColourScale {
  std::string title;            // "Reflectivity"
  std::string unit;             // "dBZ"
  double min = 0.0, max = 1.0;  // the lookup table spans this
  std::vector<ColourStop> stops;
  std::vector<double> ticks;    // labelled on the legend
};

// Reflectivity (transparent below 5 dBZ, blue-cyan-yellow-orange-red), wind
// speed (continuous blue to red, 0 .. wind_scale_max_kt) and turbulence (EDR).
ColourScale weather_scale(WeatherQuantity quantity, const WeatherSettings& settings);

// RGBA of a value, linear between stops, clamped to the ends.
std::array<float, 4> scale_colour(const ColourScale& scale, double value);

// The lookup texture's texels: `size` samples per scale from min to max, rows
// in WeatherQuantity order (RGBA8).
std::vector<std::uint8_t> weather_lut_rgba(const WeatherSettings& settings, int size);
inline constexpr int kWeatherLutSize = 256;

// Which weather data the frame has (the legend shows only what is drawn).
struct WeatherLegendInputs {
  bool grid = false;
  bool hazard_cells = false;
};

// Appends the legend for every active colour scale to overlay: the intrinsic
// quantity's bar, the wind-glyph speed bar, and the hazard swatch with its
// thresholds, fitted into area (scaled down when it does not fit, in its
// lower right corner; the PFD's free space, PfdLayout::legend) and claimed
// there (Overlay::claims, "weather legend"). The font's atlas becomes the
// overlay's atlas (the PFD uses the same font). Nothing when the settings or
// inputs show none.
void add_weather_legend(symbology::Overlay& overlay, const WeatherSettings& settings, const WeatherLegendInputs& inputs,
                        const symbology::Font& font, int height_px, const symbology::Box& area);

}  // namespace svs::display
