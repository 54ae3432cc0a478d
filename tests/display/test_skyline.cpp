// The terrain skyline against an independent ray-cast of the DEM: for each
// image column, the first row from the top whose pixel-centre ray meets the
// DEM (bilinear heights, a spherical Earth about the eye) or the sea, compared
// with the first row the renderer drew anything but sky in. Nothing of the
// renderer's mesh, LOD or sea shader is used by the ray-cast.
//
// The default view of a DEM (its pyramid from the terrain cache, chunked LOD)
// is held to median 0 px, p95 <= 1, max <= 2. The grid mesh (terrain.mesh =
// grid: a 40 km window, every 3rd or 4th sample) is measured too and its
// figures printed: on mountains it misses that bound, which is why it is not
// the default.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "render_fixture.h"
#include "svs/app/config.h"
#include "svs/app/scene.h"
#include "svs/core/units.h"

using namespace svs;
using namespace svs::display;
using namespace svs::test;

namespace {

constexpr int kW = 512;
constexpr int kH = 384;

struct Skyline {
  double median = 0.0, p95 = 0.0, max = 0.0;
};

// A spherical Earth about the eye, radius 6371 km: over the 150 km to Kauai's
// horizon it departs from WGS84 by far less than a pixel (250 m at 100 km).
class RayCaster {
 public:
  RayCaster(const terrain::DemGrid& dem, const Camera& camera) : dem_(dem), camera_(camera) {
    const AircraftPose& p = camera.pose();
    lat0_ = p.lat_deg;
    lon0_ = p.lon_deg;
    eye_height_ = p.altitude_ft_msl * units::kFeetToMetres;
  }

  // Whether the ray through pixel centre (x + 0.5, y + 0.5) meets terrain or sea.
  bool hits(int x, int y) const {
    const glm::dvec3 dir = ray(x + 0.5, y + 0.5);
    const glm::dvec3 up = up_;
    const double mu = glm::dot(dir, up);
    for (double t = 10.0; t < 400000.0; t += std::max(30.0, 0.002 * t)) {
      // Height above the sphere and the ground position along the great circle.
      const glm::dvec3 q = (kR + eye_height_) * up + t * dir;
      const double h = glm::length(q) - kR;
      if (h < 0.0) return true;  // the sea (or below it)
      const glm::dvec3 horizontal = t * (dir - mu * up);
      const double arc = std::atan2(glm::length(horizontal), kR + eye_height_ + t * mu) * kR;
      const double len = glm::length(horizontal);
      if (len < 1e-9) continue;
      const glm::dvec3 e = horizontal / len;  // unit, in the eye's east-north plane
      const double north = arc * glm::dot(e, north_);
      const double east = arc * glm::dot(e, east_);
      const double lat = lat0_ + north / kR / units::kDeg;
      const double lon = lon0_ + east / (kR * std::cos(lat0_ * units::kDeg)) / units::kDeg;
      auto ground = dem_.sample(lat, lon);
      if (ground && h <= *ground) return true;
      if (h > 9000.0 && mu > 0.0) return false;  // above every mountain, climbing
    }
    return false;
  }

  // The eye's local frame in the scene's axes (the camera's rays are in those).
  void set_axes(const glm::dvec3& east, const glm::dvec3& north, const glm::dvec3& up) {
    east_ = east;
    north_ = north;
    up_ = up;
  }

 private:
  static constexpr double kR = 6371000.0;
  glm::dvec3 ray(double px, double py) const {
    const double k = camera_.pixels_per_radian();
    const double u = (px - kW / 2.0) / k, v = (py - kH / 2.0) / k;
    return glm::normalize(camera_.forward_enu() + u * camera_.right_enu() - v * camera_.up_enu());
  }

