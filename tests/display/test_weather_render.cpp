// The weather layers on the Kauai scene (docs/rendering.md "Weather"): a
// golden image per weather gallery entry, the hazard colour exactly where the
// data exceeds its threshold (pixels mapped to cells through the G-buffer's
// geo target), shading kept readable under the intrinsic colour, the arrows'
// budget and speed encoding, the lens, the legend, and that nothing changes
// without weather data.
// Regenerate the goldens after an intended change (then look at them):
//   SVS_UPDATE_GOLDEN=1 ./build/release/tests/display/test_display_weather --gtest_filter='WeatherRender.Golden*'
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "image_compare.h"
#include "render_fixture.h"
#include "svs/core/clock.h"
#include "svs/datalink/state_store.h"
#include "svs/app/gallery.h"
#include "svs/display/platform.h"
#include "svs/display/weather_scales.h"
#include "svs/symbology/pfd.h"
#include "svs/symbology/text.h"
#include "weather_fixture.h"

using namespace svs;
using namespace svs::display;
using namespace svs::app;
using namespace svs::test;

namespace {

constexpr int kW = 256;
constexpr int kH = 192;
const std::string kGoldenDir = std::string(SVS_SOURCE_DIR) + "/tests/display/golden/weather/";

struct World {
  std::unique_ptr<Platform> platform;
  std::unique_ptr<Renderer> renderer;
  KauaiScene scene;
  sim::WeatherProducts weather;
  std::optional<symbology::Font> font;
  // What each frame shows (FrameView's weather).
  std::shared_ptr<const datalink::WeatherGrid> frame_grid{};
  std::shared_ptr<const datalink::HazardSet> frame_hazards{};
};

float channel(const Image& im, std::size_t i, int c) { return static_cast<float>(im.rgba[i * 4 + static_cast<std::size_t>(c)]) / 255.0f; }

// The hazard colour (magenta) as the weather pass and the arrows draw it, lit or not.
bool is_hazard_colour(const Image& im, std::size_t i) {
  const float r = channel(im, i, 0), g = channel(im, i, 1), b = channel(im, i, 2);
  return r > g + 0.25f && b > g + 0.25f;
}

int max_channel_diff(const Image& a, const Image& b, std::size_t i) {
  int d = 0;
  for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(int(a.rgba[i * 4 + c]) - int(b.rgba[i * 4 + c])));
  return d;
}

RenderSettings quiet_settings() {
  RenderSettings s;
  s.shading.ambient_occlusion = false;
  s.shading.shadows = false;
  s.edges.enabled = false;
  s.grid.enabled = false;
  s.aerial.enabled = false;
  s.weather.intrinsic = false;
  s.weather.cells = false;
  s.weather.wind_glyphs = false;
  s.weather.legend = false;
  return s;
}

// A grid over the view: 3x3-cell blocks alternating strong and weak echo
// (layer 0), the upper layer (5000 ft) with its own pattern, winds strong in
// other blocks.
datalink::WeatherGrid synthetic_grid() {
  datalink::WeatherGrid g;
  g.south_lat_deg = 21.95;
  g.west_lon_deg = -159.62;
  g.cell_lat_deg = 0.0099999997764825821;  // what an f32 0.01 reads back as
  g.cell_lon_deg = 0.0099999997764825821;
  g.nx = 60;
  g.ny = 40;
  g.layer_base_ft = {0.0f, 5000.0f};
  const std::size_t plane = static_cast<std::size_t>(g.nx) * g.ny;
  g.cells.resize(plane * 2);
  for (int r = 0; r < g.ny; ++r) {
    for (int c = 0; c < g.nx; ++c) {
      const std::size_t i = static_cast<std::size_t>(r) * g.nx + static_cast<std::size_t>(c);
      auto& low = g.cells[i];
      auto& high = g.cells[plane + i];
      low.reflectivity_dbz = ((c / 3 + r / 3) % 2 == 0) ? 45.0f : 30.0f;
      high.reflectivity_dbz = ((c / 4 + r / 5) % 3 == 0) ? 52.0f : 10.0f;
      const bool windy = ((c / 5 + r / 2) % 3 == 0);
      low.wind_u_mps = windy ? 31.0f : 8.0f;   // 60 kt or 16 kt
      high.wind_v_mps = 6.0f;
    }
  }
  return g;
}

}  // namespace

