// svs/display/degrade.h — the frame-budget degrade policy and the built-in
// render profiles.
//
// When frames run long the policy sheds rendering work in a documented order
// (docs/performance.md "Degrade policy"): depth of field, volumetric light,
// suggestive contours, wind glyphs, then the terrain's screen-space error tau up
// to a cap (chunked LOD only: pass has_lod = false and there are no tau steps).
// Fog is a step name too, not in the default order: the lean profile needs it. It sheds one step after `shed_after`
// frames in a row over `shed_above` of the period and restores one step after
// `restore_after` frames in a row under `restore_below`; every change is kept
// as an event (and logged by the caller), so a missed deadline is never silent.
// Steps that would change nothing for the configured settings (DOF already
// off) are skipped, so each level really sheds something.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "svs/core/result.h"
#include "svs/display/render_settings.h"

namespace svs::display {

struct DegradeSettings {
  bool enabled = true;
  // Names from degrade_step_names(), in shedding order; "tau" repeats up to the cap.
  std::vector<std::string> order{"dof", "volumetric", "contours", "glyphs", "tau"};
  double shed_above = 0.9;           // fraction of the frame period
  std::int64_t shed_after = 3;       // frames in a row over it
  double restore_below = 0.6;        // fraction of the frame period
  std::int64_t restore_after = 90;   // frames in a row under it
  double tau_step = 1.5;             // tau multiplied by this per "tau" level...
  double tau_cap_px = 2.0;           // ...never above this (pixels)
  // Dynamic resolution (the forward frame): a frame over shed_above first
  // lowers the 3D scene's linear scale, towards a frame of scale_aim of the
  // period (the scene's cost goes as the scale squared), never below
  // scale_min; cues are shed only at scale_min. The scale rises by scale_step
  // after scale_raise_after frames in a row under scale_raise_below, once no
  // cue is shed. scale_max is where it starts and its ceiling (and the fixed
  // scale where the policy does not run, as in svs replay).
  bool dynamic_scale = true;
  double scale_min = 0.7;
  double scale_max = 1.0;
  double scale_step = 0.05;
  double scale_aim = 0.75;
  double scale_raise_below = 0.65;
  std::int64_t scale_raise_after = 15;
};

// "dof", "volumetric", "contours", "fog", "glyphs", "tau".
const std::vector<std::string>& degrade_step_names();

struct DegradeEvent {
  std::uint64_t frame = 0;
  double t_s = 0.0;
  int level = 0;           // after the change
  std::string action;      // "shed dof", "restore dof", "shed tau 1.50 px", ...
  double frame_ms = 0.0;   // the frame that triggered it
};

class DegradePolicy {
 public:
  // base: the configured settings (level 0); tau_px: the configured LOD error
  // bound; has_lod false (a grid-mesh terrain): tau steps would change nothing.
  DegradePolicy(DegradeSettings settings, double period_s, const RenderSettings& base, double tau_px = 1.0,
                bool has_lod = true);

  // One finished frame. Returns true when the level changed: the caller then
  // applies settings() (and tau_px() to a chunked-LOD terrain).
  bool record(std::uint64_t frame, double t_s, double frame_ms);

  int level() const { return level_; }
  int max_level() const { return static_cast<int>(steps_.size()); }
  const RenderSettings& settings() const { return current_; }
  double tau_px() const { return tau_px_; }
  // The 3D scene's linear scale for the next frame (FrameView::scene_scale).
  double scene_scale() const { return scale_; }
  std::uint64_t scale_changes() const { return scale_changes_; }
  const std::vector<DegradeEvent>& events() const { return events_; }
  // Replaces the configured settings (config reload, a key): the level stays, re-applied.
  void set_base(const RenderSettings& base, double tau_px);

 private:
  struct Step {
    std::string name;
    double tau_px = 0.0;  // "tau" steps: the bound at this step
  };
  void rebuild();
  void apply();

  DegradeSettings settings_;
  double period_ms_;
  bool has_lod_;
  RenderSettings base_;
  double base_tau_px_;
  std::vector<Step> steps_;
  int level_ = 0;
  std::int64_t over_in_a_row_ = 0, under_in_a_row_ = 0;
  RenderSettings current_;
  double tau_px_;
  double scale_;
  std::int64_t scale_under_in_a_row_ = 0;
  std::uint64_t scale_changes_ = 0;
  std::vector<DegradeEvent> events_;
};

// Built-in profiles for `svs bench` and `svs run --profile`: what the frame
// must draw and at which rate (docs/performance.md "Profiles").
//   full: shading + AO + shadows, silhouettes and ridges, grid, aerial perspective,
//         weather (intrinsic colour + hazard highlighting + cells), trajectory tube
//         with halo and ghosting, runways, traffic, full symbology; 30 Hz.
//   lean: shading (no AO), silhouettes and ridges, grid, fog, tube (no halo, no
//         ghosting), runways, traffic, full symbology; 60 Hz.
struct RenderProfile {
  std::string name;
  double rate_hz = 30.0;
  RenderSettings settings;
};
const std::vector<std::string>& render_profile_names();
// The profile applied over base (colours, sun, layer parameters stay base's).
Result<RenderProfile> render_profile(const std::string& name, const RenderSettings& base);

}  // namespace svs::display
