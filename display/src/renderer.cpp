#include "svs/display/renderer.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <optional>
#include <string_view>

#include <glm/gtc/type_ptr.hpp>
#include <glm/matrix.hpp>
#include <glm/trigonometric.hpp>

#include "gbuffer.h"
#include "gl/gl_objects.h"
#include "passes/forward_frame.h"
#include "passes/fused_pass.h"
#include "passes/geo_layers.h"
#include "passes/overlay_pass.h"
#include "passes/pass_registry.h"
#include "passes/terrain_lod_pass.h"
#include "passes/terrain_coverage_pass.h"
#include "passes/terrain_pass.h"
#include "passes/weather_pass.h"
#include "svs/core/clock.h"
#include "svs/display/atmosphere.h"
#include "svs/display/weather_scales.h"
#include "svs/terrain/lod_selector.h"
#include "svs/terrain/pyramid.h"
#include "svs/terrain/tile_pager.h"
#include "svs/core/units.h"
#include "svs/symbology/pfd.h"
#include "sea_surface.h"
#include "terrain_vertices.h"

#include <spdlog/spdlog.h>

namespace svs::display {

namespace {

// GL_EXT_disjoint_timer_query (GLES2/gl2ext.h would pull in the extension's
// prototypes; the core query calls take these targets in ES 3).
constexpr GLenum kTimeElapsed = 0x88BF;  // GL_TIME_ELAPSED_EXT
constexpr GLenum kGpuDisjoint = 0x8FBB;  // GL_GPU_DISJOINT_EXT

gl::Texture make_lut(int w, int h, const std::vector<float>& rgba) {
  GLuint n = 0;
  glGenTextures(1, &n);
  glBindTexture(GL_TEXTURE_2D, n);
  glTexStorage2D(GL_TEXTURE_2D, 1, GL_RGBA16F, w, h);
  glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, w, h, GL_RGBA, GL_FLOAT, rgba.data());
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  return gl::Texture(n);
}

glm::vec3 sun_direction(const ShadingSettings& s) {
  const double az = glm::radians(s.sun_azimuth_deg), el = glm::radians(s.sun_elevation_deg);
  return {static_cast<float>(std::sin(az) * std::cos(el)), static_cast<float>(std::cos(az) * std::cos(el)),
          static_cast<float>(std::sin(el))};
}

}  // namespace

struct Renderer::Impl {
  Platform* platform = nullptr;
  int width = 0, height = 0;  // the output's
  // RGBA8 output (what is read back or blitted to a window) and its depth.
  gl::Framebuffer output_fbo;
  gl::Renderbuffer output_colour, output_depth;
  GLuint output_framebuffer() const { return output_fbo.get(); }
  std::unique_ptr<ForwardFrame> forward_frame;
  bool forward_ok = true;             // false after a forward shader failed: deferred from then on
  const SceneTargets* last_forward = nullptr;  // the last forward frame's targets (read_gbuffer)...
  ViewRays last_rays;                          // ...and its view rays
  bool last_was_forward = false;
  std::optional<GBuffer> gbuffer;     // the deferred frame's, made on first use
  std::optional<TerrainPass> terrain;
  // Chunked LOD (set_terrain_pyramid); when present it replaces the grid mesh.
  struct Lod {
    std::shared_ptr<const terrain::Pyramid> pyramid;
    std::optional<terrain::LodTree> tree;
    std::unique_ptr<terrain::TilePager> pager;
    std::optional<TerrainLodPass> pass;
    LodSettings settings;
    double configured_tau_px = 1.0;  // settings.tau_px as set up; a frame may ask for another
    std::optional<glm::dvec3> last_eye;
    std::size_t failures_total = 0;
  };
  std::unique_ptr<Lod> lod;
  void draw_lod(const Camera& camera, double eye_height_m, RenderStats& stats, GLuint program = 0,
                const std::function<void(GLuint)>& extra_uniforms = {});
  // Per-section profiling (RenderSettings::profile_passes): a glFinish and the
  // wall time after each section, and GL_EXT_disjoint_timer_query's time where
  // the driver has it.
  class Laps {
   public:
    Laps(Impl& m, RenderStats& stats, bool gpu, bool on) : m_(m), stats_(stats), gpu_(gpu), on_(on) { begin(); }
    void lap(const char* name) {
      if (!on_) return;
      if (gpu_) {
        glEndQuery(kTimeElapsed);
        sections_.emplace_back(name, m_.query_pool[next_++]);
      }
      glFinish();
      const TimePoint now = Clock::now();
      stats_.pass_ms.emplace_back(name, seconds_between(mark_, now) * 1000.0);
      mark_ = now;
      begin();
    }
    void finish() {
      if (!gpu_) return;
      glEndQuery(kTimeElapsed);  // the one lap() began after the last section
      GLint disjoint = 0;
      glGetIntegerv(kGpuDisjoint, &disjoint);
      if (disjoint != 0) return;  // a disjoint operation (e.g. a clock change) voids every result
      for (const auto& [name, q] : sections_) {
        GLuint ns = 0;
        glGetQueryObjectuiv(q, GL_QUERY_RESULT, &ns);  // available: lap() finished the frame
        stats_.pass_gpu_ms.emplace_back(name, static_cast<double>(ns) / 1.0e6);
      }
    }