class WeatherRender : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    if (!std::filesystem::exists(shared_file("dem/N22W160.hgt")) ||
        !std::filesystem::exists(shared_file("weather/KLOT_N0Q_20210815_0710.nids"))) {
      return;
    }
    auto platform = create_headless_platform();
    if (!platform) return;
    auto renderer = Renderer::create(**platform, kW, kH);
    auto scene = load_kauai(60000);
    auto weather = kauai_weather();
    if (!renderer || !scene || !weather) return;
    world_ = new World{std::move(*platform), std::move(*renderer), std::move(*scene), std::move(*weather), {}};
    (void)world_->renderer->set_terrain(world_->scene.mesh, *world_->scene.frame, &world_->scene.dem);
    // The symbology's size rule (18 px at 768 lines).
    auto font = symbology::Font::load(symbology::kDefaultFontPath, std::max(8, static_cast<int>(std::lround(18.0 * kH / 768.0))));
    if (font) world_->font = std::move(*font);
  }
  static void TearDownTestSuite() {
    delete world_;
    world_ = nullptr;
  }
  void SetUp() override {
    SVS_REQUIRE_SHARED_FILE("dem/N22W160.hgt");
    SVS_REQUIRE_SHARED_FILE("weather/KLOT_N0Q_20210815_0710.nids");
    SVS_REQUIRE_SHARED_FILE("weather/gfs.t12z.pgrbf120.2p5deg.grib2");
    ASSERT_NE(world_, nullptr) << "headless EGL, the Kauai scene or the weather import failed to set up";
    use_real_weather();
  }

  static void set_weather(std::shared_ptr<const datalink::WeatherGrid> grid, std::shared_ptr<const datalink::HazardSet> hazards) {
    world_->frame_grid = std::move(grid);
    world_->frame_hazards = std::move(hazards);
  }
  static void use_real_weather() {
    set_weather(world_->weather.grid, world_->weather.hazards);
  }

  static Image render(const RenderSettings& settings, const AircraftPose& pose = kauai_pose(), RenderStats* stats_out = nullptr) {
    Renderer& r = *world_->renderer;
    Camera camera(*world_->scene.frame, nullptr);
    camera.set_viewport(kW, kH);
    camera.set_pose(pose);
    auto stats = r.render({.camera = &camera, .settings = settings, .weather_grid = world_->frame_grid, .hazards = world_->frame_hazards});
    EXPECT_TRUE(stats.ok()) << (stats.ok() ? "" : stats.error().message);
    if (stats_out != nullptr && stats.ok()) *stats_out = *stats;
    r.finish();
    return *r.read_frame();
  }
  static FloatImage gbuffer(GBufferQuantity q) { return *world_->renderer->read_gbuffer(q); }

  static World* world_;
};
World* WeatherRender::world_ = nullptr;

TEST_F(WeatherRender, GoldenImageForEveryWeatherGalleryEntry) {
  const bool update = std::getenv("SVS_UPDATE_GOLDEN") != nullptr;
  ASSERT_TRUE(world_->font.has_value());
  world_->renderer->set_legend_font(*world_->font);
  const auto entries = weather_gallery_entries(kauai_pose(), RenderSettings{});
  EXPECT_GE(entries.size(), 5u);
  for (const auto& e : entries) {
    const Image image = render(e.settings, e.pose);
    const std::string path = kGoldenDir + e.name + ".png";
    if (update) {
      std::filesystem::create_directories(kGoldenDir);
      ASSERT_TRUE(write_image(path, image).ok());
      continue;
    }
    auto golden = read_image_rgba(path);
    ASSERT_TRUE(golden.ok()) << golden.error().message;
    const ImageMatch m = compare_images(image, *golden);
    EXPECT_TRUE(m.matches) << e.name << ": " << m;
  }
}

