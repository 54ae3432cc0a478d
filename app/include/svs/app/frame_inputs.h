// One frame's inputs from a StateStore snapshot — the step svs run, svs replay
// and svs bench share: the PFD state (each value with its own quality) with
// the display's own state over it (declutter, the previous frame's terrain
// gap, the DISPLAY caution), the camera pose when attitude and position are
// good, the GDL90 traffic and the datalink's weather products.
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <vector>

#include "svs/app/config.h"
#include "svs/datalink/state_store.h"
#include "svs/display/camera.h"
#include "svs/display/renderer.h"
#include "svs/display/terrain_coverage.h"
#include "svs/symbology/pfd.h"

namespace svs::app {

symbology::Validity to_validity(datalink::Quality q);
symbology::PfdState pfd_state_from(const datalink::StateSnapshot& snap);
// Nothing when attitude or position is not good: the synthetic terrain must go.
std::optional<display::AircraftPose> pose_from(const datalink::StateSnapshot& snap);

// What the display knows of itself when a frame starts.
struct DisplayState {
  symbology::Declutter declutter = symbology::Declutter::kFull;  // the pilot's selection
  bool unusual_attitude = false;      // the unusual-attitude declutter holds: minimal, DCLTR AUTO
  display::TerrainCoverage coverage;  // the previous frame's: a gap shows one frame late
  bool outside_terrain = false;       // the aircraft has left the terrain database (no mesh around it)
  bool below_terrain = false;         // the eye is under the terrain: a position/altitude fault, terrain removed
  bool display_degraded = false;      // DisplayHealth's caution
  double minimums_ft = 0.0;           // [symbology] minimums_ft; 0 = none
  symbology::BaroUnits baro_units = symbology::BaroUnits::kHpa;  // [symbology] baro_units
  double transition_altitude_ft = 18000.0;                        // [symbology] transition_altitude_ft
  symbology::SpeedScale speeds;                                   // [symbology] vs0_kt ... v_speeds
  bool heading_tape = true;                                       // [symbology] heading_tape
};

// The pilot's [symbology] settings as every frame starts from them (svs run,
// replay, bench and the one frame of svs render alike).
DisplayState display_state_from(const SymbologyConfig& symbology);

// The display's state over the aircraft's (TERRAIN UNAVAILABLE, DISPLAY, declutter).
void add_display_state(symbology::PfdState& s, const DisplayState& display);

struct FrameInputs {
  symbology::PfdState pfd;
  std::optional<display::AircraftPose> pose;
  std::vector<display::TrafficTarget> traffic;
  std::shared_ptr<const datalink::WeatherGrid> weather_grid;
  std::shared_ptr<const datalink::HazardSet> hazards;
  std::shared_ptr<const std::map<std::uint32_t, datalink::NexradBlock>> nexrad;  // FIS-B blocks (GDL90 uplinks)
};

// heading_alignment_deg: the installation's AHRS heading correction
// ([datalink] heading_alignment_deg), added to the received heading (attitude
// and PFD alike; the GPS track is not the AHRS's and keeps its value).
FrameInputs frame_inputs(const datalink::StateSnapshot& snap, const DisplayState& display, double heading_alignment_deg = 0.0);

}  // namespace svs::app
