#include "gbuffer.h"

#include <string>

namespace svs::display {

Result<GBuffer> GBuffer::create(int w, int h) {
  GBuffer g;
  g.width_ = w;
  g.height_ = h;
  const GLenum formats[kGBufferTargets] = {GL_RGBA8, GL_RGBA16F, GL_RGBA32F, GL_RGBA8, GL_RG32F};
  g.fbo_ = gl::make_framebuffer();
  glBindFramebuffer(GL_FRAMEBUFFER, g.fbo_.get());
  GLenum buffers[kGBufferTargets];
  for (int i = 0; i < kGBufferTargets; ++i) {
    g.textures_[static_cast<std::size_t>(i)] = gl::make_texture_2d(formats[i], w, h, GL_NEAREST);  // passes read exact texels
    buffers[i] = GL_COLOR_ATTACHMENT0 + static_cast<GLenum>(i);
    glFramebufferTexture2D(GL_FRAMEBUFFER, buffers[i], GL_TEXTURE_2D, g.textures_[static_cast<std::size_t>(i)].get(), 0);
  }
  glDrawBuffers(kGBufferTargets, buffers);
  g.depth_ = gl::make_depth_renderbuffer(w, h);
  if (Status s = gl::framebuffer_complete("G-buffer", w, h); !s) return s.error();

  for (int i = 0; i < 2; ++i) {
    const auto k = static_cast<std::size_t>(i);
    g.colour_[k] = gl::make_texture_2d(GL_RGBA16F, w, h, GL_NEAREST);
    // The DOF and volumetric passes sample between texels.
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    g.colour_fbo_[k] = gl::make_framebuffer();
    glBindFramebuffer(GL_FRAMEBUFFER, g.colour_fbo_[k].get());
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, g.colour_[k].get(), 0);
    if (Status s = gl::framebuffer_complete("post-processing", w, h); !s) return s.error();
  }

  for (int i = 0; i < 2; ++i) {
    const auto k = static_cast<std::size_t>(i);
    g.half_[k] = gl::make_texture_2d(GL_RGBA16F, g.half_width(), g.half_height(), GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);  // upsampled bilinearly
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    g.half_fbo_[k] = gl::make_framebuffer();
    glBindFramebuffer(GL_FRAMEBUFFER, g.half_fbo_[k].get());
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, g.half_[k].get(), 0);
    if (Status s = gl::framebuffer_complete("half-resolution", g.half_width(), g.half_height()); !s) return s.error();
  }

  return g;
}

}  // namespace svs::display