   private:
    void begin() {
      if (!gpu_) return;
      if (next_ == m_.query_pool.size()) {
        GLuint q = 0;
        glGenQueries(1, &q);
        m_.query_pool.push_back(q);
      }
      glBeginQuery(kTimeElapsed, m_.query_pool[next_]);
    }
    Impl& m_;
    RenderStats& stats_;
    bool gpu_, on_;
    TimePoint mark_ = Clock::now();
    std::vector<std::pair<std::string, GLuint>> sections_;
    std::size_t next_ = 0;
  };
  Status render_forward(const FrameView& view, FrameContext& frame, const std::vector<PostPass*>& enabled,
                        RenderStats& stats, Laps& laps);
  Status render_deferred(const FrameView& view, FrameContext& frame, RenderStats& stats, Laps& laps);
  void draw_scene_layers(const FrameContext& frame, GLuint scene_fbo, RenderStats& stats, Laps& laps);
  std::optional<OverlayPass> overlay;
  std::optional<TerrainCoveragePass> coverage;
  std::unique_ptr<GeoLayers> layers;  // trajectory, runways, traffic
  std::shared_ptr<WeatherLayers> weather;  // also held by the "weather" post pass
  std::optional<symbology::Font> legend_font;  // weather legends; none without
  std::optional<OverlayPass> legend_overlay;  // its own atlas texture, apart from the caller's
  std::vector<std::unique_ptr<PostPass>> passes;  // every known pass, by name
  // settings.order as run: runs of pointwise passes fused into one shader each
  // (RenderSettings::fuse_passes), the others alone. Rebuilt when the order changes.
  struct Step {
    PostPass* single = nullptr;
    std::unique_ptr<FusedPass> fused;
  };
  std::vector<Step> steps;
  std::vector<std::string> steps_order;
  bool steps_wanted_fused = false;
  bool steps_fused_ok = true;  // false after a fused shader failed to build
  void build_steps();
  // This frame's post chain as data: each enabled step with the colour it
  // reads and the framebuffer it writes. Steps alternate between the two
  // colour targets; the last writes the output framebuffer (no copy pass).
  struct Scheduled {
    const Step* step = nullptr;
    GLuint input = 0;
    GLuint framebuffer = 0;
    bool writes_output = false;
  };
  std::vector<Scheduled> schedule(const RenderSettings& settings) const;
  // Not used by the chain (its last step writes the output). Built anyway:
  // without it LeakSanitizer's tracer crashed at exit in several debug-asan GL
  // tests. The cause was found later: LSan reads a garbage dynamic-TLS range
  // (DTLS at 0x416f-0x1800005271) that Mesa's driver leaves; the debug-asan
  // test preset now runs LSan with use_tls=0 (tests/lsan.supp). This program
  // stays until the preset has run without it for a while.
  gl::Program present_program;
  gl::Program sea_program;  // the deferred frame's sea (shaders/gbuffer_sea.frag)
  gl::VertexArray fullscreen_vao;
  RenderSettings settings;
  terrain::Geodetic scene_origin;
  // Atmosphere tables and what they were built for.
  gl::Texture inscatter, transmittance, sky;
  AtmosphereParams atmosphere_built{-1e9, -1e9, -1.0, 0.0};
  double mie_g = 0.8;
  double max_distance_m = 200000.0;
  bool timer_queries = false;    // GL_EXT_disjoint_timer_query: profiled sections also timed by the driver
  std::vector<GLuint> query_pool;
  ~Impl() {
    if (!query_pool.empty()) glDeleteQueries(static_cast<GLsizei>(query_pool.size()), query_pool.data());
  }

  PostPass* pass(const std::string& name) {
    for (auto& p : passes) {
      if (name == p->name()) return p.get();
    }
    return nullptr;
  }

  void update_atmosphere(double eye_height_m) {
    const AtmosphereParams wanted{eye_height_m, settings.shading.sun_elevation_deg, settings.aerial.turbidity,
                                  max_distance_m};
    // Rebuilt when the eye moves 100 m vertically or the sun or haze changes (<1 ms of CPU).
    if (std::abs(wanted.eye_height_m - atmosphere_built.eye_height_m) < 100.0 &&
        wanted.sun_elevation_deg == atmosphere_built.sun_elevation_deg &&
        wanted.turbidity == atmosphere_built.turbidity) {
      return;
    }
    const AtmosphereLuts luts = build_atmosphere_luts(wanted);
    inscatter = make_lut(AtmosphereLuts::kElevations, AtmosphereLuts::kDistances, luts.inscatter);
    transmittance = make_lut(AtmosphereLuts::kElevations, AtmosphereLuts::kDistances, luts.transmittance);
    sky = make_lut(AtmosphereLuts::kSkyElevations, 1, luts.sky);
    mie_g = luts.mie_g;
    atmosphere_built = wanted;
  }
};

