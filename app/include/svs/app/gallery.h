// svs/app/gallery.h — the rendering gallery: one entry per method and
// combination, the same view each time (like the TEDAVIS paper's figures).
// `svs gallery` writes them as PNGs; the golden-image and method-effect tests
// render the same entries.
#pragma once

#include <string>
#include <vector>

#include "svs/display/airports.h"
#include "svs/display/camera.h"
#include "svs/display/render_settings.h"
#include "svs/display/traffic.h"
#include "svs/display/trajectory.h"

namespace svs::app {

struct GalleryEntry {
  std::string name;         // file stem, e.g. "illumination_local"
  std::string description;  // one line for docs/rendering.md
  display::RenderSettings settings;
  display::AircraftPose pose;
};

// base: the view every entry starts from (pose, sun) — entries change only
// what their method needs (a low sun for shadows, a sun ahead for light shafts,
// a lower altitude for relative-altitude colouring).
std::vector<GalleryEntry> gallery_entries(const display::AircraftPose& base_pose, const display::RenderSettings& base_settings);

// The base every group of entries adds to: Lambert shading (with or without
// the horizon-map AO and sun shadows), hypsometric colouring, every other
// pass of the pass table off (weather left as base has it), the default order.
display::RenderSettings methods_off(const display::RenderSettings& base, bool ao_and_shadows);

// The geo-spatial layer entries (trajectory, runways, traffic): each brings
// its layer data and the terrain it was made for — Kauai (the SRTM tile
// N22W160 the gallery is rendered with) or the built-in procedural valley
// (terrain::ProceduralParams{}), whose floor carries the sim's default runway.
// Attribute values on the paths are synthetic (smooth wind and crosswind
// profiles, a few width outliers), positions are real Kauai geography.
enum class GalleryTerrain { kKauai, kProceduralValley };
struct LayerGalleryEntry {
  GalleryEntry entry;
  GalleryTerrain terrain = GalleryTerrain::kKauai;
  display::Trajectory trajectory;
  std::vector<terrain::Runway> runways;
  display::LandingRunway landing;
  std::vector<display::TrafficTarget> traffic;
};
std::vector<LayerGalleryEntry> layer_gallery_entries(const display::RenderSettings& base_settings);

// The weather entries (intrinsic colour, wind arrows, storm cells, hazard
// highlighting, lens, legend): drawn with weather data set on the renderer
// (svs gallery --weather FILE; the tests make the same data).
std::vector<GalleryEntry> weather_gallery_entries(const display::AircraftPose& base_pose, const display::RenderSettings& base_settings);

}  // namespace svs::app