TEST_F(WeatherRender, EveryWeatherEntryShowsSomethingOfItsOwn) {
  RenderSettings none = weather_gallery_entries(kauai_pose(), RenderSettings{}).front().settings;
  none.weather.intrinsic = false;
  const Image plain = render(none);
  for (const auto& e : weather_gallery_entries(kauai_pose(), RenderSettings{})) {
    const Image image = render(e.settings, e.pose);
    std::size_t changed = 0;
    for (std::size_t i = 0; i < image.rgba.size() / 4; ++i) changed += max_channel_diff(image, plain, i) > 20;
    EXPECT_GT(changed, image.rgba.size() / 4 / 50) << e.name << " changes under 2% of the image";
  }
}

TEST_F(WeatherRender, NothingChangesWithoutWeatherData) {
  RenderSettings s;  // every weather layer at its default, the "weather" pass in the order
  set_weather(nullptr, nullptr);
  RenderStats stats;
  const Image without = render(s, kauai_pose(), &stats);
  EXPECT_EQ(stats.weather_glyphs, 0u);
  EXPECT_EQ(stats.weather_cells, 0u);
  s.order.erase(std::remove(s.order.begin(), s.order.end(), "weather"), s.order.end());
  const Image reference = render(s);
  for (std::size_t i = 0; i < without.rgba.size(); ++i) ASSERT_EQ(without.rgba[i], reference.rgba[i]) << "byte " << i;
}

// The highlight colour appears on a terrain pixel exactly when the pixel's
// grid cell (from its G-buffer latitude/longitude) is a hazard: reflectivity
// at or above the threshold in the chosen slice, wind at or above its
// threshold when wind is shown, or the cell centre inside a growing cell.
TEST_F(WeatherRender, HazardColourLiesExactlyWhereTheDataExceedsTheThreshold) {
  auto grid = std::make_shared<datalink::WeatherGrid>(synthetic_grid());
  auto hazards = std::make_shared<datalink::HazardSet>();
  datalink::HazardCell growing;
  growing.id = 1;
  growing.top_ft = 30000.0f;
  growing.intensity = 3;
  growing.trend = datalink::HazardTrend::kGrowing;
  growing.polygon = {{22.06, -159.52}, {22.06, -159.44}, {22.13, -159.44}, {22.13, -159.52}};
  datalink::HazardCell steady = growing;
  steady.id = 2;
  steady.trend = datalink::HazardTrend::kSteady;
  steady.polygon = {{22.20, -159.40}, {22.20, -159.35}, {22.25, -159.35}};
  hazards->cells = {growing, steady};
  set_weather(grid, hazards);

  struct Case {
    const char* name;
    WeatherQuantity quantity;
    WeatherSlice slice;
  };
  const Case cases[] = {{"reflectivity, column max", WeatherQuantity::kReflectivity, WeatherSlice::kColumnMax},
                        {"reflectivity, aircraft layer", WeatherQuantity::kReflectivity, WeatherSlice::kAircraftAltitude},
                        {"wind speed, column max", WeatherQuantity::kWindSpeed, WeatherSlice::kColumnMax}};
  const std::size_t plane = static_cast<std::size_t>(grid->nx) * grid->ny;
  for (const Case& c : cases) {
    RenderSettings s = quiet_settings();
    s.frame = FramePath::kDeferred;  // the G-buffer's latitude/longitude are read back (the forward frame keeps none)
    s.weather.highlight = true;
    s.weather.quantity = c.quantity;
    s.weather.slice = c.slice;
    const Image image = render(s);
    const FloatImage layer = gbuffer(GBufferQuantity::kLayer);
    const FloatImage lat = gbuffer(GBufferQuantity::kGeoLatOffset);
    const FloatImage lon = gbuffer(GBufferQuantity::kGeoLonOffset);
    const auto origin = world_->scene.frame->origin();
    std::size_t hazard_px = 0, clear_px = 0, wrong = 0, boundary = 0, grown_px = 0;
    for (std::size_t i = 0; i < layer.values.size(); ++i) {
      if (layer.values[i] != 1.0f && layer.values[i] != 2.0f) continue;
      // Cell coordinates as the shader computes them, in double from the same floats.
      const double col = (static_cast<double>(lon.values[i]) - (grid->west_lon_deg - origin.lon_deg)) / grid->cell_lon_deg;
      const double row = (static_cast<double>(lat.values[i]) - (grid->south_lat_deg - origin.lat_deg)) / grid->cell_lat_deg;
      if (col < 0 || row < 0 || col >= grid->nx || row >= grid->ny) continue;
      if (std::abs(col - std::round(col)) < 1e-3 || std::abs(row - std::round(row)) < 1e-3) {
        ++boundary;  // on a cell edge: float rounding may pick either side
        continue;
      }
      const std::size_t ci = static_cast<std::size_t>(row) * grid->nx + static_cast<std::size_t>(col);
      const auto& lo = grid->cells[ci];
      const auto& hi = grid->cells[plane + ci];
      const bool upper = c.slice == WeatherSlice::kAircraftAltitude;  // 6000 ft: the 5000 ft layer
      const float dbz = upper ? hi.reflectivity_dbz : std::max(lo.reflectivity_dbz, hi.reflectivity_dbz);
      const double kt_lo = std::hypot(lo.wind_u_mps, lo.wind_v_mps) / 0.514444, kt_hi = std::hypot(hi.wind_u_mps, hi.wind_v_mps) / 0.514444;
      const double kt = upper ? kt_hi : std::max(kt_lo, kt_hi);
      const double clat = grid->south_lat_deg + (std::floor(row) + 0.5) * grid->cell_lat_deg;
      const double clon = grid->west_lon_deg + (std::floor(col) + 0.5) * grid->cell_lon_deg;
      const bool in_growing = clat > 22.06 && clat < 22.13 && clon > -159.52 && clon < -159.44;
      const bool expected = dbz >= s.weather.hazard_dbz ||
                            (c.quantity == WeatherQuantity::kWindSpeed && kt >= s.weather.hazard_wind_kt) || in_growing;
      const bool shown = is_hazard_colour(image, i);
      if (shown != expected) ++wrong;
      (expected ? hazard_px : clear_px)++;
      if (in_growing && dbz < s.weather.hazard_dbz && expected) ++grown_px;
    }
    EXPECT_EQ(wrong, 0u) << c.name << ": " << wrong << " of " << hazard_px + clear_px << " pixels";
    EXPECT_GT(hazard_px, 500u) << c.name;
    EXPECT_GT(clear_px, 500u) << c.name;
    EXPECT_GT(grown_px, 20u) << c.name << ": the growing cell adds hazard pixels of its own";
    EXPECT_LT(boundary, (hazard_px + clear_px) / 20) << c.name;
  }
}

