// svs/display/declutter_layers.h — what a declutter level removes from the 3D
// scene. Declutter keeps every PFD symbol the regulations require
// (svs/symbology/declutter.h) and takes the secondary 3D layers instead:
//   reduced: airport signs, traffic relative-altitude labels, weather wind
//            arrows and storm-cell walls;
//   minimal: also the geo-referenced grid and the weather colouring and hazard
//            highlight on the terrain.
// Never removed: the terrain, runways, the trajectory/pathway, traffic symbols.
#pragma once

#include "svs/display/render_settings.h"
#include "svs/symbology/declutter.h"

namespace svs::display {

// The settings with the level's layers switched off (full: unchanged).
RenderSettings decluttered(RenderSettings settings, symbology::Declutter level);

}  // namespace svs::display
