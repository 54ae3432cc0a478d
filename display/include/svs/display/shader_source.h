// svs/display/shader_source.h — assembling an embedded shader for compilation.
//
// Resolves `#include "common/x.glsl"` lines (one level of files from shaders/,
// nested includes allowed, cycles rejected) and inserts `#line N S` directives
// so the driver's log can be mapped back to the file and line it came from.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "svs/core/result.h"

namespace svs::display {

struct AssembledShader {
  std::string text;                 // ready for glShaderSource
  std::vector<std::string> files;   // source-string number -> file name
};

// Finds a shader file's text by its name relative to shaders/.
using ShaderLookup = std::function<std::optional<std::string_view>(const std::string& name)>;

// The embedded shaders of the build (svs_shaders).
ShaderLookup embedded_shader_lookup();

// name is relative to shaders/, e.g. "terrain.frag".
Result<AssembledShader> assemble_shader(const std::string& name,
                                        const ShaderLookup& lookup = embedded_shader_lookup());

// Rewrites a driver log (Mesa "S:L(C): error: ..."; others "ERROR: S:L: ...")
// so every location reads "file:line:" instead.
std::string map_shader_log(const std::string& log, const AssembledShader& shader);

}  // namespace svs::display
