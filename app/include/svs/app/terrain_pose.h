// A camera pose chosen from the terrain itself, for commands given a DEM (or a
// pyramid) but no camera position: the built-in default pose is in the Alps and
// would look at nothing over Kauai or Fuji.
//
// The camera looks at the terrain's highest sample from kPoseDistanceM away,
// kPoseHeightAboveM above it (so above every sample: never inside terrain),
// pitched down onto the summit, from the side where the camera stays over the
// data (towards the middle of the data first).
#pragma once

#include "svs/app/config.h"
#include "svs/core/result.h"
#include "svs/display/camera.h"

namespace svs::app {

inline constexpr double kPoseDistanceM = 10000.0;
inline constexpr double kPoseHeightAboveM = 600.0;

// The highest point of some terrain and the box of data around it.
struct TerrainSummit {
  double lat_deg = 0.0, lon_deg = 0.0, height_m = 0.0;  // orthometric
  double lat_north_deg = 0.0, lat_south_deg = 0.0, lon_west_deg = 0.0, lon_east_deg = 0.0;
};

// Pure: the pose looking at the summit (roll 0).
display::AircraftPose pose_looking_at(const TerrainSummit& summit);

// When cfg names a DEM or a pyramid and neither camera.lat_deg nor
// camera.lon_deg was given (Config::given), replaces the camera fields that
// were not given by pose_looking_at the terrain's summit; otherwise leaves cfg
// alone. Reads the DEM (or the pyramid's index); its errors name the file.
Status choose_pose_on_terrain(Config& cfg);

}  // namespace svs::app
