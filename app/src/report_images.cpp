#include "svs/app/report_images.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace svs::app {

Canvas::Canvas(int width, int height, Rgb background) {
  image_.width = width;
  image_.height = height;
  image_.rgba.resize(static_cast<std::size_t>(width) * height * 4);
  for (std::size_t i = 0; i < image_.rgba.size(); i += 4) {
    image_.rgba[i] = background.r;
    image_.rgba[i + 1] = background.g;
    image_.rgba[i + 2] = background.b;
    image_.rgba[i + 3] = 255;
  }
}

void Canvas::blend(int x, int y, Rgb c, float alpha) {
  if (x < 0 || y < 0 || x >= image_.width || y >= image_.height || alpha <= 0.0f) return;
  std::uint8_t* p = &image_.rgba[(static_cast<std::size_t>(y) * image_.width + x) * 4];
  const float a = std::min(alpha, 1.0f);
  p[0] = static_cast<std::uint8_t>(std::lround(p[0] + (c.r - p[0]) * a));
  p[1] = static_cast<std::uint8_t>(std::lround(p[1] + (c.g - p[1]) * a));
  p[2] = static_cast<std::uint8_t>(std::lround(p[2] + (c.b - p[2]) * a));
}

void Canvas::fill_rect(int x0, int y0, int x1, int y1, Rgb c, float alpha) {
  for (int y = std::max(0, y0); y < std::min(image_.height, y1); ++y) {
    for (int x = std::max(0, x0); x < std::min(image_.width, x1); ++x) blend(x, y, c, alpha);
  }
}

// Anti-aliased by sampling along the line with a one-pixel tent.
void Canvas::line(double x0, double y0, double x1, double y1, Rgb c, float alpha) {
  const double len = std::hypot(x1 - x0, y1 - y0);
  const int steps = std::max(1, static_cast<int>(std::ceil(len * 2.0)));
  for (int i = 0; i <= steps; ++i) {
    const double t = static_cast<double>(i) / steps;
    const double x = x0 + (x1 - x0) * t, y = y0 + (y1 - y0) * t;
    const int ix = static_cast<int>(std::floor(x)), iy = static_cast<int>(std::floor(y));
    const double fx = x - ix, fy = y - iy;
    blend(ix, iy, c, static_cast<float>(alpha * (1 - fx) * (1 - fy) * 0.9));
    blend(ix + 1, iy, c, static_cast<float>(alpha * fx * (1 - fy) * 0.9));
    blend(ix, iy + 1, c, static_cast<float>(alpha * (1 - fx) * fy * 0.9));
    blend(ix + 1, iy + 1, c, static_cast<float>(alpha * fx * fy * 0.9));
  }
}

void Canvas::text(const symbology::Font& font, const std::string& s, float x, float baseline, Rgb c,
                  symbology::Anchor anchor) {
  const auto& atlas = *font.atlas();
  if (anchor == symbology::Anchor::kCentre) x -= font.measure(s) / 2.0f;
  if (anchor == symbology::Anchor::kRight) x -= font.measure(s);
  float pen = x;
  for (char ch : s) {
    const symbology::GlyphMetrics* g = font.glyph(ch);
    if (!g) continue;
    const int left = static_cast<int>(std::lround(pen)) + g->bearing_x_px;
    const int top = static_cast<int>(std::lround(baseline)) - g->bearing_y_px;
    for (int gy = 0; gy < g->height_px; ++gy) {
      for (int gx = 0; gx < g->width_px; ++gx) {
        const std::uint8_t cov = atlas.coverage[static_cast<std::size_t>(g->atlas_y + gy) * atlas.width_px + g->atlas_x + gx];
        blend(left + gx, top + gy, c, cov / 255.0f);
      }
    }
    pen += g->advance_px;
  }
}

void Canvas::blit(const display::Image& src, int x, int y) {
  for (int sy = 0; sy < src.height; ++sy) {
    const int dy = y + sy;
    if (dy < 0 || dy >= image_.height) continue;
    for (int sx = 0; sx < src.width; ++sx) {
      const int dx = x + sx;
      if (dx < 0 || dx >= image_.width) continue;
      const std::uint8_t* s = &src.rgba[(static_cast<std::size_t>(sy) * src.width + sx) * 4];
      std::uint8_t* d = &image_.rgba[(static_cast<std::size_t>(dy) * image_.width + dx) * 4];
      d[0] = s[0];
      d[1] = s[1];
      d[2] = s[2];
      d[3] = 255;
    }
  }
}

display::Image downscale(const display::Image& src, int width, int height) {
  display::Image out;
  out.width = width;
  out.height = height;
  out.rgba.resize(static_cast<std::size_t>(width) * height * 4);
  for (int y = 0; y < height; ++y) {
    const int sy0 = y * src.height / height, sy1 = std::max(sy0 + 1, (y + 1) * src.height / height);
    for (int x = 0; x < width; ++x) {
      const int sx0 = x * src.width / width, sx1 = std::max(sx0 + 1, (x + 1) * src.width / width);
      unsigned sum[4] = {0, 0, 0, 0};
      for (int sy = sy0; sy < sy1; ++sy) {
        for (int sx = sx0; sx < sx1; ++sx) {
          const std::uint8_t* p = &src.rgba[(static_cast<std::size_t>(sy) * src.width + sx) * 4];
          for (int c = 0; c < 4; ++c) sum[c] += p[c];
        }
      }
      const unsigned n = static_cast<unsigned>((sy1 - sy0) * (sx1 - sx0));
      for (int c = 0; c < 4; ++c) out.rgba[(static_cast<std::size_t>(y) * width + x) * 4 + c] = static_cast<std::uint8_t>(sum[c] / n);
    }
  }
  return out;
}