void Renderer::Impl::build_steps() {
  steps.clear();
  steps_order = settings.order;
  steps_wanted_fused = settings.fuse_passes;
  const bool fuse = settings.fuse_passes && steps_fused_ok;
  std::vector<PostPass*> run;  // consecutive pointwise passes
  auto flush = [&] {
    if (run.size() > 1 && fuse) {
      steps.push_back({nullptr, std::make_unique<FusedPass>(run)});
    } else {
      for (PostPass* p : run) steps.push_back({p, nullptr});
    }
    run.clear();
  };
  for (const std::string& name : settings.order) {
    PostPass* p = pass(name);
    if (p == nullptr) continue;
    if (p->pointwise()) {
      run.push_back(p);
      continue;
    }
    flush();
    steps.push_back({p, nullptr});
  }
  flush();
}

std::vector<Renderer::Impl::Scheduled> Renderer::Impl::schedule(const RenderSettings& s) const {
  std::vector<const Step*> on;
  for (const Step& step : steps) {
    if (step.fused ? step.fused->any_enabled(s) : step.single->enabled(s)) on.push_back(&step);
  }
  const GBuffer& g = *gbuffer;
  std::vector<Scheduled> out;
  GLuint input = g.colour_texture(1);  // the G-buffer pass's colour
  for (std::size_t i = 0; i < on.size(); ++i) {
    const bool last = i + 1 == on.size();
    const int target = static_cast<int>(i % 2);  // 0, 1, 0, ...: never the target being read
    out.push_back({on[i], input, last ? output_framebuffer() : g.colour_framebuffer(target), last});
    input = g.colour_texture(target);
  }
  return out;
}

// One frame of chunked LOD into the bound G-buffer: select against the camera,
// page what is missing (plus where the eye is heading), draw what is resident.
void Renderer::Impl::draw_lod(const Camera& camera, double eye_height_m, RenderStats& stats, GLuint program,
                              const std::function<void(GLuint)>& extra_uniforms) {
  Lod& l = *lod;
  terrain::TilePager& pager = *l.pager;
  pager.begin_frame();
  const terrain::LodView view = make_lod_view(camera);
  const terrain::LodOptions options{l.settings.tau_px, true};
  const auto select = [&] {
    return terrain::select_lod(*l.tree, view, options,
                               [&](const terrain::TileKey& k) { return pager.acquire(k) != nullptr; });
  };
  const auto report_failures = [&] {
    for (const auto& failure : pager.take_failures()) {
      ++stats.tile_failures;
      ++l.failures_total;
      spdlog::error("terrain tile {} unusable, its parent is drawn instead: {}", failure.key.to_string(),
                    failure.message);
    }
  };
  terrain::LodSelection selection = select();
  const auto all_failed = [&] {
    return std::all_of(selection.missing.begin(), selection.missing.end(),
                       [&](const terrain::TileKey& k) { return pager.failed(k); });
  };
  if (l.settings.complete_frames) {
    // Load what is wanted and select again, level by level, until the
    // selection is the one with everything resident (the depth bounds it).
    for (int level = 0; level < 32 && !all_failed(); ++level) {
      pager.request(selection.missing);
      pager.wait_idle();
      report_failures();
      selection = select();
    }
  } else {
    // Velocity from successive eye positions: prefetch where the aircraft will be.
    terrain::LodView ahead = view;
    if (l.last_eye) ahead.eye_enu += (view.eye_enu - *l.last_eye) * l.settings.prefetch_frames;
    l.last_eye = view.eye_enu;
    ahead.cull = false;
    pager.request(selection.missing, terrain::wanted_tiles(*l.tree, ahead, options));
    report_failures();
  }
  TerrainLodLighting lighting;
  lighting.sun_azimuth_deg = settings.shading.sun_azimuth_deg;
  lighting.sun_elevation_deg = settings.shading.sun_elevation_deg;
  lighting.ambient = settings.shading.ambient;
  TerrainLodDrawParams params;
  params.tau_px = l.settings.tau_px;
  if (l.settings.complete_frames) params.max_uploads = std::numeric_limits<std::size_t>::max();
  const auto& c = settings.colouring;
  const TerrainLodDrawStats drawn = l.pass->draw(camera, lighting, selection, pager, params, [&](GLuint p) {
    glUniform1i(glGetUniformLocation(p, "u_scheme"), static_cast<int>(c.scheme));
    glUniform1f(glGetUniformLocation(p, "u_aircraft_height_m"), static_cast<float>(eye_height_m));
    glUniform1f(glGetUniformLocation(p, "u_red_below_m"), static_cast<float>(c.red_below_ft * units::kFeetToMetres));
    glUniform1f(glGetUniformLocation(p, "u_yellow_below_m"), static_cast<float>(c.yellow_below_ft * units::kFeetToMetres));
    if (extra_uniforms) extra_uniforms(p);
  }, program);
  l.pass->release_unused();
  stats.triangles = drawn.triangles;
  stats.chunks = drawn.chunks;
  stats.chunks_missing = selection.missing.size() + drawn.not_uploaded;
}

