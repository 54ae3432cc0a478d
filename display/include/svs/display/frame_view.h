// svs/display/frame_view.h — one frame, as one value: everything that may
// change from one frame to the next reaches the renderer here, in
// Renderer::render(const FrameView&), and through nothing else. What is set up
// once (terrain, trajectory, runways, the legend font) is the renderer's scene.
#pragma once

#include <memory>
#include <vector>

#include "svs/datalink/weather.h"
#include "svs/display/camera.h"
#include "svs/display/render_settings.h"
#include "svs/display/traffic.h"
#include "svs/symbology/overlay.h"

namespace svs::display {

struct FrameView {
  const Camera* camera = nullptr;               // required: the eye, its frame and viewport
  RenderSettings settings{};                    // this frame's methods (the degrade policy's, when one runs)
  const symbology::Overlay* overlay = nullptr;  // symbology drawn last, at the output resolution; null = none
  // Without valid position and attitude the frame loop passes false: a
  // certified SVS removes the synthetic terrain rather than draw it wrong.
  bool draw_terrain = true;
  // The forward frame draws the 3D scene (terrain, layers, weather) at this
  // linear scale of the output and fills it up to the output; the symbology is
  // always at the output's resolution. The degrade policy's scale controller
  // sets it from the last frames' times (DegradePolicy::scene_scale). 1 = full size.
  double scene_scale = 1.0;
  double lod_tau_px = 0.0;  // > 0: the chunked LOD's screen-space error bound this frame; 0: LodSettings::tau_px
  std::vector<TrafficTarget> traffic{};
  // Weather (svs/datalink/weather.h): the grid colours the terrain and drives
  // the hazard highlighting and wind arrows; the hazards are drawn as volumes.
  // Null: none. The same pointer as the last frame's costs nothing; a new one
  // re-derives the textures.
  std::shared_ptr<const datalink::WeatherGrid> weather_grid{};
  std::shared_ptr<const datalink::HazardSet> hazards{};
};

}  // namespace svs::display
