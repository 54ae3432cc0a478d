#include "svs/display/weather_scales.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace svs::display {

ColourScale weather_scale(WeatherQuantity quantity, const WeatherSettings& s) {
  ColourScale c;
  switch (quantity) {
    case WeatherQuantity::kReflectivity:
      // No green (the terrain's), no magenta (the hazard colour).
      c.title = "Reflectivity";
      c.unit = "dBZ";
      c.min = 0.0;
      c.max = 70.0;
      c.stops = {{5.0, {0.60f, 0.85f, 1.00f}, 0.0f},  {10.0, {0.55f, 0.80f, 1.00f}, 1.0f},
                 {20.0, {0.20f, 0.50f, 0.95f}, 1.0f}, {30.0, {0.10f, 0.80f, 0.85f}, 1.0f},
                 {37.0, {0.95f, 0.92f, 0.25f}, 1.0f}, {45.0, {1.00f, 0.55f, 0.10f}, 1.0f},
                 {55.0, {0.85f, 0.10f, 0.08f}, 1.0f}, {65.0, {0.50f, 0.00f, 0.08f}, 1.0f}};
      c.ticks = {10, 20, 30, 40, 50, 60};
      break;
    case WeatherQuantity::kWindSpeed: {
      c.title = "Wind";
      c.unit = "kt";
      c.min = 0.0;
      c.max = std::max(10.0, s.wind_scale_max_kt);
      const double m = c.max;
      c.stops = {{0.0, {0.10f, 0.25f, 0.95f}, 1.0f},
                 {0.33 * m, {0.25f, 0.75f, 0.95f}, 1.0f},
                 {0.66 * m, {0.98f, 0.85f, 0.25f}, 1.0f},
                 {m, {0.90f, 0.10f, 0.08f}, 1.0f}};
      const double step = m > 60.0 ? 25.0 : 10.0;
      for (double t = 0.0; t <= m + 1e-9; t += step) c.ticks.push_back(t);
      break;
    }
    case WeatherQuantity::kTurbulence:
      c.title = "Turbulence";
      c.unit = "EDR";
      c.min = 0.0;
      c.max = 0.6;
      c.stops = {{0.05, {0.90f, 0.90f, 1.00f}, 0.0f}, {0.10, {0.85f, 0.80f, 1.00f}, 1.0f},
                 {0.30, {0.60f, 0.30f, 0.85f}, 1.0f}, {0.50, {0.30f, 0.00f, 0.45f}, 1.0f}};
      c.ticks = {0.1, 0.2, 0.3, 0.4, 0.5};
      break;
  }
  return c;
}

std::array<float, 4> scale_colour(const ColourScale& scale, double value) {
  const auto& st = scale.stops;
  if (st.empty()) return {0, 0, 0, 0};
  auto rgba = [](const ColourStop& s) { return std::array<float, 4>{s.rgb[0], s.rgb[1], s.rgb[2], s.alpha}; };
  if (value <= st.front().value) return rgba(st.front());
  if (value >= st.back().value) return rgba(st.back());
  for (std::size_t i = 1; i < st.size(); ++i) {
    if (value <= st[i].value) {
      const float t = static_cast<float>((value - st[i - 1].value) / (st[i].value - st[i - 1].value));
      const auto a = rgba(st[i - 1]), b = rgba(st[i]);
      return {a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), a[2] + t * (b[2] - a[2]), a[3] + t * (b[3] - a[3])};
    }
  }
  return rgba(st.back());
}

std::vector<std::uint8_t> weather_lut_rgba(const WeatherSettings& settings, int size) {
  std::vector<std::uint8_t> out;
  out.reserve(static_cast<std::size_t>(size) * 3 * 4);
  for (WeatherQuantity q : {WeatherQuantity::kReflectivity, WeatherQuantity::kWindSpeed, WeatherQuantity::kTurbulence}) {
    const ColourScale scale = weather_scale(q, settings);
    for (int i = 0; i < size; ++i) {
      const double v = scale.min + (scale.max - scale.min) * (i + 0.5) / size;
      for (float c : scale_colour(scale, v)) {
        out.push_back(static_cast<std::uint8_t>(std::lround(std::clamp(c, 0.0f, 1.0f) * 255.0f)));
      }
    }
  }
  return out;
}

namespace {

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, v != std::floor(v) ? "%.1f" : "%.0f", v);
  return buf;
}

}  // namespace

