// The deferred frame's G-buffer and post-processing colour targets (layout in
// shaders/common/gbuffer.glsl). The output framebuffer is the renderer's.
#pragma once

#include <array>

#include "gl/gl_objects.h"

namespace svs::display {

// Linear depth of pixels where nothing was drawn (kSkyDepth in shaders/common/gbuffer.glsl).
inline constexpr float kSkyDepth = 1.0e9f;

enum GBufferTarget : int { kAlbedo = 0, kNormal, kPosition, kMaterial, kGeo, kGBufferTargets };

class GBuffer {
 public:
  static Result<GBuffer> create(int width_px, int height_px);

  int width() const { return width_; }
  int height() const { return height_; }
  GLuint framebuffer() const { return fbo_.get(); }
  GLuint texture(GBufferTarget t) const { return textures_[static_cast<std::size_t>(t)].get(); }

  // Ping-pong colour targets for the post passes.
  GLuint colour_texture(int i) const { return colour_[static_cast<std::size_t>(i)].get(); }
  GLuint colour_framebuffer(int i) const { return colour_fbo_[static_cast<std::size_t>(i)].get(); }

  // Half-resolution RGBA16F targets (linear filtering) for the effects the eye
  // sees as smooth: 0 volumetric light's shafts, 1 depth of field's blur.
  int half_width() const { return (width_ + 1) / 2; }
  int half_height() const { return (height_ + 1) / 2; }
  GLuint half_texture(int i) const { return half_[static_cast<std::size_t>(i)].get(); }
  GLuint half_framebuffer(int i) const { return half_fbo_[static_cast<std::size_t>(i)].get(); }

 private:
  int width_ = 0, height_ = 0;
  gl::Framebuffer fbo_;
  std::array<gl::Texture, kGBufferTargets> textures_;
  gl::Renderbuffer depth_;
  std::array<gl::Texture, 2> colour_;
  std::array<gl::Framebuffer, 2> colour_fbo_;
  std::array<gl::Texture, 2> half_;
  std::array<gl::Framebuffer, 2> half_fbo_;
};

}  // namespace svs::display
