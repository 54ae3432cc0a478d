// The geo-spatial layers' inputs for the svs commands: traffic from the
// snapshot's GDL90 traffic reports, runways from an OurAirports CSV
// ([runways] file, landing_airport, landing_runway), a trajectory from a
// recorded track file ([trajectory] file), and the layer entries of
// `svs gallery`.
#pragma once

#include <string>
#include <vector>

#include "svs/app/scene.h"
#include "svs/datalink/state_store.h"
#include "svs/app/config.h"
#include "svs/display/renderer.h"

namespace svs::app {

// One TrafficTarget per traffic report with a valid position: placed at
// ownship MSL altitude + (its pressure altitude − ownship's pressure altitude)
// when both pressure altitudes are known, else at its pressure altitude as MSL;
// relative_altitude_ft is that difference (TCAS-style label). Reports older
// than max_age_s and targets without altitude are left out.
std::vector<display::TrafficTarget> traffic_from(const datalink::StateSnapshot& snap, double max_age_s = 20.0);

// Reads the configured runways and trajectory into the renderer (nothing
// configured: nothing set). Errors name the file; bad CSV rows are counted and logged.
Status attach_layers(display::Renderer& renderer, const app::Config& cfg);

// Renders the layer entries of the gallery into out_dir (Kauai ones only when
// the scene's DEM covers them; procedural-valley ones on a valley built here),
// then puts the scene's terrain back.
Status write_layer_gallery(display::Renderer& renderer, const Scene& scene, const app::Config& cfg,
                           const std::string& out_dir);

}  // namespace svs::app
