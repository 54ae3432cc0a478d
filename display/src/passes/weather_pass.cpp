#include "passes/weather_pass.h"

#include <algorithm>
#include <array>
#include <cmath>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/mat4x4.hpp>
#include <glm/trigonometric.hpp>

#include "svs/display/weather_scales.h"
#include "svs/core/units.h"

namespace svs::display {

namespace {
constexpr double kKtPerMps = 1.0 / 0.514444;

// Crossing-number point in polygon, (lat, lon) vertices.
bool inside_polygon(const std::vector<std::array<double, 2>>& poly, double lat, double lon) {
  bool in = false;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    if ((poly[i][0] > lat) != (poly[j][0] > lat) &&
        lon < (poly[j][1] - poly[i][1]) * (lat - poly[i][0]) / (poly[j][0] - poly[i][0]) + poly[i][1]) {
      in = !in;
    }
  }
  return in;
}

// The lower bound of a VIP level, dBZ (NWS: 18, 30, 41, 46, 50, 57).
double vip_floor_dbz(int vip) {
  static constexpr double kFloor[7] = {0, 18, 30, 41, 46, 50, 57};
  return kFloor[std::clamp(vip, 0, 6)];
}

// Arrow mesh in its own frame: (t along the part, side, up, part 0 shaft / 1 head), normal (along, side, up).
struct ArrowVertex {
  float local[4];
  float normal[3];
};

std::vector<ArrowVertex> arrow_mesh() {
  std::vector<ArrowVertex> v;
  const double kAngles[3] = {glm::radians(90.0), glm::radians(210.0), glm::radians(330.0)};
  auto ring = [&](int i, float r) { return std::array<float, 2>{r * static_cast<float>(std::cos(kAngles[i % 3])), r * static_cast<float>(std::sin(kAngles[i % 3]))}; };
  auto add = [&](float t, std::array<float, 2> yz, float part, std::array<float, 3> n) {
    v.push_back({{t, yz[0], yz[1], part}, {n[0], n[1], n[2]}});
  };
  // Shaft: a triangular prism, radius 0.5 (of the arrow width).
  for (int i = 0; i < 3; ++i) {
    const double mid = (kAngles[i] + kAngles[(i + 1) % 3] + (i == 2 ? 2.0 * glm::pi<double>() : 0.0)) * 0.5;
    const std::array<float, 3> n{0.0f, static_cast<float>(std::cos(mid)), static_cast<float>(std::sin(mid))};
    const auto a = ring(i, 0.5f), b = ring(i + 1, 0.5f);
    add(0, a, 0, n), add(1, a, 0, n), add(1, b, 0, n);
    add(0, a, 0, n), add(1, b, 0, n), add(0, b, 0, n);
  }
  add(0, ring(0, 0.5f), 0, {-1, 0, 0}), add(0, ring(2, 0.5f), 0, {-1, 0, 0}), add(0, ring(1, 0.5f), 0, {-1, 0, 0});
  // Head: a triangular pyramid, base radius 1.3, tip on the axis.
  for (int i = 0; i < 3; ++i) {
    const double mid = (kAngles[i] + kAngles[(i + 1) % 3] + (i == 2 ? 2.0 * glm::pi<double>() : 0.0)) * 0.5;
    const std::array<float, 3> n{0.45f, static_cast<float>(std::cos(mid)) * 0.9f, static_cast<float>(std::sin(mid)) * 0.9f};
    add(0, ring(i, 1.3f), 1, n), add(0, ring(i + 1, 1.3f), 1, n), add(1, {0, 0}, 1, n);
  }
  add(0, ring(0, 1.3f), 1, {-1, 0, 0}), add(0, ring(2, 1.3f), 1, {-1, 0, 0}), add(0, ring(1, 1.3f), 1, {-1, 0, 0});
  return v;
}

struct GlyphInstance {
  float position[3];  // relative to the scene origin (ENU, metres)
  float length_m;
  float direction[3];
  float speed_kt;
};

struct CellVertex {
  float position[3];  // relative to the cells' origin
  float attributes[4];  // kind (0 wall, 1 cap, 2 outline), VIP, growing, 0 at the base / 1 at the top
};

}  // namespace

struct WeatherLayers::Impl {
  std::shared_ptr<const datalink::WeatherGrid> grid;
  std::shared_ptr<const datalink::HazardSet> hazards;

  // Post-pass inputs and what they were built for.
  PostInputs post;
  gl::Texture values, mask, lut;
  struct PostKey {
    const void* grid = nullptr;
    const void* hazards = nullptr;
    int layer = -2;
    WeatherQuantity quantity{};
    WeatherSlice slice{};
    double dbz = 0, kt = 0, scale_max = 0;
    bool growing = false;
    double origin_lat = 1e9, origin_lon = 1e9;
    bool operator==(const PostKey&) const = default;
  } post_key;
  int built_nx = 0, built_ny = 0;

