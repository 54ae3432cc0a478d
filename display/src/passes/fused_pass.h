// Fused post-processing: a run of consecutive pointwise passes (shading,
// weather, edges, grid, aerial perspective, fog) as ONE full-screen shader.
//
// On llvmpipe every full-screen pass costs a colour write and read of the whole
// frame plus its G-buffer fetches; fused, the G-buffer is fetched once per pixel
// (the compiler merges the passes' identical fetches) and the colour stays in a
// register. The shader is generated from the passes' own sources (nothing is
// written twice): each pass's main() becomes <name>_main(), its uniforms,
// functions and constants get the "<name>_" prefix, its colour input/output
// become one variable, and its mode switches (PostPass::constants) become
// constants, so code switched off is gone rather than run masked.
// The result equals running the passes one by one (a test).
#pragma once

#include <map>
#include <string>
#include <vector>

#include "passes/post_pass.h"

namespace svs::display {

// One pass of a fused shader and the mode switches compiled into it.
struct FusedPart {
  std::string pass;                // shaders/<pass>.frag
  PostPass::Constants constants;   // uniform name (unprefixed) -> value
};

// Where a fused shader runs and reads its G-buffer values (common/gbuffer.glsl):
enum class FusedSource {
  kGBuffer,          // a full-screen pass over the deferred G-buffer (the quality frame)
  kTerrainFragment,  // the forward frame's terrain fragment shader: gbuffer_terrain.frag's values, then the passes
  kSky,              // the forward frame's sky, where no terrain was drawn and no sea is: the passes with the sky's values
  kSea,              // the forward frame's sea, where no terrain was drawn and the view ray meets the sea-level surface
  kForwardTargets,   // a full-screen pass over the forward frame's colour and surface targets (the edges)
};

// The generated fragment source for these passes, in order, or an error naming
// what could not be transformed. Exposed for tests.
Result<std::string> fused_fragment_source(const std::vector<FusedPart>& parts,
                                          FusedSource source = FusedSource::kGBuffer);

// A chain of consecutive pointwise passes. Each combination of enabled passes
// and mode switches is its own program, compiled on first use and kept (a
// one-off cost when a key or the degrade policy first turns a method on/off).
class FusedPass {
 public:
  explicit FusedPass(std::vector<PostPass*> passes);

  // The label for profiles: the enabled passes joined with '+'.
  std::string label(const RenderSettings& settings) const;
  bool any_enabled(const RenderSettings& settings) const;
  // The output framebuffer is bound; input_colour is the previous result (or unused).
  Status run(const FrameContext& frame, GLuint input_colour);
  std::size_t variants() const { return variants_.size(); }
  const std::vector<PostPass*>& passes() const { return passes_; }

 private:
  struct Variant {
    gl::Program program;
    std::vector<PostPass*> passes;
  };
  std::vector<PostPass*> passes_;
  std::map<std::string, Variant> variants_;
  gl::VertexArray vao_;
};

}  // namespace svs::display
