// svs/display/render_settings.h — every rendering method and its parameters,
// per layer. The config file's [shading] [colouring] [edges] [grid] [fog]
// [aerial] [dof] [volumetric] tables map onto this; docs/rendering.md explains
// each method.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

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
  double spacing_m = 1852.0;    // one nautical mile
  double spacing_arcmin = 1.0;
  double width_px = 1.2;
  Rgb colour{1.0f, 1.0f, 1.0f};
  double opacity = 0.45;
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

struct RenderSettings {
  ShadingSettings shading;
  ColouringSettings colouring;
  EdgeSettings edges;
  GridSettings grid;
  FogSettings fog;
  AerialSettings aerial;
  DofSettings dof;
  VolumetricSettings volumetric;
  // Post-processing order after the G-buffer; names from post_pass_names().
  std::vector<std::string> order{"shading", "edges", "grid", "aerial", "fog", "dof", "volumetric"};
  bool profile_passes = false;   // glFinish + time around every pass
};

// The post-pass names `order` may contain.
const std::vector<std::string>& post_pass_names();

}  // namespace svs::display
