#include "passes/pass_registry.h"

#include <algorithm>

#include "passes/aerial_pass.h"
#include "passes/dof_pass.h"
#include "passes/edge_pass.h"
#include "passes/fog_pass.h"
#include "passes/grid_pass.h"
#include "passes/shading_pass.h"
#include "passes/volumetric_pass.h"

namespace svs::display {

namespace {

template <auto Create>
Result<std::unique_ptr<PostPass>> make(const PassDeps&) {
  return Create();
}

}  // namespace

// The one list of post passes, in the default order ([passes] order).
const std::vector<PassEntry>& pass_entries() {
  static const std::vector<PassEntry> entries{
      {{"shading", "Lambert / Phong shading, ambient occlusion and sun shadows from the horizon maps, the colouring",
        nullptr, false},
       make<ShadingPass::create>},
      {{"weather", "weather on the terrain: intrinsic reflectivity colour and hazard highlighting",
        [](RenderSettings& s) -> bool& { return s.weather.enabled; }, false},
       [](const PassDeps& d) { return WeatherPass::create(d.weather); }},
      {{"edges", "silhouettes, ridges and valleys from curvature, suggestive contours",
        [](RenderSettings& s) -> bool& { return s.edges.enabled; }, false},
       make<EdgePass::create>},
      {{"grid", "the geo-referenced grid draped on the terrain", [](RenderSettings& s) -> bool& { return s.grid.enabled; },
        false},
       make<GridPass::create>},
      {{"aerial", "aerial perspective and the sky", [](RenderSettings& s) -> bool& { return s.aerial.enabled; }, false},
       make<AerialPass::create>},
      {{"fog", "height fog", [](RenderSettings& s) -> bool& { return s.fog.enabled; }, true}, make<FogPass::create>},
      {{"dof", "depth of field", [](RenderSettings& s) -> bool& { return s.dof.enabled; }, true}, make<DofPass::create>},
      {{"volumetric", "volumetric light (sun shafts)", [](RenderSettings& s) -> bool& { return s.volumetric.enabled; },
        true},
       make<VolumetricPass::create>},
  };
  return entries;
}

const std::vector<PassInfo>& post_passes() {
  static const std::vector<PassInfo> infos = [] {
    std::vector<PassInfo> v;
    for (const PassEntry& e : pass_entries()) v.push_back(e.info);
    return v;
  }();
  return infos;
}

const std::vector<std::string>& post_pass_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> v;
    for (const PassInfo& p : post_passes()) v.emplace_back(p.name);
    return v;
  }();
  return names;
}

const PassInfo* find_post_pass(std::string_view name) {
  const auto& all = post_passes();
  const auto it = std::find_if(all.begin(), all.end(), [&](const PassInfo& p) { return p.name == name; });
  return it == all.end() ? nullptr : &*it;
}

bool pass_switched_on(const PassInfo& pass, const RenderSettings& s) {
  // The switch accessor takes a mutable RenderSettings; reading through it changes nothing.
  return pass.flag == nullptr || pass.flag(const_cast<RenderSettings&>(s));
}

void switch_passes_off(RenderSettings& s, std::initializer_list<std::string_view> keep) {
  for (const PassInfo& p : post_passes()) {
    if (p.flag == nullptr || std::find(keep.begin(), keep.end(), p.name) != keep.end()) continue;
    p.flag(s) = false;
  }
}

}  // namespace svs::display
