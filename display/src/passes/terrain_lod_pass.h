// Chunked-LOD terrain: draws a terrain::LodSelection of pyramid chunks served
// by a terrain::TilePager, geomorphing in the vertex shader
// (shaders/terrain_lod.vert) and drawing eye-relative (per-chunk origin - eye
// in double on the CPU). Draws into whatever framebuffer is bound, with depth
// test and back-face culling; a self-contained pass for the renderer to adopt.
//
// Per frame (see also tests/lod/test_terrain_lod_pass.cpp):
//   pager.begin_frame();
//   auto sel = terrain::select_lod(tree, make_lod_view(camera), {tau},
//                                  [&](const terrain::TileKey& k) { return pager.acquire(k) != nullptr; });
//   pager.request(sel.missing, terrain::wanted_tiles(tree, predicted_view, {tau}));
//   pass.draw(camera, lighting, sel, pager, params);
//
// The vertex shader's outputs are those of gbuffer_terrain.vert (v_normal,
// v_height_m, v_void, v_eye_relative, v_geo_deg, v_horizon_0/1 as sines) plus
// v_distance_m and v_ambient_occlusion, so it pairs with gbuffer_terrain.frag
// as well as with its own forward-shaded terrain_lod.frag.
#pragma once

#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <unordered_map>

#include <glm/vec3.hpp>

#include "gl/gl_objects.h"
#include "svs/display/camera.h"
#include "svs/terrain/chunk_mesh.h"
#include "svs/terrain/lod_selector.h"
#include "svs/terrain/tile_pager.h"

namespace svs::display {

// The selector's view of a camera: eye, K and the eye-relative frustum.
terrain::LodView make_lod_view(const Camera& camera);

struct TerrainLodLighting {
  double sun_azimuth_deg = 315.0;
  double sun_elevation_deg = 35.0;
  double ambient = 0.28;
  glm::vec3 haze_colour{0.72f, 0.80f, 0.90f};
  double haze_distance_m = 120000.0;
};

struct TerrainLodDrawParams {
  double tau_px = 1.0;          // the selection's tau: the morph band is tau/4 .. tau/2
  bool morph = true;
  bool shadows = true;          // horizon-map sun visibility and AO in terrain_lod.frag
  std::size_t max_uploads = 64; // new chunks uploaded per draw; the rest wait a frame (parents drawn)
};

struct TerrainLodDrawStats {
  std::size_t chunks = 0;
  std::size_t triangles = 0;
  std::size_t uploads = 0;
  std::size_t not_uploaded = 0;  // selected but over max_uploads (nothing drawn there this frame)
  std::size_t gpu_bytes = 0;
};

class TerrainLodPass {
 public:
  // fragment: "terrain_lod.frag" (forward shading) or e.g. "gbuffer_terrain.frag".
  static Result<TerrainLodPass> create(const std::string& fragment = "terrain_lod.frag");

  // Extra uniforms for a foreign fragment shader: called with the bound program.
  using UniformHook = std::function<void(GLuint program)>;
  TerrainLodDrawStats draw(const Camera& camera, const TerrainLodLighting& lighting,
                           const terrain::LodSelection& selection, terrain::TilePager& pager,
                           const TerrainLodDrawParams& params, const UniformHook& hook = {},
                           GLuint program = 0);

  // Frees GPU buffers of chunks the pager no longer holds (call once a frame).
  void release_unused();

 private:
  struct GpuChunk {
    std::weak_ptr<const terrain::ChunkMesh> mesh;
    gl::VertexArray vao;
    gl::Buffer vertices;
    std::size_t bytes = 0;
  };
  gl::Program program_;
  gl::Buffer indices_;
  GLsizei index_count_ = 0;
  std::unordered_map<terrain::TileKey, GpuChunk, terrain::TileKeyHash> gpu_;
  GLint u_vp_ = -1, u_origin_minus_eye_ = -1, u_ppr_ = -1, u_tau_ = -1, u_coarser_ = -1, u_finer_ = -1,
        u_morph_ = -1, u_sun_ = -1, u_sun_az_ = -1, u_sun_sin_ = -1, u_ambient_ = -1, u_haze_ = -1,
        u_haze_distance_ = -1, u_shadows_ = -1, u_view_forward_ = -1;
};

}  // namespace svs::display
