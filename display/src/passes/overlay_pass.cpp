#include "passes/overlay_pass.h"

#include <algorithm>
#include <cmath>

namespace svs::display {

namespace {

symbology::Rgba halo_colour(const symbology::Halo& halo, const symbology::Rgba& symbol) {
  return {halo.rgba[0], halo.rgba[1], halo.rgba[2], halo.rgba[3] * symbol[3]};  // a ghosted symbol, a ghosted halo
}

// A segment lengthened by d at both ends: GL's wide lines have square-cut ends,
// so the halo reaches past a line's ends only when its segment does.
void push_extended(std::vector<float>& out, symbology::Point a, symbology::Point b, float d) {
  const float dx = b.x - a.x, dy = b.y - a.y;
  const float len = std::hypot(dx, dy);
  const float ux = len > 0.0f ? dx / len * d : 0.0f, uy = len > 0.0f ? dy / len * d : 0.0f;
  out.insert(out.end(), {a.x - ux, a.y - uy, b.x + ux, b.y + uy});
}

}  // namespace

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
  pass.u_text_halo_ = gl::uniform(pass.text_program_, "u_halo");
  pass.u_text_halo_px_ = gl::uniform(pass.text_program_, "u_halo_px");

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

void OverlayPass::draw_lines(const float* xy, std::size_t segments, const symbology::Rgba& rgba, float width_px) {
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(segments * 4 * sizeof(float)), xy, GL_STREAM_DRAW);
  glUniform4fv(u_colour_, 1, rgba.data());
  glLineWidth(width_px);
  glDrawArrays(GL_LINES, 0, static_cast<GLsizei>(segments * 2));
}

OverlayCounts OverlayPass::draw(const symbology::Overlay& overlay, int width_px, int height_px) {
  OverlayCounts counts;
  glDisable(GL_DEPTH_TEST);
  glEnable(GL_BLEND);
  // Colour blended; the frame's alpha kept (opaque): a translucent tape
  // background must not make the written PNG, or a composited window, see-through.
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);

  const symbology::Halo& halo = overlay.halo;
  const bool halos = halo.width_px > 0.0f && halo.rgba[3] > 0.0f;
  glUseProgram(program_.get());
  glUniform2f(u_viewport_, static_cast<float>(width_px), static_cast<float>(height_px));
  glBindVertexArray(vao_.get());
  glBindBuffer(GL_ARRAY_BUFFER, buffer_.get());
  for (const auto& fill : overlay.fills) {
    if (fill.triangles.size() < 3) continue;
    const std::size_t vertices = fill.triangles.size() / 3 * 3;
    if (halos && fill.halo) {
      // The triangles' edges at twice the halo width: the fill drawn next
      // covers the inner half (and every edge shared inside the shape).
      scratch_.clear();
      for (std::size_t i = 0; i < vertices; i += 3) {
        for (std::size_t k = 0; k < 3; ++k) push_extended(scratch_, fill.triangles[i + k], fill.triangles[i + (k + 1) % 3], halo.width_px);
      }
      draw_lines(scratch_.data(), scratch_.size() / 4, halo_colour(halo, fill.rgba), 2.0f * halo.width_px);
    }
    scratch_.clear();
    for (const auto& p : fill.triangles) scratch_.insert(scratch_.end(), {p.x, p.y});
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(scratch_.size() * sizeof(float)), scratch_.data(),
                 GL_STREAM_DRAW);
    glUniform4fv(u_colour_, 1, fill.rgba.data());
    glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(vertices));
    counts.triangles += vertices / 3;
  }
  // Every halo under every line: a line crossing another is not cut by its halo.
  if (halos) {
    for (const auto& group : overlay.groups) {
      if (group.segments.empty() || !group.halo) continue;
      scratch_.clear();
      for (const auto& s : group.segments) push_extended(scratch_, s.a, s.b, halo.width_px);
      draw_lines(scratch_.data(), group.segments.size(), halo_colour(halo, group.rgba), group.width_px + 2.0f * halo.width_px);
    }
  }
  for (const auto& group : overlay.groups) {
    if (group.segments.empty()) continue;
    scratch_.clear();
    for (const auto& s : group.segments) scratch_.insert(scratch_.end(), {s.a.x, s.a.y, s.b.x, s.b.y});
    draw_lines(scratch_.data(), group.segments.size(), group.rgba, group.width_px);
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
      const bool text_halo = halos && text.halo;
      // With a halo each quad grows by the glyph margin (the atlas keeps that
      // much empty space round every glyph), so the dilated edge is not cut off.
      const float m = text_halo ? symbology::kGlyphMarginPx : 0.0f;
      scratch_.clear();
      for (const auto& g : text.quads) {
        symbology::GlyphQuad q = g;
        if (m > 0.0f && q.x1 > q.x0 && q.y1 > q.y0) {
          const float du = (q.u1 - q.u0) / (q.x1 - q.x0) * m, dv = (q.v1 - q.v0) / (q.y1 - q.y0) * m;
          q = {q.x0 - m, q.y0 - m, q.x1 + m, q.y1 + m, q.u0 - du, q.v0 - dv, q.u1 + du, q.v1 + dv};
        }
        scratch_.insert(scratch_.end(), {q.x0, q.y0, q.u0, q.v0, q.x1, q.y0, q.u1, q.v0, q.x1, q.y1, q.u1, q.v1,
                                         q.x0, q.y0, q.u0, q.v0, q.x1, q.y1, q.u1, q.v1, q.x0, q.y1, q.u0, q.v1});
      }
      const symbology::Rgba h = text_halo ? halo_colour(halo, text.rgba) : symbology::Rgba{0.0f, 0.0f, 0.0f, 0.0f};
      glUniform4fv(u_text_halo_, 1, h.data());
      glUniform1f(u_text_halo_px_, text_halo ? std::min(halo.width_px, symbology::kGlyphMarginPx - 0.5f) : 0.0f);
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
