#include "svs/display/declutter_layers.h"

namespace svs::display {

RenderSettings decluttered(RenderSettings s, symbology::Declutter level) {
  if (level == symbology::Declutter::kFull) return s;
  s.runways.signs = false;
  s.traffic.labels = false;
  s.weather.wind_glyphs = false;
  s.weather.cells = false;
  if (level == symbology::Declutter::kMinimal) {
    s.grid.enabled = false;
    s.weather.intrinsic = false;
    s.weather.highlight = false;
  }
  return s;
}

}  // namespace svs::display
