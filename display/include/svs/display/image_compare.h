// svs/display/image_compare.h — the project's one image tolerance, used by the
// golden-image tests and by `svs replay --golden` (replay-driven CI).
//
// A pixel fails when any of R, G, B differs by more than 0.05 (13/255); two
// images match when at most 0.5 % of the pixels fail and the mean error is below
// 0.01. docs/replay-ci.md gives the measurement behind it (the same frames with
// llvmpipe on 1 and 2 threads, and between Mesa builds): that absorbs rasteriser
// rounding and rejects a black frame, a missing layer or a view turned by 2°.
#pragma once

#include <ostream>

#include "svs/display/capture.h"

namespace svs::display {

struct ImageTolerance {
  double pixel_threshold = 0.05;   // a channel difference above this fails the pixel
  double max_fail_fraction = 0.005;
  double max_mean_error = 0.01;
};

struct ImageMatch {
  double mean_error = 1.0;     // mean over R, G, B of |a - b|, 0..1
  double max_error = 1.0;
  double fail_fraction = 1.0;  // share of pixels over the threshold
  bool same_size = false;
  bool matches = false;
};

std::ostream& operator<<(std::ostream& os, const ImageMatch& m);

// Alpha is ignored: every frame is opaque, and OIIO would premultiply on read.
ImageMatch compare_images(const Image& a, const Image& b, const ImageTolerance& tolerance = {});

// |a - b| per channel times gain (clamped), opaque: where and how much two frames differ.
Image amplified_difference(const Image& a, const Image& b, float gain = 8.0f);

// a | b | diff side by side (the report's picture); diff is usually amplified_difference(a, b).
Image side_by_side(const Image& a, const Image& b, const Image& diff);

}  // namespace svs::display