TEST_F(WeatherRender, IntrinsicShadedBlendKeepsTheTerrainsShading) {
  // A uniform 30 dBZ everywhere: only the shading varies across the terrain.
  auto grid = std::make_shared<datalink::WeatherGrid>(synthetic_grid());
  for (auto& c : grid->cells) c.reflectivity_dbz = 30.0f;
  set_weather(grid, nullptr);
  RenderSettings off = quiet_settings();
  const Image plain = render(off);
  const FloatImage layer = gbuffer(GBufferQuantity::kLayer);
  auto correlation = [&](const Image& a) {
    double sa = 0, sb = 0, saa = 0, sbb = 0, sab = 0, n = 0;
    for (std::size_t i = 0; i < layer.values.size(); ++i) {
      if (layer.values[i] != 1.0f) continue;
      const double x = channel(plain, i, 0) + channel(plain, i, 1) + channel(plain, i, 2);
      const double y = channel(a, i, 0) + channel(a, i, 1) + channel(a, i, 2);
      sa += x, sb += y, saa += x * x, sbb += y * y, sab += x * y, n += 1;
    }
    const double cov = sab / n - sa / n * sb / n;
    return cov / std::sqrt((saa / n - sa / n * sa / n) * (sbb / n - sb / n * sb / n) + 1e-12);
  };
  RenderSettings shaded = off;
  shaded.weather.intrinsic = true;
  shaded.weather.opacity = 1.0;
  const Image with_shaded = render(shaded);
  RenderSettings mixed = shaded;
  mixed.weather.blend = WeatherBlend::kMix;
  const Image with_mix = render(mixed);
  // The data colour is there (the terrain turned cyan-ish: 30 dBZ), and shading survives only with "shaded".
  std::size_t tinted = 0, terrain = 0;
  for (std::size_t i = 0; i < layer.values.size(); ++i) {
    if (layer.values[i] != 1.0f) continue;
    ++terrain;
    tinted += channel(with_shaded, i, 2) > channel(with_shaded, i, 0) + 0.1f;
  }
  EXPECT_GT(tinted, terrain * 9 / 10);
  EXPECT_GT(correlation(with_shaded), 0.9);
  EXPECT_LT(correlation(with_mix), 0.5);
}

