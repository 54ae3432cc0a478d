// svs/shaders/embedded.h — the GLSL ES 3.20 sources of shaders/, embedded at
// build time so the svs binary needs no files at run time (bgfx/Filament habit).
#pragma once

#include <span>
#include <string_view>

namespace svs::shaders {

struct EmbeddedShader {
  std::string_view name;    // path relative to shaders/, e.g. "terrain.vert"
  std::string_view source;  // file contents, verbatim
};

std::span<const EmbeddedShader> all();
const EmbeddedShader* find(std::string_view name);  // nullptr when absent

}  // namespace svs::shaders