  // Wind-arrow candidates: grid cells at the configured spacing.
  struct Candidate {
    glm::dvec3 enu;
    glm::vec3 direction;
    float speed_kt;
    int col, row, layer;
  };
  std::vector<Candidate> candidates;
  struct GlyphKey {
    const void* grid = nullptr;
    double spacing = 0, min_ft = 0, max_ft = 0;
    double lat = 1e9, lon = 1e9, h = 1e9;
    const void* geoid = nullptr;
    bool operator==(const GlyphKey&) const = default;
  } glyph_key;
  int stride = 1;
  std::vector<GlyphInstance> instances;
  std::vector<std::size_t> visible;

  // Hazard-cell geometry: walls and caps (triangles), outlines (lines).
  std::vector<CellVertex> cell_triangles, cell_lines;
  glm::dvec3 cells_origin{0.0};
  struct CellKey {
    const void* hazards = nullptr;
    double lat = 1e9, lon = 1e9, h = 1e9;
    const void* geoid = nullptr;
    bool operator==(const CellKey&) const = default;
  } cell_key;
  std::size_t cells_drawn = 0;

  gl::Program glyph_program, cell_program, lens_program;
  gl::VertexArray glyph_vao, cell_vao, lens_vao;
  gl::Buffer arrow_buffer, instance_buffer, cell_buffer;
  GLsizei arrow_vertices = 0;
  std::size_t instance_capacity = 0;
  gl::Texture lens_texture;
  gl::Framebuffer lens_fbo;
  int lens_size = 0;

  void build_post(const FrameContext& frame, const PostKey& key);
  void build_candidates(const FrameContext& frame, const GlyphKey& key);
  void build_cells(const FrameContext& frame);
  void select_glyphs(const FrameContext& frame);
};

WeatherLayers::WeatherLayers(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
WeatherLayers::~WeatherLayers() = default;

Result<std::shared_ptr<WeatherLayers>> WeatherLayers::create() {
  auto impl = std::make_unique<Impl>();
  auto glyph = gl::build_program("weather_glyph.vert", "weather_glyph.frag");
  if (!glyph) return glyph.error();
  auto cell = gl::build_program("weather_cell.vert", "weather_cell.frag");
  if (!cell) return cell.error();
  auto lens = gl::build_program("fullscreen.vert", "weather_lens.frag");
  if (!lens) return lens.error();
  impl->glyph_program = std::move(*glyph);
  impl->cell_program = std::move(*cell);
  impl->lens_program = std::move(*lens);

  // Arrow mesh (per vertex) + instances (per arrow).
  const std::vector<ArrowVertex> mesh = arrow_mesh();
  impl->arrow_vertices = static_cast<GLsizei>(mesh.size());
  impl->glyph_vao = gl::make_vertex_array();
  impl->arrow_buffer = gl::make_buffer();
  impl->instance_buffer = gl::make_buffer();
  glBindVertexArray(impl->glyph_vao.get());
  glBindBuffer(GL_ARRAY_BUFFER, impl->arrow_buffer.get());
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(mesh.size() * sizeof(ArrowVertex)), mesh.data(), GL_STATIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 4, GL_FLOAT, GL_FALSE, sizeof(ArrowVertex), nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(ArrowVertex), reinterpret_cast<const void*>(4 * sizeof(float)));  // NOLINT
  glBindBuffer(GL_ARRAY_BUFFER, impl->instance_buffer.get());
  glEnableVertexAttribArray(2);
  glVertexAttribPointer(2, 4, GL_FLOAT, GL_FALSE, sizeof(GlyphInstance), nullptr);
  glVertexAttribDivisor(2, 1);
  glEnableVertexAttribArray(3);
  glVertexAttribPointer(3, 4, GL_FLOAT, GL_FALSE, sizeof(GlyphInstance), reinterpret_cast<const void*>(4 * sizeof(float)));  // NOLINT
  glVertexAttribDivisor(3, 1);

  impl->cell_vao = gl::make_vertex_array();
  impl->cell_buffer = gl::make_buffer();
  glBindVertexArray(impl->cell_vao.get());
  glBindBuffer(GL_ARRAY_BUFFER, impl->cell_buffer.get());
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(CellVertex), nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, sizeof(CellVertex), reinterpret_cast<const void*>(3 * sizeof(float)));  // NOLINT
  glBindVertexArray(0);
  impl->lens_vao = gl::make_vertex_array();
  impl->lens_fbo = gl::make_framebuffer();
  if (Status s = gl::check("weather layers setup"); !s) return s.error();
  return std::shared_ptr<WeatherLayers>(new WeatherLayers(std::move(impl)));
}

