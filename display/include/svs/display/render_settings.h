// svs/display/render_settings.h — every rendering method and its parameters,
// per layer. The config file's [shading] [colouring] [edges] [grid] [fog]
// [aerial] [dof] [volumetric] tables map onto this; docs/rendering.md explains
// each method.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "svs/core/units.h"

namespace svs::display {

// Layer ids written into the G-buffer; post passes apply per layer.
enum class Layer : std::uint8_t { kSky = 0, kTerrain = 1, kWater = 2, kData = 3 };
inline constexpr std::uint32_t layer_bit(Layer l) { return 1u << static_cast<unsigned>(l); }

using Rgb = std::array<float, 3>;

enum class ColourScheme { kHypsometric, kNatural, kRelativeAltitude };
enum class ShadingModel { kLambert, kPhong };

struct ShadingSettings {
  bool enabled = true;
  ShadingModel model = ShadingModel::kLambert;
  double sun_azimuth_deg = 315.0;
  double sun_elevation_deg = 35.0;
  double ambient = 0.28;
  bool ambient_occlusion = true;   // from horizon angles
  double ao_strength = 1.0;
  bool shadows = true;             // sun below the local horizon
  double shadow_strength = 0.65;   // 1 = shadowed areas get ambient only
  double specular = 0.15;          // Phong only
  double shininess = 24.0;
};

struct ColouringSettings {
  ColourScheme scheme = ColourScheme::kHypsometric;
  // Relative-altitude scheme (TAWS-like): red where terrain is above or within
  // red_below_ft below the aircraft, yellow down to yellow_below_ft below.
  double red_below_ft = 100.0;
  double yellow_below_ft = 1000.0;
};

struct EdgeSettings {
  bool enabled = true;
  bool silhouettes = true;
  double silhouette_threshold = 0.04;  // relative depth jump within the 3x3 window
  Rgb silhouette_colour{0.05f, 0.05f, 0.08f};
  double silhouette_width_px = 1.0;
  bool ridges = true;                  // ridges and valleys from normal variation
  double ridge_threshold = 0.12;
  Rgb ridge_colour{0.95f, 0.95f, 0.9f};
  Rgb valley_colour{0.10f, 0.12f, 0.25f};
  double ridge_width_px = 1.0;
  bool suggestive_contours = false;
  double contour_threshold = 0.3;      // n·v below this at a local minimum of n·v
  Rgb contour_colour{0.15f, 0.12f, 0.10f};
  double contour_width_px = 1.0;
  double opacity = 0.75;
  double fade_distance_m = 60000.0;    // lines fade out towards this distance
};

struct GridSettings {
  bool enabled = true;
  bool arc_minutes = false;     // false: metres in the scene's ENU plane
  double spacing_m = units::kMetresPerNm;    // one nautical mile
  double spacing_arcmin = 1.0;
  double width_px = 1.2;
  // Dark, as a map's graticule drawn into the ground: the symbology's colours
  // are bright over a dark halo, so a grid line never reads as a symbol.
  Rgb colour{0.06f, 0.06f, 0.10f};
  double opacity = 0.40;
  double fade_distance_m = 30000.0;
};

struct FogSettings {
  bool enabled = false;
  double density_per_km = 0.03;  // at sea level
  double height_falloff_per_km = 0.6;
  Rgb colour{0.72f, 0.78f, 0.85f};
};

struct AerialSettings {
  bool enabled = true;
  double turbidity = 2.0;        // Mie haze multiplier (1 = clear)
  double sun_intensity = 20.0;
  double exposure = 1.0;
};

struct DofSettings {
  bool enabled = false;
  double focus_distance_m = 8000.0;
  double focus_range_m = 4000.0;   // sharp within ± this
  double max_blur_px = 6.0;
};

struct VolumetricSettings {
  bool enabled = false;
  double strength = 0.5;
  std::int64_t samples = 48;
  double decay = 0.96;
};

// Geo-spatial layers drawn over the terrain after the post passes ([trajectory]
// [runways] [traffic]; docs/rendering.md "Trajectory, runways and traffic").
enum class TrajectoryStyle { kTube, kBoxes };     // tube, or Garmin-style pathway boxes
enum class GhostStyle { kOff, kTranslucent, kOutline };  // what hidden parts look like

struct TrajectorySettings {
  bool enabled = true;
  TrajectoryStyle style = TrajectoryStyle::kTube;
  std::int64_t tube_sides = 6;         // cross-section polygon (6 = hexagon)
  double tube_radius_m = 30.0;
  Rgb tube_colour{0.85f, 0.25f, 0.85f};
  double near_fade_m = 250.0;          // the tube fades out this close to the eye (unobtrusive near)
  // Halo: a soft band around the path, its screen width growing with distance.
  bool halo = false;
  Rgb halo_colour{1.0f, 1.0f, 1.0f};
  double halo_opacity = 0.45;
  double halo_near_px = 1.0;           // extra width each side at the eye...
  double halo_far_px = 9.0;            // ...growing linearly to this at halo_far_m
  double halo_far_m = 20000.0;
  // Ghosting: parts hidden by terrain drawn through it.
  GhostStyle ghost = GhostStyle::kTranslucent;
  double ghost_opacity = 0.4;
  // Attribute encoding (Trajectory's channels).
  bool colour_by_attributes = false;   // channel a on the upper faces, b on the lower
  Rgb colour_a_low{1.0f, 0.95f, 0.25f};   // yellow...
  Rgb colour_a_high{0.85f, 0.05f, 0.05f}; // ...to red
  Rgb colour_b_low{0.75f, 0.88f, 1.0f};   // light blue...
  Rgb colour_b_high{0.05f, 0.12f, 0.50f}; // ...to dark blue
  bool width_by_attribute = false;
  double width_max_scale = 3.0;        // radius × (1 .. this) over the width channel's range
  // Distance lines: vertical lines from the path down to the terrain.
  bool distance_lines = false;
  double distance_line_spacing_m = 926.0;  // 0.5 NM along the path
  double distance_line_width_px = 1.5;
  Rgb distance_line_colour{1.0f, 1.0f, 1.0f};
  double distance_line_opacity = 0.8;
  double distance_line_speed_mps = 0.0;    // > 0: the lines move along the path, away from the start
  // Pathway boxes (style = boxes).
  double box_width_m = 200.0;
  double box_height_m = 120.0;
  double box_bar_m = 7.0;              // frame thickness
  double box_spacing_m = 556.0;        // 0.3 NM
  double box_range_m = 15000.0;        // boxes farther than this from the eye are not drawn
  Rgb box_colour{0.90f, 0.20f, 0.90f};
  bool operator==(const TrajectorySettings&) const = default;
};

struct RunwaySettings {
  bool enabled = true;
  Rgb surface_colour{0.30f, 0.30f, 0.33f};
  Rgb marking_colour{0.95f, 0.95f, 0.95f};
  Rgb landing_colour{0.20f, 0.95f, 1.0f};  // the landing runway's outline and extended centreline
  double line_width_px = 1.5;
  double extended_centreline_nm = 10.0;    // from the landing threshold outwards (0 = none)
  // Airport signs (certified-SVS behaviour): sign from sign_nm, identifier from
  // ident_nm, nothing inside sign_min_nm.
  bool signs = true;
  double sign_nm = 15.0;
  double ident_nm = 8.0;
  double sign_min_nm = 4.5;
  bool operator==(const RunwaySettings&) const = default;
};

struct TrafficSettings {
  bool enabled = true;
  Rgb colour{0.30f, 0.95f, 1.0f};       // other and proximate traffic
  Rgb alert_colour{1.0f, 0.70f, 0.0f};  // traffic alert
  double symbol_px = 14.0;
  bool labels = true;                   // relative-altitude digits by each symbol (declutter removes them)
  double range_nm = 20.0;               // not drawn beyond
  double proximate_nm = 6.0;            // filled diamond within this and proximate_ft
  double proximate_ft = 1200.0;
};

// Weather from the datalink's weather grid and hazard cells ([weather];
// docs/rendering.md "Weather"). Nothing is drawn until Renderer::set_weather.
enum class WeatherQuantity { kReflectivity, kWindSpeed, kTurbulence };
enum class WeatherSlice { kColumnMax, kAircraftAltitude };  // which value of a column is shown
enum class WeatherBlend { kShaded, kMultiply, kMix };

struct WeatherSettings {
  bool enabled = true;
  // Intrinsic: the value coloured into the terrain surface.
  bool intrinsic = true;
  WeatherQuantity quantity = WeatherQuantity::kReflectivity;
  WeatherSlice slice = WeatherSlice::kColumnMax;
  // shaded: the data colour replaces the terrain colour under the same light;
  // multiply: data colour times the shaded terrain; mix: data colour over it.
  WeatherBlend blend = WeatherBlend::kShaded;
  double opacity = 0.65;
  // Extrinsic: wind arrows (instanced, 3D) and hazard-cell volumes.
  bool wind_glyphs = false;
  std::int64_t max_glyphs = 1500;     // per frame; thinned evenly beyond this
  double glyph_spacing_m = 4000.0;    // at least this apart horizontally
  double glyph_range_m = 40000.0;     // none farther from the eye
  double glyph_min_ft = 0.0;          // layers (by middle altitude) that get arrows
  double glyph_max_ft = 40000.0;
  double glyph_m_per_kt = 30.0;       // arrow length per knot of wind
  double wind_scale_max_kt = 100.0;   // top of the blue-to-red speed scale
  bool cells = true;
  double cell_opacity = 0.12;      // walls; a near storm's walls cover the view
  // Hazard highlighting: these in hazard_colour, everything else de-emphasised.
  bool highlight = false;
  double hazard_dbz = 40.0;
  double hazard_wind_kt = 50.0;
  bool hazard_growing = true;         // cells whose trend is growing
  Rgb hazard_colour{1.0f, 0.0f, 1.0f};
  double deemphasis = 0.6;            // 0: as is, 1: grey and dim
  // Magnifying lens (focus + context) over the finished 3D image.
  bool lens = false;
  double lens_x = 0.68, lens_y = 0.62;  // centre, fractions of width / height from the top left
  double lens_radius = 0.2;             // fraction of the image height
  double lens_zoom = 2.5;
  bool legend = true;                 // a legend per active colour scale (the caller's overlay)
};

// How the frame is built (docs/performance.md "The frame").
//   kForward: the terrain's own fragment shader shades it (every pass that needs
//     only the pixel's own surface), the sky is drawn only where no terrain is,
//     the edges read two lean targets; the scene may be drawn at a scale of the
//     output (dynamic resolution). Methods only the deferred frame has (depth of
//     field, volumetric light) switch a frame to kDeferred by themselves.
//   kDeferred: the G-buffer (5 targets) and the post chain, always at full size.
enum class FramePath : std::uint8_t { kForward, kDeferred };

struct RenderSettings {
  ShadingSettings shading;
  ColouringSettings colouring;
  EdgeSettings edges;
  GridSettings grid;
  FogSettings fog;
  AerialSettings aerial;
  DofSettings dof;
  VolumetricSettings volumetric;
  TrajectorySettings trajectory;
  RunwaySettings runways;
  TrafficSettings traffic;
  WeatherSettings weather;
  // Post-processing order after the G-buffer; names from the pass table
  // (svs/display/pass_registry.h), which a test checks this default against.
  std::vector<std::string> order{"shading", "weather", "edges", "grid", "aerial", "fog", "dof", "volumetric"};
  bool profile_passes = false;   // glFinish + time around every pass
  // Consecutive pointwise passes (all but dof, volumetric) run as one generated
  // shader: the same image, one G-buffer fetch instead of one per pass.
  bool fuse_passes = true;
  FramePath frame = FramePath::kForward;
  // The forward frame's upscale (a scene drawn below the output size): strength
  // of its unsharp mask, 0 = plain bilinear (the driver's blit: on llvmpipe 4.5 ms at
  // 1024x768 against 8.6 ms for the five-tap sharpening shader).
  double upscale_sharpness = 0.0;
};

// The post-pass names `order` may contain (the pass table's, in its order).
const std::vector<std::string>& post_pass_names();

}  // namespace svs::display
