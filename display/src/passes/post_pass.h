// Post-processing passes: one full-screen shader each (shaders/<name>.frag),
// reading the G-buffer and the previous pass's colour, writing the next.
#pragma once

#include <glm/ext/vector_double3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "gbuffer.h"
#include "gl/gl_objects.h"
#include "svs/display/camera.h"
#include <memory>

#include "svs/display/render_settings.h"

namespace svs::display {

// Everything a pass may read about this frame; computed once per frame in double.
struct FrameContext {
  const Camera* camera = nullptr;
  const RenderSettings* settings = nullptr;
  const GBuffer* gbuffer = nullptr;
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
};

// Layers the surface passes apply to by default (terrain and water, not data glyphs).
inline constexpr int kSurfaceLayers =
    static_cast<int>(layer_bit(Layer::kTerrain) | layer_bit(Layer::kWater));

class PostPass {
 public:
  virtual ~PostPass() = default;
  virtual const char* name() const = 0;
  virtual bool enabled(const RenderSettings& settings) const = 0;
  // The output framebuffer is bound; input_colour is the previous pass's result.
  void run(const FrameContext& frame, GLuint input_colour);

 protected:
  explicit PostPass(gl::Program program);
  // Pass-specific uniforms (the program is in use).
  virtual void set_uniforms(const FrameContext& frame) = 0;
  GLint loc(const char* uniform) const { return gl::uniform(program_, uniform); }
  // Binds an extra texture at unit 6+ to a sampler uniform.
  void bind_texture(int unit, GLuint texture, const char* sampler) const;

 private:
  gl::Program program_;
  gl::VertexArray vao_;
};

// Builds a pass's program from shaders/fullscreen.vert + shaders/<fragment>.
Result<gl::Program> build_post_program(const char* fragment);

}  // namespace svs::display