Renderer::Renderer(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Renderer::~Renderer() = default;

Result<std::unique_ptr<Renderer>> Renderer::create(Platform& platform, int width_px, int height_px) {
  auto impl = std::make_unique<Impl>();
  impl->platform = &platform;
  impl->width = width_px;
  impl->height = height_px;
  impl->output_fbo = gl::make_framebuffer();
  impl->output_colour = gl::make_renderbuffer();
  glBindRenderbuffer(GL_RENDERBUFFER, impl->output_colour.get());
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width_px, height_px);
  glBindFramebuffer(GL_FRAMEBUFFER, impl->output_fbo.get());
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, impl->output_colour.get());
  impl->output_depth = gl::make_depth_renderbuffer(width_px, height_px);
  if (!gl::set_depth_convention()) {
    spdlog::warn("GL_EXT_clip_control missing: reversed-Z depth at fixed-point precision (distant terrain may fight)");
  }
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
    return make_error(ErrorCode::kPlatform, "output framebuffer incomplete (" + std::to_string(width_px) + "x" +
                                                std::to_string(height_px) + ")");
  }
  auto forward = ForwardFrame::create();
  if (!forward) return forward.error();
  impl->forward_frame = std::move(*forward);
  auto terrain_pass = TerrainPass::create();
  if (!terrain_pass) return terrain_pass.error();
  impl->terrain.emplace(std::move(*terrain_pass));
  auto overlay = OverlayPass::create();
  if (!overlay) return overlay.error();
  impl->overlay.emplace(std::move(*overlay));
  auto coverage = TerrainCoveragePass::create();
  if (!coverage) return coverage.error();
  impl->coverage.emplace(std::move(*coverage));
  auto weather = WeatherLayers::create();
  if (!weather) return weather.error();
  impl->weather = *weather;
  const PassDeps deps{impl->weather};
  for (const PassEntry& entry : pass_entries()) {  // every post pass of the pass table
    auto pass = entry.create(deps);
    if (!pass) return pass.error();
    assert(entry.info.name == (*pass)->name());
    impl->passes.push_back(std::move(*pass));
  }
  auto layers = GeoLayers::create();
  if (!layers) return layers.error();
  impl->layers = std::move(*layers);
  impl->timer_queries = gl::has_extension("GL_EXT_disjoint_timer_query");
  auto present = gl::build_program("fullscreen.vert", "present.frag");
  if (!present) return present.error();
  impl->present_program = std::move(*present);
  auto sea = gl::build_program("fullscreen_far.vert", "gbuffer_sea.frag");
  if (!sea) return sea.error();
  impl->sea_program = std::move(*sea);
  impl->fullscreen_vao = gl::make_vertex_array();
  if (Status s = gl::check("renderer setup"); !s) return s.error();
  return std::unique_ptr<Renderer>(new Renderer(std::move(impl)));
}

int Renderer::width_px() const { return impl_->width; }
int Renderer::height_px() const { return impl_->height; }

Status Renderer::set_terrain(const terrain::GridMesh& mesh, const terrain::LocalFrame& frame,
                             const terrain::DemGrid* horizon_dem) {
  impl_->scene_origin = frame.origin();
  impl_->layers->set_terrain_heights(layers::HeightField::from_grid_mesh(mesh, frame));
  const std::vector<TerrainVertex> vertices = build_terrain_vertices(mesh, frame, horizon_dem);
  return impl_->terrain->upload(vertices, mesh.indices, mesh.mesh_origin_enu);
}

Status Renderer::set_terrain_pyramid(const std::string& path, const terrain::LocalFrame& frame,
                                     const terrain::GeoidModel* geoid, const LodSettings& settings) {
  auto pyramid = terrain::Pyramid::open(path);
  if (!pyramid) return pyramid.error();
  auto lod = std::make_unique<Impl::Lod>();
  lod->pyramid = std::make_shared<const terrain::Pyramid>(std::move(*pyramid));
  lod->tree.emplace(terrain::LodTree::build(*lod->pyramid, frame, geoid));
  terrain::TilePagerOptions options;
  options.cache_budget_bytes = settings.cache_bytes;
  options.geoid = geoid;
  lod->pager = std::make_unique<terrain::TilePager>(lod->pyramid, frame, options);
  auto pass = TerrainLodPass::create("gbuffer_terrain.frag");
  if (!pass) return pass.error();
  lod->pass.emplace(std::move(*pass));
  lod->settings = settings;
  lod->configured_tau_px = settings.tau_px;
  impl_->scene_origin = frame.origin();
  impl_->lod = std::move(lod);
  impl_->layers->set_terrain_heights(std::nullopt);  // distance lines end by the depth test alone
  return {};
}

void Renderer::wait_for_paging() {
  if (impl_->lod) impl_->lod->pager->wait_idle();
}

void Renderer::set_trajectory(const Trajectory& path) { impl_->layers->set_trajectory(path); }
void Renderer::set_runways(const std::vector<terrain::Runway>& runways, const LandingRunway& landing) {
  impl_->layers->set_runways(runways, landing);
}

