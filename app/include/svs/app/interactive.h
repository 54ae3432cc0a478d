// svs/app/interactive.h — what the prototype window's keys and mouse do.
//
// Pure: events in, changes to a Config and a small state out. The platform
// only delivers InputEvents; `svs run --window` feeds them here each frame and
// applies the result (render settings, FOV, declutter, save/reload, camera
// source). The bindings are the table key_bindings() returns (README, docs).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "svs/display/camera.h"
#include "svs/app/config.h"
#include "svs/display/input_event.h"

namespace svs::app {

enum class Action {
  kToggleShading, kToggleEdges, kToggleGrid, kToggleAerial, kToggleFog, kToggleDof, kToggleVolumetric,
  kToggleTrajectory, kToggleRunways, kToggleTraffic,
  kStepDeclutter, kNarrowerFov, kWiderFov, kSaveConfig, kReloadConfig, kToggleFreeCamera, kToggleTour, kQuit,
};

struct KeyBinding {
  const char* key;   // X keysym name
  Action action;
  const char* help;
};
const std::vector<KeyBinding>& key_bindings();
std::optional<Action> action_for_key(std::string_view keysym);

inline constexpr double kFovStepDeg = 5.0;

// Where the camera's pose comes from.
enum class CameraSource {
  kDatalink,  // the state store (scripted flight, held pose, a receiver)
  kFree,      // flown with the keyboard and mouse
  kTour,      // follows the scenario's path at its own pace
};
const char* to_string(CameraSource source);

// A camera flown by hand: arrows pitch and turn, Home/End climb and descend,
// Prior/Next (page up/down) or the wheel change speed, dragging with the left
// button looks around. Moves along its heading and pitch.
class FreeCamera {
 public:
  static constexpr double kPitchRateDegS = 20.0, kTurnRateDegS = 30.0, kClimbFpm = 2000.0;
  static constexpr double kSpeedStepKt = 20.0, kMaxSpeedKt = 600.0, kDragDegPerPx = 0.2;

  void set_pose(const display::AircraftPose& pose) { pose_ = pose; }
  const display::AircraftPose& pose() const { return pose_; }
  double speed_kt() const { return speed_kt_; }
  // True when the event is one of the free camera's controls.
  bool handle(const display::InputEvent& event);
  // Advances by dt_s with the controls held now; returns the new pose.
  const display::AircraftPose& step(double dt_s);

 private:
  display::AircraftPose pose_;
  double speed_kt_ = 140.0;
  bool up_ = false, down_ = false, left_ = false, right_ = false, climb_ = false, descend_ = false;
  bool dragging_ = false;
  int drag_x_ = 0, drag_y_ = 0;
};

// A path flown at constant speed, looping: the pose at a time along it, the
// heading turning towards the next leg within kTurnLeadM of a waypoint.
class Tour {
 public:
  static constexpr double kTurnLeadM = 1500.0;
  struct Waypoint {
    double lat_deg, lon_deg, altitude_ft_msl;
  };
  Tour(std::vector<Waypoint> waypoints, double speed_kt);
  bool empty() const { return legs_.empty(); }
  double loop_length_m() const { return length_m_; }
  display::AircraftPose at(double t_s) const;

 private:
  struct Leg {
    Waypoint from, to;
    double length_m, start_m, heading_deg, pitch_deg;
  };
  std::vector<Leg> legs_;
  double length_m_ = 0.0;
  double speed_mps_ = 0.0;
};

// What the frame loop must do after an event.
struct InteractiveEffects {
  bool render_settings = false;  // renderer.set_settings(cfg.render)
  bool view = false;             // the camera's FOV changed
  bool declutter = false;
  bool save = false, reload = false, quit = false;
  bool camera_source = false;    // CameraSource changed
  std::string message;           // for the log: what the key did
};

struct InteractiveState {
  CameraSource source = CameraSource::kDatalink;
  FreeCamera free_camera;
};

// Applies one event to cfg and state. A key that is no binding (and no free
// camera control while flying free) changes nothing.
InteractiveEffects handle_input(const display::InputEvent& event, Config& cfg, InteractiveState& state);

// Where "save" writes: the --config file it was loaded from, else svs.toml.
std::string save_path(const Config& cfg);
// Writes config_to_toml(cfg) to path (what load_config_file reads back).
Status save_config(const Config& cfg, const std::string& path);

// Polls a file's modification time; changed() is true once per change.
class ConfigWatcher {
 public:
  explicit ConfigWatcher(std::string path);
  const std::string& path() const { return path_; }
  bool changed();
  void mark_current();  // after writing the file ourselves

 private:
  std::optional<std::filesystem::file_time_type> mtime() const;
  std::string path_;
  std::optional<std::filesystem::file_time_type> seen_;
};

// Reloads the file over cfg, keeping what needs a restart (terrain, view
// size, run, discretes, camera pose): only render settings, FOV and declutter
// change live. On an error cfg is unchanged.
Status reload_config(const std::string& path, Config& cfg);

}  // namespace svs::app
