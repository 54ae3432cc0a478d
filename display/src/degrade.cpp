#include "svs/display/degrade.h"

#include <cassert>
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "svs/display/pass_registry.h"

namespace svs::display {

// The sheddable passes of the pass table, then the finer steps inside passes.
const std::vector<std::string>& degrade_step_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> v;
    for (const PassInfo& p : post_passes()) {
      if (p.sheddable) v.emplace_back(p.name);
    }
    for (const char* step : {"contours", "glyphs", "tau"}) v.emplace_back(step);
    return v;
  }();
  return names;
}

namespace {

// A sheddable pass of the pass table, or null for the finer steps.
const PassInfo* sheddable_pass(const std::string& name) {
  const PassInfo* p = find_post_pass(name);
  return p != nullptr && p->sheddable && p->flag != nullptr ? p : nullptr;
}

// Whether shedding the named step changes anything for these settings.
bool sheds_something(const std::string& name, const RenderSettings& s) {
  if (const PassInfo* p = sheddable_pass(name)) return pass_switched_on(*p, s);
  if (name == "contours") return s.edges.enabled && s.edges.suggestive_contours;
  if (name == "glyphs") return s.weather.enabled && s.weather.wind_glyphs && s.weather.max_glyphs > 0;
  return false;
}

void shed(const std::string& name, RenderSettings& s) {
  if (const PassInfo* p = sheddable_pass(name)) p->flag(s) = false;
  else if (name == "contours") s.edges.suggestive_contours = false;
  else if (name == "glyphs") s.weather.wind_glyphs = false;
}

}  // namespace

DegradePolicy::DegradePolicy(DegradeSettings settings, double period_s, const RenderSettings& base, double tau_px,
                             bool has_lod)
    : settings_(std::move(settings)), period_ms_(period_s * 1000.0), has_lod_(has_lod), base_(base), base_tau_px_(tau_px),
      current_(base), tau_px_(tau_px), scale_(std::clamp(settings_.scale_max, 0.25, 1.0)) {
  assert(period_s > 0.0);
  rebuild();
}

void DegradePolicy::set_base(const RenderSettings& base, double tau_px) {
  base_ = base;
  base_tau_px_ = tau_px;
  rebuild();
  level_ = std::min(level_, max_level());
  apply();
}

void DegradePolicy::rebuild() {
  steps_.clear();
  for (const std::string& name : settings_.order) {
    if (name == "tau") {
      // Steps of tau_step up to the cap, the cap last (a bound already at the cap sheds nothing).
      if (!has_lod_ || settings_.tau_cap_px <= base_tau_px_) continue;
      for (double tau = base_tau_px_ * settings_.tau_step; settings_.tau_step > 1.0 && tau < settings_.tau_cap_px - 1e-9;
           tau *= settings_.tau_step) {
        steps_.push_back({name, tau});
      }
      steps_.push_back({name, settings_.tau_cap_px});
    } else if (sheds_something(name, base_)) {
      steps_.push_back({name, 0.0});
    }
  }
}

void DegradePolicy::apply() {
  current_ = base_;
  tau_px_ = base_tau_px_;
  for (int i = 0; i < level_; ++i) {
    const Step& step = steps_[static_cast<std::size_t>(i)];
    if (step.name == "tau") tau_px_ = step.tau_px;
    else shed(step.name, current_);
  }
}