void Renderer::set_legend_font(const symbology::Font& font) { impl_->legend_font = font; }
Result<RenderStats> Renderer::render(const FrameView& view) {
  assert(view.camera != nullptr);
  Impl& m = *impl_;
  // The frame's own inputs; nothing else changes between frames.
  m.settings = view.settings;
  if (m.lod) m.lod->settings.tau_px = view.lod_tau_px > 0.0 ? view.lod_tau_px : m.lod->configured_tau_px;
  m.layers->set_traffic(view.traffic);
  m.weather->set(view.weather_grid, view.hazards);  // the same pointers again cost nothing
  const Camera& camera = *view.camera;
  RenderStats stats;
  const RenderSettings& settings = m.settings;
  // Profiling: each section ends with a glFinish and its wall time (CPU side);
  // where the driver has GL_EXT_disjoint_timer_query a time-elapsed query
  // brackets it too (the driver's own measure; on llvmpipe the two agree).
  Impl::Laps laps(m, stats, settings.profile_passes && m.timer_queries, settings.profile_passes);

  const double eye_height_m = camera.pose().altitude_ft_msl * units::kFeetToMetres;
  m.update_atmosphere(eye_height_m);
  FrameContext frame;
  frame.camera = &camera;
  frame.settings = &settings;
  frame.inverse_view_projection = glm::mat4(glm::inverse(camera.projection() * camera.view_rotation()));
  frame.sun_direction = sun_direction(settings.shading);
  frame.eye_enu = camera.eye_enu();
  frame.eye_height_m = eye_height_m;
  frame.scene_origin_lat_deg = m.scene_origin.lat_deg;
  frame.scene_origin_lon_deg = m.scene_origin.lon_deg;
  frame.atmosphere_inscatter = m.inscatter.get();
  frame.atmosphere_transmittance = m.transmittance.get();
  frame.atmosphere_sky = m.sky.get();
  frame.atmosphere_max_distance_m = m.max_distance_m;
  frame.atmosphere_mie_g = m.mie_g;
  frame.sea = sea_surface(camera, view.draw_terrain);

  // The passes this frame runs, in the configured order; the forward frame
  // unless one of them exists only in the deferred one.
  std::vector<PostPass*> enabled;
  for (const std::string& name : settings.order) {
    PostPass* p = m.pass(name);
    if (p != nullptr && p->enabled(settings)) enabled.push_back(p);
  }
  const bool forward = settings.frame == FramePath::kForward && settings.fuse_passes && m.forward_ok &&
                       ForwardFrame::supports(enabled);
  Status drawn = forward ? m.render_forward(view, frame, enabled, stats, laps)
                         : m.render_deferred(view, frame, stats, laps);
  if (!drawn) {
    if (!forward) return drawn.error();
    // Correct either way: the deferred frame draws every method.
    spdlog::error("forward frame failed, the deferred frame is drawn from now on: {}", drawn.error().message);
    m.forward_ok = false;
    stats = RenderStats{};
    if (Status again = m.render_deferred(view, frame, stats, laps); !again) return again.error();
  }

  // Symbology at the output's resolution, over the finished scene.
  glBindFramebuffer(GL_FRAMEBUFFER, m.output_framebuffer());
  glViewport(0, 0, m.width, m.height);
  if (stats.scene_drawn && m.legend_font && (m.weather->has_grid() || m.weather->has_hazards())) {
    symbology::Overlay legend;
    add_weather_legend(legend, settings.weather, {m.weather->has_grid(), m.weather->has_hazards()}, *m.legend_font,
                       m.height, symbology::pfd_layout({m.width, m.height, 1.0}).legend);
    if (!legend.texts.empty()) {
      if (!m.legend_overlay) {
        auto pass = OverlayPass::create();
        if (!pass) return pass.error();
        m.legend_overlay.emplace(std::move(*pass));
      }
      glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_FALSE);  // blended, the frame stays opaque
      m.legend_overlay->draw(legend, m.width, m.height);
      glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    }
    laps.lap("legend");
  }
  if (view.overlay != nullptr) stats.overlay_segments = m.overlay->draw(*view.overlay, m.width, m.height).segments;
  laps.lap("overlay");
  laps.finish();
  if (Status s = gl::check("frame"); !s) return s.error();
  return stats;
}