void WeatherLayers::set(std::shared_ptr<const datalink::WeatherGrid> grid, std::shared_ptr<const datalink::HazardSet> hazards) {
  if (grid && (grid->nx == 0 || grid->ny == 0 || grid->layer_base_ft.empty() ||
               grid->cells.size() != static_cast<std::size_t>(grid->nx) * grid->ny * grid->layer_base_ft.size())) {
    grid.reset();  // not a usable grid (the decoder never makes one; a hand-built value might)
  }
  impl_->grid = std::move(grid);
  impl_->hazards = std::move(hazards);
}

bool WeatherLayers::has_grid() const { return impl_->grid != nullptr; }
bool WeatherLayers::has_hazards() const { return impl_->hazards != nullptr && !impl_->hazards->cells.empty(); }

bool WeatherLayers::post_pass_active(const RenderSettings& settings) const {
  const auto& w = settings.weather;
  return w.enabled && (w.intrinsic || w.highlight) && impl_->grid != nullptr;
}

const WeatherLayers::PostInputs& WeatherLayers::post_inputs() const { return impl_->post; }
std::size_t WeatherLayers::cells_drawn() const { return impl_->cells_drawn; }
std::size_t WeatherLayers::glyph_triangles() const { return static_cast<std::size_t>(impl_->arrow_vertices) / 3; }

// Per column: the slice's reflectivity, wind speed and turbulence, and the hazard mask.
void WeatherLayers::Impl::build_post(const FrameContext& frame, const PostKey& key) {
  const WeatherSettings& s = frame.settings->weather;
  if (!grid) {  // the pass does not run without a grid
    post = {};
    post_key = key;
    return;
  }
  const datalink::WeatherGrid& g = *grid;
  const std::size_t nx = g.nx, ny = g.ny, nz = g.layer_base_ft.size(), plane = nx * ny;
  std::vector<float> texels(plane * 4);
  std::vector<std::uint8_t> hazard(plane, 0);
  for (std::size_t i = 0; i < plane; ++i) {
    float dbz = -100.0f, kt = 0.0f, edr = 0.0f;
    auto take = [&](std::size_t k) {
      const datalink::WeatherCell& c = g.cells[k * plane + i];
      dbz = std::max(dbz, c.reflectivity_dbz);
      kt = std::max(kt, static_cast<float>(std::hypot(c.wind_u_mps, c.wind_v_mps) * kKtPerMps));
      edr = std::max(edr, c.turbulence_edr);
    };
    if (key.layer >= 0) take(static_cast<std::size_t>(key.layer));
    else for (std::size_t k = 0; k < nz; ++k) take(k);
    texels[i * 4 + 0] = dbz;
    texels[i * 4 + 1] = kt;
    texels[i * 4 + 2] = edr;
    texels[i * 4 + 3] = 1.0f;
    if (dbz >= s.hazard_dbz) hazard[i] |= 1;
    if (s.quantity == WeatherQuantity::kWindSpeed && kt >= s.hazard_wind_kt) hazard[i] |= 2;
  }
  if (s.hazard_growing && hazards) {
    for (const datalink::HazardCell& cell : hazards->cells) {
      if (cell.trend != datalink::HazardTrend::kGrowing || cell.polygon.size() < 3) continue;
      double lat0 = 90, lat1 = -90, lon0 = 180, lon1 = -180;
      for (const auto& p : cell.polygon) {
        lat0 = std::min(lat0, p[0]), lat1 = std::max(lat1, p[0]);
        lon0 = std::min(lon0, p[1]), lon1 = std::max(lon1, p[1]);
      }
      const long r0 = std::max(0L, static_cast<long>(std::floor((lat0 - g.south_lat_deg) / g.cell_lat_deg)));
      const long r1 = std::min(static_cast<long>(ny) - 1, static_cast<long>(std::floor((lat1 - g.south_lat_deg) / g.cell_lat_deg)));
      const long c0 = std::max(0L, static_cast<long>(std::floor((lon0 - g.west_lon_deg) / g.cell_lon_deg)));
      const long c1 = std::min(static_cast<long>(nx) - 1, static_cast<long>(std::floor((lon1 - g.west_lon_deg) / g.cell_lon_deg)));
      for (long r = r0; r <= r1; ++r) {
        for (long c = c0; c <= c1; ++c) {
          const double lat = g.south_lat_deg + (static_cast<double>(r) + 0.5) * g.cell_lat_deg;
          const double lon = g.west_lon_deg + (static_cast<double>(c) + 0.5) * g.cell_lon_deg;
          if (inside_polygon(cell.polygon, lat, lon)) hazard[static_cast<std::size_t>(r) * nx + static_cast<std::size_t>(c)] |= 4;
        }
      }
    }
  }
  const int w = static_cast<int>(nx), h = static_cast<int>(ny);
  if (!values.get() || built_nx != w || built_ny != h) {
    values = gl::make_texture_2d(GL_RGBA16F, w, h, GL_LINEAR);
    mask = gl::make_texture_2d(GL_R8, w, h, GL_NEAREST);
    built_nx = w;
    built_ny = h;
  }
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glBindTexture(GL_TEXTURE_2D, values.get());
  glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, w, h, GL_RGBA, GL_FLOAT, texels.data());
  for (auto& m : hazard) m = m ? 255 : 0;
  glBindTexture(GL_TEXTURE_2D, mask.get());
  glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, w, h, GL_RED, GL_UNSIGNED_BYTE, hazard.data());
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  post.values = values.get();
  post.hazard_mask = mask.get();
  // Offsets from the scene origin in double, then float (the G-buffer's geo is relative too).
  double dlon = g.west_lon_deg - frame.scene_origin_lon_deg;
  dlon -= 360.0 * std::round(dlon / 360.0);
  post.origin_lon = static_cast<float>(dlon);
  post.origin_lat = static_cast<float>(g.south_lat_deg - frame.scene_origin_lat_deg);
  post.cell_lon = static_cast<float>(g.cell_lon_deg);
  post.cell_lat = static_cast<float>(g.cell_lat_deg);
  post.nx = w;
  post.ny = h;
  post_key = key;
}

