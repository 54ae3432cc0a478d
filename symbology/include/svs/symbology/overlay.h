// svs/symbology/overlay.h — 2D symbology as plain geometry: line segments in
// pixels (origin top-left) grouped by colour. The display draws it last; this
// module never touches GL, so every symbol is testable as numbers.
#pragma once

#include <array>
#include <vector>

namespace svs::symbology {

struct Point {
  float x = 0.0f;
  float y = 0.0f;
};

struct Segment {
  Point a;
  Point b;
};

struct LineGroup {
  std::array<float, 4> rgba{1.0f, 1.0f, 1.0f, 1.0f};
  float width_px = 2.0f;
  std::vector<Segment> segments;
};

struct Overlay {
  std::vector<LineGroup> groups;
  std::size_t segment_count() const {
    std::size_t n = 0;
    for (const auto& g : groups) n += g.segments.size();
    return n;
  }
};

}  // namespace svs::symbology
