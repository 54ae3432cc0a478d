// svs/display/renderer.h — draws one frame into an offscreen framebuffer:
// sky, shaded terrain, then the 2D symbology overlay; presents it to a window
// or reads it back for capture. Needs a current GLES 3.2 context (a Platform).
#pragma once

#include <memory>

#include <glm/vec3.hpp>

#include "svs/core/result.h"
#include "svs/display/camera.h"
#include "svs/display/capture.h"
#include "svs/display/platform.h"
#include "svs/symbology/overlay.h"
#include "svs/terrain/grid_mesh.h"

namespace svs::display {

struct Lighting {
  double sun_azimuth_deg = 315.0;
  double sun_elevation_deg = 35.0;
  double ambient = 0.28;
  glm::vec3 zenith_colour{0.20f, 0.38f, 0.72f};
  glm::vec3 haze_colour{0.72f, 0.80f, 0.90f};
  double haze_distance_m = 120000.0;
};

struct RenderStats {
  std::size_t triangles = 0;
  std::size_t overlay_segments = 0;
};

class Renderer {
 public:
  static Result<std::unique_ptr<Renderer>> create(Platform& platform, int width_px, int height_px);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  int width_px() const;
  int height_px() const;

  // Replaces the terrain mesh (uploaded to GPU buffers).
  Status set_terrain(const terrain::GridMesh& mesh);
  void set_lighting(const Lighting& lighting);

  // Draws the frame into the offscreen target. overlay may be null. Without
  // valid position and attitude the caller passes draw_terrain = false: a
  // certified SVS removes the synthetic terrain rather than draw it wrong.
  Result<RenderStats> render(const Camera& camera, const symbology::Overlay* overlay,
                             bool draw_terrain = true);
  // Blocks until the GPU has finished (frame timing is taken after this).
  void finish();
  // Copies the frame to the window's default framebuffer and swaps; no-op headless.
  Status present();
  // Reads the finished frame back (top row first).
  Result<Image> read_frame();

 private:
  struct Impl;
  explicit Renderer(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace svs::display
