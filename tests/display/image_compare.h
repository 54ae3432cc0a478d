// Image comparison for golden-image tests (OpenImageIO ImageBufAlgo::compare).
//
// Tolerance: a pixel fails when any channel differs by more than 0.05 (13/255);
// images match when at most 0.5% of pixels fail and the mean error is below
// 0.01. That absorbs rasteriser rounding between Mesa versions, and rejects a
// black frame, a missing layer or a camera turned by a few degrees.
#pragma once

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <ostream>

#include "svs/display/capture.h"

namespace svs::test {

struct ImageMatch {
  double mean_error = 1.0;
  double max_error = 1.0;
  double fail_fraction = 1.0;
  bool matches = false;
};

inline std::ostream& operator<<(std::ostream& os, const ImageMatch& m) {
  return os << "mean error " << m.mean_error << ", max " << m.max_error << ", failing pixels "
            << m.fail_fraction * 100.0 << "%";
}

inline OIIO::ImageBuf to_buf(const display::Image& image) {
  OIIO::ImageSpec spec(image.width, image.height, 4, OIIO::TypeDesc::UINT8);
  OIIO::ImageBuf buf(spec);
  buf.set_pixels(OIIO::ROI::All(), OIIO::TypeDesc::UINT8, image.rgba.data());
  return buf;
}

inline ImageMatch compare_images(const display::Image& a, const display::Image& b) {
  ImageMatch m;
  if (a.width != b.width || a.height != b.height) return m;
  constexpr float kFailThreshold = 0.05f;
  const auto r = OIIO::ImageBufAlgo::compare(to_buf(a), to_buf(b), kFailThreshold, kFailThreshold);
  m.mean_error = r.meanerror;
  m.max_error = r.maxerror;
  m.fail_fraction = static_cast<double>(r.nfail) / (static_cast<double>(a.width) * a.height);
  m.matches = m.fail_fraction <= 0.005 && m.mean_error < 0.01;
  return m;
}

// Mean of R, G, B over the image, 0..255.
inline double mean_brightness(const display::Image& image) {
  double sum = 0.0;
  for (std::size_t i = 0; i + 3 < image.rgba.size(); i += 4) {
    sum += image.rgba[i] + image.rgba[i + 1] + image.rgba[i + 2];
  }
  return sum / (3.0 * static_cast<double>(image.rgba.size() / 4));
}

}  // namespace svs::test