// The forward frame (passes/forward_frame.h).
Status Renderer::Impl::render_forward(const FrameView& view, FrameContext& frame, const std::vector<PostPass*>& enabled,
                                      RenderStats& stats, Laps& laps) {
  const Camera& camera = *view.camera;
  const double scale = std::clamp(view.scene_scale, 0.25, 1.0);
  const int sw = std::max(1, static_cast<int>(std::lround(width * scale)));
  const int sh = std::max(1, static_cast<int>(std::lround(height * scale)));
  const bool full_size = sw == width && sh == height;
  stats.forward = true;
  stats.scene_scale = full_size ? 1.0 : scale;
  if (!view.draw_terrain) {  // no terrain, no conformal layers: black under the symbology
    coverage->clear();
    glBindFramebuffer(GL_FRAMEBUFFER, output_framebuffer());
    glViewport(0, 0, width, height);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    return {};
  }
  auto made = forward_frame->targets(sw, sh);
  if (!made) return made.error();
  const SceneTargets& t = **made;
  last_forward = &t;
  last_was_forward = true;
  last_rays = view_rays(frame);
  frame.width = sw;
  frame.height = sh;
  frame.linear_depth = t.surface_texture();
  weather->prepare(frame);  // its textures, before the terrain's shader reads them
  ForwardVariant& v = forward_frame->variant(frame, enabled);

  // 1. Terrain, shaded in its own fragment shader.
  glBindFramebuffer(GL_FRAMEBUFFER, t.framebuffer());
  glViewport(0, 0, sw, sh);
  glClear(GL_DEPTH_BUFFER_BIT);  // colour and surface: every pixel is terrain or sky
  const double eye_height_m = frame.eye_height_m;
  auto program = forward_frame->terrain_program(v, lod != nullptr, settings.colouring.scheme);
  if (!program) return program.error();
  const auto pass_uniforms = [&](GLuint p) { forward_frame->set_fragment_uniforms(v, p, frame); };
  if (lod) {
    draw_lod(camera, eye_height_m, stats, *program, pass_uniforms);
  } else {
    stats.triangles = terrain->draw(camera, settings, frame.sun_direction, eye_height_m, *program, pass_uniforms);
  }
  glDisable(GL_CULL_FACE);
  laps.lap("terrain");
  // 2. The sky where no terrain was drawn.
  glBindFramebuffer(GL_FRAMEBUFFER, t.framebuffer());
  glViewport(0, 0, sw, sh);
  if (Status s = forward_frame->draw_sky(v, frame); !s) return s;
  laps.lap("sky");
  coverage->run_packed(t.colour_texture(), sw, sh);
  laps.lap("coverage");
  // 3. The passes that read around their pixel, into the scene target.
  const GLuint scene_fbo = full_size ? output_framebuffer() : t.scene_framebuffer();
  glBindFramebuffer(GL_FRAMEBUFFER, scene_fbo);
  glViewport(0, 0, sw, sh);
  glClear(GL_DEPTH_BUFFER_BIT);
  if (Status s = forward_frame->draw_after(v, frame, t, scene_fbo); !s) return s;
  glViewport(0, 0, sw, sh);
  std::string after_label;
  for (const PostPass* p : v.after) after_label += (after_label.empty() ? "" : "+") + std::string(p->name());
  laps.lap(after_label.empty() ? "copy" : after_label.c_str());
  // 4. Layers and weather volumes at the scene's size, then up to the output.
  draw_scene_layers(frame, scene_fbo, stats, laps);
  if (!full_size) {
    glBindFramebuffer(GL_FRAMEBUFFER, output_framebuffer());
    forward_frame->upscale(t, width, height, settings.upscale_sharpness);
    laps.lap("upscale");
  }
  stats.scene_drawn = true;
  return {};
}

// The conformal layers, weather arrows and storm cells, then the lens over the
// finished 3D image: into the bound scene framebuffer (the output, or the
// forward frame's scene target), at frame's size.
void Renderer::Impl::draw_scene_layers(const FrameContext& frame, GLuint scene_fbo, RenderStats& stats, Laps& laps) {
  stats.layer_triangles = layers->draw(frame);
  laps.lap("layers");
  stats.weather_glyphs = weather->draw_volumes(frame);
  stats.weather_cells = weather->cells_drawn();
  laps.lap("weather 3D");
  weather->draw_lens(frame, scene_fbo);
  laps.lap("lens");
}

