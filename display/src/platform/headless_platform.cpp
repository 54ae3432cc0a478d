// Headless EGL: Mesa's surfaceless platform (no window system, no device
// node needed; llvmpipe in CI), falling back to EGL_EXT_platform_device.
// Frames go into FBOs only, so no EGL surface is ever created.
#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <string>

#include "platform/egl_common.h"
#include "svs/display/platform.h"

namespace svs::display {
namespace {

class HeadlessPlatform final : public Platform {
 public:
  HeadlessPlatform(EGLDisplay display, EGLContext context, PlatformKind kind)
      : display_(display), context_(context), kind_(kind) {}
  ~HeadlessPlatform() override {
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(display_, context_);
    eglTerminate(display_);
    eglReleaseThread();
  }
  PlatformKind kind() const override { return kind_; }
  bool has_window() const override { return false; }
  Status present() override { return {}; }

 private:
  EGLDisplay display_;
  EGLContext context_;
  PlatformKind kind_;
};

using GetPlatformDisplay = PFNEGLGETPLATFORMDISPLAYEXTPROC;

Result<EGLDisplay> open_surfaceless(GetPlatformDisplay get_display, const char* client_ext) {
  if (!egl::has_extension(client_ext, "EGL_MESA_platform_surfaceless")) {
    return make_error(ErrorCode::kPlatform, "EGL_MESA_platform_surfaceless not offered");
  }
  EGLDisplay d = get_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  if (d == EGL_NO_DISPLAY) return egl::failure("surfaceless EGL display");
  return d;
}

Result<EGLDisplay> open_device(GetPlatformDisplay get_display, const char* client_ext) {
  if (!egl::has_extension(client_ext, "EGL_EXT_platform_device")) {
    return make_error(ErrorCode::kPlatform, "EGL_EXT_platform_device not offered");
  }
  auto query_devices =
      reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
  if (query_devices == nullptr) return make_error(ErrorCode::kPlatform, "eglQueryDevicesEXT missing");
  EGLDeviceEXT devices[8];
  EGLint count = 0;
  if (query_devices(8, devices, &count) != EGL_TRUE || count < 1) {
    return make_error(ErrorCode::kPlatform, "no EGL device found");
  }
  EGLDisplay d = get_display(EGL_PLATFORM_DEVICE_EXT, devices[0], nullptr);
  if (d == EGL_NO_DISPLAY) return egl::failure("EGL device display");
  return d;
}

}  // namespace

Result<std::unique_ptr<Platform>> create_headless_platform() {
  const char* client_ext = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  auto get_display = reinterpret_cast<GetPlatformDisplay>(
      eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (client_ext == nullptr || get_display == nullptr) {
    return make_error(ErrorCode::kPlatform,
                      "no EGL display: libEGL offers no EGL_EXT_platform_base (install libegl-mesa0)");
  }
  std::string tried;
  const struct {
    PlatformKind kind;
    Result<EGLDisplay> (*open)(GetPlatformDisplay, const char*);
  } candidates[] = {{PlatformKind::kSurfaceless, open_surfaceless},
                    {PlatformKind::kDevice, open_device}};
  for (const auto& candidate : candidates) {
    auto display = candidate.open(get_display, client_ext);
    if (!display) {
      tried += std::string(tried.empty() ? "" : "; ") + display.error().message;
      continue;
    }
    EGLint major = 0, minor = 0;
    if (eglInitialize(*display, &major, &minor) != EGL_TRUE) {
      tried += "; " + egl::failure(std::string(to_string(candidate.kind)) + " eglInitialize").message;
      continue;
    }
    egl::keep_drivers_loaded_for_sanitizers();
    auto context = egl::create_gles32_context(*display, /*want_window=*/false);
    if (!context) {
      tried += "; " + context.error().message;
      eglTerminate(*display);
      continue;
    }
    if (eglMakeCurrent(*display, EGL_NO_SURFACE, EGL_NO_SURFACE, context->context) != EGL_TRUE) {
      tried += "; " + egl::failure("eglMakeCurrent without surface").message;
      eglDestroyContext(*display, context->context);
      eglTerminate(*display);
      continue;
    }
    auto platform = std::make_unique<HeadlessPlatform>(*display, context->context, candidate.kind);
    if (Status gles = egl::check_gles32_current(); !gles) return gles.error();
    return std::unique_ptr<Platform>(std::move(platform));
  }
  return make_error(ErrorCode::kPlatform, "no EGL display for headless rendering (" + tried + ")");
}

}  // namespace svs::display
