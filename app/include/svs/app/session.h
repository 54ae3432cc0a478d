// The svs program's GL session (platform + renderer) and the symbology font
// sized for the display: what run, render, gallery, replay and bench open.
#pragma once

#include <memory>
#include <string>

#include "svs/core/result.h"
#include "svs/app/config.h"
#include "svs/display/platform.h"
#include "svs/display/renderer.h"
#include "svs/symbology/text.h"

namespace svs::app {

struct Session {
  std::unique_ptr<display::Platform> platform;
  std::unique_ptr<display::Renderer> renderer;
};

// view.width_px x view.height_px within limits::kMaxImagePixels (a one-line error naming the limit).
Status check_image_size(const app::Config& cfg);

// Headless (surfaceless EGL) or an X11 window of the configured size (the
// frame's settings come with each FrameView). The GL description is logged at info level.
// Refuses an image over the size limit before any GL is opened.
Result<Session> open_session(const app::Config& cfg, bool window);

// svs run's session: [display] platform (or run.window) picks headless, an X11
// window or KMS; KMS sets cfg.view to its mode's size (the screen is the view).
Result<Session> open_display_session(app::Config& cfg);

// The symbology's font, rasterised for the display size (18 px at 1024x768).
Result<symbology::Font> load_symbology_font(const app::Config& cfg);

// A command's --config FILE (when given) then --size (when given) over cfg.
Status apply_display_options(app::Config& cfg, const std::string& config_path, const std::string& size);

// --size WIDTHxHEIGHT into cfg.view (each in the config's range); an empty text changes nothing.
Status apply_size_option(app::Config& cfg, const std::string& size);

}  // namespace svs::app
