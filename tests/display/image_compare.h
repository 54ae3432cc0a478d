// Image comparison for golden-image tests: the project's one tolerance,
// svs/display/image_compare.h (also what `svs replay --golden` uses).
#pragma once

#include "svs/display/image_compare.h"

namespace svs::test {

using display::compare_images;
using display::ImageMatch;

// Mean of R, G, B over the image, 0..255.
inline double mean_brightness(const display::Image& image) {
  double sum = 0.0;
  for (std::size_t i = 0; i + 3 < image.rgba.size(); i += 4) {
    sum += image.rgba[i] + image.rgba[i + 1] + image.rgba[i + 2];
  }
  return sum / (3.0 * static_cast<double>(image.rgba.size() / 4));
}

}  // namespace svs::test
