// svs/app/frame_loop.h — the one frame step of `svs run`, `svs replay` and
// `svs bench`:
//
//   snapshot -> frame inputs (PFD state, pose, traffic, weather) -> camera
//   -> remesh (grid terrain) -> overlay -> render(FrameView) -> finish
//   ... the caller's clock ...
//   -> health (DISPLAY caution) / degrade policy -> terrain coverage
//
// What differs between the three is outside the step: where the snapshot
// comes from and which clock decides a deadline (the wall clock's FrameClock
// for run and bench, the virtual clock's slot for replay), and what is done
// with the finished frame (present, capture, latency). A change to the frame
// itself is made here once.
#pragma once

#include <algorithm>
#include <memory>
#include <optional>
#include <string>

#include "svs/app/config.h"
#include "svs/app/frame_inputs.h"
#include "svs/app/scene.h"
#include "svs/core/clock.h"
#include "svs/core/result.h"
#include "svs/datalink/state_store.h"
#include "svs/datalink/weather.h"
#include "svs/display/camera.h"
#include "svs/display/degrade.h"
#include "svs/display/display_health.h"
#include "svs/display/frame_clock.h"
#include "svs/display/renderer.h"
#include "svs/sim/weather_import.h"
#include "svs/symbology/declutter.h"
#include "svs/symbology/text.h"

namespace svs::app {

struct FrameLoopOptions {
  bool layers = true;         // traffic and the datalink's weather drawn (replay may turn them off)
  bool degrade = true;        // the [degrade] policy sheds work on long frames (replay: never, frames must not depend on timing)
  bool log_health = false;    // log DISPLAY caution changes and terrain gaps (svs run)
  std::string log_name = "frame";  // prefix of the log lines
};

// Per frame: what the caller decides.
struct FrameOptions {
  bool svs_enabled = true;  // the SVS-enable discrete: false removes the terrain
  bool profile = false;     // per-section timing (a glFinish each: not a frame the display would show)
};

// What one step did, for the caller's records.
struct FrameOutcome {
  FrameInputs inputs;
  display::RenderStats stats;
  bool terrain_drawn = false;
  TimePoint inputs_done{};  // frame inputs, remesh and overlay built
  TimePoint submitted{};    // render() returned
  TimePoint finished{};     // after finish()
};

class FrameLoop {
 public:
  // scene, renderer, font and camera must outlive the loop; the renderer has
  // the scene's terrain attached.
  FrameLoop(Scene& scene, const Config& cfg, display::Renderer& renderer, const symbology::Font& font,
            display::Camera& camera, FrameLoopOptions options = {});

  // Renders outside any clock (Mesa compiles shader variants on first use),
  // with the overlay of the camera's pose when with_overlay, and once more
  // profiled when profiled_too.
  Status warm_up(bool with_overlay, bool profiled_too = false);

  // One frame from the snapshot, rendered and finished.
  Result<FrameOutcome> step(const datalink::StateSnapshot& snap, const FrameOptions& frame = {});

  // The frame's deadline outcome: the DISPLAY caution (shown from the next
  // frame), and with a wall-clock record the degrade policy (not for a
  // profiled frame, whose glFinish per section the display never pays).
  // Returns whether the policy changed the settings.
  bool record_deadline(bool deadline_met, const display::FrameRecord* record = nullptr, bool profiled = false);
  // Reads the finished frame's terrain coverage: TERRAIN UNAVAILABLE on the next.
  Status read_coverage(std::uint64_t frame_index);

  // The settings and LOD bound a key, a reload or a degrade step change.
  void set_base(const display::RenderSettings& settings, double tau_px);
  // The weather shown until the datalink delivers its own (the [weather] file's).
  void set_weather(sim::WeatherProducts weather) { weather_ = std::move(weather); }