void add_weather_legend(symbology::Overlay& overlay, const WeatherSettings& s, const WeatherLegendInputs& in,
                        const symbology::Font& font, int height_px, const symbology::Box& area) {
  if (!s.enabled || !s.legend) return;
  std::vector<std::pair<ColourScale, std::string>> bars;  // scale, how it is shown
  if (in.grid && s.intrinsic) {
    bars.emplace_back(weather_scale(s.quantity, s),
                      s.slice == WeatherSlice::kColumnMax ? "on the terrain, column max" : "on the terrain, aircraft layer");
  }
  if (in.grid && s.wind_glyphs && !(s.intrinsic && s.quantity == WeatherQuantity::kWindSpeed)) {
    bars.emplace_back(weather_scale(WeatherQuantity::kWindSpeed, s), "arrows: colour, length");
  }
  const bool swatch = s.highlight && (in.grid || in.hazard_cells);
  const bool cells = s.cells && in.hazard_cells && !s.highlight;
  if (bars.empty() && !swatch && !cells) return;

  const float u = static_cast<float>(height_px) / 768.0f;
  const float text_scale = 0.72f * u * 18.0f / static_cast<float>(std::max(1, font.pixel_size()));
  const float line = font.ascender_px() * text_scale * 1.6f;
  const float x0 = 10.0f * u, bar_w = 200.0f * u, bar_h = 11.0f * u, pad = 8.0f * u;
  const float panel_w = bar_w + 2.0f * pad + 24.0f * u;
  float y = 10.0f * u + pad;

  symbology::FillGroup panel{{0.0f, 0.0f, 0.0f, 0.45f}, {}};
  // On their own dark panel: no halo (at a small scale it would swallow the glyphs).
  symbology::TextGroup text{{1.0f, 1.0f, 1.0f, 1.0f}, {}, false};
  symbology::LineGroup ticks{{1.0f, 1.0f, 1.0f, 1.0f}, std::max(1.0f, u), {}, false};
  std::vector<symbology::FillGroup> colours;
  float right = x0 + panel_w;  // grows with the longest label
  auto label = [&](const std::string& t, float x, float baseline) {
    right = std::max(right, x + font.measure(t, text_scale) + pad);
    auto q = font.layout(t, x, baseline, symbology::Anchor::kLeft, text_scale);
    text.quads.insert(text.quads.end(), q.begin(), q.end());
  };
  const float y_top = y - pad;
  for (const auto& [scale, how] : bars) {
    label(scale.title + " (" + scale.unit + "), " + how, x0 + pad, y + font.ascender_px() * text_scale);
    y += line;
    const int steps = 16;  // one overlay draw each: 16 keep the legend cheap
    for (int i = 0; i < steps; ++i) {
      const double v = scale.min + (scale.max - scale.min) * (i + 0.5) / steps;
      auto c = scale_colour(scale, v);
      symbology::FillGroup f{{c[0], c[1], c[2], c[3] < 0.02f ? 0.0f : std::max(c[3], 0.35f)}, {}};
      f.add_rect(x0 + pad + bar_w * static_cast<float>(i) / steps, y, x0 + pad + bar_w * static_cast<float>(i + 1) / steps, y + bar_h);
      colours.push_back(std::move(f));
    }
    for (double t : scale.ticks) {
      const float x = x0 + pad + bar_w * static_cast<float>((t - scale.min) / (scale.max - scale.min));
      ticks.segments.push_back({{x, y + bar_h}, {x, y + bar_h + 3.0f * u}});
      auto q = font.layout(number(t), x, y + bar_h + 4.0f * u + font.ascender_px() * text_scale, symbology::Anchor::kCentre, text_scale);
      text.quads.insert(text.quads.end(), q.begin(), q.end());
    }
    y += bar_h + 6.0f * u + line;
  }
  auto swatch_row = [&](symbology::Rgba rgba, const std::string& t) {
    symbology::FillGroup f{rgba, {}};
    f.add_rect(x0 + pad, y, x0 + pad + 14.0f * u, y + 14.0f * u);
    colours.push_back(std::move(f));
    label(t, x0 + pad + 20.0f * u, y + 7.0f * u + font.ascender_px() * text_scale * 0.5f);
    y += 14.0f * u + 6.0f * u;
  };
  if (swatch) {
    std::string t = "hazard: >= " + number(s.hazard_dbz) + " dBZ";
    if (s.wind_glyphs || s.quantity == WeatherQuantity::kWindSpeed) t += ", >= " + number(s.hazard_wind_kt) + " kt";
    if (s.hazard_growing) t += ", growing cells";
    swatch_row({s.hazard_colour[0], s.hazard_colour[1], s.hazard_colour[2], 1.0f}, t);
  }
  if (cells) swatch_row({1.0f, 1.0f, 1.0f, 0.5f}, "storm cell (outline, base to top)");
  panel.add_rect(x0, y_top, right, y + pad * 0.5f);

  // Into the area's lower right corner, scaled down if it is too big.
  const float natural_w = right - x0, natural_h = y + pad * 0.5f - y_top;
  const float area_w = std::max(1.0f, area.x1 - area.x0), area_h = std::max(1.0f, area.y1 - area.y0);
  const float k = std::min({1.0f, area_w / natural_w, area_h / natural_h});
  const float ox = area.x1 - natural_w * k, oy = area.y1 - natural_h * k;
  const auto place = [&](symbology::Point& p) { p = {ox + (p.x - x0) * k, oy + (p.y - y_top) * k}; };
  for (auto& p : panel.triangles) place(p);
  for (auto& f : colours) for (auto& p : f.triangles) place(p);
  for (auto& seg : ticks.segments) {
    place(seg.a);
    place(seg.b);
  }
  ticks.width_px = std::max(1.0f, ticks.width_px * k);
  for (auto& q : text.quads) {
    symbology::Point a{q.x0, q.y0}, b{q.x1, q.y1};
    place(a);
    place(b);
    q.x0 = a.x;
    q.y0 = a.y;
    q.x1 = b.x;
    q.y1 = b.y;
  }
  overlay.claims.push_back({"weather legend", {ox, oy, ox + natural_w * k, oy + natural_h * k}, false});
  // Fills draw in order: the panel first, then the colours over it.
  overlay.fills.push_back(std::move(panel));
  for (auto& f : colours) overlay.fills.push_back(std::move(f));
  overlay.groups.push_back(std::move(ticks));
  overlay.texts.push_back(std::move(text));
  if (!overlay.atlas) overlay.atlas = font.atlas();
}

}  // namespace svs::display
