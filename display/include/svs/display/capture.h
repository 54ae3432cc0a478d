// svs/display/capture.h — writing frames to image files (OpenImageIO).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "svs/core/result.h"

namespace svs::display {

struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;  // top row first, 4 bytes per pixel
};

// Format from the extension (.png, .tif, .exr, ...).
Status write_image(const std::string& path, const Image& image);
Result<Image> read_image_rgba(const std::string& path);

}  // namespace svs::display
