#include "svs/app/interactive.h"
#include "svs/core/units.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>
#include <system_error>

namespace svs::app {

// Moved from display/ with the program: the renderer's vocabulary unqualified.
using namespace svs::display;  // NOLINT(google-build-using-namespace)
namespace {

double wrap360(double d) {
  d = std::fmod(d, 360.0);
  return d < 0.0 ? d + 360.0 : d;
}

// Local flat-earth offsets: fine over a tour leg or a frame's movement.
void move(AircraftPose& p, double north_m, double east_m) {
  p.lat_deg += north_m / units::metres_per_deg_lat(p.lat_deg);
  p.lon_deg += east_m / units::metres_per_deg_lon(p.lat_deg);
}

bool* toggle_for(Action a, RenderSettings& r) {
  switch (a) {
    case Action::kToggleShading: return &r.shading.enabled;
    case Action::kToggleEdges: return &r.edges.enabled;
    case Action::kToggleGrid: return &r.grid.enabled;
    case Action::kToggleAerial: return &r.aerial.enabled;
    case Action::kToggleFog: return &r.fog.enabled;
    case Action::kToggleDof: return &r.dof.enabled;
    case Action::kToggleVolumetric: return &r.volumetric.enabled;
    case Action::kToggleTrajectory: return &r.trajectory.enabled;
    case Action::kToggleRunways: return &r.runways.enabled;
    case Action::kToggleTraffic: return &r.traffic.enabled;
    default: return nullptr;
  }
}

}  // namespace

const std::vector<KeyBinding>& key_bindings() {
  static const std::vector<KeyBinding> bindings{
      {"1", Action::kToggleShading, "shading on/off"},
      {"2", Action::kToggleEdges, "edges on/off"},
      {"3", Action::kToggleGrid, "grid on/off"},
      {"4", Action::kToggleAerial, "aerial perspective on/off"},
      {"5", Action::kToggleFog, "fog on/off"},
      {"6", Action::kToggleDof, "depth of field on/off"},
      {"7", Action::kToggleVolumetric, "volumetric light on/off"},
      {"8", Action::kToggleTrajectory, "trajectory layer on/off"},
      {"9", Action::kToggleRunways, "runways layer on/off"},
      {"0", Action::kToggleTraffic, "traffic layer on/off"},
      {"d", Action::kStepDeclutter, "declutter: full -> reduced -> minimal -> full"},
      {"bracketleft", Action::kNarrowerFov, "field of view 5° narrower ([)"},
      {"bracketright", Action::kWiderFov, "field of view 5° wider (])"},
      {"s", Action::kSaveConfig, "save the configuration (the --config file, else svs.toml)"},
      {"r", Action::kReloadConfig, "reload the --config file now"},
      {"f", Action::kToggleFreeCamera, "free camera on/off (keyboard and mouse fly it)"},
      {"t", Action::kToggleTour, "tour on/off (follows the scenario's path)"},
      {"q", Action::kQuit, "quit"},
      {"Escape", Action::kQuit, "quit"},
  };
  return bindings;
}

std::optional<Action> action_for_key(std::string_view keysym) {
  for (const auto& b : key_bindings()) {
    if (keysym == b.key) return b.action;
  }
  return std::nullopt;
}

const char* to_string(CameraSource source) {
  switch (source) {
    case CameraSource::kDatalink: return "datalink";
    case CameraSource::kFree: return "free camera";
    case CameraSource::kTour: return "tour";
  }
  return "?";
}

bool FreeCamera::handle(const InputEvent& e) {
  const bool press = e.type == InputEvent::Type::kKeyPress;
  if (e.type == InputEvent::Type::kKeyPress || e.type == InputEvent::Type::kKeyRelease) {
    bool* held = e.key == "Up" ? &up_ : e.key == "Down" ? &down_ : e.key == "Left" ? &left_ : e.key == "Right" ? &right_
               : e.key == "Home" ? &climb_ : e.key == "End" ? &descend_ : nullptr;
    if (held != nullptr) {
      *held = press;
      return true;
    }
    if (press && (e.key == "Prior" || e.key == "Next")) {
      speed_kt_ = std::clamp(speed_kt_ + (e.key == "Prior" ? kSpeedStepKt : -kSpeedStepKt), 0.0, kMaxSpeedKt);
      return true;
    }
    return false;
  }
  switch (e.type) {
    case InputEvent::Type::kButtonPress:
      if (e.button == 1) {
        dragging_ = true;
        drag_x_ = e.x;
        drag_y_ = e.y;
        return true;
      }
      if (e.button == 4 || e.button == 5) {
        speed_kt_ = std::clamp(speed_kt_ + (e.button == 4 ? kSpeedStepKt : -kSpeedStepKt), 0.0, kMaxSpeedKt);
        return true;
      }
      return false;
    case InputEvent::Type::kButtonRelease:
      if (e.button != 1) return false;
      dragging_ = false;
      return true;
    case InputEvent::Type::kPointerMotion:
      if (!dragging_) return false;
      // Drag the view: right turns right, up pitches up (the scene follows the hand).
      pose_.heading_deg = wrap360(pose_.heading_deg + (e.x - drag_x_) * kDragDegPerPx);
      pose_.pitch_deg = std::clamp(pose_.pitch_deg - (e.y - drag_y_) * kDragDegPerPx, -89.0, 89.0);
      drag_x_ = e.x;
      drag_y_ = e.y;
      return true;
    default: return false;
  }
}

const AircraftPose& FreeCamera::step(double dt_s) {
  pose_.pitch_deg = std::clamp(pose_.pitch_deg + ((up_ ? 1 : 0) - (down_ ? 1 : 0)) * kPitchRateDegS * dt_s, -89.0, 89.0);
  pose_.heading_deg = wrap360(pose_.heading_deg + ((right_ ? 1 : 0) - (left_ ? 1 : 0)) * kTurnRateDegS * dt_s);
  pose_.roll_deg = 0.0;
  const double v = speed_kt_ * units::kKnotsToMps;
  const double horizontal = v * std::cos(pose_.pitch_deg * units::kDeg) * dt_s;
  move(pose_, horizontal * std::cos(pose_.heading_deg * units::kDeg), horizontal * std::sin(pose_.heading_deg * units::kDeg));
  pose_.altitude_ft_msl += (v * std::sin(pose_.pitch_deg * units::kDeg) * dt_s) / units::kFeetToMetres +
                           ((climb_ ? 1 : 0) - (descend_ ? 1 : 0)) * kClimbFpm / 60.0 * dt_s;
  return pose_;
}

Tour::Tour(std::vector<Waypoint> waypoints, double speed_kt) : speed_mps_(std::max(1.0, speed_kt) * units::kKnotsToMps) {
  if (waypoints.size() < 2) return;
  for (std::size_t i = 0; i < waypoints.size(); ++i) {
    const Waypoint& a = waypoints[i];
    const Waypoint& b = waypoints[(i + 1) % waypoints.size()];  // the last leg closes the loop
    const double north = (b.lat_deg - a.lat_deg) * units::metres_per_deg_lat(a.lat_deg);
    const double east = (b.lon_deg - a.lon_deg) * units::metres_per_deg_lon(a.lat_deg);
    const double ground = std::hypot(north, east);
    if (ground < 1.0) continue;
    const double climb_m = (b.altitude_ft_msl - a.altitude_ft_msl) * units::kFeetToMetres;
    legs_.push_back({a, b, ground, length_m_, wrap360(std::atan2(east, north) / units::kDeg), std::atan2(climb_m, ground) / units::kDeg});
    length_m_ += ground;
  }
}

AircraftPose Tour::at(double t_s) const {
  AircraftPose p;
  if (legs_.empty()) return p;
  const double s = std::fmod(std::max(0.0, t_s) * speed_mps_, length_m_);
  std::size_t i = 0;
  while (i + 1 < legs_.size() && s >= legs_[i + 1].start_m) ++i;
  const Leg& leg = legs_[i];
  const double f = std::clamp((s - leg.start_m) / leg.length_m, 0.0, 1.0);
  p.lat_deg = leg.from.lat_deg + f * (leg.to.lat_deg - leg.from.lat_deg);
  p.lon_deg = leg.from.lon_deg + f * (leg.to.lon_deg - leg.from.lon_deg);
  p.altitude_ft_msl = leg.from.altitude_ft_msl + f * (leg.to.altitude_ft_msl - leg.from.altitude_ft_msl);
  p.pitch_deg = leg.pitch_deg;
  // Turn towards the next leg over the last kTurnLeadM, banked with the turn.
  const Leg& next = legs_[(i + 1) % legs_.size()];
  const double to_go = leg.length_m - (s - leg.start_m);
  const double lead = std::min(kTurnLeadM, leg.length_m / 2.0);
  double turn = std::remainder(next.heading_deg - leg.heading_deg, 360.0);
  const double w = to_go < lead ? 0.5 * (1.0 - to_go / lead) : 0.0;
  // ...and the first half of the next turn's blend continues on the next leg.
  const Leg& prev = legs_[(i + legs_.size() - 1) % legs_.size()];
  const double done = s - leg.start_m;
  const double prev_turn = std::remainder(leg.heading_deg - prev.heading_deg, 360.0);
  const double prev_lead = std::min(kTurnLeadM, leg.length_m / 2.0);
  const double w_prev = done < prev_lead ? 0.5 * (1.0 - done / prev_lead) : 0.0;
  p.heading_deg = wrap360(leg.heading_deg + w * turn - w_prev * prev_turn);
  // Banked into the turn, rolling in and out over a quarter of the blend.
  const double bank_in = std::clamp(turn * 0.5, -25.0, 25.0) * std::min(1.0, 4.0 * w);
  const double bank_out = std::clamp(prev_turn * 0.5, -25.0, 25.0) * std::min(1.0, 4.0 * w_prev);
  p.roll_deg = w > 0.0 ? bank_in : bank_out;
  return p;
}

InteractiveEffects handle_input(const InputEvent& e, Config& cfg, InteractiveState& state) {
  InteractiveEffects fx;
  if (state.source == CameraSource::kFree && state.free_camera.handle(e)) return fx;
  if (e.type != InputEvent::Type::kKeyPress) return fx;
  const auto action = action_for_key(e.key);
  if (!action) return fx;
  if (bool* flag = toggle_for(*action, cfg.render)) {
    *flag = !*flag;
    fx.render_settings = true;
    for (const auto& b : key_bindings()) {
      if (b.action == *action) fx.message = std::string(b.help).substr(0, std::string(b.help).find(" on/off")) + (*flag ? " on" : " off");
    }
    return fx;
  }
  switch (*action) {
    case Action::kStepDeclutter:
      cfg.symbology.declutter = symbology::next(cfg.symbology.declutter);
      fx.declutter = true;
      fx.message = std::string("declutter ") + symbology::to_string(cfg.symbology.declutter);
      break;
    case Action::kNarrowerFov:
    case Action::kWiderFov: {
      const double step = *action == Action::kWiderFov ? kFovStepDeg : -kFovStepDeg;
      cfg.view.horizontal_fov_deg = std::clamp(cfg.view.horizontal_fov_deg + step, 10.0, 150.0);  // the key's range
      fx.view = true;
      fx.message = "field of view " + std::to_string(static_cast<int>(std::lround(cfg.view.horizontal_fov_deg))) + "°";
      break;
    }
    case Action::kSaveConfig: fx.save = true; fx.message = "save " + save_path(cfg); break;
    case Action::kReloadConfig: fx.reload = !cfg.source_path.empty(); fx.message = fx.reload ? "reload " + cfg.source_path : "no --config file to reload"; break;
    case Action::kToggleFreeCamera:
    case Action::kToggleTour: {
      const CameraSource wanted = *action == Action::kToggleFreeCamera ? CameraSource::kFree : CameraSource::kTour;
      state.source = state.source == wanted ? CameraSource::kDatalink : wanted;
      fx.camera_source = true;
      fx.message = std::string("camera: ") + to_string(state.source);
      break;
    }
    case Action::kQuit: fx.quit = true; fx.message = "quit"; break;
    default: break;
  }
  return fx;
}

std::string save_path(const Config& cfg) { return cfg.source_path.empty() ? "svs.toml" : cfg.source_path; }

Status save_config(const Config& cfg, const std::string& path) {
  std::ofstream out(path, std::ios::trunc);
  out << config_to_toml(cfg);
  out.close();
  if (!out) return make_error(ErrorCode::kIo, "cannot write config file " + path);
  return {};
}

ConfigWatcher::ConfigWatcher(std::string path) : path_(std::move(path)) { seen_ = mtime(); }

std::optional<std::filesystem::file_time_type> ConfigWatcher::mtime() const {
  std::error_code ec;
  const auto t = std::filesystem::last_write_time(path_, ec);
  if (ec) return std::nullopt;
  return t;
}

bool ConfigWatcher::changed() {
  const auto now = mtime();
  if (!now || now == seen_) return false;  // a file being replaced may be missing for a moment
  seen_ = now;
  return true;
}

void ConfigWatcher::mark_current() { seen_ = mtime(); }

Status reload_config(const std::string& path, Config& cfg) {
  Config next = cfg;
  if (Status s = load_config_file(path, next); !s) return s;
  // Live: what the keys change. Everything else keeps its running value.
  cfg.render = next.render;
  cfg.view.horizontal_fov_deg = next.view.horizontal_fov_deg;
  cfg.symbology = next.symbology;
  return {};
}

}  // namespace svs::app