// The deferred frame: the G-buffer, the post chain, always at full size.
Status Renderer::Impl::render_deferred(const FrameView& view, FrameContext& frame, RenderStats& stats, Laps& laps) {
  const Camera& camera = *view.camera;
  const bool draw_terrain = view.draw_terrain;
  if (!gbuffer) {  // made on first use: the forward frame does not need its 40 bytes a pixel
    auto made = GBuffer::create(width, height);
    if (!made) return made.error();
    gbuffer.emplace(std::move(*made));
  }
  const GBuffer& g = *gbuffer;
  last_was_forward = false;
  frame.gbuffer = &g;
  frame.width = g.width();
  frame.height = g.height();
  frame.linear_depth = g.texture(kPosition);
  const double eye_height_m = frame.eye_height_m;

  // G-buffer: cleared to layer 0 (sky) everywhere.
  glBindFramebuffer(GL_FRAMEBUFFER, g.framebuffer());
  glViewport(0, 0, g.width(), g.height());
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  const GLfloat sky_position[4] = {0.0f, 0.0f, 0.0f, kSkyDepth};  // shaders/common/gbuffer.glsl
  glClearBufferfv(GL_COLOR, kPosition, sky_position);
  if (draw_terrain && lod) {
    draw_lod(camera, eye_height_m, stats);
  } else if (draw_terrain) {
    stats.triangles = terrain->draw(camera, settings, frame.sun_direction, eye_height_m);
  }
  if (draw_terrain) {  // the sea where no terrain was drawn
    glUseProgram(sea_program.get());
    glUniformMatrix4fv(gl::uniform(sea_program, "u_inverse_view_projection"), 1, GL_FALSE,
                       glm::value_ptr(frame.inverse_view_projection));
    glUniform2f(gl::uniform(sea_program, "u_texel"), 1.0f / static_cast<float>(g.width()),
                1.0f / static_cast<float>(g.height()));
    set_sea_uniforms(sea_program.get(), frame.sea);
    draw_where_no_terrain(fullscreen_vao.get());
  }
  if (draw_terrain) coverage->run(g);
  else coverage->clear();
  laps.lap("gbuffer");

  if (draw_terrain) {
    weather->prepare(frame);
    bool prepared = false;
    for (const std::string& name : settings.order) {  // half-resolution work before the chain
      PostPass* p = pass(name);
      if (p != nullptr && p->enabled(settings)) prepared |= p->prepare(frame);
    }
    if (prepared) laps.lap("half-resolution");
  }
  // The post chain, scheduled as data for this frame (Impl::schedule).
  std::vector<Impl::Scheduled> chain;
  if (draw_terrain) {
    if (steps_order != settings.order || steps_wanted_fused != settings.fuse_passes || steps.empty()) {
      build_steps();
    }
    chain = schedule(settings);
  }
  for (const Impl::Scheduled& run : chain) {
    glBindFramebuffer(GL_FRAMEBUFFER, run.framebuffer);
    if (run.writes_output) glClear(GL_DEPTH_BUFFER_BIT);  // the full-screen pass writes every colour pixel
    const Impl::Step& step = *run.step;
    if (step.fused) {
      if (Status st = step.fused->run(frame, run.input); !st) {
        // Correct either way: the passes one by one are what the fused shader equals.
        spdlog::warn("post passes not fused, run one by one from now on: {}", st.error().message);
        steps_fused_ok = false;
        steps_order.clear();  // rebuilt unfused next frame
        for (PostPass* p : step.fused->passes()) {
          if (!p->enabled(settings)) continue;
          p->run(frame, run.input);
        }
      }
    } else {
      step.single->run(frame, run.input);
    }
    laps.lap(step.fused ? step.fused->label(settings).c_str() : step.single->name());
  }
  const bool post_drawn = !chain.empty();  // the last step wrote the output framebuffer

  // Output: the post-processed colour (or black when terrain is removed), then the layers.
  glBindFramebuffer(GL_FRAMEBUFFER, output_framebuffer());
  glViewport(0, 0, g.width(), g.height());
  if (!post_drawn) {
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    return {};
  }
  // The conformal layers go with the terrain when it is removed.
  draw_scene_layers(frame, output_framebuffer(), stats, laps);
  stats.scene_drawn = true;
  return {};
}

void Renderer::finish() { glFinish(); }

Status Renderer::present() {
  if (!impl_->platform->has_window()) return {};
  const Impl& m = *impl_;
  glBindFramebuffer(GL_READ_FRAMEBUFFER, m.output_framebuffer());
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
  glBlitFramebuffer(0, 0, m.width, m.height, 0, 0, m.width, m.height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_FRAMEBUFFER, m.output_framebuffer());
  if (Status s = gl::check("present blit"); !s) return s;
  return impl_->platform->present();
}

Result<Image> Renderer::read_frame() {
  const Impl& g = *impl_;
  Image image;
  image.width = g.width;
  image.height = g.height;
  const std::size_t row = static_cast<std::size_t>(g.width) * 4;
  std::vector<std::uint8_t> bottom_up(row * static_cast<std::size_t>(g.height));
  glBindFramebuffer(GL_FRAMEBUFFER, g.output_framebuffer());
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, g.width, g.height, GL_RGBA, GL_UNSIGNED_BYTE, bottom_up.data());
  if (Status s = gl::check("read frame"); !s) return s.error();
  image.rgba.resize(bottom_up.size());
  for (int y = 0; y < g.height; ++y) {  // GL rows are bottom-up
    std::copy_n(bottom_up.data() + static_cast<std::size_t>(g.height - 1 - y) * row, row,
                image.rgba.data() + static_cast<std::size_t>(y) * row);
  }
  return image;
}

Result<TerrainCoverage> Renderer::read_terrain_coverage() {
  return impl_->coverage->read(impl_->width, impl_->height);
}