void WeatherLayers::prepare(const FrameContext& frame) {
  Impl& m = *impl_;
  const WeatherSettings& s = frame.settings->weather;
  if (!s.enabled) return;
  // Colour scales (the wind scale's top is configurable).
  const ColourScale scale = weather_scale(s.quantity, s);
  if (!m.lut.get() || m.post_key.scale_max != s.wind_scale_max_kt) {
    const std::vector<std::uint8_t> lut = weather_lut_rgba(s, kWeatherLutSize);
    if (!m.lut.get()) m.lut = gl::make_texture_2d(GL_RGBA8, kWeatherLutSize, 3, GL_LINEAR);
    glBindTexture(GL_TEXTURE_2D, m.lut.get());
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, kWeatherLutSize, 3, GL_RGBA, GL_UNSIGNED_BYTE, lut.data());
  }
  Impl::PostKey key;
  key.grid = m.grid.get();
  key.hazards = m.hazards.get();
  key.quantity = s.quantity;
  key.slice = s.slice;
  key.dbz = s.hazard_dbz;
  key.kt = s.hazard_wind_kt;
  key.growing = s.hazard_growing;
  key.scale_max = s.wind_scale_max_kt;
  key.origin_lat = frame.scene_origin_lat_deg;
  key.origin_lon = frame.scene_origin_lon_deg;
  key.layer = -1;
  if (m.grid && s.slice == WeatherSlice::kAircraftAltitude) {
    const double ft = frame.eye_height_m / units::kFeetToMetres;
    const auto& bases = m.grid->layer_base_ft;
    key.layer = static_cast<int>(std::upper_bound(bases.begin(), bases.end(), static_cast<float>(ft)) - bases.begin()) - 1;
    key.layer = std::max(0, key.layer);
  }
  if (!(key == m.post_key)) m.build_post(frame, key);
  m.post.lut = m.lut.get();
  m.post.scale_min = static_cast<float>(scale.min);
  m.post.scale_max = static_cast<float>(scale.max);
}

void WeatherPass::set_uniforms(const FrameContext& frame) {
  const WeatherSettings& s = frame.settings->weather;
  const WeatherLayers::PostInputs& in = layers_->post_inputs();
  bind_texture(6, in.values, "u_values");
  bind_texture(7, in.hazard_mask, "u_hazard_mask");
  bind_texture(8, in.lut, "u_lut");
  glUniform1i(loc("u_has_grid"), in.nx > 0 ? 1 : 0);
  glUniform2f(loc("u_grid_origin"), in.origin_lon, in.origin_lat);
  glUniform2f(loc("u_cell_deg"), in.cell_lon, in.cell_lat);
  glUniform2i(loc("u_grid_size"), in.nx, in.ny);
  glUniform1i(loc("u_quantity"), static_cast<int>(s.quantity));
  glUniform2f(loc("u_scale_range"), in.scale_min, in.scale_max);
  glUniform1i(loc("u_intrinsic"), s.intrinsic ? 1 : 0);
  glUniform1i(loc("u_blend"), static_cast<int>(s.blend));
  glUniform1f(loc("u_opacity"), static_cast<float>(s.opacity));
  glUniform1i(loc("u_highlight"), s.highlight ? 1 : 0);
  glUniform3fv(loc("u_hazard_colour"), 1, s.hazard_colour.data());
  glUniform1f(loc("u_deemphasis"), static_cast<float>(s.deemphasis));
}

