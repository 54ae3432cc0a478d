// svs/display/renderer.h — the deferred renderer: a G-buffer pass (colour,
// normal, eye-relative position and linear depth, layer id, horizon-map terms),
// then post-processing passes in the configured order (shading, edges, grid,
// aerial perspective, fog, depth of field, volumetric light), then the 2D
// symbology overlay. Presents to a window or reads the frame back.
// Needs a current GLES 3.2 context (a Platform). docs/rendering.md describes
// each method.
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "svs/core/result.h"
#include "svs/datalink/weather.h"
#include "svs/display/airports.h"
#include "svs/display/traffic.h"
#include "svs/display/trajectory.h"
#include "svs/display/camera.h"
#include "svs/display/capture.h"
#include "svs/display/frame_view.h"
#include "svs/display/platform.h"
#include "svs/display/render_settings.h"
#include "svs/display/terrain_coverage.h"
#include "svs/symbology/overlay.h"
#include "svs/symbology/text.h"
#include "svs/terrain/dem.h"
#include "svs/terrain/geodesy.h"
#include "svs/terrain/grid_mesh.h"

namespace svs::display {

// Chunked-LOD terrain from a `svs prep` pyramid (docs/formats/terrain-pyramid.md).
struct LodSettings {
  double tau_px = 1.0;                      // screen-space error bound (Ulrich), pixels
  std::size_t cache_bytes = 192u << 20;     // pager's LRU budget
  double prefetch_frames = 45.0;            // prefetch where the eye will be this many frames ahead
  // Each frame waits until every tile its selection wants is resident (or
  // failed) and uploads them all: complete and deterministic frames for the
  // offline tools and the virtual-clock replay. Off for a display in real
  // time, whose frames never wait for the disk.
  bool complete_frames = false;
};

struct RenderStats {
  std::size_t triangles = 0;
  std::size_t overlay_segments = 0;
  std::size_t chunks = 0;          // LOD terrain: chunks drawn
  std::size_t chunks_missing = 0;  // LOD terrain: wanted but not yet resident (parents drawn)
  std::size_t tile_failures = 0;   // LOD terrain: corrupt/unreadable tiles reported this frame
  std::size_t layer_triangles = 0; // trajectory, runway and traffic layers
  std::size_t weather_glyphs = 0;  // wind arrows drawn
  std::size_t weather_cells = 0;   // hazard cells drawn
  bool forward = false;            // drawn by the forward frame (else the deferred one)
  double scene_scale = 1.0;        // the 3D scene's linear scale of the output this frame (forward frame)
  bool scene_drawn = false;        // terrain (and its layers) drawn; false: black under the symbology
  // With RenderSettings::profile_passes: milliseconds per section (wall time to
  // a glFinish after each): G-buffer, the post steps (a fused chain is one,
  // named by its passes, e.g. "shading+edges+grid"), present, layers, weather
  // 3D, lens+legend, overlay.
  std::vector<std::pair<std::string, double>> pass_ms;
  // The same sections timed by GL_EXT_disjoint_timer_query where the driver
  // has it (empty otherwise, or when the driver reported a disjoint interval).
  std::vector<std::pair<std::string, double>> pass_gpu_ms;
};

// A float read-back of one G-buffer quantity, for tests and tools.
struct FloatImage {
  int width = 0;
  int height = 0;
  std::vector<float> values;  // top row first, one value per pixel
  float at(int x, int y) const { return values[static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)]; }
};

// Geo offsets: latitude / longitude minus the scene origin's, degrees.
enum class GBufferQuantity { kLayer, kLinearDepth, kDistance, kHeightAboveEye, kGeoLatOffset, kGeoLonOffset };

class Renderer {
 public:
  static Result<std::unique_ptr<Renderer>> create(Platform& platform, int width_px, int height_px);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  int width_px() const;
  int height_px() const;

  // Replaces the terrain mesh. frame is the scene frame the mesh was built in;
  // horizon_dem (may be null) is searched for horizon angles (AO, shadows).
  Status set_terrain(const terrain::GridMesh& mesh, const terrain::LocalFrame& frame,
                     const terrain::DemGrid* horizon_dem);
  // Replaces the terrain by the chunked LOD of a tile pyramid: per frame the
  // quadtree is selected against the camera (error ≤ tau on screen) and tiles
  // page in on a background thread; the frame never waits for the disk.
  // geoid may be null and must outlive the renderer.
  Status set_terrain_pyramid(const std::string& path, const terrain::LocalFrame& frame,
                             const terrain::GeoidModel* geoid, const LodSettings& lod);
  // Blocks until the LOD pager has loaded everything requested so far (tools
  // and tests that want a complete frame; the frame loop never calls it).
  void wait_for_paging();
  // Geo-spatial data layers of the scene (traffic is the frame's, FrameView),
  // drawn after the post passes and before the 2D overlay, depth-tested
  // against the G-buffer's terrain depth (hidden parts ghosted or dropped);
  // docs/rendering.md "Trajectory, runways and traffic". Each takes plain
  // values, copies them and replaces what was set before (an empty value
  // removes the layer). Positions are geodetic and are placed at
  // the next render() with that camera's scene frame and geoid, the way the
  // camera places the eye, so they can be set before the terrain or camera.
  // Styles: RenderSettings::trajectory / runways / traffic.
  void set_trajectory(const Trajectory& path);
  void set_runways(const std::vector<terrain::Runway>& runways, const LandingRunway& landing = {});
  // The font of the weather legends (a bar per active colour scale, top left,
  // drawn under the caller's overlay); without one no legend is drawn.
  void set_legend_font(const symbology::Font& font);

  // Draws the frame into the offscreen target: the terrain and its methods,
  // the layers and weather of view, then view.overlay.
  Result<RenderStats> render(const FrameView& view);
  // Blocks until the GPU has finished (frame timing is taken after this).
  void finish();
  // Copies the frame to the window's default framebuffer and swaps; no-op headless.
  Status present();
  // Reads the finished frame back (top row first).
  Result<Image> read_frame();
  // Reads a G-buffer quantity of the last frame.
  Result<FloatImage> read_gbuffer(GBufferQuantity quantity);
  // Where the last frame's terrain had no data (DEM voids); empty when the
  // terrain was not drawn. Cheap after finish(); the frame loop feeds it to
  // the next frame's symbology (TERRAIN UNAVAILABLE).
  Result<TerrainCoverage> read_terrain_coverage();

 private:
  Result<FloatImage> read_forward_targets(GBufferQuantity quantity);
  struct Impl;
  explicit Renderer(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace svs::display