TEST_F(WeatherRender, WindArrowsStayWithinTheirBudget) {
  RenderSettings s = quiet_settings();
  s.weather.wind_glyphs = true;
  s.weather.glyph_spacing_m = 1500.0;  // many candidates
  s.weather.max_glyphs = 100000;
  RenderStats all;
  render(s, kauai_pose(), &all);
  ASSERT_GT(all.weather_glyphs, 400u);
  for (std::int64_t budget : {0, 50, 300}) {
    s.weather.max_glyphs = budget;
    RenderStats stats;
    render(s, kauai_pose(), &stats);
    EXPECT_LE(stats.weather_glyphs, static_cast<std::size_t>(budget));
    EXPECT_GT(stats.weather_glyphs + 30, static_cast<std::size_t>(budget) / 2);  // thinned, not emptied
  }
}

TEST_F(WeatherRender, ArrowColourAndLengthFollowTheSpeed) {
  auto grid_at = [](float u_mps) {
    auto g = std::make_shared<datalink::WeatherGrid>(synthetic_grid());
    for (auto& c : g->cells) c = {-32.0f, u_mps, 0.0f, 0.0f, 0.0f};
    return g;
  };
  RenderSettings s = quiet_settings();
  s.weather.wind_glyphs = true;
  s.weather.glyph_min_ft = 6000.0;  // the 5000 ft layer (middle 6000 ft): arrows at eye height
  set_weather(nullptr, nullptr);
  const Image none = render(s);
  auto measure = [&](float u_mps, double& blue_minus_red) {
    set_weather(grid_at(u_mps), nullptr);
    const Image im = render(s);
    std::size_t n = 0;
    blue_minus_red = 0.0;
    for (std::size_t i = 0; i < im.rgba.size() / 4; ++i) {
      if (max_channel_diff(im, none, i) <= 24) continue;
      ++n;
      blue_minus_red += channel(im, i, 2) - channel(im, i, 0);
    }
    if (n > 0) blue_minus_red /= static_cast<double>(n);
    return n;
  };
  double slow_hue = 0, fast_hue = 0;
  const std::size_t slow = measure(8.0f, slow_hue);    // 16 kt
  const std::size_t fast = measure(45.0f, fast_hue);   // 87 kt
  EXPECT_GT(slow, 60u);
  EXPECT_GT(fast, slow * 3 / 2) << "faster wind, longer arrows";
  EXPECT_GT(slow_hue, 0.2) << "slow arrows are blue";
  EXPECT_LT(fast_hue, -0.2) << "fast arrows are red";
}

TEST_F(WeatherRender, LensMagnifiesItsRegionAndLeavesTheRestAlone) {
  RenderSettings s = quiet_settings();
  s.weather.intrinsic = true;
  const Image plain = render(s);
  s.weather.lens = true;
  s.weather.lens_x = 0.5;
  s.weather.lens_y = 0.6;
  s.weather.lens_radius = 0.25;
  s.weather.lens_zoom = 2.0;
  const Image lens = render(s);
  const double cx = 0.5 * kW, cy = 0.6 * kH, r = 0.25 * kH;
  double inside_error = 0.0;
  std::size_t inside = 0, outside_changed = 0;
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * kW + static_cast<std::size_t>(x);
      const double d = std::hypot(x + 0.5 - cx, y + 0.5 - cy);
      if (d > r + 4.0) {
        outside_changed += max_channel_diff(lens, plain, i) != 0;
      } else if (d < r - 4.0) {
        // The magnified image: the pixel half as far from the centre.
        const int sx = static_cast<int>(std::floor(cx + (x + 0.5 - cx) / 2.0)), sy = static_cast<int>(std::floor(cy + (y + 0.5 - cy) / 2.0));
        inside_error += max_channel_diff(lens, plain, static_cast<std::size_t>(sy) * kW + static_cast<std::size_t>(sx));
        ++inside;
      }
    }
  }
  EXPECT_EQ(outside_changed, 0u);
  ASSERT_GT(inside, 1000u);
  EXPECT_LT(inside_error / static_cast<double>(inside), 12.0) << "lens pixels are the centre region enlarged";
}

