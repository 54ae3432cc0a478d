// What each declutter level takes from the 3D scene (display::decluttered):
// the secondary layers go, the terrain, runways, pathway and traffic symbols stay.
#include <gtest/gtest.h>

#include "svs/display/declutter_layers.h"

using svs::display::decluttered;
using svs::display::RenderSettings;
using svs::symbology::Declutter;

namespace {
RenderSettings everything_on() {
  RenderSettings s;
  s.weather.wind_glyphs = true;
  s.weather.highlight = true;
  return s;
}

// Never decluttered: the terrain's own methods and the layers a pilot navigates by.
void expect_kept(const RenderSettings& s, const RenderSettings& base) {
  EXPECT_EQ(s.shading.enabled, base.shading.enabled);
  EXPECT_EQ(s.edges.enabled, base.edges.enabled);
  EXPECT_TRUE(s.runways.enabled);
  EXPECT_TRUE(s.trajectory == base.trajectory);
  EXPECT_TRUE(s.traffic.enabled);
  EXPECT_TRUE(s.weather.enabled);
  EXPECT_EQ(s.order, base.order);
}
}  // namespace

TEST(DeclutterLayers, FullChangesNothing) {
  const RenderSettings base = everything_on();
  const RenderSettings s = decluttered(base, Declutter::kFull);
  EXPECT_TRUE(s.runways == base.runways);
  EXPECT_TRUE(s.grid.enabled && s.traffic.labels && s.weather.cells && s.weather.wind_glyphs && s.weather.intrinsic &&
              s.weather.highlight);
}

TEST(DeclutterLayers, ReducedRemovesSignsTrafficLabelsAndWeatherGlyphs) {
  const RenderSettings base = everything_on();
  const RenderSettings s = decluttered(base, Declutter::kReduced);
  EXPECT_FALSE(s.runways.signs);
  EXPECT_FALSE(s.traffic.labels);
  EXPECT_FALSE(s.weather.wind_glyphs);
  EXPECT_FALSE(s.weather.cells);
  EXPECT_TRUE(s.grid.enabled);
  EXPECT_TRUE(s.weather.intrinsic && s.weather.highlight);
  expect_kept(s, base);
}

TEST(DeclutterLayers, MinimalAlsoRemovesTheGridAndTheWeatherColouring) {
  const RenderSettings base = everything_on();
  const RenderSettings s = decluttered(base, Declutter::kMinimal);
  EXPECT_FALSE(s.runways.signs || s.traffic.labels || s.weather.wind_glyphs || s.weather.cells);
  EXPECT_FALSE(s.grid.enabled);
  EXPECT_FALSE(s.weather.intrinsic);
  EXPECT_FALSE(s.weather.highlight);
  expect_kept(s, base);
}