  DisplayState& display_state() { return state_; }
  const display::DisplayHealth& health() const { return health_; }
  const display::DegradePolicy& degrade() const { return policy_; }
  std::size_t remeshes() const { return remeshes_; }
  // The 3D scene's scale over the frames stepped (profiled ones left out).
  struct ScaleSummary {
    std::uint64_t frames = 0;
    double sum = 0.0;
    double min = 1.0;
    void add(double s) {
      ++frames;
      sum += s;
      min = frames == 1 ? s : std::min(min, s);
    }
    double mean() const { return frames == 0 ? 1.0 : sum / static_cast<double>(frames); }
  };
  const ScaleSummary& scene_scale() const { return scale_; }
  // Frames the aircraft spent where the terrain database could not be meshed around it.
  std::uint64_t frames_outside_terrain() const { return frames_outside_terrain_; }
  // Frames whose eye was more than kBelowTerrainFaultM under the terrain: terrain removed.
  std::uint64_t frames_below_terrain() const { return frames_below_terrain_; }
  // Pyramid tiles that failed to load (CRC, bad heights, I/O): each is logged by
  // the renderer, its parent drawn instead (or the sea, flagged TERRAIN PARTIAL).
  std::uint64_t tile_failures() const { return tile_failures_; }

  // The eye against the DEM's height under the aircraft. More than this below
  // is a data fault (position or altitude wrong, or the wrong DEM): drawn, the
  // view would be the terrain's inside out. Less is within the DEM's vertical
  // error (SRTM: 16 m at 90 %; a runway's DEM cell can sit above its threshold):
  // the eye is drawn kEyeAboveTerrainM over the surface instead, the symbology
  // keeps the altitude received.
  static constexpr double kBelowTerrainFaultM = 30.0;
  static constexpr double kEyeAboveTerrainM = 2.0;

 private:
  // level: the declutter level shown, whose 3D layers the view leaves out.
  display::FrameView view(const symbology::Overlay* overlay, bool draw_terrain, bool profile,
                          symbology::Declutter level) const;
  void keep_mesh_around_eye();
  // Sets the camera to the pose (place_eye_over_terrain) and the below-terrain state.
  void place_eye(const display::AircraftPose& pose);

  Scene& scene_;
  const Config& cfg_;
  display::Renderer& renderer_;
  const symbology::Font& font_;
  display::Camera& camera_;
  FrameLoopOptions options_;
  display::DegradePolicy policy_;
  display::DisplayHealth health_;
  DisplayState state_;
  symbology::UnusualAttitudeDeclutter unusual_attitude_;
  sim::WeatherProducts weather_;
  // The FIS-B NEXRAD mosaic the weather was last made from, and around where.
  std::shared_ptr<const std::map<std::uint32_t, datalink::NexradBlock>> nexrad_mosaic_;
  std::optional<std::array<double, 2>> nexrad_centre_;
  std::vector<display::TrafficTarget> traffic_;
  glm::dvec3 mesh_centre_;
  std::optional<glm::dvec3> failed_remesh_at_;  // where the last re-mesh found no terrain
  std::size_t remeshes_ = 0;
  std::uint64_t frames_outside_terrain_ = 0;
  std::uint64_t frames_below_terrain_ = 0;
  std::uint64_t tile_failures_ = 0;
  ScaleSummary scale_;
};

// Where the eye is drawn for a pose over a DEM (FrameLoop::kBelowTerrainFaultM):
// below = the fault; otherwise the pose, lifted kEyeAboveTerrainM over the
// DEM's height where it was under it. Off the DEM (or no grid): the pose as it is.
struct EyePlacement {
  display::AircraftPose eye;
  bool below_terrain = false;
};
EyePlacement place_eye_over_terrain(const terrain::DemGrid& dem, const display::AircraftPose& pose);

// The [weather] file's products (none configured: empty). Errors name the file.
// static_uat false: a uat_file is not drawn from here (svs run replays it as a live source, uat_replay.h).
Result<sim::WeatherProducts> load_weather(const Config& cfg, bool static_uat = true);

// The PFD of a one-frame tool: the configured pose is all it knows (attitude,
// heading, altitude, position valid; everything else never received).
symbology::PfdState pose_pfd_state(const display::AircraftPose& pose);
symbology::Overlay pfd_overlay(const display::Camera& camera, const symbology::PfdState& state,
                               const symbology::Font& font);

}  // namespace svs::app