  const terrain::DemGrid& dem_;
  const Camera& camera_;
  double lat0_ = 0.0, lon0_ = 0.0, eye_height_ = 0.0;
  glm::dvec3 east_{1.0, 0.0, 0.0}, north_{0.0, 1.0, 0.0}, up_{0.0, 0.0, 1.0};
};

// The first row from the top at which the ray meets something (kH: none),
// by bisection (lower rays of a column meet the heightfield no later).
int expected_first_row(const RayCaster& caster, int x) {
  int lo = 0, hi = kH;  // invariant: rows < lo miss, rows >= hi hit
  if (caster.hits(x, 0)) return 0;
  lo = 1;
  while (lo < hi) {
    const int mid = (lo + hi) / 2;
    if (caster.hits(x, mid)) hi = mid;
    else lo = mid + 1;
  }
  return lo;
}

Skyline compare(const FloatImage& layer, const RayCaster& caster) {
  std::vector<double> errors;
  for (int x = 2; x < kW; x += 8) {
    int drawn = kH;
    for (int y = 0; y < kH; ++y) {
      if (layer.at(x, y) != 0.0f) {
        drawn = y;
        break;
      }
    }
    errors.push_back(std::abs(drawn - expected_first_row(caster, x)));
  }
  std::sort(errors.begin(), errors.end());
  Skyline s;
  s.median = errors[errors.size() / 2];
  s.p95 = errors[static_cast<std::size_t>(0.95 * static_cast<double>(errors.size() - 1))];
  s.max = errors.back();
  return s;
}

struct Pose {
  const char* name;
  AircraftPose pose;
};

// Level, +-10 deg pitch, +-30 deg roll, low over a valley, high over the sea.
const std::vector<Pose> kKauaiPoses = {
    {"Kauai level, 6000 ft, east over the Alakai", {22.10, -159.60, 6000.0, 90.0, 0.0, 0.0}},
    {"Kauai pitch -10", {22.10, -159.60, 6000.0, 90.0, -10.0, 0.0}},
    {"Kauai pitch +10", {22.10, -159.60, 6000.0, 90.0, 10.0, 0.0}},
    {"Kauai roll +30", {22.10, -159.60, 6000.0, 70.0, -3.0, 30.0}},
    {"Kauai roll -30", {22.10, -159.60, 6000.0, 110.0, -3.0, -30.0}},
    {"Kauai low in Waimea Canyon, 2500 ft", {21.98, -159.66, 2500.0, 20.0, 0.0, 0.0}},
    {"Kauai high over the sea, 25000 ft", {21.70, -159.90, 25000.0, 45.0, -5.0, 0.0}},
};
// Fuji from the south-west: the worst case is pitch -10.
const std::vector<Pose> kFujiPoses = {
    {"Fuji level, 12000 ft", {35.22, 138.55, 12000.0, 50.0, 0.0, 0.0}},
    {"Fuji pitch -10", {35.22, 138.55, 12000.0, 50.0, -10.0, 0.0}},
    {"Fuji roll +30", {35.22, 138.55, 12000.0, 40.0, -3.0, 30.0}},
};

struct Measured {
  std::vector<Skyline> lod, grid;
};

// The program's own scene for a DEM with the default config (app::load_scene:
// its pyramid from the terrain cache, chunked LOD) and with terrain.mesh =
// grid; each pose rendered as the tools render it (every wanted tile
// resident) and compared with the ray-cast.
Measured measure(const std::string& dem_file, const std::vector<Pose>& poses) {
  Measured m;
  auto platform = create_headless_platform();
  EXPECT_TRUE(platform.ok());
  if (!platform) return m;
  for (app::TerrainMesh mesh : {app::TerrainMesh::kLod, app::TerrainMesh::kGrid}) {
    app::Config cfg;
    cfg.terrain.dem = dem_file;
    cfg.terrain.mesh = mesh;
    cfg.terrain.complete_frames = true;  // as svs render and replay draw
    cfg.camera = poses.front().pose;
    auto scene = app::load_scene(cfg);
    EXPECT_TRUE(scene.ok()) << (scene ? "" : scene.error().message);
    auto renderer = Renderer::create(**platform, kW, kH);
    EXPECT_TRUE(renderer.ok());
    if (!scene || !renderer) return m;
    EXPECT_EQ(scene->uses_pyramid(), mesh == app::TerrainMesh::kLod);
    const Status attached = app::attach_terrain(**renderer, *scene, cfg);
    EXPECT_TRUE(attached.ok()) << (attached ? "" : attached.error().message);
    for (const Pose& p : poses) {
      Camera camera(*scene->frame, nullptr);
      camera.set_viewport(kW, kH);
      camera.set_pose(p.pose);
      auto stats = (*renderer)->render({.camera = &camera});
      EXPECT_TRUE(stats.ok());
      if (stats) {
        EXPECT_EQ(stats->chunks_missing, 0u) << p.name;
      }
      (*renderer)->finish();
      RayCaster caster(scene->dem, camera);
      const glm::dvec3 eye = camera.eye_enu();
      const double height_m = p.pose.altitude_ft_msl * units::kFeetToMetres;
      const auto axis = [&](double dlat, double dlon, double dh) {
        return glm::normalize(camera.to_enu(p.pose.lat_deg + dlat, p.pose.lon_deg + dlon, height_m + dh) - eye);
      };
      caster.set_axes(axis(0.0, 1e-4, 0.0), axis(1e-4, 0.0, 0.0), axis(0.0, 0.0, 100.0));
      const Skyline sky = compare(*(*renderer)->read_gbuffer(GBufferQuantity::kLayer), caster);
      (mesh == app::TerrainMesh::kLod ? m.lod : m.grid).push_back(sky);
    }
  }
  return m;
}

void check(const std::vector<Pose>& poses, const Measured& m) {
  ASSERT_EQ(m.lod.size(), poses.size());
  ASSERT_EQ(m.grid.size(), poses.size());
  for (std::size_t i = 0; i < poses.size(); ++i) {
    std::printf("skyline %-44s default (LOD) median %.0f p95 %.0f max %.0f px | mesh = grid median %.0f p95 %.0f max %.0f px\n",
                poses[i].name, m.lod[i].median, m.lod[i].p95, m.lod[i].max, m.grid[i].median, m.grid[i].p95,
                m.grid[i].max);
    EXPECT_EQ(m.lod[i].median, 0.0) << poses[i].name;
    EXPECT_LE(m.lod[i].p95, 1.0) << poses[i].name;
    EXPECT_LE(m.lod[i].max, 2.0) << poses[i].name;
  }
}

TEST(Skyline, DefaultViewMatchesTheRayCastOnKauaiAndTheGridMeshIsMeasured) {
  SVS_REQUIRE_SHARED_FILE("dem/N22W160.hgt");
  check(kKauaiPoses, measure(shared_file("dem/N22W160.hgt"), kKauaiPoses));
}

TEST(Skyline, DefaultViewMatchesTheRayCastOnFujiAndTheGridMeshIsMeasured) {
  SVS_REQUIRE_SHARED_FILE("dem/mt_fuji_90m.tif");
  check(kFujiPoses, measure(shared_file("dem/mt_fuji_90m.tif"), kFujiPoses));
}

}  // namespace
