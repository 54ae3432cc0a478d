// Full screen on a DRM/KMS connector: EGL on GBM (EGL_PLATFORM_GBM_KHR), each
// frame page-flipped with drmModePageFlip and waited for, as embedded displays
// present (Qt EGLFS, Kodi, kmscube's drm-legacy.c). The flip event's
// timestamp is the vblank the frame went out on: the photon time the timing
// files report. Keys come from evdev (/dev/input/event*), read directly.
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GLES3/gl32.h>
#include <drm_fourcc.h>
#include <fcntl.h>
#include <gbm.h>
#include <glob.h>
#include <linux/input.h>
#include <poll.h>
#include <sys/ioctl.h>
#include <unistd.h>
#include <xf86drm.h>
#include <xf86drmMode.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <utility>
#include <vector>

#include "platform/egl_common.h"
#include "svs/display/platform.h"

namespace svs::display {
namespace {

constexpr std::uint32_t kFormat = GBM_FORMAT_XRGB8888;
constexpr int kFlipTimeoutMs = 2000;  // a flip event later than this means the display is gone

Error kms_error(const std::string& what) { return make_error(ErrorCode::kPlatform, what); }

std::string connector_name(const drmModeConnector& c) {
  const char* type = drmModeGetConnectorTypeName(c.connector_type);
  return std::string(type != nullptr ? type : "Unknown") + "-" + std::to_string(c.connector_type_id);
}

// Rounded refresh in Hz from the timings (vrefresh is 0 for some drivers).
int refresh_hz(const drmModeModeInfo& m) {
  if (m.htotal == 0 || m.vtotal == 0) return static_cast<int>(m.vrefresh);
  return static_cast<int>(std::lround(m.clock * 1000.0 / (static_cast<double>(m.htotal) * m.vtotal)));
}

std::string mode_name(const drmModeModeInfo& m) {
  return std::to_string(m.hdisplay) + "x" + std::to_string(m.vdisplay) + "@" + std::to_string(refresh_hz(m));
}

struct ModeRequest {
  int width = 0, height = 0, hz = 0;  // width 0: preferred; hz 0: any
};

Result<ModeRequest> parse_mode(const std::string& text) {
  ModeRequest r;
  if (text.empty()) return r;
  char tail = 0;
  const int n = std::sscanf(text.c_str(), "%dx%d@%d%c", &r.width, &r.height, &r.hz, &tail);
  if ((n == 2 && text.find('@') == std::string::npos) || n == 3) {
    if (r.width > 0 && r.height > 0 && r.hz >= 0) return r;
  }
  return kms_error("--mode: expected WIDTHxHEIGHT or WIDTHxHEIGHT@HZ, got '" + text + "'");
}

// The connector's mode as asked: the preferred one (else the first) by default.
Result<drmModeModeInfo> choose_mode(const drmModeConnector& c, const ModeRequest& want) {
  if (want.width == 0) {
    for (int i = 0; i < c.count_modes; ++i) {
      if ((c.modes[i].type & DRM_MODE_TYPE_PREFERRED) != 0) return c.modes[i];
    }
    return c.modes[0];
  }
  for (int i = 0; i < c.count_modes; ++i) {
    const drmModeModeInfo& m = c.modes[i];
    if (m.hdisplay == want.width && m.vdisplay == want.height && (want.hz == 0 || refresh_hz(m) == want.hz)) return m;
  }
  std::string offered;
  for (int i = 0; i < c.count_modes; ++i) {
    const std::string name = mode_name(c.modes[i]);
    if (offered.find(name) == std::string::npos) offered += (offered.empty() ? "" : ", ") + name;
  }
  return kms_error("mode " + std::to_string(want.width) + "x" + std::to_string(want.height) +
                   (want.hz != 0 ? "@" + std::to_string(want.hz) : "") + " not offered by " + connector_name(c) +
                   "; it offers: " + offered);
}

// A CRTC that can drive the connector: its current encoder's, else any its encoders allow.
std::uint32_t find_crtc(int fd, const drmModeRes& res, const drmModeConnector& c) {
  if (drmModeEncoder* enc = c.encoder_id != 0 ? drmModeGetEncoder(fd, c.encoder_id) : nullptr) {
    const std::uint32_t crtc = enc->crtc_id;
    drmModeFreeEncoder(enc);
    if (crtc != 0) return crtc;
  }
  for (int e = 0; e < c.count_encoders; ++e) {
    drmModeEncoder* enc = drmModeGetEncoder(fd, c.encoders[e]);
    if (enc == nullptr) continue;
    for (int i = 0; i < res.count_crtcs; ++i) {
      if ((enc->possible_crtcs & (1u << i)) != 0) {
        drmModeFreeEncoder(enc);
        return res.crtcs[i];
      }
    }
    drmModeFreeEncoder(enc);
  }
  return 0;
}

struct Output {
  int fd = -1;
  std::string path;
  std::uint32_t connector_id = 0;
  std::string connector;
  std::uint32_t crtc_id = 0;
  drmModeModeInfo mode{};
};

// Opens the first /dev/dri/card* with a connector as asked. The error is the
// most telling one met (permission, no connector, mode) when none fits.
Result<Output> open_output(const KmsOptions& options, const ModeRequest& want) {
  glob_t found{};
  const int g = glob("/dev/dri/card*", 0, nullptr, &found);
  std::vector<std::string> cards(found.gl_pathv, found.gl_pathv + (g == 0 ? found.gl_pathc : 0));
  globfree(&found);
  if (cards.empty()) {
    return kms_error("no DRM device: no /dev/dri/card* (no KMS driver loaded, or not a board with a display)");
  }
  std::optional<Error> first_error;
  std::vector<std::string> connected;
  for (const std::string& path : cards) {
    const int fd = open(path.c_str(), O_RDWR | O_CLOEXEC);
    if (fd < 0) {
      const int err = errno;
      if (!first_error) {
        first_error = err == EACCES || err == EPERM
                          ? kms_error("permission denied opening " + path +
                                      ": add the user to the video group (usermod -aG video USER, then log in again)")
                          : kms_error("cannot open " + path + ": " + std::strerror(err));
      }
      continue;
    }
    drmModeRes* res = drmModeGetResources(fd);
    if (res == nullptr) {  // a render-only device: no KMS
      close(fd);
      continue;
    }
    for (int i = 0; i < res->count_connectors; ++i) {
      drmModeConnector* c = drmModeGetConnector(fd, res->connectors[i]);
      if (c == nullptr) continue;
      const std::string name = connector_name(*c);
      const bool usable = c->connection == DRM_MODE_CONNECTED && c->count_modes > 0;
      if (usable) connected.push_back(name);
      if (usable && (options.connector == "auto" || options.connector == name)) {
        auto mode = choose_mode(*c, want);
        const std::uint32_t crtc = find_crtc(fd, *res, *c);
        const std::uint32_t id = c->connector_id;
        drmModeFreeConnector(c);
        if (mode && crtc != 0) {
          drmModeFreeResources(res);
          return Output{fd, path, id, name, crtc, *mode};
        }
        first_error = mode ? kms_error("no CRTC can drive " + name + " on " + path) : mode.error();
        continue;
      }
      drmModeFreeConnector(c);
    }
    drmModeFreeResources(res);
    close(fd);
  }
  if (first_error) return *first_error;
  if (connected.empty()) return kms_error("no connected connector on " + cards.front() + " (is a display plugged in?)");
  std::string names;
  for (const auto& n : connected) names += (names.empty() ? "" : ", ") + n;
  return kms_error("connector " + options.connector + " is not connected; connected: " + names);
}

// Keyboards among /dev/input/event*, non-blocking. Not being in the input
// group costs the keys, not the display: the reason is returned to warn with.
std::vector<int> open_keyboards(std::string& warning) {
  std::vector<int> fds;
  glob_t found{};
  if (glob("/dev/input/event*", 0, nullptr, &found) != 0) {
    globfree(&found);
    warning = "no keyboard: no /dev/input/event*";
    return fds;
  }
  bool denied = false;
  for (std::size_t i = 0; i < found.gl_pathc; ++i) {
    const int fd = open(found.gl_pathv[i], O_RDONLY | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0) {
      denied |= errno == EACCES || errno == EPERM;
      continue;
    }
    // A keyboard reports EV_KEY with letter keys (mice report buttons only).
    unsigned long keys[(KEY_MAX + 1) / (8 * sizeof(unsigned long)) + 1] = {};
    const bool is_keyboard = ioctl(fd, EVIOCGBIT(EV_KEY, sizeof keys), keys) >= 0 &&
                             (keys[KEY_Q / (8 * sizeof(unsigned long))] >> (KEY_Q % (8 * sizeof(unsigned long))) & 1u) != 0;
    if (is_keyboard) {
      fds.push_back(fd);
    } else {
      close(fd);
    }
  }
  globfree(&found);
  if (fds.empty()) {
    warning = denied ? "no keyboard: permission denied on /dev/input/event* (add the user to the input group)"
                     : "no keyboard among /dev/input/event*";
  }
  return fds;
}

class KmsPlatform final : public Platform {
 public:
  KmsPlatform(Output output, gbm_device* gbm, gbm_surface* surface, EGLDisplay display, EGLContext context,
              EGLSurface egl_surface, drmModeCrtc* saved_crtc, std::vector<int> keyboards)
      : out_(std::move(output)), gbm_(gbm), gbm_surface_(surface), display_(display), context_(context),
        egl_surface_(egl_surface), saved_crtc_(saved_crtc), keyboards_(std::move(keyboards)) {}

