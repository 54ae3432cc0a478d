#include "svs/display/capture.h"

#include <OpenImageIO/imageio.h>

namespace svs::display {

Status write_image(const std::string& path, const Image& image) {
  auto out = OIIO::ImageOutput::create(path);
  if (!out) return make_error(ErrorCode::kIo, "no image writer for " + path + ": " + OIIO::geterror());
  const OIIO::ImageSpec spec(image.width, image.height, 4, OIIO::TypeDesc::UINT8);
  if (!out->open(path, spec)) return make_error(ErrorCode::kIo, "cannot open " + path + ": " + out->geterror());
  if (!out->write_image(OIIO::TypeDesc::UINT8, image.rgba.data())) {
    return make_error(ErrorCode::kIo, "cannot write " + path + ": " + out->geterror());
  }
  if (!out->close()) return make_error(ErrorCode::kIo, "cannot close " + path + ": " + out->geterror());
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