Result<std::unique_ptr<PostPass>> WeatherPass::create(std::shared_ptr<WeatherLayers> layers) {
  auto program = build_post_program("weather.frag");
  if (!program) return program.error();
  return std::unique_ptr<PostPass>(new WeatherPass(std::move(*program), std::move(layers)));
}

// ---------------------------------------------------------------- wind arrows

void WeatherLayers::Impl::build_candidates(const FrameContext& frame, const GlyphKey& key) {
  candidates.clear();
  glyph_key = key;
  if (!grid) return;
  const datalink::WeatherGrid& g = *grid;
  const WeatherSettings& s = frame.settings->weather;
  const Camera& camera = *frame.camera;
  const double mid_lat = g.south_lat_deg + 0.5 * g.ny * g.cell_lat_deg;
  const double cell_m = std::min(g.cell_lat_deg * 111195.0, g.cell_lon_deg * 111195.0 * std::cos(glm::radians(mid_lat)));
  stride = std::max(1, static_cast<int>(std::ceil(s.glyph_spacing_m / std::max(cell_m, 1.0) - 1e-9)));
  const std::size_t nz = g.layer_base_ft.size(), plane = static_cast<std::size_t>(g.nx) * g.ny;
  for (std::size_t k = 0; k < nz; ++k) {
    const double top_ft = k + 1 < nz ? g.layer_base_ft[k + 1] : g.layer_base_ft[k] + 2000.0;
    const double mid_ft = 0.5 * (g.layer_base_ft[k] + top_ft);
    if (mid_ft < s.glyph_min_ft || mid_ft > s.glyph_max_ft) continue;
    for (int row = stride / 2; row < g.ny; row += stride) {
      const double lat = g.south_lat_deg + (row + 0.5) * g.cell_lat_deg;
      for (int col = stride / 2; col < g.nx; col += stride) {
        const datalink::WeatherCell& c = g.cells[k * plane + static_cast<std::size_t>(row) * g.nx + static_cast<std::size_t>(col)];
        const glm::dvec3 wind(c.wind_u_mps, c.wind_v_mps, c.wind_w_mps);
        const double speed = glm::length(glm::dvec2(wind));
        if (speed < 0.5) continue;  // calm: no direction to show
        const double lon = g.west_lon_deg + (col + 0.5) * g.cell_lon_deg;
        Candidate cand;
        cand.enu = camera.to_enu(lat, lon, mid_ft * units::kFeetToMetres);
        cand.direction = glm::vec3(glm::normalize(wind));
        cand.speed_kt = static_cast<float>(speed * kKtPerMps);
        cand.col = col / stride;
        cand.row = row / stride;
        cand.layer = static_cast<int>(k);
        candidates.push_back(cand);
      }
    }
  }
}

// The arrows this frame: in range and in view, thinned evenly (every k-th
// candidate in both directions) until at most max_glyphs remain.
void WeatherLayers::Impl::select_glyphs(const FrameContext& frame) {
  const WeatherSettings& s = frame.settings->weather;
  const Camera& camera = *frame.camera;
  const glm::dmat4 vp = camera.projection() * camera.view_rotation();
  const glm::dvec3 eye = camera.eye_enu();
  const double range2 = s.glyph_range_m * s.glyph_range_m;
  const double near2 = 0.25 * s.glyph_spacing_m * s.glyph_spacing_m;  // none within half a spacing: they would fill the view
  const double margin = 0.15;  // of the image, so arrows entering the view are not popped late
  visible.clear();
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    const glm::dvec3 rel = candidates[i].enu - eye;
    const double d2 = rel.x * rel.x + rel.y * rel.y + rel.z * rel.z;
    if (rel.x * rel.x + rel.y * rel.y > range2 || d2 < near2) continue;
    const glm::dvec4 clip = vp * glm::dvec4(rel, 1.0);
    if (clip.w <= 1.0) continue;
    const double x = clip.x / clip.w, y = clip.y / clip.w;
    if (std::abs(x) > 1.0 + 2.0 * margin || std::abs(y) > 1.0 + 2.0 * margin) continue;
    visible.push_back(i);
  }
  const std::size_t budget = static_cast<std::size_t>(std::max<std::int64_t>(0, s.max_glyphs));
  if (visible.size() > budget) {
    // Every kx-th column and ky-th row, (kx, ky) = (2,1), (2,2), (3,2), (3,3), ...:
    // the density drops in steps of about 1/k² and stays even over the view.
    int kx = 1, ky = 1;
    auto keep = [&](std::size_t i) { return candidates[i].col % kx == 0 && candidates[i].row % ky == 0; };
    auto count = [&] { return static_cast<std::size_t>(std::count_if(visible.begin(), visible.end(), keep)); };
    while (kx < 64 && count() > budget) (kx == ky ? kx : ky)++;
    visible.erase(std::remove_if(visible.begin(), visible.end(), [&](std::size_t i) { return !keep(i); }), visible.end());
    if (visible.size() > budget) {  // still too many (many layers): the nearest
      std::nth_element(visible.begin(), visible.begin() + static_cast<std::ptrdiff_t>(budget), visible.end(),
                       [&](std::size_t a, std::size_t b) {
                         return glm::length(candidates[a].enu - eye) < glm::length(candidates[b].enu - eye);
                       });
      visible.resize(budget);
    }
  }
  const double spacing = std::max(1.0, s.glyph_spacing_m);
  instances.clear();
  for (std::size_t i : visible) {
    const Candidate& c = candidates[i];
    GlyphInstance g{};
    g.position[0] = static_cast<float>(c.enu.x);
    g.position[1] = static_cast<float>(c.enu.y);
    g.position[2] = static_cast<float>(c.enu.z);
    g.length_m = static_cast<float>(std::clamp(c.speed_kt * s.glyph_m_per_kt, 0.15 * spacing, 1.2 * spacing));
    g.direction[0] = c.direction.x;
    g.direction[1] = c.direction.y;
    g.direction[2] = c.direction.z;
    g.speed_kt = c.speed_kt;
    instances.push_back(g);
  }
}