  ~KmsPlatform() override {
    // Give the screen back as it was (the console's framebuffer), then tear down.
    if (saved_crtc_ != nullptr) {
      if (saved_crtc_->mode_valid) {
        drmModeSetCrtc(out_.fd, saved_crtc_->crtc_id, saved_crtc_->buffer_id, saved_crtc_->x, saved_crtc_->y,
                       &out_.connector_id, 1, &saved_crtc_->mode);
      }
      drmModeFreeCrtc(saved_crtc_);
    }
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (shown_ != nullptr) gbm_surface_release_buffer(gbm_surface_, shown_);
    eglDestroySurface(display_, egl_surface_);
    eglDestroyContext(display_, context_);
    eglTerminate(display_);
    eglReleaseThread();
    gbm_surface_destroy(gbm_surface_);  // its bos' user data (our FBs) are removed with them
    gbm_device_destroy(gbm_);
    for (int fd : keyboards_) close(fd);
    close(out_.fd);
  }

  PlatformKind kind() const override { return PlatformKind::kKms; }
  bool has_window() const override { return true; }
  std::optional<TimePoint> last_flip_time() const override { return last_flip_; }
  std::optional<std::pair<int, int>> screen_size_px() const override {
    return std::pair<int, int>{out_.mode.hdisplay, out_.mode.vdisplay};
  }