TEST_F(WeatherRender, LegendShowsTheActiveScalesOnly) {
  ASSERT_TRUE(world_->font.has_value());
  const symbology::Box area = symbology::pfd_layout({kW, kH, 1.0}).legend;  // where the renderer puts it
  const WeatherLegendInputs both{true, true};
  WeatherSettings s;
  s.intrinsic = true;
  s.wind_glyphs = true;
  s.highlight = false;
  s.cells = false;
  symbology::Overlay two;
  add_weather_legend(two, s, both, *world_->font, kH, area);
  s.wind_glyphs = false;
  symbology::Overlay one;
  add_weather_legend(one, s, both, *world_->font, kH, area);
  EXPECT_EQ(two.fills.size(), one.fills.size() + 16) << "one more 16-step bar for the arrows' speed scale";
  s.intrinsic = false;
  symbology::Overlay none;
  add_weather_legend(none, s, both, *world_->font, kH, area);
  EXPECT_TRUE(none.fills.empty());
  s.highlight = true;
  symbology::Overlay swatch;
  add_weather_legend(swatch, s, both, *world_->font, kH, area);
  ASSERT_EQ(swatch.fills.size(), 2u);  // panel + the hazard swatch
  EXPECT_EQ(swatch.fills[1].rgba[0], s.hazard_colour[0]);
  // Inside its area, and claimed there.
  ASSERT_EQ(two.claims.size(), 1u);
  const symbology::Box& claimed = two.claims[0].box;
  EXPECT_GE(claimed.x0, area.x0 - 0.01f);
  EXPECT_GE(claimed.y0, area.y0 - 0.01f);
  EXPECT_LE(claimed.x1, area.x1 + 0.01f);
  EXPECT_LE(claimed.y1, area.y1 + 0.01f);
  for (const auto& t : two.texts)
    for (const auto& q : t.quads) EXPECT_TRUE(claimed.contains({q.x0, q.y0}) && claimed.contains({q.x1, q.y1}));
  // Drawn by the renderer with its legend font, in the PFD's free space at the lower right, only when asked.
  world_->renderer->set_legend_font(*world_->font);
  RenderSettings r = quiet_settings();
  r.weather.intrinsic = true;
  const Image without = render(r);
  r.weather.legend = true;
  const Image with = render(r);
  std::size_t in_area = 0, elsewhere = 0;
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * kW + static_cast<std::size_t>(x);
      if (max_channel_diff(with, without, i) == 0) continue;
      (area.contains({static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f}) ? in_area : elsewhere)++;
    }
  }
  EXPECT_GT(in_area, 400u);
  EXPECT_EQ(elsewhere, 0u);
}

TEST_F(WeatherRender, SnapshotWeatherDrawsLikeTheFile) {
  datalink::StateStore store;
  const datalink::SourceId source = store.add_source({"weather:4010", 0, 0.0});
  store.publish_weather_grid(source, world_->weather.grid, Clock::now());
  store.publish_hazards(source, world_->weather.hazards, Clock::now());
  const datalink::StateSnapshot snap = store.snapshot(Clock::now());
  ASSERT_TRUE(snap.weather_grid && snap.hazards);
  const RenderSettings s = weather_gallery_entries(kauai_pose(), RenderSettings{})[0].settings;
  const Image direct = render(s);
  set_weather(snap.weather_grid, snap.hazards);
  const Image via_store = render(s);
  EXPECT_TRUE(compare_images(direct, via_store).matches);
  EXPECT_EQ(direct.rgba, via_store.rgba);
}
