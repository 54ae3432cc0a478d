// svs/terrain/horizon.h — horizon angles: for a point on the terrain, how high
// the surrounding terrain rises in each of a few azimuths.
//
// They drive two lighting terms without ray marching at run time (Max 1988,
// "Horizon mapping"; the TEDAVIS global-illumination approximation): a point
// is in the sun's shadow when the sun is below its horizon in the sun's
// azimuth, and its ambient occlusion is the mean blocked sky, 1 − mean(sin h).
#pragma once

#include <array>
#include <vector>

#include "svs/terrain/dem.h"

namespace svs::terrain {

inline constexpr int kHorizonAzimuths = 8;  // N, NE, E, SE, S, SW, W, NW

// sin(horizon elevation) per azimuth (0 = north, clockwise, 45° apart),
// clamped at 0 (a horizon below the local level does not occlude).
using HorizonSines = std::array<float, kHorizonAzimuths>;

struct HorizonOptions {
  double max_distance_m = 12000.0;  // farther terrain is not searched
  double first_step_m = 0.0;        // 0 = one DEM spacing
  double step_growth = 1.12;        // geometric step growth: fine near, coarse far
};

// Horizon of the point (lat, lon) at height_m (orthometric, on the surface).
HorizonSines horizon_at(const DemGrid& dem, double lat_deg, double lon_deg, double height_m,
                        const HorizonOptions& options = {});

// Ambient occlusion from horizon sines: 1 − mean(sin h), in [0, 1].
float ambient_occlusion(const HorizonSines& h);

}  // namespace svs::terrain
