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
// Writes size bytes as path.partial, every write checked, then renames it to
// path: a reader never sees a truncated file; on an error nothing is left.
Status write_file_atomically(const std::string& path, const void* data, std::size_t size);
Result<Image> read_image_rgba(const std::string& path);

}  // namespace svs::display