  // Sets the mode with the first buffer (black): every later present() is a
  // page flip, so frames flipped can be compared with frames rendered.
  Status set_mode() {
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    auto fb = swap_and_lock();
    if (!fb) return fb.error();
    if (drmModeSetCrtc(out_.fd, out_.crtc_id, *fb, 0, 0, &out_.connector_id, 1, &out_.mode) != 0) {
      const int err = errno;
      return kms_error("drmModeSetCrtc " + mode_name(out_.mode) + " on " + out_.connector + ": " + std::strerror(err) +
                       (err == EACCES || err == EPERM ? " (another process holds DRM master)" : ""));
    }
    std::fprintf(stderr, "svs: KMS %s on %s (%s, CRTC %u)\n", mode_name(out_.mode).c_str(), out_.connector.c_str(),
                 out_.path.c_str(), out_.crtc_id);
    return {};
  }

  Status present() override {
    auto fb = swap_and_lock();
    if (!fb) return fb.error();
    flip_pending_ = true;
    if (drmModePageFlip(out_.fd, out_.crtc_id, *fb, DRM_MODE_PAGE_FLIP_EVENT, this) != 0) {
      const int err = errno;
      flip_pending_ = false;
      gbm_surface_release_buffer(gbm_surface_, locked_);  // never shown: GBM may reuse it
      locked_ = nullptr;
      return kms_error(std::string("drmModePageFlip on ") + out_.connector + ": " + std::strerror(err));
    }
    return wait_for_flip();
  }

  // The flip event of the buffer just queued; then the one it replaced is free.
  Status wait_for_flip() {
    drmEventContext events{};
    events.version = 2;
    events.page_flip_handler = &KmsPlatform::on_flip;
    while (flip_pending_) {
      pollfd p{out_.fd, POLLIN, 0};
      const int n = poll(&p, 1, kFlipTimeoutMs);
      if (n < 0 && errno == EINTR) continue;  // a stop signal: finish this flip, the loop then ends
      if (n < 0) return kms_error(std::string("poll on ") + out_.path + ": " + std::strerror(errno));
      if (n == 0) return kms_error("no page-flip event from " + out_.connector + " within " +
                                   std::to_string(kFlipTimeoutMs) + " ms");
      if (drmHandleEvent(out_.fd, &events) != 0) return kms_error("drmHandleEvent on " + out_.path + " failed");
    }
    // The buffer shown until now is free again once the new one is on screen.
    if (shown_ != nullptr) gbm_surface_release_buffer(gbm_surface_, shown_);
    shown_ = locked_;
    locked_ = nullptr;
    return {};
  }

