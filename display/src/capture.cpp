#include "svs/display/capture.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <vector>

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

namespace svs::display {

Status write_image(const std::string& path, const Image& image) {
  // Encoded in memory, then written with every write checked: OIIO's own file
  // output does not report a full disk (a truncated PNG and success). The file
  // appears under its name only when complete (written as NAME.partial, renamed).
  std::vector<unsigned char> encoded;
  OIIO::Filesystem::IOVecOutput memory(encoded);
  auto out = OIIO::ImageOutput::create(path, &memory);
  if (!out) return make_error(ErrorCode::kIo, "no image writer for " + path + ": " + OIIO::geterror());
  const OIIO::ImageSpec spec(image.width, image.height, 4, OIIO::TypeDesc::UINT8);
  if (!out->open(path, spec)) return make_error(ErrorCode::kIo, "cannot encode " + path + ": " + out->geterror());
  if (!out->write_image(OIIO::TypeDesc::UINT8, image.rgba.data())) {
    return make_error(ErrorCode::kIo, "cannot encode " + path + ": " + out->geterror());
  }
  if (!out->close()) return make_error(ErrorCode::kIo, "cannot encode " + path + ": " + out->geterror());
  return write_file_atomically(path, encoded.data(), encoded.size());
}

Status write_file_atomically(const std::string& path, const void* data, std::size_t size) {
  const std::string partial = path + ".partial";
  std::FILE* f = std::fopen(partial.c_str(), "wb");
  if (f == nullptr) return make_error(ErrorCode::kIo, "cannot create " + partial + ": " + std::strerror(errno));
  errno = 0;
  const bool written = std::fwrite(data, 1, size, f) == size && std::fflush(f) == 0;
  const int write_errno = errno;
  const bool closed = std::fclose(f) == 0;
  if (!written || !closed) {
    std::remove(partial.c_str());
    return make_error(ErrorCode::kIo, "cannot write " + path + ": " +
                                          (write_errno != 0 ? std::strerror(write_errno) : "write error") + " (nothing left behind)");
  }
  if (std::rename(partial.c_str(), path.c_str()) != 0) {
    const int e = errno;
    std::remove(partial.c_str());
    return make_error(ErrorCode::kIo, "cannot rename " + partial + " to " + path + ": " + std::strerror(e));
  }
  return {};
}

Result<Image> read_image_rgba(const std::string& path) {
  auto in = OIIO::ImageInput::open(path);
  if (!in) return make_error(ErrorCode::kIo, "cannot read image " + path + ": " + OIIO::geterror());
  const OIIO::ImageSpec& spec = in->spec();
  Image image;
  image.width = spec.width;
  image.height = spec.height;
  image.rgba.assign(static_cast<std::size_t>(spec.width) * static_cast<std::size_t>(spec.height) * 4, 255);
  const int channels = std::min(spec.nchannels, 4);
  if (!in->read_image(0, 0, 0, channels, OIIO::TypeDesc::UINT8, image.rgba.data(), 4)) {
    return make_error(ErrorCode::kIo, "cannot decode image " + path + ": " + in->geterror());
  }
  return image;
}

}  // namespace svs::display
