#include "passes/overlay_pass.h"

namespace svs::display {

Result<OverlayPass> OverlayPass::create() {
  auto program = gl::build_program("overlay.vert", "overlay.frag");
  if (!program) return program.error();
  auto text_program = gl::build_program("overlay_text.vert", "overlay_text.frag");
  if (!text_program) return text_program.error();
  OverlayPass pass;
  pass.program_ = std::move(*program);
  pass.u_viewport_ = gl::uniform(pass.program_, "u_viewport_px");
  pass.u_colour_ = gl::uniform(pass.program_, "u_colour");
  pass.text_program_ = std::move(*text_program);
  pass.u_text_viewport_ = gl::uniform(pass.text_program_, "u_viewport_px");
  pass.u_text_colour_ = gl::uniform(pass.text_program_, "u_colour");
  pass.u_atlas_ = gl::uniform(pass.text_program_, "u_atlas");

  pass.vao_ = gl::make_vertex_array();
  pass.buffer_ = gl::make_buffer();
  glBindVertexArray(pass.vao_.get());
  glBindBuffer(GL_ARRAY_BUFFER, pass.buffer_.get());
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 2 * sizeof(float), nullptr);

  pass.text_vao_ = gl::make_vertex_array();
  pass.text_buffer_ = gl::make_buffer();
  glBindVertexArray(pass.text_vao_.get());
  glBindBuffer(GL_ARRAY_BUFFER, pass.text_buffer_.get());
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 4 * sizeof(float), nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, 4 * sizeof(float),
                        reinterpret_cast<const void*>(2 * sizeof(float)));  // NOLINT: GL's offset-as-pointer
  glBindVertexArray(0);
  return pass;
}

void OverlayPass::upload_atlas(const std::shared_ptr<const symbology::GlyphAtlas>& atlas) {
  if (atlas == atlas_) return;
  GLuint n = 0;
  glGenTextures(1, &n);
  glBindTexture(GL_TEXTURE_2D, n);
  glTexStorage2D(GL_TEXTURE_2D, 1, GL_R8, atlas->width_px, atlas->height_px);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, atlas->width_px, atlas->height_px, GL_RED, GL_UNSIGNED_BYTE,
                  atlas->coverage.data());
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  // Linear: glyphs drawn at a scale other than the rasterised size stay smooth.
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  atlas_texture_ = gl::Texture(n);
  atlas_ = atlas;
}

OverlayCounts OverlayPass::draw(const symbology::Overlay& overlay, int width_px, int height_px) {
  OverlayCounts counts;
  glDisable(GL_DEPTH_TEST);
  glEnable(GL_BLEND);
  // Colour blended; the frame's alpha kept (opaque): a translucent tape
  // background must not make the written PNG, or a composited window, see-through.
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);

  glUseProgram(program_.get());
  glUniform2f(u_viewport_, static_cast<float>(width_px), static_cast<float>(height_px));
  glBindVertexArray(vao_.get());
  glBindBuffer(GL_ARRAY_BUFFER, buffer_.get());
  for (const auto& fill : overlay.fills) {
    if (fill.triangles.size() < 3) continue;
    scratch_.clear();
    for (const auto& p : fill.triangles) scratch_.insert(scratch_.end(), {p.x, p.y});
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(scratch_.size() * sizeof(float)), scratch_.data(),
                 GL_STREAM_DRAW);
    glUniform4fv(u_colour_, 1, fill.rgba.data());
    const std::size_t vertices = fill.triangles.size() / 3 * 3;
    glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(vertices));
    counts.triangles += vertices / 3;
  }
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
    counts.segments += group.segments.size();
  }

  if (overlay.atlas && !overlay.atlas->coverage.empty() && overlay.glyph_count() > 0) {
    upload_atlas(overlay.atlas);
    glUseProgram(text_program_.get());
    glUniform2f(u_text_viewport_, static_cast<float>(width_px), static_cast<float>(height_px));
    glUniform1i(u_atlas_, 0);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, atlas_texture_.get());
    glBindVertexArray(text_vao_.get());
    glBindBuffer(GL_ARRAY_BUFFER, text_buffer_.get());
    for (const auto& text : overlay.texts) {
      if (text.quads.empty()) continue;
      scratch_.clear();
      for (const auto& q : text.quads) {
        scratch_.insert(scratch_.end(), {q.x0, q.y0, q.u0, q.v0, q.x1, q.y0, q.u1, q.v0, q.x1, q.y1, q.u1, q.v1,
                                         q.x0, q.y0, q.u0, q.v0, q.x1, q.y1, q.u1, q.v1, q.x0, q.y1, q.u0, q.v1});
      }
      glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(scratch_.size() * sizeof(float)), scratch_.data(),
                   GL_STREAM_DRAW);
      glUniform4fv(u_text_colour_, 1, text.rgba.data());
      glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(text.quads.size() * 6));
      counts.glyphs += text.quads.size();
    }
  }
  glBindVertexArray(0);
  glDisable(GL_BLEND);
  return counts;
}

}  // namespace svs::display