Result<FloatImage> Renderer::read_gbuffer(GBufferQuantity quantity) {
  if (impl_->last_was_forward) return read_forward_targets(quantity);
  if (!impl_->gbuffer) return make_error(ErrorCode::kUnsupported, "read_gbuffer: no frame drawn yet");
  const GBuffer& g = *impl_->gbuffer;
  const std::size_t n = static_cast<std::size_t>(g.width()) * static_cast<std::size_t>(g.height());
  std::vector<float> rgba(n * 4);
  glBindFramebuffer(GL_FRAMEBUFFER, g.framebuffer());
  const bool layer = quantity == GBufferQuantity::kLayer;
  const bool geo = quantity == GBufferQuantity::kGeoLatOffset || quantity == GBufferQuantity::kGeoLonOffset;
  glReadBuffer(layer ? GL_COLOR_ATTACHMENT0 + kAlbedo : GL_COLOR_ATTACHMENT0 + (geo ? kGeo : kPosition));
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  if (layer) {
    std::vector<std::uint8_t> bytes(n * 4);
    glReadPixels(0, 0, g.width(), g.height(), GL_RGBA, GL_UNSIGNED_BYTE, bytes.data());
    for (std::size_t i = 0; i < n * 4; ++i) rgba[i] = bytes[i];
  } else {
    glReadPixels(0, 0, g.width(), g.height(), GL_RGBA, GL_FLOAT, rgba.data());
  }
  glReadBuffer(GL_COLOR_ATTACHMENT0);
  if (Status s = gl::check("read G-buffer"); !s) return s.error();
  FloatImage out;
  out.width = g.width();
  out.height = g.height();
  out.values.resize(n);
  for (int y = 0; y < g.height(); ++y) {
    for (int x = 0; x < g.width(); ++x) {
      const std::size_t src = (static_cast<std::size_t>(g.height() - 1 - y) * static_cast<std::size_t>(g.width()) + static_cast<std::size_t>(x)) * 4;
      float v = 0.0f;
      switch (quantity) {
        case GBufferQuantity::kLayer: v = rgba[src + 3]; break;  // layer id (0..255)
        case GBufferQuantity::kLinearDepth: v = rgba[src + 3]; break;
        case GBufferQuantity::kDistance: v = std::sqrt(rgba[src] * rgba[src] + rgba[src + 1] * rgba[src + 1] + rgba[src + 2] * rgba[src + 2]); break;
        case GBufferQuantity::kHeightAboveEye: v = rgba[src + 2]; break;
        case GBufferQuantity::kGeoLatOffset: v = rgba[src]; break;
        case GBufferQuantity::kGeoLonOffset: v = rgba[src + 1]; break;
      }
      out.values[static_cast<std::size_t>(y) * static_cast<std::size_t>(g.width()) + static_cast<std::size_t>(x)] = v;
    }
  }
  return out;
}

// The forward frame keeps the layer id and the linear depth (its two targets);
// the rest of the G-buffer exists in the deferred frame only.
Result<FloatImage> Renderer::read_forward_targets(GBufferQuantity quantity) {
  const SceneTargets& t = *impl_->last_forward;
  const bool layer = quantity == GBufferQuantity::kLayer;
  if (quantity == GBufferQuantity::kGeoLatOffset || quantity == GBufferQuantity::kGeoLonOffset) {
    return make_error(ErrorCode::kUnsupported,
                      "read_gbuffer: the forward frame keeps no latitude/longitude; draw the frame deferred "
                      "([passes] frame = \"deferred\") to read them");
  }
  const std::size_t n = static_cast<std::size_t>(t.width()) * static_cast<std::size_t>(t.height());
  std::vector<float> rgba(n * 4);
  glBindFramebuffer(GL_FRAMEBUFFER, t.framebuffer());
  glReadBuffer(layer ? GL_COLOR_ATTACHMENT0 : GL_COLOR_ATTACHMENT1);
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  if (layer) {
    std::vector<std::uint8_t> bytes(n * 4);
    glReadPixels(0, 0, t.width(), t.height(), GL_RGBA, GL_UNSIGNED_BYTE, bytes.data());
    for (std::size_t i = 0; i < n * 4; ++i) rgba[i] = static_cast<float>(bytes[i] % 4);  // without the void bit
  } else {
    glReadPixels(0, 0, t.width(), t.height(), GL_RGBA, GL_FLOAT, rgba.data());
  }
  glReadBuffer(GL_COLOR_ATTACHMENT0);
  if (Status s = gl::check("read forward targets"); !s) return s.error();
  FloatImage out;
  out.width = t.width();
  out.height = t.height();
  out.values.resize(n);
  for (int y = 0; y < t.height(); ++y) {  // GL rows are bottom-up
    for (int x = 0; x < t.width(); ++x) {
      const std::size_t src = (static_cast<std::size_t>(t.height() - 1 - y) * static_cast<std::size_t>(t.width()) +
                               static_cast<std::size_t>(x)) * 4;
      const float w = rgba[src + 3];
      float value = w;  // the layer id, or the linear depth
      if (quantity == GBufferQuantity::kDistance || quantity == GBufferQuantity::kHeightAboveEye) {
        // The position from the depth and the pixel centre's view ray (GL rows bottom-up).
        const double u = (x + 0.5) / t.width(), v = (t.height() - 1 - y + 0.5) / t.height();
        const glm::dvec3 p = static_cast<double>(w) * (impl_->last_rays.origin + u * impl_->last_rays.du + v * impl_->last_rays.dv);
        const bool sky = w >= kSkyDepth;
        value = quantity == GBufferQuantity::kDistance ? (sky ? 0.0f : static_cast<float>(glm::length(p)))
                                                       : (sky ? 0.0f : static_cast<float>(p.z));
      }
      out.values[static_cast<std::size_t>(y) * static_cast<std::size_t>(t.width()) + static_cast<std::size_t>(x)] = value;
    }
  }
  return out;
}

}  // namespace svs::display