bool DegradePolicy::record(std::uint64_t frame, double t_s, double frame_ms) {
  if (!settings_.enabled) return false;
  if (settings_.dynamic_scale && settings_.scale_step > 0.0) {
    const double step = settings_.scale_step;
    const double floor_scale = std::min(std::max(settings_.scale_min, 0.25), scale_);
    const double ceiling = std::clamp(settings_.scale_max, floor_scale, 1.0);
    if (frame_ms > settings_.shed_above * period_ms_ && scale_ > floor_scale + 1e-9) {
      // Per-pixel cost goes as the scale squared: aim the next frame at scale_aim of the period.
      const double wanted = scale_ * std::sqrt(settings_.scale_aim * period_ms_ / frame_ms);
      const double stepped = std::floor(wanted / step + 1e-6) * step;  // whole steps: a few target sizes
      scale_ = std::max(floor_scale, std::min(stepped, scale_ - step));
      ++scale_changes_;
      scale_under_in_a_row_ = 0;
      over_in_a_row_ = 0;
      under_in_a_row_ = 0;
      return false;  // no cue is shed while the scale can still come down
    }
    scale_under_in_a_row_ = frame_ms < settings_.scale_raise_below * period_ms_ ? scale_under_in_a_row_ + 1 : 0;
    if (level_ == 0 && scale_ < ceiling - 1e-9 && scale_under_in_a_row_ >= settings_.scale_raise_after) {
      scale_ = std::min(ceiling, scale_ + step);
      ++scale_changes_;
      scale_under_in_a_row_ = 0;
    }
  }
  if (frame_ms > settings_.shed_above * period_ms_) {
    ++over_in_a_row_;
    under_in_a_row_ = 0;
  } else if (frame_ms < settings_.restore_below * period_ms_) {
    ++under_in_a_row_;
    over_in_a_row_ = 0;
  } else {
    over_in_a_row_ = 0;
    under_in_a_row_ = 0;
  }
  std::string action;
  if (over_in_a_row_ >= settings_.shed_after && level_ < max_level()) {
    const Step& step = steps_[static_cast<std::size_t>(level_)];
    ++level_;
    action = "shed " + step.name;
    if (step.name == "tau") {
      char text[32];
      std::snprintf(text, sizeof text, " %.2f px", step.tau_px);
      action += text;
    }
  } else if (under_in_a_row_ >= settings_.restore_after && level_ > 0) {
    --level_;
    const Step& step = steps_[static_cast<std::size_t>(level_)];
    action = "restore " + step.name;
    if (step.name == "tau") {
      char text[32];
      std::snprintf(text, sizeof text, " %.2f px", level_ > 0 && steps_[static_cast<std::size_t>(level_ - 1)].name == "tau"
                                                       ? steps_[static_cast<std::size_t>(level_ - 1)].tau_px
                                                       : base_tau_px_);
      action += text;
    }
  } else {
    return false;
  }
  over_in_a_row_ = 0;
  under_in_a_row_ = 0;
  apply();
  events_.push_back({frame, t_s, level_, action, frame_ms});
  return true;
}

const std::vector<std::string>& render_profile_names() {
  static const std::vector<std::string> names{"full", "lean"};
  return names;
}

Result<RenderProfile> render_profile(const std::string& name, const RenderSettings& base) {
  RenderProfile p;
  p.name = name;
  RenderSettings& s = p.settings;
  s = base;
  s.shading.enabled = true;
  s.edges.enabled = true;
  s.edges.silhouettes = true;
  s.edges.ridges = true;
  s.edges.suggestive_contours = false;
  s.grid.enabled = true;
  s.dof.enabled = false;
  s.volumetric.enabled = false;
  s.trajectory.enabled = true;
  s.trajectory.style = TrajectoryStyle::kTube;
  s.runways.enabled = true;
  s.traffic.enabled = true;
  if (name == "full") {
    p.rate_hz = 30.0;
    s.shading.ambient_occlusion = true;
    s.shading.shadows = true;
    s.aerial.enabled = true;
    s.fog.enabled = false;
    s.weather.enabled = true;
    s.weather.intrinsic = true;
    s.weather.highlight = true;
    s.weather.cells = true;
    s.trajectory.halo = true;
    if (s.trajectory.ghost == GhostStyle::kOff) s.trajectory.ghost = GhostStyle::kTranslucent;
  } else if (name == "lean") {
    p.rate_hz = 60.0;
    s.shading.ambient_occlusion = false;
    s.shading.shadows = false;
    s.aerial.enabled = false;
    s.fog.enabled = true;
    s.weather.enabled = false;
    s.trajectory.halo = false;
    s.trajectory.ghost = GhostStyle::kOff;
  } else {
    return make_error(ErrorCode::kConfig, "unknown render profile '" + name + "' (full, lean)");
  }
  return p;
}

}  // namespace svs::display
