#include "svs/app/session.h"

#include <algorithm>
#include <cmath>

#include <spdlog/spdlog.h>

#include "svs/core/limits.h"
#include "svs/symbology/pfd.h"

namespace svs::app {

Status check_image_size(const app::Config& cfg) {
  if (cfg.view.width_px * cfg.view.height_px > limits::kMaxImagePixels) {
    return make_error(ErrorCode::kConfig, "image " + std::to_string(cfg.view.width_px) + "x" +
                                              std::to_string(cfg.view.height_px) + " is over the image size limit of " +
                                              std::to_string(limits::kMaxImagePixels) + " pixels (e.g. 4096x4096)");
  }
  return {};
}

Result<Session> open_session(const app::Config& cfg, bool window) {
  if (Status s = check_image_size(cfg); !s) return s.error();
  const int w = static_cast<int>(cfg.view.width_px), h = static_cast<int>(cfg.view.height_px);
  auto platform = window ? display::create_x11_window_platform(w, h, "SVS") : display::create_headless_platform();
  if (!platform) return platform.error();
  spdlog::info("{}: {}", display::to_string((*platform)->kind()), (*platform)->gl_description());
  auto renderer = display::Renderer::create(**platform, w, h);
  if (!renderer) return renderer.error();
  return Session{std::move(*platform), std::move(*renderer)};
}

Result<symbology::Font> load_symbology_font(const app::Config& cfg) {
  const symbology::PfdLayout layout =
      symbology::pfd_layout({static_cast<int>(cfg.view.width_px), static_cast<int>(cfg.view.height_px), 800.0});
  return symbology::Font::load(symbology::kDefaultFontPath, std::max(8, static_cast<int>(std::lround(18.0 * layout.unit))));
}

Status apply_display_options(app::Config& cfg, const std::string& config_path, const std::string& size) {
  if (!config_path.empty()) {
    if (Status s = app::load_config_file(config_path, cfg); !s) return s;
  }
  return apply_size_option(cfg, size);
}

Status apply_size_option(app::Config& cfg, const std::string& size) {
  if (size.empty()) return {};
  const auto x = size.find('x');
  app::Config sized = cfg;
  if (x != std::string::npos && app::set_config_value(sized, "view.width_px", size.substr(0, x)) &&
      app::set_config_value(sized, "view.height_px", size.substr(x + 1))) {
    cfg = std::move(sized);
    return {};
  }
  return make_error(ErrorCode::kConfig, "--size: expected WIDTHxHEIGHT with each in [16, 8192], got '" + size + "'");
}

}  // namespace svs::app
