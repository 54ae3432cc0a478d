// Post-processing passes: one full-screen shader each (shaders/<name>.frag),
// reading the G-buffer and the previous pass's colour, writing the next.
#pragma once

#include <glm/ext/vector_double3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "gbuffer.h"
#include "gl/gl_objects.h"
#include "sea_surface.h"
#include "svs/display/camera.h"
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "svs/display/render_settings.h"

namespace svs::display {

// Everything a pass may read about this frame; computed once per frame in double.
struct FrameContext {
  const Camera* camera = nullptr;
  const RenderSettings* settings = nullptr;
  const GBuffer* gbuffer = nullptr;  // the deferred frame's targets (null in the forward frame)
  // The 3D scene's size (the forward frame draws it at a scale of the output's)
  // and the texture whose w is the linear view depth (kSkyDepth on sky), which
  // the layers' terrain test reads: the G-buffer's position or the forward surface.
  int width = 0, height = 0;
  GLuint linear_depth = 0;
  glm::mat4 inverse_view_projection{1.0f};
  glm::vec3 sun_direction{0.0f, 0.0f, 1.0f};  // towards the sun, scene ENU
  glm::dvec3 eye_enu{0.0};
  double eye_height_m = 0.0;                  // orthometric
  double scene_origin_lat_deg = 0.0;
  double scene_origin_lon_deg = 0.0;
  GLuint atmosphere_inscatter = 0;
  GLuint atmosphere_transmittance = 0;
  GLuint atmosphere_sky = 0;
  double atmosphere_max_distance_m = 0.0;
  double atmosphere_mie_g = 0.8;
  SeaSurface sea;  // where no terrain was drawn (sea_surface.h)
};

// Layers the surface passes apply to by default (terrain and water, not data glyphs).
inline constexpr int kSurfaceLayers =
    static_cast<int>(layer_bit(Layer::kTerrain) | layer_bit(Layer::kWater));

class PostPass {
 public:
  virtual ~PostPass() = default;
  virtual const char* name() const = 0;
  // On in these settings: by default the pass's switch in the pass table
  // (svs/display/pass_registry.h); a pass whose activity depends on more says so.
  virtual bool enabled(const RenderSettings& settings) const;
  // Whether the pass reads the previous colour at its own pixel only (and the
  // G-buffer anywhere): such passes can run fused into one shader (FusedPass).
  virtual bool pointwise() const { return true; }
  // Its place in the forward frame (passes/forward_frame.h): in the terrain's
  // (and the sky's) fragment shader, in the full-screen pass after it over the
  // forward targets (a pass reading the surface around its pixel), or only in
  // the deferred frame (reads its own targets, e.g. at half resolution).
  enum class ForwardRole { kInFragment, kAfter, kDeferredOnly };
  virtual ForwardRole forward_role() const { return pointwise() ? ForwardRole::kInFragment : ForwardRole::kDeferredOnly; }
  // Mode switches (bool/int uniforms) a fused shader compiles in as constants:
  // llvmpipe runs both sides of a branch on a uniform, so code switched off
  // still costs unless the compiler sees it is dead.
  using Constants = std::vector<std::pair<std::string, int>>;
  virtual Constants constants(const FrameContext& frame) const { return (static_cast<void>(frame), Constants{}); }
  // Before the chain, after the G-buffer: work a pass does apart from the
  // chain, e.g. at half resolution. Leaves any framebuffer and the full viewport
  // bound; returns whether it drew anything.
  virtual bool prepare(const FrameContext& frame) { return (static_cast<void>(frame), false); }
  // The output framebuffer is bound; input_colour is the previous pass's result.
  virtual void run(const FrameContext& frame, GLuint input_colour);
  // Sets this pass's uniforms on a fused program that is in use: every name is
  // prefixed "<name>_" and extra texture units are moved up by unit_offset.
  void set_fused_uniforms(const FrameContext& frame, GLuint fused_program, int unit_offset);

 protected:
  explicit PostPass(gl::Program program);
  // Pass-specific uniforms (the program is in use).
  virtual void set_uniforms(const FrameContext& frame) = 0;
  GLint loc(const char* uniform) const;
  // Binds an extra texture at unit 6+ to a sampler uniform.
  void bind_texture(int unit, GLuint texture, const char* sampler) const;
  // Draws a full-screen triangle with another program of the pass (in use)
  // into framebuffer fbo at w x h, then restores the full-resolution viewport.
  void draw_into(GLuint fbo, int w, int h, const FrameContext& frame) const;

 private:
  gl::Program program_;
  gl::VertexArray vao_;
  // Where loc() and bind_texture() point: the pass's own program, or a fused one.
  GLuint target_ = 0;
  std::string prefix_;
  int unit_offset_ = 0;
};

// Extra texture units (6, 7, 8) a pass may use; a fused shader gives each pass its own three.
inline constexpr int kPassTextureUnits = 3;

// What every full-screen pass program reads, on the program in use: the
// G-buffer on units 0-4, input_colour on unit 5 (u_colour), u_texel and
// u_inverse_view_projection. Shared by PostPass, FusedPass and the
// half-resolution stages.
void bind_frame_inputs(GLuint program, const FrameContext& frame, GLuint input_colour);
// The full-screen triangle into the bound framebuffer, no depth test or blending.
void draw_fullscreen(GLuint vao);

// Builds a pass's program from shaders/fullscreen.vert + shaders/<fragment>.
Result<gl::Program> build_post_program(const char* fragment);

}  // namespace svs::display
