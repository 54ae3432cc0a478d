#include "passes/forward_frame.h"

#include <algorithm>

#include <glm/gtc/type_ptr.hpp>
#include <glm/matrix.hpp>

#include "sea_surface.h"
#include "svs/display/shader_source.h"

namespace svs::display {

namespace {

// Builds a program whose fragment stage is generated text; with defines,
// the (embedded) vertex stage is compiled with them too.
Result<gl::Program> build_generated(const char* vertex, const std::string& file, const std::string& text,
                                    const std::string& vertex_defines = {}) {
  const ShaderLookup embedded = embedded_shader_lookup();
  std::string vertex_name = vertex, vertex_text;
  if (!vertex_defines.empty()) {
    const auto original = embedded(vertex);
    if (!original) return make_error(ErrorCode::kFormat, std::string("no shader shaders/") + vertex);
    vertex_text = std::string(*original);
    const std::size_t line_end = vertex_text.find('\n');  // after #version
    if (line_end == std::string::npos) return make_error(ErrorCode::kFormat, std::string("shaders/") + vertex + ": empty");
    vertex_text.insert(line_end + 1, vertex_defines);
    vertex_name = "forward-" + vertex_name;
  }
  const ShaderLookup lookup = [&](const std::string& name) -> std::optional<std::string_view> {
    if (name == file) return std::string_view(text);
    if (!vertex_text.empty() && name == vertex_name) return std::string_view(vertex_text);
    return embedded(name);
  };
  return gl::build_program(vertex_name, file, lookup);
}

// The aerial perspective per vertex (common/aerial_vertex.glsl) where the
// aerial pass runs in the terrain's fragment: both stages get the switch,
// the fragment the interpolated values.
constexpr const char* kAerialPerVertex = "#define SVS_AERIAL_PER_VERTEX 1\n";
constexpr const char* kAerialVaryings =
    "in vec3 v_aerial_transmittance;  // common/aerial_vertex.glsl\n"
    "in vec3 v_aerial_inscatter;\n";

std::string file_name(const char* stage, const std::vector<FusedPart>& parts) {
  std::string file = std::string("forward-") + stage;
  for (const FusedPart& p : parts) file += "-" + p.pass;
  return file + ".frag";
}

// Texture units: the in-fragment passes' extra textures from unit 0 (their
// units 6, 7, 8 moved down: the forward shaders read no G-buffer), the pass
// after from unit 2 (0 the surface, 1 the colour).
constexpr int kFirstExtraUnit = 6;
constexpr int kSurfaceUnit = 0, kColourUnit = 1, kAfterFirstUnit = 2;

void set_shared_uniforms(GLuint program, const FrameContext& frame) {
  glUniform2f(glGetUniformLocation(program, "u_texel"), 1.0f / static_cast<float>(frame.width),
              1.0f / static_cast<float>(frame.height));
  glUniformMatrix4fv(glGetUniformLocation(program, "u_inverse_view_projection"), 1, GL_FALSE,
                     glm::value_ptr(frame.inverse_view_projection));
}

}  // namespace

ViewRays view_rays(const FrameContext& frame) {
  // Affine in uv for a perspective projection: the far plane's points have one w.
  const glm::dmat4 inverse = glm::inverse(frame.camera->projection() * frame.camera->view_rotation());
  const glm::dvec3 forward = frame.camera->forward_enu();
  const auto ray = [&](double u, double v) {
    const glm::dvec4 far = inverse * glm::dvec4(u * 2.0 - 1.0, v * 2.0 - 1.0, 1.0, 1.0);
    const glm::dvec3 d = glm::dvec3(far) / far.w;
    return d / glm::dot(d, forward);
  };
  ViewRays r;
  r.origin = ray(0.0, 0.0);
  r.du = ray(1.0, 0.0) - r.origin;
  r.dv = ray(0.0, 1.0) - r.origin;
  return r;
}

Result<SceneTargets> SceneTargets::create(int w, int h) {
  SceneTargets t;
  t.width_ = w;
  t.height_ = h;
  t.fbo_ = gl::make_framebuffer();
  glBindFramebuffer(GL_FRAMEBUFFER, t.fbo_.get());
  // Nearest: the after pass reads exact texels (depth jumps, layer ids must not blend).
  t.colour_ = gl::make_texture_2d(GL_RGBA8, w, h, GL_NEAREST);
  t.surface_ = gl::make_texture_2d(GL_RGBA32F, w, h, GL_NEAREST);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, t.colour_.get(), 0);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, GL_TEXTURE_2D, t.surface_.get(), 0);
  const GLenum buffers[2] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1};
  glDrawBuffers(2, buffers);
  t.depth_ = gl::make_depth_renderbuffer(w, h);
  if (Status s = gl::framebuffer_complete("forward frame", w, h); !s) return s.error();
  t.scene_fbo_ = gl::make_framebuffer();
  glBindFramebuffer(GL_FRAMEBUFFER, t.scene_fbo_.get());
  t.scene_ = gl::make_texture_2d(GL_RGBA8, w, h, GL_LINEAR);  // the upscale filters it
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, t.scene_.get(), 0);
  t.scene_depth_ = gl::make_depth_renderbuffer(w, h);
  if (Status s = gl::framebuffer_complete("scene", w, h); !s) return s.error();
  return t;
}

