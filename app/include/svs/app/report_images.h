// Report pictures for svs replay (and svs bench): a contact sheet of frames
// with time stamps, and a frame-time plot. Drawn on the CPU into an Image
// with the symbology's B612 glyph atlas, so they need no GL context.
#pragma once

#include <string>
#include <vector>

#include "svs/display/capture.h"
#include "svs/symbology/text.h"

namespace svs::app {

struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
};

// A small raster canvas: fills, lines and text, alpha-blended.
class Canvas {
 public:
  Canvas(int width, int height, Rgb background);
  const display::Image& image() const { return image_; }
  void fill_rect(int x0, int y0, int x1, int y1, Rgb c, float alpha = 1.0f);
  void line(double x0, double y0, double x1, double y1, Rgb c, float alpha = 1.0f);
  // Text whose baseline starts at (x, baseline); anchor as the symbology's.
  void text(const symbology::Font& font, const std::string& s, float x, float baseline, Rgb c,
            symbology::Anchor anchor = symbology::Anchor::kLeft);
  void blit(const display::Image& src, int x, int y);

 private:
  void blend(int x, int y, Rgb c, float alpha);
  display::Image image_;
};

// Box-filtered downscale to width x height.
display::Image downscale(const display::Image& src, int width, int height);

struct SheetFrame {
  display::Image image;  // full-size frame
  std::string label;     // e.g. "t = 42.0 s"
};
// Frames in a grid (columns wide), each scaled to tile_width, labelled under it.
display::Image contact_sheet(const std::vector<SheetFrame>& frames, const symbology::Font& font, int columns,
                             int tile_width, const std::string& title);

struct PlotSeries {
  std::string name;
  std::vector<double> values_ms;  // one per frame
  Rgb colour;
};
// Frame times against frame index, with the period (the deadline) drawn as a line.
display::Image frame_time_plot(const std::vector<PlotSeries>& series, double period_ms, const symbology::Font& font,
                               const std::string& title, int width = 1024, int height = 420);

}  // namespace svs::app
