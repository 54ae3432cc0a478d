#include "passes/fused_pass.h"

#include <algorithm>
#include <regex>
#include <set>
#include <sstream>

#include "svs/display/shader_source.h"

namespace svs::display {

namespace {

constexpr int kColourUnit = kGBufferTargets;  // 5: bind_frame_inputs' colour unit

// Declared once in the fused shader and set once per frame, not per pass.
const std::set<std::string> kSharedUniforms{"u_colour", "u_texel", "u_inverse_view_projection"};
const std::string kOwnColour = "texelFetch(u_colour, ivec2(gl_FragCoord.xy), 0)";

struct Part {
  std::string body;
  std::set<std::string> includes;
};

Result<Part> transform(const FusedPart& fp, std::string_view source) {
  const std::string& pass = fp.pass;
  static const std::regex uniform_decl(R"(^uniform\s+(?:\w+\s+)?\w+\s+(u_\w+)\s*(?:\[[^\]]*\])?\s*;)");
  static const std::regex function_decl(R"(^(?:void|float|int|bool|vec[234]|ivec[234]|mat[234])\s+(\w+)\s*\()");
  static const std::regex const_decl(R"(^const\s+\w+\s+(\w+)\s*=)");
  Part part;
  std::set<std::string> names{"main"};
  std::ostringstream kept;
  std::istringstream in{std::string(source)};
  std::string line;
  bool has_main = false;
  while (std::getline(in, line)) {
    std::smatch m;
    if (line.rfind("#version", 0) == 0 || line.rfind("precision ", 0) == 0 || line.rfind("in vec2 v_uv;", 0) == 0 ||
        line.rfind("layout(location = 0) out vec4 o_colour;", 0) == 0) {
      continue;
    }
    if (line.rfind("#include ", 0) == 0) {
      part.includes.insert(line);
      continue;
    }
    if (std::regex_search(line, m, uniform_decl)) {
      if (kSharedUniforms.contains(m[1].str())) continue;
      names.insert(m[1].str());
      const auto c = std::find_if(fp.constants.begin(), fp.constants.end(), [&](const auto& k) { return k.first == m[1].str(); });
      if (c != fp.constants.end()) {
        const bool is_bool = line.rfind("uniform bool ", 0) == 0;
        if (!is_bool && line.rfind("uniform int ", 0) != 0) {
          return make_error(ErrorCode::kFormat, "shaders/" + pass + ".frag: " + c->first + " is not a bool or int uniform");
        }
        line = std::string("const ") + (is_bool ? "bool " : "int ") + c->first + " = " +
               (is_bool ? (c->second != 0 ? "true" : "false") : std::to_string(c->second)) + ";";
      }
    } else if (std::regex_search(line, m, function_decl)) {
      if (m[1].str() == "main") has_main = true;
      names.insert(m[1].str());
    } else if (std::regex_search(line, m, const_decl)) {
      names.insert(m[1].str());
    }
    kept << line << '\n';
  }
  if (!has_main) return make_error(ErrorCode::kFormat, "shaders/" + pass + ".frag: no main() to fuse");
  std::string body = kept.str();
  // Own-pixel colour in and out: one variable shared along the chain.
  for (std::size_t at = body.find(kOwnColour); at != std::string::npos; at = body.find(kOwnColour, at)) {
    body.replace(at, kOwnColour.size(), "fused_colour");
  }
  if (body.find("u_colour") != std::string::npos) {
    return make_error(ErrorCode::kFormat, "shaders/" + pass + ".frag reads the colour away from its pixel: not fusable");
  }
  body = std::regex_replace(body, std::regex(R"(\bo_colour\b)"), "fused_colour");
  for (const std::string& n : names) body = std::regex_replace(body, std::regex("\\b" + n + "\\b"), pass + "_" + n);
  part.body = "// ---- shaders/" + pass + ".frag\n" + body;
  return part;
}

}  // namespace

namespace {

// The terrain G-buffer shader's body as the forward shader's first step: its
// main() fills the G-buffer values as globals (SVS_FORWARD_FRAGMENT in
// common/gbuffer.glsl) instead of writing render targets.
Result<Part> surface_part(std::string_view source) {
  Part part;
  std::ostringstream kept;
  std::istringstream in{std::string(source)};
  std::string line;
  bool has_main = false;
  while (std::getline(in, line)) {
    if (line.rfind("#version", 0) == 0 || line.rfind("precision ", 0) == 0 || line.rfind("layout(location", 0) == 0) {
      continue;
    }
    if (line.rfind("#include ", 0) == 0) {
      part.includes.insert(line);
      continue;
    }
    if (line.rfind("void main()", 0) == 0) {
      line = "void surface_main()" + line.substr(11);
      has_main = true;
    }
    kept << line << '\n';
  }
  if (!has_main) return make_error(ErrorCode::kFormat, "shaders/gbuffer_terrain.frag: no main()");
  std::string body = kept.str();
  for (const char* target : {"albedo", "normal", "position", "material"}) {
    body = std::regex_replace(body, std::regex(std::string("\\bo_") + target + "\\b"), std::string("u_") + target + "_own");
  }
  body = std::regex_replace(body, std::regex(R"(\bo_geo\b)"), "u_geo_own.xy");
  part.body = "// ---- shaders/gbuffer_terrain.frag\n" + body;
  return part;
}

}  // namespace

Result<std::string> fused_fragment_source(const std::vector<FusedPart>& parts, FusedSource source) {
  const ShaderLookup lookup = embedded_shader_lookup();
  std::set<std::string> includes{"#include \"common/gbuffer.glsl\""};
  std::string bodies, calls;
  const bool far = source == FusedSource::kSky || source == FusedSource::kSea;
  const bool fragment = source == FusedSource::kTerrainFragment || far;
  if (far) {  // the sea where the view ray meets it
    includes.insert("#include \"common/hypsometric.glsl\"");
    includes.insert("#include \"common/sea.glsl\"");
  }
  if (source == FusedSource::kTerrainFragment) {
    const auto terrain = lookup("gbuffer_terrain.frag");
    if (!terrain) return make_error(ErrorCode::kFormat, "no shader shaders/gbuffer_terrain.frag");
    auto part = surface_part(*terrain);
    if (!part) return part.error();
    includes.insert(part->includes.begin(), part->includes.end());
    bodies += part->body;
  }
  for (const FusedPart& fp : parts) {
    const auto text = lookup(fp.pass + ".frag");
    if (!text) return make_error(ErrorCode::kFormat, "no shader shaders/" + fp.pass + ".frag to fuse");
    auto part = transform(fp, *text);
    if (!part) return part.error();
    includes.insert(part->includes.begin(), part->includes.end());
    bodies += part->body;
    calls += "  " + fp.pass + "_main();\n";
  }
  std::string text =
      "#version 320 es\n"
      "// Generated by display/src/passes/fused_pass.cpp from the passes' own shaders.\n"
      "precision highp float;\n"
      "precision highp sampler2D;\n";
  if (source == FusedSource::kForwardTargets) text += "#define SVS_FORWARD_TARGETS 1\n";
  if (fragment) text += "#define SVS_FORWARD_FRAGMENT 1\n";
  // Declared before the includes: common/gbuffer.glsl's readers use them.
  if (!fragment) text += "in vec2 v_uv;\n";
  if (far) text += "in vec3 v_far_ray;  // fullscreen_far.vert: the far plane's point, eye-relative (affine on screen)\n";
  text +=
      "uniform sampler2D u_colour;\n"
      "uniform vec2 u_texel;\n"
      "uniform mat4 u_inverse_view_projection;\n";
  for (const std::string& i : includes) text += i + "\n";
  text += "layout(location = 0) out vec4 o_colour;\n";
  if (fragment) text += "layout(location = 1) out vec4 o_surface;\n";
  text += "vec4 fused_colour;\n";
  text += bodies;
  text += "void main() {\n";
  switch (source) {
    case FusedSource::kGBuffer:
    case FusedSource::kForwardTargets:
      text += "  fused_colour = " + kOwnColour + ";\n" + calls + "  o_colour = vec4(fused_colour.rgb, 1.0);\n";
      break;
    case FusedSource::kTerrainFragment:
      // The forward targets (common/gbuffer.glsl, SVS_FORWARD_TARGETS): the
      // colour with the layer id and the void flag, and what the edges read.
      text +=
          "  v_uv = gl_FragCoord.xy * u_texel;\n"
          "  surface_main();\n"
          "  fw_ray = normalize(u_position_own.xyz);\n"
          "  fused_colour = vec4(u_albedo_own.rgb, 1.0);\n" +
          calls +
          "  float void_bit = u_material_own.b > 0.5 ? 4.0 : 0.0;\n"
          "  float haze = 16.0 * floor(clamp(fw_transmittance, 0.0, 1.0) * 15.0 + 0.5);\n"
          "  o_colour = vec4(fused_colour.rgb, (layer_here() + void_bit + haze) / 255.0);\n"
          "  o_surface = vec4(u_normal_own.xy, u_normal_own.w, u_position_own.w);\n";
      break;
    case FusedSource::kSky:
      // The sky, layer 0 at kSkyDepth, where no terrain was drawn and the
      // view ray misses the sea (common/sea.glsl: why two programs).
      text +=
          "  v_uv = gl_FragCoord.xy * u_texel;\n"
          "  fw_ray = normalize(v_far_ray);\n"
          "  if (is_sea_pixel()) discard;\n"
          "  sky_own();\n"
          "  fused_colour = vec4(u_albedo_own.rgb, 1.0);\n" +
          calls +
          "  o_colour = vec4(fused_colour.rgb, 0.0);\n"
          "  o_surface = vec4(u_normal_own.xy, u_normal_own.w, u_position_own.w);\n";
      break;
    case FusedSource::kSea:
      // The sea (common/sea.glsl) is a surface like the terrain's, with the beyond flag.
      text +=
          "  v_uv = gl_FragCoord.xy * u_texel;\n"
          "  fw_ray = normalize(v_far_ray);\n"
          "  if (!sea_own()) discard;\n"
          "  fused_colour = vec4(u_albedo_own.rgb, 1.0);\n" +
          calls +
          "  float haze = 16.0 * floor(clamp(fw_transmittance, 0.0, 1.0) * 15.0 + 0.5);\n"
          "  o_colour = vec4(fused_colour.rgb, (kLayerWater + 8.0 + haze) / 255.0);\n"
          "  o_surface = vec4(u_normal_own.xy, u_normal_own.w, u_position_own.w);\n";
      break;
  }
  text += "}\n";
  return text;
}

FusedPass::FusedPass(std::vector<PostPass*> passes) : passes_(std::move(passes)), vao_(gl::make_vertex_array()) {}

std::string FusedPass::label(const RenderSettings& settings) const {
  std::string out;
  for (const PostPass* p : passes_) {
    if (!p->enabled(settings)) continue;
    if (!out.empty()) out += "+";
    out += p->name();
  }
  return out;
}

bool FusedPass::any_enabled(const RenderSettings& settings) const {
  for (const PostPass* p : passes_) {
    if (p->enabled(settings)) return true;
  }
  return false;
}

Status FusedPass::run(const FrameContext& frame, GLuint input_colour) {
  std::vector<FusedPart> parts;
  std::vector<PostPass*> active;
  std::string key;
  for (PostPass* p : passes_) {
    if (!p->enabled(*frame.settings)) continue;
    parts.push_back({p->name(), p->constants(frame)});
    active.push_back(p);
    key += std::string(p->name()) + "(";
    for (const auto& [n, v] : parts.back().constants) key += n + "=" + std::to_string(v) + ",";
    key += ")";
  }
  auto found = variants_.find(key);
  if (found == variants_.end()) {
    GLint max_units = 0;
    glGetIntegerv(GL_MAX_TEXTURE_IMAGE_UNITS, &max_units);
    const int needed = kColourUnit + 1 + static_cast<int>(active.size()) * kPassTextureUnits;
    if (needed > max_units) {
      return make_error(ErrorCode::kUnsupported, "fusing " + std::to_string(active.size()) + " passes needs " +
                                                     std::to_string(needed) + " texture units, the driver has " +
                                                     std::to_string(max_units));
    }
    auto source = fused_fragment_source(parts);
    if (!source) return source.error();
    std::string file = "fused";
    for (const PostPass* p : active) file += std::string("-") + p->name();
    file += ".frag";
    const ShaderLookup embedded = embedded_shader_lookup();
    const std::string text = std::move(*source);
    const ShaderLookup lookup = [&](const std::string& name) -> std::optional<std::string_view> {
      if (name == file) return std::string_view(text);
      return embedded(name);
    };
    auto program = gl::build_program("fullscreen.vert", file, lookup);
    if (!program) return program.error();
    found = variants_.emplace(key, Variant{std::move(*program), active}).first;
  }
  const GLuint program = found->second.program.get();
  glUseProgram(program);
  bind_frame_inputs(program, frame, input_colour);
  for (std::size_t i = 0; i < active.size(); ++i) {
    active[i]->set_fused_uniforms(frame, program, static_cast<int>(i) * kPassTextureUnits);
  }
  draw_fullscreen(vao_.get());
  glActiveTexture(GL_TEXTURE0);
  return {};
}

}  // namespace svs::display
