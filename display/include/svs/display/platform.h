// svs/display/platform.h — where GL frames come from: an EGL display, a
// GLES 3.2 context and (for a window) a surface to present to.
//
// The renderer always draws into its own framebuffer objects; a platform only
// supplies the context and, for a window, shows the finished frame. Which EGL
// platform backs it is this class's concern alone (Filament's
// PlatformEGLHeadless habit). No EGL or X11 type leaks from this header.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "svs/core/clock.h"
#include "svs/core/result.h"
#include "svs/display/input_event.h"

namespace svs::display {

enum class PlatformKind {
  kSurfaceless,  // EGL_PLATFORM_SURFACELESS_MESA
  kDevice,       // EGL_EXT_platform_device (first device)
  kX11Window,    // EGL_PLATFORM_X11_KHR, a real window
  kKms,          // EGL_PLATFORM_GBM_KHR on a DRM/KMS connector, page-flipped
};

const char* to_string(PlatformKind kind);

class Platform {
 public:
  virtual ~Platform() = default;
  Platform(const Platform&) = delete;
  Platform& operator=(const Platform&) = delete;

  virtual PlatformKind kind() const = 0;
  // The default framebuffer to present into (0 for a window), or none (headless).
  virtual bool has_window() const = 0;
  // Shows the default framebuffer's contents (eglSwapBuffers); no-op headless.
  virtual Status present() = 0;
  // Handles pending window-system events; false once the user closed the window.
  virtual bool poll_events() { return true; }
  // Keyboard and pointer events gathered by poll_events since the last call.
  virtual std::vector<InputEvent> take_input() { return {}; }
  // X11 window id for tests that read the screen back; 0 when headless.
  virtual std::uint64_t native_window() const { return 0; }
  // When the last present() reached the screen (the KMS page-flip event's
  // vblank time, on Clock's timeline); none where the platform cannot tell.
  virtual std::optional<TimePoint> last_flip_time() const { return std::nullopt; }
  // The surface size a full-screen platform imposes (the KMS mode); none for
  // headless and windows, which take the configured view size.
  virtual std::optional<std::pair<int, int>> screen_size_px() const { return std::nullopt; }

  // GL_VENDOR / GL_RENDERER / GL_VERSION, one line.
  std::string gl_description() const;

 protected:
  Platform() = default;
};

// Headless: surfaceless Mesa first, then the EGL device platform. The error
// names what is missing (no EGL display, no GLES 3.2 context, ...).
Result<std::unique_ptr<Platform>> create_headless_platform();

// A real X11 window of the given size (DISPLAY must point at a server, e.g. Xvfb).
Result<std::unique_ptr<Platform>> create_x11_window_platform(int width_px, int height_px,
                                                             const std::string& title);

// Full screen on a DRM/KMS connector through GBM (no X server or compositor).
struct KmsOptions {
  std::string connector = "auto";  // "auto": the first connected one; else its name, e.g. "HDMI-A-1", "Virtual-1"
  std::string mode;                // "": the connector's preferred mode; "WxH" or "WxH@HZ"
};
// Errors name the usual causes in one line: no DRM device, permission denied
// (the video group), no connected connector, mode not offered (with the
// offered list), DRM master held by another process.
Result<std::unique_ptr<Platform>> create_kms_platform(const KmsOptions& options);

// The X keysym name (InputEvent::key) of a Linux evdev key code (KEY_*), so
// evdev keys drive the same bindings as X11's; nullptr for keys without one.
const char* evdev_key_name(unsigned code);

}  // namespace svs::display
