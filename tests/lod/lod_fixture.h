// A small real pyramid for the LOD tests: a 257x257 window of the Kauai SRTM3
// tile (coast, ocean and the Waialeale massif), 4 levels, 85 tiles, built
// into a scratch directory in well under a second.
#pragma once

#include <cmath>
#include <memory>
#include <string>

#include <glm/ext/matrix_clip_space.hpp>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include <gtest/gtest.h>

#include "svs/terrain/dem_readers.h"
#include "svs/terrain/geodesy.h"
#include "svs/terrain/lod_selector.h"
#include "svs/terrain/prep.h"
#include "svs/terrain/pyramid.h"
#include "temp_dir.h"
#include "test_data.h"

namespace svs::test {

inline terrain::DemGrid kauai_window(const terrain::DemGrid& full, int col0, int row0, int side) {
  terrain::DemGrid g;
  g.width = g.height = side;
  g.lat_north_deg = full.row_lat_deg(row0);
  g.lat_south_deg = full.row_lat_deg(row0 + side - 1);
  g.lon_west_deg = full.col_lon_deg(col0);
  g.lon_east_deg = full.col_lon_deg(col0 + side - 1);
  g.source = "kauai-window";
  for (int r = row0; r < row0 + side; ++r) {
    for (int c = col0; c < col0 + side; ++c) {
      const std::size_t i = static_cast<std::size_t>(r) * static_cast<std::size_t>(full.width) + static_cast<std::size_t>(c);
      g.heights_m.push_back(full.heights_m[i]);
      g.void_mask.push_back(full.void_mask[i]);
      g.void_count += full.void_mask[i];
    }
  }
  return g;
}

struct SmallPyramid {
  TempDir dir;
  std::string path;
  terrain::DemGrid dem;
  std::shared_ptr<terrain::Pyramid> pyramid;
  std::unique_ptr<terrain::LocalFrame> frame;
  terrain::LodTree tree;
};

// Call after SVS_REQUIRE_SHARED_FILE("dem/N22W160.hgt").
inline std::unique_ptr<SmallPyramid> make_small_pyramid() {
  auto out = std::make_unique<SmallPyramid>();
  auto full = terrain::read_hgt(shared_file("dem/N22W160.hgt"));
  EXPECT_TRUE(full.ok());
  if (!full) return nullptr;
  out->dem = kauai_window(*full, 450, 900, 257);
  out->path = out->dir.file("kauai.svsp");
  terrain::PrepOptions options;
  options.threads = 2;
  auto summary = terrain::build_pyramid(out->dem, out->path, 1234u, options);
  EXPECT_TRUE(summary.ok()) << (summary ? "" : summary.error().message);
  if (!summary) return nullptr;
  auto pyr = terrain::Pyramid::open(out->path);
  EXPECT_TRUE(pyr.ok()) << (pyr ? "" : pyr.error().message);
  if (!pyr) return nullptr;
  out->pyramid = std::make_shared<terrain::Pyramid>(std::move(*pyr));
  out->frame = std::make_unique<terrain::LocalFrame>(terrain::Geodetic{22.1, -159.55, 0.0});
  out->tree = terrain::LodTree::build(*out->pyramid, *out->frame, nullptr);
  return out;
}

// A camera the way display::Camera makes one (pure maths, kept here so the
// terrain tests need no display library): eye, heading, pitch; 1024x768, 65 deg.
struct TestView {
  terrain::LodView view;
  glm::dvec3 forward;
};

inline TestView make_view(const terrain::LocalFrame& frame, double lat, double lon, double alt_m, double heading_deg,
                          double pitch_deg, int width = 1024, int height = 768, double hfov_deg = 65.0) {
  TestView t;
  t.view.eye_enu = frame.to_enu({lat, lon, alt_m});
  t.view.pixels_per_radian = width / (2.0 * std::tan(glm::radians(hfov_deg) / 2.0));
  const double h = glm::radians(heading_deg), p = glm::radians(pitch_deg);
  const glm::dvec3 fwd(std::sin(h) * std::cos(p), std::cos(h) * std::cos(p), std::sin(p));
  const glm::dvec3 right = glm::normalize(glm::cross(fwd, glm::dvec3(0, 0, 1)));
  const glm::dvec3 up = glm::cross(right, fwd);
  glm::dmat4 rot(1.0);
  for (int c = 0; c < 3; ++c) {
    rot[c][0] = right[c];
    rot[c][1] = up[c];
    rot[c][2] = -fwd[c];
  }
  const double aspect = static_cast<double>(width) / height;
  const double vfov = 2.0 * std::atan(std::tan(glm::radians(hfov_deg) / 2.0) / aspect);
  t.view.view_projection = glm::perspective(vfov, aspect, 5.0, 200000.0) * rot;
  t.forward = fwd;
  return t;
}

// The same, pitched 5° down.
inline terrain::LodView view_at(const terrain::LocalFrame& frame, double lat, double lon, double alt_m,
                                double heading_deg) {
  return make_view(frame, lat, lon, alt_m, heading_deg, -5.0).view;
}

}  // namespace svs::test
