#include "svs/display/image_compare.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace svs::display {

std::ostream& operator<<(std::ostream& os, const ImageMatch& m) {
  if (!m.same_size) return os << "sizes differ";
  return os << "mean error " << m.mean_error << ", max " << m.max_error << ", failing pixels " << m.fail_fraction * 100.0 << "%";
}

ImageMatch compare_images(const Image& a, const Image& b, const ImageTolerance& tolerance) {
  ImageMatch m;
  if (a.width != b.width || a.height != b.height || a.rgba.size() != b.rgba.size() || a.rgba.empty()) return m;
  m.same_size = true;
  // Integer threshold: a channel fails above 0.05 of full scale, as OIIO's compare did.
  const int threshold = static_cast<int>(std::floor(tolerance.pixel_threshold * 255.0 + 1e-9));
  std::uint64_t sum = 0, failed = 0;
  int max_diff = 0;
  const std::size_t pixels = a.rgba.size() / 4;
  for (std::size_t p = 0; p < pixels; ++p) {
    int worst = 0;
    for (int c = 0; c < 3; ++c) {
      const int d = std::abs(static_cast<int>(a.rgba[p * 4 + c]) - static_cast<int>(b.rgba[p * 4 + c]));
      sum += static_cast<std::uint64_t>(d);
      worst = std::max(worst, d);
    }
    max_diff = std::max(max_diff, worst);
    failed += worst > threshold;
  }
  m.mean_error = static_cast<double>(sum) / (3.0 * 255.0 * static_cast<double>(pixels));
  m.max_error = max_diff / 255.0;
  m.fail_fraction = static_cast<double>(failed) / static_cast<double>(pixels);
  m.matches = m.fail_fraction <= tolerance.max_fail_fraction && m.mean_error < tolerance.max_mean_error;
  return m;
}

Image amplified_difference(const Image& a, const Image& b, float gain) {
  Image out;
  out.width = std::min(a.width, b.width);
  out.height = std::min(a.height, b.height);
  out.rgba.assign(static_cast<std::size_t>(out.width) * out.height * 4, 255);
  for (int y = 0; y < out.height; ++y) {
    for (int x = 0; x < out.width; ++x) {
      const std::size_t o = (static_cast<std::size_t>(y) * out.width + x) * 4;
      const std::size_t ia = (static_cast<std::size_t>(y) * a.width + x) * 4;
      const std::size_t ib = (static_cast<std::size_t>(y) * b.width + x) * 4;
      for (int c = 0; c < 3; ++c) {
        const float d = std::fabs(static_cast<float>(a.rgba[ia + c]) - static_cast<float>(b.rgba[ib + c])) * gain;
        out.rgba[o + c] = static_cast<std::uint8_t>(std::min(255.0f, d));
      }
    }
  }
  return out;
}

Image side_by_side(const Image& a, const Image& b, const Image& diff) {
  const Image* parts[] = {&a, &b, &diff};
  Image out;
  for (const Image* p : parts) {
    out.width += p->width;
    out.height = std::max(out.height, p->height);
  }
  out.rgba.assign(static_cast<std::size_t>(out.width) * out.height * 4, 0);
  for (std::size_t i = 3; i < out.rgba.size(); i += 4) out.rgba[i] = 255;
  int x0 = 0;
  for (const Image* p : parts) {
    for (int y = 0; y < p->height; ++y) {
      std::copy_n(p->rgba.begin() + static_cast<std::ptrdiff_t>(static_cast<std::size_t>(y) * p->width * 4),
                  static_cast<std::size_t>(p->width) * 4,
                  out.rgba.begin() + static_cast<std::ptrdiff_t>((static_cast<std::size_t>(y) * out.width + x0) * 4));
    }
    x0 += p->width;
  }
  return out;
}

}  // namespace svs::display
