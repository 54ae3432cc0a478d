// svs/terrain/procedural.h — the built-in terrain of the demo (no data files).
//
// Deterministic fractal terrain: a ridged multifractal of value noise
// (several octaves, lacunarity 2) shaped into a mountain range with a valley
// and a lake at sea level, so the demo shows ridges, valleys and water.
// docs/procedural-terrain.md explains the recipe.
#pragma once

#include <cstdint>

#include "svs/terrain/dem.h"

namespace svs::terrain {

struct ProceduralParams {
  std::uint32_t seed = 1;
  double lat_center_deg = 46.5;   // somewhere alpine-like
  double lon_center_deg = 8.0;
  double extent_deg = 0.5;        // square side, degrees of latitude
  int samples = 513;              // per side
  double max_height_m = 3200.0;
};

DemGrid make_procedural_terrain(const ProceduralParams& params);

}  // namespace svs::terrain
