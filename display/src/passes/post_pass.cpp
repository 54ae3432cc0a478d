#include "passes/post_pass.h"

#include <cassert>

#include <glm/gtc/type_ptr.hpp>

#include "svs/display/pass_registry.h"

namespace svs::display {

namespace {
constexpr const char* kGBufferSamplers[kGBufferTargets] = {"u_albedo", "u_normal", "u_position", "u_material",
                                                           "u_geo"};
constexpr int kColourUnit = kGBufferTargets;  // 5
}  // namespace

bool PostPass::enabled(const RenderSettings& settings) const {
  const PassInfo* info = find_post_pass(name());
  assert(info != nullptr && "every post pass has a line in the pass table");
  return info != nullptr && pass_switched_on(*info, settings);
}

void bind_frame_inputs(GLuint program, const FrameContext& frame, GLuint input_colour) {
  for (int i = 0; i < kGBufferTargets; ++i) {
    glActiveTexture(GL_TEXTURE0 + static_cast<GLenum>(i));
    glBindTexture(GL_TEXTURE_2D, frame.gbuffer->texture(static_cast<GBufferTarget>(i)));
    glUniform1i(glGetUniformLocation(program, kGBufferSamplers[i]), i);
  }
  glActiveTexture(GL_TEXTURE0 + kColourUnit);
  glBindTexture(GL_TEXTURE_2D, input_colour);
  glUniform1i(glGetUniformLocation(program, "u_colour"), kColourUnit);
  glUniform2f(glGetUniformLocation(program, "u_texel"), 1.0f / static_cast<float>(frame.width),
              1.0f / static_cast<float>(frame.height));
  glUniformMatrix4fv(glGetUniformLocation(program, "u_inverse_view_projection"), 1, GL_FALSE,
                     glm::value_ptr(frame.inverse_view_projection));
}

void draw_fullscreen(GLuint vao) {
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_BLEND);
  glBindVertexArray(vao);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glBindVertexArray(0);
}

Result<gl::Program> build_post_program(const char* fragment) {
  return gl::build_program("fullscreen.vert", fragment);
}

PostPass::PostPass(gl::Program program)
    : program_(std::move(program)), vao_(gl::make_vertex_array()), target_(program_.get()) {}

GLint PostPass::loc(const char* uniform) const {
  if (prefix_.empty()) return glGetUniformLocation(target_, uniform);
  return glGetUniformLocation(target_, (prefix_ + uniform).c_str());
}

void PostPass::bind_texture(int unit, GLuint texture, const char* sampler) const {
  const int u = unit >= kColourUnit + 1 ? unit + unit_offset_ : unit;
  glActiveTexture(GL_TEXTURE0 + static_cast<GLenum>(u));
  glBindTexture(GL_TEXTURE_2D, texture);
  glUniform1i(loc(sampler), u);
}

void PostPass::draw_into(GLuint fbo, int w, int h, const FrameContext& frame) const {
  glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  glViewport(0, 0, w, h);
  draw_fullscreen(vao_.get());
  glViewport(0, 0, frame.width, frame.height);
  glActiveTexture(GL_TEXTURE0);
}

void PostPass::set_fused_uniforms(const FrameContext& frame, GLuint fused_program, int unit_offset) {
  target_ = fused_program;
  prefix_ = std::string(name()) + "_";
  unit_offset_ = unit_offset;
  glUniform1i(loc("u_layers"), kSurfaceLayers);
  set_uniforms(frame);
  target_ = program_.get();
  prefix_.clear();
  unit_offset_ = 0;
}

void PostPass::run(const FrameContext& frame, GLuint input_colour) {
  glUseProgram(program_.get());
  bind_frame_inputs(program_.get(), frame, input_colour);
  glUniform1i(loc("u_layers"), kSurfaceLayers);
  set_uniforms(frame);
  draw_fullscreen(vao_.get());
  glActiveTexture(GL_TEXTURE0);
}

}  // namespace svs::display
