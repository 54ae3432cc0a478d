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

namespace {

Result<Session> with_renderer(Result<std::unique_ptr<display::Platform>> platform, const app::Config& cfg) {
  if (!platform) return platform.error();
  spdlog::info("{}: {}", display::to_string((*platform)->kind()), (*platform)->gl_description());
  auto renderer = display::Renderer::create(**platform, static_cast<int>(cfg.view.width_px),
                                            static_cast<int>(cfg.view.height_px));
  if (!renderer) return renderer.error();
  return Session{std::move(*platform), std::move(*renderer)};
}

}  // namespace

Result<Session> open_session(const app::Config& cfg, bool window) {
  if (Status s = check_image_size(cfg); !s) return s.error();
  const int w = static_cast<int>(cfg.view.width_px), h = static_cast<int>(cfg.view.height_px);
  return with_renderer(window ? display::create_x11_window_platform(w, h, "SVS") : display::create_headless_platform(),
                       cfg);
}

Result<Session> open_display_session(app::Config& cfg) {
  const bool kms = cfg.display.platform == DisplayPlatform::kKms;
  if (!kms) return open_session(cfg, cfg.run.window || cfg.display.platform == DisplayPlatform::kX11);
  if (cfg.run.window) {
    return make_error(ErrorCode::kConfig, "--window (run.window) and --kms (display.platform = \"kms\") exclude each other");
  }
  auto platform = display::create_kms_platform({cfg.display.connector, cfg.display.mode});
  if (!platform) return platform.error();
  // Full screen at the panel's resolution: the renderer draws what the mode shows, 1:1.
  const auto [w, h] = *(*platform)->screen_size_px();
  cfg.view.width_px = w;
  cfg.view.height_px = h;
  if (Status s = check_image_size(cfg); !s) return s.error();
  return with_renderer(std::move(platform), cfg);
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
