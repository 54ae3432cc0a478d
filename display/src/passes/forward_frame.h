// The forward frame (docs/performance.md "The frame"): the frame built for
// the budget on a software rasteriser, where bytes per pixel and full-screen
// passes are the cost.
//
//   1. terrain: one fragment shader does what needs only the pixel's own
//      surface -- colouring, shading + AO + sun shadow, weather, grid, aerial
//      perspective, fog (the passes' own shaders fused behind
//      gbuffer_terrain.frag, FusedSource::kTerrainFragment) -- and writes two
//      targets: the colour (RGBA8, a = layer id + 4 * void flag + 8 * the
//      transmittance in 5 bits, which hazes the edges drawn after) and the surface
//      (RGBA32F: n.x, n.y, n.v, linear view depth), 20 bytes a pixel against
//      the deferred G-buffer's 40 and its read-back;
//   2. sky and sea: the same passes with the sky's or the sea's values, only
//      where no terrain was drawn (far-plane triangles under the depth test),
//      each scissored to its box on screen (split_sea_and_sky, sea_surface.h)
//      and discarding the other's pixels inside it (common/sea.glsl);
//   3. after: the passes that read around their pixel (edges) in one
//      full-screen pass over the two targets, into the scene target;
//   4. layers and weather volumes into the scene target, then the upscale to
//      the output when the scene was drawn at a scale below 1.
//
// The scene is drawn at a size chosen per frame (FrameView::scene_scale);
// targets are kept per size (a few, as the scale controller settles).
#pragma once

#include <array>
#include <list>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "gl/gl_objects.h"
#include "passes/fused_pass.h"
#include "passes/post_pass.h"

namespace svs::display {

// The forward frame's render targets at one scene size.
class SceneTargets {
 public:
  static Result<SceneTargets> create(int width_px, int height_px);
  int width() const { return width_; }
  int height() const { return height_; }
  // Terrain and sky: colour + surface + depth.
  GLuint framebuffer() const { return fbo_.get(); }
  GLuint colour_texture() const { return colour_.get(); }
  GLuint surface_texture() const { return surface_.get(); }
  // The finished 3D scene at this size (edges, layers, weather), read by the upscale.
  GLuint scene_framebuffer() const { return scene_fbo_.get(); }
  GLuint scene_texture() const { return scene_.get(); }

 private:
  int width_ = 0, height_ = 0;
  gl::Framebuffer fbo_;
  gl::Texture colour_, surface_;
  gl::Renderbuffer depth_;
  gl::Framebuffer scene_fbo_;
  gl::Texture scene_;
  gl::Renderbuffer scene_depth_;
};

// The view ray scaled to unit view depth, affine in the scene's uv (0..1):
// ray(u, v) = origin + u du + v dv; a surface point is its linear depth times it.
struct ViewRays {
  glm::dvec3 origin{0.0}, du{0.0}, dv{0.0};
};
ViewRays view_rays(const FrameContext& frame);

// The programs of one combination of passes and mode switches.
struct ForwardVariant {
  std::vector<PostPass*> in_fragment;  // in the terrain's and the sky's shader, in order
  std::vector<PostPass*> after;        // the full-screen pass after (none: the colour is copied)
  std::vector<FusedPart> fragment_parts, after_parts;
  // Built on first use; the terrain's per colour scheme (compiled in: a
  // uniform switch would run every scheme's code on every pixel on llvmpipe).
  std::array<std::optional<gl::Program>, 3> grid, lod;
  std::optional<gl::Program> sky, sea, after_program;
};

class ForwardFrame {
 public:
  static Result<std::unique_ptr<ForwardFrame>> create();

  // Whether these enabled passes (in the configured order) can be drawn forward:
  // none is deferred-only. The caller draws the deferred frame otherwise.
  static bool supports(const std::vector<PostPass*>& enabled);

  // The variant for the enabled passes, their mode switches read from frame.
  ForwardVariant& variant(const FrameContext& frame, const std::vector<PostPass*>& enabled);
  // The terrain's program over the grid mesh's or the chunked LOD's vertex stage.
  Result<GLuint> terrain_program(ForwardVariant& v, bool lod, ColourScheme scheme);
  // Sets the in-fragment passes' uniforms (and the shared ones) on a program in use.
  void set_fragment_uniforms(const ForwardVariant& v, GLuint program, const FrameContext& frame) const;

  // Steps 2 and 3 into the bound framebuffers (see the file comment).
  Status draw_sky(ForwardVariant& v, const FrameContext& frame);
  Status draw_after(ForwardVariant& v, const FrameContext& frame, const SceneTargets& targets, GLuint scene_fbo);
  // The scene target filled up to the bound output framebuffer at w x h.
  void upscale(const SceneTargets& targets, int w, int h, double sharpness);

  // Targets of a scene size (kept for the last few sizes used).
  Result<const SceneTargets*> targets(int width_px, int height_px);

 private:
  gl::Program upscale_;
  gl::VertexArray vao_;
  std::map<std::string, ForwardVariant> variants_;
  std::list<SceneTargets> targets_;  // most recently used first
};

}  // namespace svs::display