// ---------------------------------------------------------------- hazard cells

void WeatherLayers::Impl::build_cells(const FrameContext& frame) {
  cell_triangles.clear();
  cell_lines.clear();
  if (!hazards) return;
  const Camera& camera = *frame.camera;
  bool origin_set = false;
  for (const datalink::HazardCell& cell : hazards->cells) {
    const std::size_t n = cell.polygon.size();
    if (n < 3) continue;
    std::vector<glm::dvec3> base(n), top(n);
    for (std::size_t i = 0; i < n; ++i) {
      base[i] = camera.to_enu(cell.polygon[i][0], cell.polygon[i][1], cell.base_ft * units::kFeetToMetres);
      top[i] = camera.to_enu(cell.polygon[i][0], cell.polygon[i][1], cell.top_ft * units::kFeetToMetres);
    }
    // Counter-clockwise seen from above, whatever order the sender used (faces are culled).
    double area2 = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t j = (i + 1) % n;
      area2 += base[i].x * base[j].y - base[j].x * base[i].y;
    }
    if (area2 < 0.0) {
      std::reverse(base.begin(), base.end());
      std::reverse(top.begin(), top.end());
    }
    if (!origin_set) {
      cells_origin = glm::floor(base[0]);
      origin_set = true;
    }
    const float vip = static_cast<float>(cell.intensity);
    const float growing = cell.trend == datalink::HazardTrend::kGrowing ? 1.0f : 0.0f;
    auto vertex = [&](const glm::dvec3& p, float kind) {
      const glm::vec3 q(p - cells_origin);
      const bool is_top = std::find(top.begin(), top.end(), p) != top.end();
      return CellVertex{{q.x, q.y, q.z}, {kind, vip, growing, is_top ? 1.0f : 0.0f}};
    };
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t j = (i + 1) % n;
      for (const glm::dvec3* p : {&base[i], &base[j], &top[j], &base[i], &top[j], &top[i]}) {
        cell_triangles.push_back(vertex(*p, 0.0f));
      }
      for (std::size_t k = 1; k + 1 < n && i == 0; ++k) {  // the top cap, a fan (convex hulls)
        for (const glm::dvec3* p : {&top[0], &top[k], &top[k + 1]}) cell_triangles.push_back(vertex(*p, 1.0f));
      }
      for (const glm::dvec3* p : {&top[i], &top[j], &base[i], &top[i], &base[i], &base[j]}) {
        cell_lines.push_back(vertex(*p, 2.0f));
      }
    }
  }
}

