// terrain_pose.cpp — a default pose looking at the terrain's summit (see terrain_pose.h).
#include "svs/app/terrain_pose.h"

#include <array>
#include <cmath>
#include <numbers>

#include <spdlog/spdlog.h>

#include "svs/core/units.h"
#include "svs/terrain/dem_readers.h"
#include "svs/terrain/geodesy.h"
#include "svs/terrain/pyramid.h"

namespace svs::app {
namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;

bool inside(const TerrainSummit& s, const terrain::Geodetic& g) {
  return g.lat_deg <= s.lat_north_deg && g.lat_deg >= s.lat_south_deg && g.lon_deg >= s.lon_west_deg &&
         g.lon_deg <= s.lon_east_deg;
}

Result<TerrainSummit> dem_summit(const std::string& path) {
  auto dem = terrain::read_dem(path);
  if (!dem) return dem.error();
  const terrain::DemGrid::Extreme top = dem->highest();
  return TerrainSummit{top.lat_deg,          top.lon_deg,          top.height_m,        dem->lat_north_deg,
                       dem->lat_south_deg, dem->lon_west_deg, dem->lon_east_deg};
}

// The full-resolution tile with the highest sample, at its centre, in its region's box.
Result<TerrainSummit> pyramid_summit(const std::string& path) {
  auto pyramid = terrain::Pyramid::open(path);
  if (!pyramid) return pyramid.error();
  const terrain::TileIndexEntry* best = nullptr;
  for (const terrain::TileIndexEntry& e : pyramid->index()) {
    if (e.key.level != pyramid->region(e.key.region).max_level) continue;
    if (best == nullptr || e.max_height_m > best->max_height_m) best = &e;
  }
  if (best == nullptr) return make_error(ErrorCode::kFormat, "pyramid " + path + ": no full-resolution tile");
  const terrain::PyramidInfo& info = pyramid->region(best->key.region);
  constexpr int kMid = terrain::kTileCells / 2;
  return TerrainSummit{info.row_lat_deg(info.sample_row(best->key, kMid)),
                       info.col_lon_deg(info.sample_col(best->key, kMid)),
                       best->max_height_m,
                       info.lat_north_deg,
                       info.lat_south_deg,
                       info.lon_west_deg,
                       info.lon_east_deg};
}

}  // namespace

display::AircraftPose pose_looking_at(const TerrainSummit& summit) {
  const terrain::LocalFrame at_summit({summit.lat_deg, summit.lon_deg, summit.height_m});
  // First towards the middle of the data, then turning away from it in 45° steps.
  const glm::dvec3 middle = at_summit.to_enu({0.5 * (summit.lat_north_deg + summit.lat_south_deg),
                                              0.5 * (summit.lon_west_deg + summit.lon_east_deg), summit.height_m});
  const double towards_middle_deg =
      std::hypot(middle.x, middle.y) > 1.0 ? std::atan2(middle.x, middle.y) * kDegPerRad : 0.0;
  constexpr std::array<double, 8> kTurns = {0.0, 45.0, -45.0, 90.0, -90.0, 135.0, -135.0, 180.0};
  const double height_m = summit.height_m + kPoseHeightAboveM;
  terrain::Geodetic eye{};
  bool found = false;
  // A DEM smaller than the distance: come closer until the camera is over the data.
  for (double distance_m = kPoseDistanceM; !found && distance_m >= kPoseDistanceM / 16.0; distance_m /= 2.0) {
    for (const double turn : kTurns) {
      const double bearing = (towards_middle_deg + turn) / kDegPerRad;
      const terrain::Geodetic g =
          at_summit.to_geodetic({distance_m * std::sin(bearing), distance_m * std::cos(bearing), 0.0});
      if (inside(summit, g)) {
        eye = g;
        found = true;
        break;
      }
    }
  }
  if (!found) {
    eye = at_summit.to_geodetic({kPoseDistanceM * std::sin(towards_middle_deg / kDegPerRad),
                                 kPoseDistanceM * std::cos(towards_middle_deg / kDegPerRad), 0.0});
  }
  // Heading and pitch from the eye's own frame, so the summit sits at the centre of the view.
  const terrain::LocalFrame at_eye({eye.lat_deg, eye.lon_deg, height_m});
  const glm::dvec3 to_summit = at_eye.to_enu({summit.lat_deg, summit.lon_deg, summit.height_m});
  display::AircraftPose pose;
  pose.lat_deg = eye.lat_deg;
  pose.lon_deg = eye.lon_deg;
  pose.altitude_ft_msl = height_m * units::kMetresToFeet;
  pose.heading_deg = std::fmod(std::atan2(to_summit.x, to_summit.y) * kDegPerRad + 360.0, 360.0);
  pose.pitch_deg = std::atan2(to_summit.z, std::hypot(to_summit.x, to_summit.y)) * kDegPerRad;
  pose.roll_deg = 0.0;
  return pose;
}

Status choose_pose_on_terrain(Config& cfg) {
  if (cfg.given("camera.lat_deg") || cfg.given("camera.lon_deg")) return {};
  const bool pyramid = !cfg.terrain.pyramid.empty();
  if (!pyramid && cfg.terrain.dem.empty()) return {};
  auto summit = pyramid ? pyramid_summit(cfg.terrain.pyramid) : dem_summit(cfg.terrain.dem);
  if (!summit) return summit.error();
  const display::AircraftPose chosen = pose_looking_at(*summit);
  display::AircraftPose& pose = cfg.camera;
  pose.lat_deg = chosen.lat_deg;
  pose.lon_deg = chosen.lon_deg;
  if (!cfg.given("camera.alt_ft")) pose.altitude_ft_msl = chosen.altitude_ft_msl;
  if (!cfg.given("camera.heading_deg")) pose.heading_deg = chosen.heading_deg;
  if (!cfg.given("camera.pitch_deg")) pose.pitch_deg = chosen.pitch_deg;
  if (!cfg.given("camera.roll_deg")) pose.roll_deg = chosen.roll_deg;
  spdlog::info("no camera position given: looking at the terrain's summit ({:.0f} m at {:.4f}, {:.4f}) from {:.4f}, "
               "{:.4f}, {:.0f} ft, heading {:.0f}°",
               summit->height_m, summit->lat_deg, summit->lon_deg, pose.lat_deg, pose.lon_deg, pose.altitude_ft_msl,
               pose.heading_deg);
  return {};
}

}  // namespace svs::app