display::Image contact_sheet(const std::vector<SheetFrame>& frames, const symbology::Font& font, int columns,
                             int tile_width, const std::string& title) {
  const int gap = 8;
  const int label_h = static_cast<int>(std::ceil(font.pixel_size() * 1.6));
  const int aspect_h = frames.empty() || frames[0].image.width == 0
                           ? tile_width * 3 / 4
                           : tile_width * frames[0].image.height / frames[0].image.width;
  const int rows = (static_cast<int>(frames.size()) + columns - 1) / columns;
  const int title_h = label_h + gap;
  Canvas c(gap + columns * (tile_width + gap), title_h + gap + rows * (aspect_h + label_h + gap), {24, 26, 30});
  c.text(font, title, static_cast<float>(gap), static_cast<float>(gap + font.ascender_px()), {235, 235, 235});
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const int col = static_cast<int>(i) % columns, row = static_cast<int>(i) / columns;
    const int x = gap + col * (tile_width + gap);
    const int y = title_h + gap + row * (aspect_h + label_h + gap);
    c.blit(downscale(frames[i].image, tile_width, aspect_h), x, y);
    c.text(font, frames[i].label, static_cast<float>(x + 2), static_cast<float>(y + aspect_h + 4) + font.ascender_px(),
           {220, 220, 220});
  }
  return c.image();
}

display::Image frame_time_plot(const std::vector<PlotSeries>& series, double period_ms, const symbology::Font& font,
                               const std::string& title, int width, int height) {
  Canvas c(width, height, {250, 250, 250});
  const double left = 64, right = width - 16.0, top = font.pixel_size() * 3.4, bottom = height - 40.0;
  std::size_t n = 1;
  double vmax = period_ms * 1.5;
  for (const PlotSeries& s : series) {
    n = std::max(n, s.values_ms.size());
    for (double v : s.values_ms) vmax = std::max(vmax, v);
  }
  // A round axis maximum: 1, 2 or 5 times a power of ten above the data.
  const double mag = std::pow(10.0, std::floor(std::log10(vmax)));
  double axis = mag;
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    if (m * mag >= vmax * 1.05) {
      axis = m * mag;
      break;
    }
  }
  const auto X = [&](double i) { return left + (right - left) * i / std::max<double>(1.0, static_cast<double>(n - 1)); };
  const auto Y = [&](double v) { return bottom - (bottom - top) * std::min(v, axis) / axis; };
  c.text(font, title, static_cast<float>(left), static_cast<float>(font.ascender_px() + 6), {20, 20, 20});
  for (int k = 0; k <= 5; ++k) {
    const double v = axis * k / 5.0;
    c.line(left, Y(v), right, Y(v), {200, 200, 200});
    char label[32];
    std::snprintf(label, sizeof label, "%.0f", v);
    c.text(font, label, static_cast<float>(left - 6), static_cast<float>(Y(v) + font.ascender_px() / 2), {60, 60, 60},
           symbology::Anchor::kRight);
  }
  c.text(font, "ms", 6.0f, static_cast<float>(top - 4.0), {60, 60, 60});
  c.text(font, "frame", static_cast<float>((left + right) / 2.0), static_cast<float>(height - 6), {60, 60, 60},
         symbology::Anchor::kCentre);
  char frames_label[32];
  std::snprintf(frames_label, sizeof frames_label, "%zu", n - 1);
  c.text(font, "0", static_cast<float>(left), static_cast<float>(bottom + font.ascender_px() + 6), {60, 60, 60});
  c.text(font, frames_label, static_cast<float>(right), static_cast<float>(bottom + font.ascender_px() + 6), {60, 60, 60},
         symbology::Anchor::kRight);
  c.line(left, top, left, bottom, {40, 40, 40});
  c.line(left, bottom, right, bottom, {40, 40, 40});
  // The deadline.
  c.line(left, Y(period_ms), right, Y(period_ms), {210, 40, 40});
  char deadline[48];
  std::snprintf(deadline, sizeof deadline, "deadline %.1f ms", period_ms);
  c.text(font, deadline, static_cast<float>(right - 4), static_cast<float>(Y(period_ms) - 4), {210, 40, 40},
         symbology::Anchor::kRight);
  float legend_x = static_cast<float>(right);
  for (auto it = series.rbegin(); it != series.rend(); ++it) {
    const PlotSeries& s = *it;
    for (std::size_t i = 1; i < s.values_ms.size(); ++i) {
      c.line(X(static_cast<double>(i - 1)), Y(s.values_ms[i - 1]), X(static_cast<double>(i)), Y(s.values_ms[i]), s.colour);
    }
    c.text(font, s.name, legend_x, static_cast<float>(top - 8.0), s.colour, symbology::Anchor::kRight);
    legend_x -= font.measure(s.name) + 20.0f;
  }
  return c.image();
}

}  // namespace svs::app