  bool poll_events() override {
    input_event ev[32];
    for (std::size_t k = 0; k < keyboards_.size(); ++k) {
      for (;;) {
        const ssize_t n = read(keyboards_[k], ev, sizeof ev);
        if (n <= 0) {
          // EAGAIN: drained. Any other error (ENODEV: unplugged): stop reading it.
          if (n == 0 || (errno != EAGAIN && errno != EINTR)) {
            std::fprintf(stderr, "svs: warning: keyboard %zu gone: %s\n", k, n == 0 ? "end of file" : std::strerror(errno));
            close(keyboards_[k]);
            keyboards_.erase(keyboards_.begin() + static_cast<std::ptrdiff_t>(k));
            --k;
          }
          break;
        }
        for (std::size_t i = 0; i < static_cast<std::size_t>(n) / sizeof(input_event); ++i) {
          // value 1 press, 0 release, 2 autorepeat (ignored: a held toggle key toggles once, as in X11 tests).
          if (ev[i].type != EV_KEY || ev[i].value == 2) continue;
          const char* name = evdev_key_name(ev[i].code);
          if (name == nullptr) continue;
          InputEvent e;
          e.type = ev[i].value == 1 ? InputEvent::Type::kKeyPress : InputEvent::Type::kKeyRelease;
          e.key = name;
          input_.push_back(std::move(e));
        }
      }
    }
    return true;
  }
  std::vector<InputEvent> take_input() override { return std::exchange(input_, {}); }

 private:
  static void on_flip(int, unsigned, unsigned tv_sec, unsigned tv_usec, void* data) {
    auto* self = static_cast<KmsPlatform*>(data);
    // DRM timestamps are CLOCK_MONOTONIC (DRM_CAP_TIMESTAMP_MONOTONIC, checked at open), as is Clock.
    self->last_flip_ = TimePoint(std::chrono::duration_cast<Clock::duration>(
        std::chrono::seconds(tv_sec) + std::chrono::microseconds(tv_usec)));
    self->flip_pending_ = false;
  }

  static void destroy_fb(gbm_bo* bo, void* data) {
    const auto fb = static_cast<std::uint32_t>(reinterpret_cast<std::uintptr_t>(data));
    drmModeRmFB(gbm_device_get_fd(gbm_bo_get_device(bo)), fb);
  }

  // eglSwapBuffers, then the new front buffer as a KMS framebuffer (one per
  // bo, kept as the bo's user data for as long as GBM keeps the bo).
  Result<std::uint32_t> swap_and_lock() {
    if (eglSwapBuffers(display_, egl_surface_) != EGL_TRUE) return egl::failure("eglSwapBuffers on GBM");
    gbm_bo* bo = gbm_surface_lock_front_buffer(gbm_surface_);
    if (bo == nullptr) return kms_error("gbm_surface_lock_front_buffer: no buffer");
    if (void* cached = gbm_bo_get_user_data(bo)) {
      locked_ = bo;
      return static_cast<std::uint32_t>(reinterpret_cast<std::uintptr_t>(cached));
    }
    const std::uint32_t handles[4] = {gbm_bo_get_handle(bo).u32, 0, 0, 0};
    const std::uint32_t pitches[4] = {gbm_bo_get_stride(bo), 0, 0, 0};
    const std::uint32_t offsets[4] = {gbm_bo_get_offset(bo, 0), 0, 0, 0};
    std::uint32_t fb = 0;
    if (drmModeAddFB2(out_.fd, gbm_bo_get_width(bo), gbm_bo_get_height(bo), kFormat, handles, pitches, offsets, &fb,
                      0) != 0) {
      const int err = errno;
      gbm_surface_release_buffer(gbm_surface_, bo);
      return kms_error(std::string("drmModeAddFB2: ") + std::strerror(err));
    }
    gbm_bo_set_user_data(bo, reinterpret_cast<void*>(static_cast<std::uintptr_t>(fb)), &KmsPlatform::destroy_fb);
    locked_ = bo;
    return fb;
  }

