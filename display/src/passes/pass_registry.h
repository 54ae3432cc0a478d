// The renderer's side of the pass table (svs/display/pass_registry.h): how
// each pass is made.
#pragma once

#include <memory>
#include <vector>

#include "passes/post_pass.h"
#include "passes/weather_pass.h"
#include "svs/core/result.h"
#include "svs/display/pass_registry.h"

namespace svs::display {

// What a pass may need from the renderer when it is made.
struct PassDeps {
  std::shared_ptr<WeatherLayers> weather;
};

struct PassEntry {
  PassInfo info;
  Result<std::unique_ptr<PostPass>> (*create)(const PassDeps& deps);
};

const std::vector<PassEntry>& pass_entries();

}  // namespace svs::display