Result<std::unique_ptr<ForwardFrame>> ForwardFrame::create() {
  auto upscale = build_post_program("upscale.frag");
  if (!upscale) return upscale.error();
  auto f = std::make_unique<ForwardFrame>();
  f->upscale_ = std::move(*upscale);
  f->vao_ = gl::make_vertex_array();
  return f;
}

bool ForwardFrame::supports(const std::vector<PostPass*>& enabled) {
  for (const PostPass* p : enabled) {
    if (p->forward_role() == PostPass::ForwardRole::kDeferredOnly) return false;
  }
  return true;
}

ForwardVariant& ForwardFrame::variant(const FrameContext& frame, const std::vector<PostPass*>& enabled) {
  std::string key;
  std::vector<FusedPart> parts;
  for (PostPass* p : enabled) {
    parts.push_back({p->name(), p->constants(frame)});
    key += std::string(p->name()) + "(";
    for (const auto& [n, value] : parts.back().constants) key += n + "=" + std::to_string(value) + ",";
    key += ")";
  }
  auto found = variants_.find(key);
  if (found != variants_.end()) return found->second;
  ForwardVariant v;
  for (std::size_t i = 0; i < enabled.size(); ++i) {
    const bool after = enabled[i]->forward_role() == PostPass::ForwardRole::kAfter;
    (after ? v.after : v.in_fragment).push_back(enabled[i]);
    (after ? v.after_parts : v.fragment_parts).push_back(parts[i]);
  }
  return variants_.emplace(key, std::move(v)).first->second;
}

Result<GLuint> ForwardFrame::terrain_program(ForwardVariant& v, bool lod, ColourScheme scheme) {
  const auto index = static_cast<std::size_t>(scheme);
  std::optional<gl::Program>& slot = lod ? v.lod.at(index) : v.grid.at(index);
  if (!slot) {
    auto source = fused_fragment_source(v.fragment_parts, FusedSource::kTerrainFragment);
    if (!source) return source.error();
    const std::string uniform = "uniform int u_scheme;";
    const std::size_t at = source->find(uniform);
    if (at == std::string::npos) return make_error(ErrorCode::kFormat, "gbuffer_terrain.frag: no u_scheme uniform");
    source->replace(at, uniform.size(), "const int u_scheme = " + std::to_string(index) + ";");
    const bool aerial = std::any_of(v.fragment_parts.begin(), v.fragment_parts.end(),
                                    [](const FusedPart& p) { return p.pass == "aerial"; });
    if (aerial) {
      const std::string precision = "precision highp sampler2D;\n";  // the varyings after the default precisions
      const std::size_t after = source->find(precision);
      if (after == std::string::npos) return make_error(ErrorCode::kFormat, "forward terrain: no precision line");
      source->insert(after + precision.size(), kAerialVaryings);
      source->insert(source->find('\n') + 1, kAerialPerVertex);
    }
    auto program = build_generated(lod ? "terrain_lod.vert" : "gbuffer_terrain.vert",
                                   file_name("terrain", v.fragment_parts), *source, aerial ? kAerialPerVertex : "");
    if (!program) return program.error();
    slot = std::move(*program);
  }
  return slot->get();
}

void ForwardFrame::set_fragment_uniforms(const ForwardVariant& v, GLuint program, const FrameContext& frame) const {
  set_shared_uniforms(program, frame);
  for (std::size_t i = 0; i < v.in_fragment.size(); ++i) {
    v.in_fragment[i]->set_fused_uniforms(frame, program, static_cast<int>(i) * kPassTextureUnits - kFirstExtraUnit);
  }
}

Status ForwardFrame::draw_sky(ForwardVariant& v, const FrameContext& frame) {
  const SeaSkySplit split = split_sea_and_sky(frame.sea, frame.inverse_view_projection, frame.width, frame.height);
  const auto draw = [&](std::optional<gl::Program>& slot, FusedSource source, const char* stage,
                        const ScreenBox& box) -> Status {
    if (box.empty()) return {};
    if (!slot) {
      auto text = fused_fragment_source(v.fragment_parts, source);
      if (!text) return text.error();
      auto program = build_generated("fullscreen_far.vert", file_name(stage, v.fragment_parts), *text);
      if (!program) return program.error();
      slot = std::move(*program);
    }
    glUseProgram(slot->get());
    set_fragment_uniforms(v, slot->get(), frame);
    set_sea_uniforms(slot->get(), frame.sea);
    glEnable(GL_SCISSOR_TEST);
    glScissor(box.x0, box.y0, box.x1 - box.x0, box.y1 - box.y0);
    draw_where_no_terrain(vao_.get());
    glDisable(GL_SCISSOR_TEST);
    return {};
  };
  if (Status s = draw(v.sky, FusedSource::kSky, "sky", split.sky); !s) return s;
  if (Status s = draw(v.sea, FusedSource::kSea, "sea", split.sea); !s) return s;
  glActiveTexture(GL_TEXTURE0);
  return {};
}

