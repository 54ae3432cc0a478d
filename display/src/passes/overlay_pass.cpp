#include "passes/overlay_pass.h"

namespace svs::display {

Result<OverlayPass> OverlayPass::create() {
  auto program = gl::build_program("overlay.vert", "overlay.frag");
  if (!program) return program.error();
  OverlayPass pass;
  pass.program_ = std::move(*program);
  pass.u_viewport_ = gl::uniform(pass.program_, "u_viewport_px");
  pass.u_colour_ = gl::uniform(pass.program_, "u_colour");
  pass.vao_ = gl::make_vertex_array();
  pass.buffer_ = gl::make_buffer();
  glBindVertexArray(pass.vao_.get());
  glBindBuffer(GL_ARRAY_BUFFER, pass.buffer_.get());
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 2 * sizeof(float), nullptr);
  glBindVertexArray(0);
  return pass;
}

std::size_t OverlayPass::draw(const symbology::Overlay& overlay, int width_px, int height_px) {
  glUseProgram(program_.get());
  glUniform2f(u_viewport_, static_cast<float>(width_px), static_cast<float>(height_px));
  glDisable(GL_DEPTH_TEST);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glBindVertexArray(vao_.get());
  glBindBuffer(GL_ARRAY_BUFFER, buffer_.get());
  std::size_t drawn = 0;
  for (const auto& group : overlay.groups) {
    if (group.segments.empty()) continue;
    scratch_.clear();
    for (const auto& s : group.segments) {
      scratch_.insert(scratch_.end(), {s.a.x, s.a.y, s.b.x, s.b.y});
    }
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(scratch_.size() * sizeof(float)),
                 scratch_.data(), GL_STREAM_DRAW);
    glUniform4fv(u_colour_, 1, group.rgba.data());
    glLineWidth(group.width_px);
    glDrawArrays(GL_LINES, 0, static_cast<GLsizei>(group.segments.size() * 2));
    drawn += group.segments.size();
  }
  glBindVertexArray(0);
  glDisable(GL_BLEND);
  return drawn;
}

}  // namespace svs::display
