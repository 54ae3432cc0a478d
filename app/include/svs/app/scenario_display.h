// What svs replay and svs bench share to put a scenario on the display: the
// display configuration for its terrain and size, its layers (the approach as
// a trajectory, the runway), its simulator with the display's own terrain for
// the radio altimeter, and the protocols it sends.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "svs/app/scene.h"
#include "svs/app/session.h"
#include "svs/core/result.h"
#include "svs/datalink/ingest.h"
#include "svs/app/config.h"
#include "svs/display/renderer.h"
#include "svs/sim/scenario.h"
#include "svs/sim/simulator.h"
#include "svs/terrain/dem.h"

namespace svs::app {

// The scene, a headless session with its terrain attached, and the symbology
// font (also the weather legends'). On the heap: the renderer keeps pointers into the scene.
struct DisplayView {
  Scene scene;
  Session session;
  symbology::Font font;
};
Result<std::unique_ptr<DisplayView>> open_display_view(const app::Config& cfg);

// base with the scenario's terrain (a DEM file or the procedural grid, never a
// paged pyramid: paging would make frames depend on timing), camera start,
// frame rate and, when size_from_scenario, its image size.
app::Config scenario_display_config(const sim::Scenario& sc, app::Config base, bool size_from_scenario,
                                        double rate_hz);

// The scenario's runway as a runway layer entry (the far end placed along the heading).
terrain::Runway runway_of(const sim::Scenario& sc);

// The approach path as the trajectory layer and the runway as the landing runway.
void attach_scenario_layers(display::Renderer& renderer, const sim::Simulator& sim, const sim::Scenario& sc);

// The simulator, its radio altimeter over dem (which must outlive it).
Result<std::unique_ptr<sim::Simulator>> scenario_simulator(const sim::Scenario& sc, const terrain::DemGrid& dem);

// The simulated aircraft's pose now (the camera before the first datalink frame).
display::AircraftPose sim_pose(const sim::Simulator& sim);

// Each protocol the scenario's streams send, once, in stream order.
std::vector<datalink::Protocol> scenario_protocols(const sim::Scenario& sc);

// "gdl90:4000", the source name in the StateStore.
std::string channel_name(datalink::Protocol p, const std::string& where);

// A JSON number with three decimals (non-finite: 0).
std::string json_number(double v);

// Writes text to path; the error names the file.
Status write_text_file(const std::string& path, const std::string& text);

}  // namespace svs::app
