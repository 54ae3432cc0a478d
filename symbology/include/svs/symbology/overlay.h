// svs/symbology/overlay.h — 2D symbology as plain geometry in pixels (origin
// top-left): line groups, filled triangles and text quads, each grouped by
// colour, plus the glyph atlas the text quads sample. The display draws it last;
// this module never touches GL, so every symbol is testable as numbers.
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace svs::symbology {

using Rgba = std::array<float, 4>;

struct Point {
  float x = 0.0f;
  float y = 0.0f;
};

struct Box {
  float x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool contains(Point p) const { return p.x >= x0 && p.x <= x1 && p.y >= y0 && p.y <= y1; }
  // Overlap by more than tolerance_px on both axes (boxes that touch do not).
  bool overlaps(const Box& o, float tolerance_px = 0.5f) const {
    return std::min(x1, o.x1) - std::max(x0, o.x0) > tolerance_px && std::min(y1, o.y1) - std::max(y0, o.y0) > tolerance_px;
  }
};

// The box one element of the symbology takes on screen, for the layout check
// (tests/symbology: no two instruments' claims overlap, none leaves the
// screen). Fixed elements claim where they are: an instrument, its readouts,
// labels, bugs and its failure flag under one owner; a caution under its own.
// Conformal ones (pitch ladder, horizon marks, FPM) move with the view by design
// and are marked so: they cross the fixed ones, over their halos.
struct Claim {
  std::string owner;
  Box box;
  bool conformal = false;
};

struct Segment {
  Point a;
  Point b;
};

struct LineGroup {
  Rgba rgba{1.0f, 1.0f, 1.0f, 1.0f};
  float width_px = 2.0f;
  std::vector<Segment> segments;
  bool halo = true;  // drawn over the Overlay's halo (below); false for dark lines
};

// Filled shapes as triangles (three points each): tape backgrounds, pointers,
// readout boxes. Drawn before lines and text.
struct FillGroup {
  Rgba rgba{0.0f, 0.0f, 0.0f, 0.5f};
  std::vector<Point> triangles;  // size is a multiple of 3
  // Symbols (pointers, the course arrow) are outlined by the halo along their
  // triangles' edges; backgrounds (tapes, readout boxes, reversion) are not.
  bool halo = false;
  void add_rect(float x0, float y0, float x1, float y1) {
    triangles.insert(triangles.end(), {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y0}, {x1, y1}, {x0, y1}});
  }
};

// An 8-bit coverage bitmap holding every glyph of a font (row 0 at the top).
struct GlyphAtlas {
  int width_px = 0;
  int height_px = 0;
  std::vector<std::uint8_t> coverage;  // width_px * height_px
};

// One glyph on screen: a pixel rectangle and the atlas rectangle it samples
// (texture coordinates in [0, 1], v down like the bitmap).
struct GlyphQuad {
  float x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  float u0 = 0, v0 = 0, u1 = 0, v1 = 0;
};

struct TextGroup {
  Rgba rgba{1.0f, 1.0f, 1.0f, 1.0f};
  std::vector<GlyphQuad> quads;
  bool halo = true;
};

// The dark outline under every symbol and glyph that asks for one (AC 25-11B:
// a symbol keeps its contrast over snow, haze, sky and sea alike). The display
// draws it in the overlay pass: each line widened by width_px on both sides and
// its ends extended, each filled symbol's edges, each glyph's coverage dilated
// by width_px (the glyph quads carry a margin of kGlyphMarginPx for it).
struct Halo {
  Rgba rgba{0.0f, 0.0f, 0.0f, 1.0f};
  float width_px = 1.0f;  // 0: no halo
};
inline constexpr float kGlyphMarginPx = 2.0f;

struct Overlay {
  std::vector<FillGroup> fills;
  std::vector<LineGroup> groups;
  std::vector<TextGroup> texts;
  std::shared_ptr<const GlyphAtlas> atlas;  // what the text quads sample; null when there is no text
  Halo halo;
  std::vector<Claim> claims;

  std::size_t segment_count() const {
    std::size_t n = 0;
    for (const auto& g : groups) n += g.segments.size();
    return n;
  }
  std::size_t glyph_count() const {
    std::size_t n = 0;
    for (const auto& t : texts) n += t.quads.size();
    return n;
  }
};

}  // namespace svs::symbology