std::size_t WeatherLayers::draw_volumes(const FrameContext& frame) {
  Impl& m = *impl_;
  m.cells_drawn = 0;
  const WeatherSettings& s = frame.settings->weather;
  if (!s.enabled) return 0;
  const Camera& camera = *frame.camera;
  const terrain::Geodetic& scene = camera.scene().origin();
  const glm::mat4 view_projection = camera.view_projection_f();
  const glm::vec3 view_forward(camera.forward_enu());
  const float w = static_cast<float>(frame.width), h = static_cast<float>(frame.height);
  std::size_t drawn = 0;
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(gl::kDepthNearer);
  glDisable(GL_CULL_FACE);
  auto common = [&](const gl::Program& p, const glm::vec3& origin_minus_eye) {
    glUseProgram(p.get());
    glUniformMatrix4fv(gl::uniform(p, "u_view_projection"), 1, GL_FALSE, glm::value_ptr(view_projection));
    glUniform3fv(gl::uniform(p, "u_origin_minus_eye"), 1, glm::value_ptr(origin_minus_eye));
    glUniform3fv(gl::uniform(p, "u_view_forward"), 1, glm::value_ptr(view_forward));
    glUniform3fv(gl::uniform(p, "u_sun_direction"), 1, glm::value_ptr(frame.sun_direction));
    glUniform1i(gl::uniform(p, "u_highlight"), s.highlight ? 1 : 0);
    glUniform3fv(gl::uniform(p, "u_hazard_colour"), 1, s.hazard_colour.data());
    glUniform1f(gl::uniform(p, "u_deemphasis"), static_cast<float>(s.deemphasis));
    glUniform2f(gl::uniform(p, "u_viewport"), w, h);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, frame.linear_depth);
    glUniform1i(gl::uniform(p, "u_position"), 0);
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, m.lut.get());
    glUniform1i(gl::uniform(p, "u_lut"), 1);
  };

  if (s.wind_glyphs && m.grid && s.max_glyphs > 0) {
    Impl::GlyphKey key{m.grid.get(), s.glyph_spacing_m, s.glyph_min_ft, s.glyph_max_ft, scene.lat_deg, scene.lon_deg,
                       scene.height_m, camera.geoid()};
    if (!(key == m.glyph_key)) m.build_candidates(frame, key);
    m.select_glyphs(frame);
    if (!m.instances.empty()) {
      glBindBuffer(GL_ARRAY_BUFFER, m.instance_buffer.get());
      const std::size_t bytes = m.instances.size() * sizeof(GlyphInstance);
      if (bytes > m.instance_capacity) {
        m.instance_capacity = std::max(bytes, m.instance_capacity * 2);
        glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(m.instance_capacity), nullptr, GL_STREAM_DRAW);
      }
      glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(bytes), m.instances.data());
      common(m.glyph_program, glm::vec3(-camera.eye_enu()));
      glUniform1f(gl::uniform(m.glyph_program, "u_width_m"), static_cast<float>(std::max(1.0, s.glyph_spacing_m) * 0.07));
      glUniform1f(gl::uniform(m.glyph_program, "u_scale_max_kt"), static_cast<float>(std::max(10.0, s.wind_scale_max_kt)));
      glUniform1f(gl::uniform(m.glyph_program, "u_hazard_kt"), static_cast<float>(s.hazard_wind_kt));
      glDepthMask(GL_TRUE);
      glDisable(GL_BLEND);
      glBindVertexArray(m.glyph_vao.get());
      glDrawArraysInstanced(GL_TRIANGLES, 0, m.arrow_vertices, static_cast<GLsizei>(m.instances.size()));
      drawn = m.instances.size();
    }
  }

  if (s.cells && m.hazards && !m.hazards->cells.empty()) {
    Impl::CellKey key{m.hazards.get(), scene.lat_deg, scene.lon_deg, scene.height_m, camera.geoid()};
    if (!(key == m.cell_key)) {
      m.build_cells(frame);
      m.cell_key = key;
    }
    if (!m.cell_triangles.empty()) {
      common(m.cell_program, glm::vec3(m.cells_origin - camera.eye_enu()));
      glUniform1f(gl::uniform(m.cell_program, "u_opacity"), static_cast<float>(s.cell_opacity));
      glUniform1f(gl::uniform(m.cell_program, "u_hazard_dbz"), static_cast<float>(s.hazard_dbz));
      glUniform1i(gl::uniform(m.cell_program, "u_hazard_growing"), s.hazard_growing ? 1 : 0);
      std::array<float, 7> vip_dbz{};
      for (int v = 0; v < 7; ++v) vip_dbz[static_cast<std::size_t>(v)] = static_cast<float>(vip_floor_dbz(v));
      glUniform1fv(gl::uniform(m.cell_program, "u_vip_dbz"), 7, vip_dbz.data());
      glUniform2f(gl::uniform(m.cell_program, "u_scale_range"), 0.0f, 70.0f);
      glBindVertexArray(m.cell_vao.get());
      glBindBuffer(GL_ARRAY_BUFFER, m.cell_buffer.get());
      // Translucent walls and caps (no depth writes), then the outlines over them.
      glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(m.cell_triangles.size() * sizeof(CellVertex)),
                   m.cell_triangles.data(), GL_STREAM_DRAW);
      glEnable(GL_BLEND);
      glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
      glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_FALSE);  // the frame stays opaque (read-back, PNGs)
      glDepthMask(GL_FALSE);
      // Outward faces only (walls wound counter-clockwise from outside, the cap seen from above):
      // half the fill of both sides, and a cell the eye is inside draws no walls over the view.
      glEnable(GL_CULL_FACE);
      glCullFace(GL_BACK);
      glFrontFace(GL_CCW);
      glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(m.cell_triangles.size()));
      glDisable(GL_CULL_FACE);
      glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(m.cell_lines.size() * sizeof(CellVertex)),
                   m.cell_lines.data(), GL_STREAM_DRAW);
      glLineWidth(1.5f);
      glDrawArrays(GL_LINES, 0, static_cast<GLsizei>(m.cell_lines.size()));
      glDepthMask(GL_TRUE);
      glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
      glDisable(GL_BLEND);
      m.cells_drawn = m.hazards->cells.size();
    }
  }
  glBindVertexArray(0);
  glDisable(GL_DEPTH_TEST);
  glActiveTexture(GL_TEXTURE0);
  return drawn;
}

