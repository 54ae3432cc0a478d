#include "passes/terrain_coverage_pass.h"

#include <vector>

#include "passes/post_pass.h"

namespace svs::display {

Result<TerrainCoveragePass> TerrainCoveragePass::create() {
  auto program = build_post_program("terrain_coverage.frag");
  if (!program) return program.error();
  TerrainCoveragePass pass;
  pass.program_ = std::move(*program);
  pass.u_material_ = gl::uniform(pass.program_, "u_material");
  pass.u_size_ = gl::uniform(pass.program_, "u_size_px");
  pass.u_packed_ = gl::uniform(pass.program_, "u_packed");
  pass.vao_ = gl::make_vertex_array();
  GLuint n = 0;
  glGenTextures(1, &n);
  glBindTexture(GL_TEXTURE_2D, n);
  glTexStorage2D(GL_TEXTURE_2D, 1, GL_RGBA8, TerrainCoverage::kColumns, TerrainCoverage::kRows);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  pass.target_ = gl::Texture(n);
  pass.fbo_ = gl::make_framebuffer();
  glBindFramebuffer(GL_FRAMEBUFFER, pass.fbo_.get());
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, pass.target_.get(), 0);
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    return make_error(ErrorCode::kPlatform, "terrain coverage framebuffer incomplete");
  }
  if (Status s = gl::check("terrain coverage setup"); !s) return s.error();
  return pass;
}

void TerrainCoveragePass::run(const GBuffer& gbuffer) {
  draw(gbuffer.texture(kMaterial), false, gbuffer.width(), gbuffer.height());
}

void TerrainCoveragePass::run_packed(GLuint colour_texture, int width_px, int height_px) {
  draw(colour_texture, true, width_px, height_px);
}

void TerrainCoveragePass::draw(GLuint texture, bool packed, int width_px, int height_px) {
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_.get());
  glViewport(0, 0, TerrainCoverage::kColumns, TerrainCoverage::kRows);
  glUseProgram(program_.get());
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, texture);
  glUniform1i(u_material_, 0);
  glUniform1i(u_packed_, packed ? 1 : 0);
  glUniform2i(u_size_, width_px, height_px);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_BLEND);
  glBindVertexArray(vao_.get());
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glBindVertexArray(0);
  glViewport(0, 0, width_px, height_px);
  measured_ = true;
}

Result<TerrainCoverage> TerrainCoveragePass::read(int width_px, int height_px) {
  constexpr int kCells = TerrainCoverage::kColumns * TerrainCoverage::kRows;
  std::vector<float> share(kCells, 0.0f), beyond(kCells, 0.0f);
  if (measured_) {
    std::vector<std::uint8_t> rgba(static_cast<std::size_t>(kCells) * 4);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_.get());
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, TerrainCoverage::kColumns, TerrainCoverage::kRows, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
    if (Status s = gl::check("read terrain coverage"); !s) return s.error();
    for (int row = 0; row < TerrainCoverage::kRows; ++row) {  // GL rows are bottom-up
      for (int col = 0; col < TerrainCoverage::kColumns; ++col) {
        const std::size_t src = (static_cast<std::size_t>(TerrainCoverage::kRows - 1 - row) * TerrainCoverage::kColumns +
                                 static_cast<std::size_t>(col)) * 4;
        share[static_cast<std::size_t>(row * TerrainCoverage::kColumns + col)] = rgba[src] / 255.0f;
        beyond[static_cast<std::size_t>(row * TerrainCoverage::kColumns + col)] = rgba[src + 1] / 255.0f;
      }
    }
  }
  return summarise_terrain_coverage(std::move(share), width_px, height_px, std::move(beyond));
}

}  // namespace svs::display
