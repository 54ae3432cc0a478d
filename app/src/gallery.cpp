#include "svs/app/gallery.h"
#include "svs/display/pass_registry.h"

namespace svs::app {

// Moved from display/ with the program: the renderer's vocabulary unqualified.
using namespace svs::display;  // NOLINT(google-build-using-namespace)
namespace {

// Everything off but plain Lambert shading: the reference each entry adds to.
RenderSettings plain(const RenderSettings& base) { return methods_off(base, /*ao_and_shadows=*/false); }

}  // namespace

RenderSettings methods_off(const RenderSettings& base, bool ao_and_shadows) {
  RenderSettings s = base;
  s.shading.enabled = true;
  s.shading.model = ShadingModel::kLambert;
  s.shading.ambient_occlusion = ao_and_shadows;
  s.shading.shadows = ao_and_shadows;
  s.colouring.scheme = ColourScheme::kHypsometric;
  switch_passes_off(s, {"weather"});  // weather has entries of its own
  s.order = post_pass_names();
  return s;
}

std::vector<GalleryEntry> gallery_entries(const AircraftPose& base_pose, const RenderSettings& base_settings) {
  std::vector<GalleryEntry> g;
  auto add = [&](std::string name, std::string description, RenderSettings s, AircraftPose pose) {
    g.push_back({std::move(name), std::move(description), std::move(s), pose});
  };
  const RenderSettings p = plain(base_settings);
  AircraftPose pose = base_pose;

  // Local features: illumination.
  RenderSettings low_sun = p;
  low_sun.shading.sun_elevation_deg = 20.0;
  add("illumination_local", "Lambert shading, sun 20° high: local illumination only", low_sun, pose);
  RenderSettings ao = low_sun;
  ao.shading.ambient_occlusion = true;
  add("illumination_ao", "+ ambient occlusion from the horizon angles", ao, pose);
  RenderSettings shadows = ao;
  shadows.shading.shadows = true;
  add("illumination_ao_shadows", "+ sun shadows from the horizon angles", shadows, pose);
  RenderSettings phong = shadows;
  phong.shading.model = ShadingModel::kPhong;
  phong.shading.specular = 0.25;
  add("illumination_phong", "Phong instead of Lambert (specular highlights on water and slopes)", phong, pose);

  // Global features: edges.
  RenderSettings sil = p;
  sil.edges.enabled = true;
  sil.edges.silhouettes = true;
  sil.edges.ridges = false;
  sil.edges.suggestive_contours = false;
  add("edges_silhouettes", "silhouettes from depth discontinuities (3x3 window, depth-scaled threshold)", sil, pose);
  RenderSettings ridges = sil;
  ridges.edges.ridges = true;
  add("edges_silhouettes_ridges", "+ ridge (light) and valley (dark) lines from curvature", ridges, pose);
  RenderSettings contours = ridges;
  contours.edges.suggestive_contours = true;
  add("edges_silhouettes_ridges_contours", "+ suggestive contours", contours, pose);
  RenderSettings shaded_edges = contours;
  shaded_edges.shading = shadows.shading;
  add("edges_on_shaded", "shading with AO and shadows, plus all edge lines", shaded_edges, pose);

  // Distance awareness.
  add("distance_no_cue", "no distance cue", p, pose);
  RenderSettings grid = p;
  grid.grid.enabled = true;
  add("distance_grid", "geo-referenced grid, 1 NM spacing, fading with distance", grid, pose);
  RenderSettings grid_arc = grid;
  grid_arc.grid.arc_minutes = true;
  add("distance_grid_arcmin", "geo-referenced grid in arc-minutes of latitude/longitude", grid_arc, pose);
  RenderSettings aerial = p;
  aerial.aerial.enabled = true;
  add("distance_aerial", "aerial perspective and sky from the scattering lookup tables", aerial, pose);
  RenderSettings fog = p;
  fog.fog.enabled = true;
  fog.fog.density_per_km = 0.12;
  add("distance_fog", "exponential height fog", fog, pose);
  RenderSettings dof = p;
  dof.dof.enabled = true;
  dof.dof.focus_distance_m = 2500.0;
  dof.dof.focus_range_m = 1000.0;
  dof.dof.max_blur_px = 8.0;
  add("distance_dof", "depth of field: sharp 1.5–3.5 km ahead, blurred beyond", dof, pose);
  RenderSettings vol = p;
  vol.aerial.enabled = true;
  vol.volumetric.enabled = true;
  vol.volumetric.strength = 0.8;
  vol.shading.sun_azimuth_deg = base_pose.heading_deg;  // the sun ahead, low: shafts over the ridges
  vol.shading.sun_elevation_deg = 6.0;
  add("distance_volumetric", "volumetric light: light shafts and terrain shadows in the air, sun ahead", vol, pose);

  // Colouring.
  RenderSettings natural = shadows;
  natural.colouring.scheme = ColourScheme::kNatural;
  add("colour_natural", "natural colouring (green lowland, rock, snow) with AO and shadows", natural, pose);
  RenderSettings relative = shadows;
  relative.colouring.scheme = ColourScheme::kRelativeAltitude;
  AircraftPose low = pose;
  low.altitude_ft_msl = 4500.0;  // Kauai's plateau and ridges reach 3500–5200 ft: red and yellow both show
  add("colour_relative_altitude", "relative-altitude colouring at 4500 ft: red above/within 100 ft, yellow within 1000 ft",
      relative, low);

  RenderSettings all = shaded_edges;
  all.grid.enabled = true;
  all.aerial.enabled = true;
  add("all_cues", "the default display: shading + AO + shadows, edges, grid, aerial perspective", all, pose);
  return g;
}

}  // namespace svs::app