// ---------------------------------------------------------------- lens

void WeatherLayers::draw_lens(const FrameContext& frame, GLuint output_framebuffer) {
  Impl& m = *impl_;
  const WeatherSettings& s = frame.settings->weather;
  if (!s.enabled || !s.lens || s.lens_zoom <= 1.0) return;
  const int W = frame.width, H = frame.height;
  const double r = std::clamp(s.lens_radius, 0.02, 0.5) * H;
  const double cx = std::clamp(s.lens_x, 0.0, 1.0) * W, cy = (1.0 - std::clamp(s.lens_y, 0.0, 1.0)) * H;  // GL: y up
  // The region the lens shows: 2r / zoom around its centre, copied out of the output first.
  const int src = std::max(2, static_cast<int>(std::ceil(2.0 * r / s.lens_zoom)));
  if (m.lens_size != src) {
    m.lens_texture = gl::make_texture_2d(GL_RGBA8, src, src, GL_LINEAR);
    glBindFramebuffer(GL_FRAMEBUFFER, m.lens_fbo.get());
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, m.lens_texture.get(), 0);
    m.lens_size = src;
  }
  const int sx = static_cast<int>(std::lround(cx - src * 0.5)), sy = static_cast<int>(std::lround(cy - src * 0.5));
  glBindFramebuffer(GL_READ_FRAMEBUFFER, output_framebuffer);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, m.lens_fbo.get());
  // Parts outside the image stay black.
  const GLfloat black[4] = {0, 0, 0, 1};
  glClearBufferfv(GL_COLOR, 0, black);
  const int x0 = std::max(0, sx), y0 = std::max(0, sy), x1 = std::min(W, sx + src), y1 = std::min(H, sy + src);
  if (x1 > x0 && y1 > y0) {
    glBlitFramebuffer(x0, y0, x1, y1, x0 - sx, y0 - sy, x1 - sx, y1 - sy, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  }
  glBindFramebuffer(GL_FRAMEBUFFER, output_framebuffer);
  glViewport(0, 0, W, H);
  glEnable(GL_SCISSOR_TEST);
  const int bx = std::max(0, static_cast<int>(std::floor(cx - r - 2))), by = std::max(0, static_cast<int>(std::floor(cy - r - 2)));
  glScissor(bx, by, std::min(W, static_cast<int>(std::ceil(cx + r + 2))) - bx, std::min(H, static_cast<int>(std::ceil(cy + r + 2))) - by);
  glDisable(GL_DEPTH_TEST);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_FALSE);
  glUseProgram(m.lens_program.get());
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, m.lens_texture.get());
  glUniform1i(gl::uniform(m.lens_program, "u_source"), 0);
  glUniform2f(gl::uniform(m.lens_program, "u_centre_px"), static_cast<float>(cx), static_cast<float>(cy));
  glUniform1f(gl::uniform(m.lens_program, "u_radius_px"), static_cast<float>(r));
  glUniform1f(gl::uniform(m.lens_program, "u_source_px"), static_cast<float>(src));
  glUniform2f(gl::uniform(m.lens_program, "u_source_offset"), static_cast<float>(cx - sx - src * 0.5),
              static_cast<float>(cy - sy - src * 0.5));
  glBindVertexArray(m.lens_vao.get());
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glBindVertexArray(0);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glDisable(GL_BLEND);
  glDisable(GL_SCISSOR_TEST);
}

PostPass::Constants WeatherPass::constants(const FrameContext& frame) const {
  const WeatherSettings& s = frame.settings->weather;
  return {{"u_has_grid", layers_->post_inputs().nx > 0 ? 1 : 0},
          {"u_intrinsic", s.intrinsic},
          {"u_highlight", s.highlight},
          {"u_blend", static_cast<int>(s.blend)},
          {"u_quantity", static_cast<int>(s.quantity)}};
}

}  // namespace svs::display