Status ForwardFrame::draw_after(ForwardVariant& v, const FrameContext& frame, const SceneTargets& targets,
                                GLuint scene_fbo) {
  if (v.after.empty()) {  // nothing reads around its pixel: the colour is the scene
    glBindFramebuffer(GL_READ_FRAMEBUFFER, targets.framebuffer());
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, scene_fbo);
    glBlitFramebuffer(0, 0, targets.width(), targets.height(), 0, 0, targets.width(), targets.height(),
                      GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_FRAMEBUFFER, scene_fbo);
    // The colour target's alpha holds the layer ids; the scene is opaque.
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_TRUE);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    return {};
  }
  if (!v.after_program) {
    auto source = fused_fragment_source(v.after_parts, FusedSource::kForwardTargets);
    if (!source) return source.error();
    auto program = build_generated("fullscreen.vert", file_name("after", v.after_parts), *source);
    if (!program) return program.error();
    v.after_program = std::move(*program);
  }
  const GLuint p = v.after_program->get();
  glBindFramebuffer(GL_FRAMEBUFFER, scene_fbo);
  glUseProgram(p);
  set_shared_uniforms(p, frame);
  glActiveTexture(GL_TEXTURE0 + kSurfaceUnit);
  glBindTexture(GL_TEXTURE_2D, targets.surface_texture());
  glUniform1i(glGetUniformLocation(p, "u_surface"), kSurfaceUnit);
  glActiveTexture(GL_TEXTURE0 + kColourUnit);
  glBindTexture(GL_TEXTURE_2D, targets.colour_texture());
  glUniform1i(glGetUniformLocation(p, "u_colour"), kColourUnit);
  // The position is the stored depth times the pixel's view ray (common/gbuffer.glsl, SVS_FORWARD_TARGETS).
  const ViewRays rays = view_rays(frame);
  const glm::vec3 o(rays.origin), du(rays.du), dv(rays.dv);
  glUniform3fv(glGetUniformLocation(p, "u_ray_origin"), 1, glm::value_ptr(o));
  glUniform3fv(glGetUniformLocation(p, "u_ray_du"), 1, glm::value_ptr(du));
  glUniform3fv(glGetUniformLocation(p, "u_ray_dv"), 1, glm::value_ptr(dv));
  for (std::size_t i = 0; i < v.after.size(); ++i) {
    v.after[i]->set_fused_uniforms(frame, p,
                                   kAfterFirstUnit + static_cast<int>(i) * kPassTextureUnits - kFirstExtraUnit);
  }
  draw_fullscreen(vao_.get());
  glActiveTexture(GL_TEXTURE0);
  return {};
}

void ForwardFrame::upscale(const SceneTargets& targets, int w, int h, double sharpness) {
  if (sharpness <= 0.0) {  // plain bilinear: the driver's blit
    GLint draw = 0;
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &draw);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, targets.scene_framebuffer());
    glBlitFramebuffer(0, 0, targets.width(), targets.height(), 0, 0, w, h, GL_COLOR_BUFFER_BIT, GL_LINEAR);
    glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(draw));
    glViewport(0, 0, w, h);
    return;
  }
  glViewport(0, 0, w, h);
  glUseProgram(upscale_.get());
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, targets.scene_texture());
  glUniform1i(gl::uniform(upscale_, "u_scene"), 0);
  glUniform2f(gl::uniform(upscale_, "u_scene_texel"), 1.0f / static_cast<float>(targets.width()),
              1.0f / static_cast<float>(targets.height()));
  glUniform1f(gl::uniform(upscale_, "u_sharpness"), static_cast<float>(sharpness));
  draw_fullscreen(vao_.get());
}

Result<const SceneTargets*> ForwardFrame::targets(int w, int h) {
  for (auto it = targets_.begin(); it != targets_.end(); ++it) {
    if (it->width() == w && it->height() == h) {
      targets_.splice(targets_.begin(), targets_, it);
      return &targets_.front();
    }
  }
  auto made = SceneTargets::create(w, h);
  if (!made) return made.error();
  targets_.push_front(std::move(*made));
  constexpr std::size_t kKept = 3;  // the controller moves between neighbouring sizes
  if (targets_.size() > kKept) targets_.pop_back();
  return &targets_.front();
}

}  // namespace svs::display
