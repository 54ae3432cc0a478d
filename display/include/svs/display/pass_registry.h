// svs/display/pass_registry.h — the post passes the renderer knows, as one
// table (display/src/passes/pass_registry.cpp): each pass's name (its key in
// [passes] order and its config section), what it does, the RenderSettings
// switch that turns it on, and whether the degrade policy may shed it. The
// renderer creates its passes from the same table, the config validates
// [passes] order against it, the gallery and the degrade policy switch passes
// through it: adding a pass is a shader, a class and a line in that table.
#pragma once

#include <string_view>
#include <vector>

#include "svs/display/render_settings.h"

namespace svs::display {

struct PassInfo {
  std::string_view name;
  std::string_view summary;
  // The pass's on/off switch in RenderSettings; null: on whenever [passes]
  // order lists it (a pass without settings of its own).
  bool& (*flag)(RenderSettings&) = nullptr;
  bool sheddable = false;  // a [degrade] order step of the same name switches it off
};

// In the default [passes] order.
const std::vector<PassInfo>& post_passes();
// Null when no pass has that name.
const PassInfo* find_post_pass(std::string_view name);
// The pass's switch in s (true for a pass without one).
bool pass_switched_on(const PassInfo& pass, const RenderSettings& s);
// Turns every pass with a switch off except those named in keep.
void switch_passes_off(RenderSettings& s, std::initializer_list<std::string_view> keep = {});

}  // namespace svs::display