  Output out_;
  gbm_device* gbm_;
  gbm_surface* gbm_surface_;
  EGLDisplay display_;
  EGLContext context_;
  EGLSurface egl_surface_;
  drmModeCrtc* saved_crtc_;
  std::vector<int> keyboards_;
  gbm_bo* shown_ = nullptr;   // on screen now
  gbm_bo* locked_ = nullptr;  // flipping to
  bool flip_pending_ = false;
  std::optional<TimePoint> last_flip_;
  std::vector<InputEvent> input_;
};

}  // namespace

Result<std::unique_ptr<Platform>> create_kms_platform(const KmsOptions& options) {
  auto want = parse_mode(options.mode);
  if (!want) return want.error();
  auto output = open_output(options, *want);
  if (!output) return output.error();
  Output out = std::move(*output);
  auto fail = [&](Error e) {
    close(out.fd);
    return e;
  };
  // Root opens as master when nobody holds it; EBUSY/EACCES here means an X
  // server, a compositor or another svs has it.
  if (drmSetMaster(out.fd) != 0 && !drmIsMaster(out.fd)) {
    return fail(kms_error("DRM master of " + out.path + " is held by another process (an X server, a compositor or "
                          "another svs): stop it or run from a VT without one"));
  }
  std::uint64_t monotonic = 0;
  if (drmGetCap(out.fd, DRM_CAP_TIMESTAMP_MONOTONIC, &monotonic) != 0 || monotonic == 0) {
    return fail(kms_error(out.path + " does not report monotonic vblank timestamps"));
  }
  gbm_device* gbm = gbm_create_device(out.fd);
  if (gbm == nullptr) return fail(kms_error("gbm_create_device on " + out.path + " failed"));
  const int w = out.mode.hdisplay, h = out.mode.vdisplay;
  gbm_surface* surface = gbm_surface_create(gbm, static_cast<std::uint32_t>(w), static_cast<std::uint32_t>(h), kFormat,
                                            GBM_BO_USE_SCANOUT | GBM_BO_USE_RENDERING);
  if (surface == nullptr) {
    gbm_device_destroy(gbm);
    return fail(kms_error("gbm_surface_create " + std::to_string(w) + "x" + std::to_string(h) + " XRGB8888 failed"));
  }
  auto fail_gbm = [&](Error e) {
    gbm_surface_destroy(surface);
    gbm_device_destroy(gbm);
    return fail(std::move(e));
  };
  const char* client_ext = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  auto get_display =
      reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (get_display == nullptr || !egl::has_extension(client_ext, "EGL_KHR_platform_gbm")) {
    return fail_gbm(kms_error("no EGL display: EGL_KHR_platform_gbm not offered"));
  }
  EGLDisplay display = get_display(EGL_PLATFORM_GBM_KHR, gbm, nullptr);
  EGLint major = 0, minor = 0;
  if (display == EGL_NO_DISPLAY || eglInitialize(display, &major, &minor) != EGL_TRUE) {
    return fail_gbm(egl::failure("no EGL display on GBM (" + out.path + ")"));
  }
  egl::keep_drivers_loaded_for_sanitizers();
  auto context = egl::create_gles32_context(display, /*want_window=*/true, static_cast<EGLint>(kFormat));
  if (!context) {
    eglTerminate(display);
    return fail_gbm(context.error());
  }
  EGLSurface egl_surface = eglCreateWindowSurface(display, context->config, reinterpret_cast<EGLNativeWindowType>(surface), nullptr);
  if (egl_surface == EGL_NO_SURFACE || eglMakeCurrent(display, egl_surface, egl_surface, context->context) != EGL_TRUE) {
    Error err = egl::failure("EGL window surface on GBM");
    if (egl_surface != EGL_NO_SURFACE) eglDestroySurface(display, egl_surface);
    eglDestroyContext(display, context->context);
    eglTerminate(display);
    return fail_gbm(std::move(err));
  }
  std::string keyboard_warning;
  std::vector<int> keyboards = open_keyboards(keyboard_warning);
  if (!keyboard_warning.empty()) std::fprintf(stderr, "svs: warning: %s\n", keyboard_warning.c_str());
  drmModeCrtc* saved = drmModeGetCrtc(out.fd, out.crtc_id);
  auto platform = std::make_unique<KmsPlatform>(std::move(out), gbm, surface, display, context->context, egl_surface,
                                                saved, std::move(keyboards));
  if (Status gles = egl::check_gles32_current(); !gles) return gles.error();
  if (Status s = platform->set_mode(); !s) return s.error();
  return std::unique_ptr<Platform>(std::move(platform));
}

}  // namespace svs::display
