#include "platform/egl_common.h"

#include <GLES3/gl32.h>

#include <dlfcn.h>
#include <link.h>

#include <cstdio>
#include <cstring>

#include "svs/display/platform.h"

namespace svs::display {

const char* to_string(PlatformKind kind) {
  switch (kind) {
    case PlatformKind::kSurfaceless: return "EGL surfaceless (Mesa)";
    case PlatformKind::kDevice: return "EGL device";
    case PlatformKind::kX11Window: return "EGL X11 window";
    case PlatformKind::kKms: return "EGL GBM on DRM/KMS";
  }
  return "unknown";
}

std::string Platform::gl_description() const {
  auto str = [](GLenum name) {
    const auto* s = reinterpret_cast<const char*>(glGetString(name));
    return std::string(s != nullptr ? s : "?");
  };
  return str(GL_RENDERER) + " | " + str(GL_VERSION) + " | " + str(GL_VENDOR);
}

namespace egl {

const char* error_name(EGLint error) {
  switch (error) {
    case EGL_SUCCESS: return "EGL_SUCCESS";
    case EGL_NOT_INITIALIZED: return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ACCESS: return "EGL_BAD_ACCESS";
    case EGL_BAD_ALLOC: return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE: return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONTEXT: return "EGL_BAD_CONTEXT";
    case EGL_BAD_CONFIG: return "EGL_BAD_CONFIG";
    case EGL_BAD_CURRENT_SURFACE: return "EGL_BAD_CURRENT_SURFACE";
    case EGL_BAD_DISPLAY: return "EGL_BAD_DISPLAY";
    case EGL_BAD_SURFACE: return "EGL_BAD_SURFACE";
    case EGL_BAD_MATCH: return "EGL_BAD_MATCH";
    case EGL_BAD_PARAMETER: return "EGL_BAD_PARAMETER";
    case EGL_BAD_NATIVE_PIXMAP: return "EGL_BAD_NATIVE_PIXMAP";
    case EGL_BAD_NATIVE_WINDOW: return "EGL_BAD_NATIVE_WINDOW";
    case EGL_CONTEXT_LOST: return "EGL_CONTEXT_LOST";
    default: return "EGL error";
  }
}

Error failure(const std::string& what) {
  char code[16];
  const EGLint err = eglGetError();
  std::snprintf(code, sizeof code, "0x%04x", static_cast<unsigned>(err));
  return make_error(ErrorCode::kPlatform, what + ": " + error_name(err) + " (" + code + ")");
}

bool has_extension(const char* extension_list, const char* name) {
  if (extension_list == nullptr) return false;
  const std::size_t n = std::strlen(name);
  for (const char* p = extension_list; (p = std::strstr(p, name)) != nullptr; p += n) {
    const bool starts = p == extension_list || p[-1] == ' ';
    const bool ends = p[n] == '\0' || p[n] == ' ';
    if (starts && ends) return true;
  }
  return false;
}

void keep_drivers_loaded_for_sanitizers() {
#if defined(__SANITIZE_ADDRESS__)
  dl_iterate_phdr(
      [](dl_phdr_info* info, std::size_t, void*) {
        if (info->dlpi_name != nullptr && info->dlpi_name[0] != '\0') {
          // NOLOAD: only touches what is loaded; NODELETE: a later dlclose keeps it.
          dlopen(info->dlpi_name, RTLD_NOW | RTLD_NOLOAD | RTLD_NODELETE);
        }
        return 0;
      },
      nullptr);
#endif
}

Result<ContextSetup> create_gles32_context(EGLDisplay display, bool want_window, EGLint native_visual_id) {
  if (eglBindAPI(EGL_OPENGL_ES_API) != EGL_TRUE) return failure("no OpenGL ES API in EGL");
  const EGLint surface_type = want_window ? EGL_WINDOW_BIT : 0;
  const EGLint config_attribs[] = {
      EGL_RENDERABLE_TYPE, EGL_OPENGL_ES3_BIT, EGL_SURFACE_TYPE, surface_type,
      EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8, EGL_NONE};
  ContextSetup setup;
  EGLint count = 0;
  if (native_visual_id != 0) {
    EGLConfig configs[64];
    if (eglChooseConfig(display, config_attribs, configs, 64, &count) != EGL_TRUE) count = 0;
    for (EGLint i = 0; i < count && setup.config == nullptr; ++i) {
      EGLint id = 0;
      if (eglGetConfigAttrib(display, configs[i], EGL_NATIVE_VISUAL_ID, &id) == EGL_TRUE && id == native_visual_id) {
        setup.config = configs[i];
      }
    }
    if (setup.config == nullptr) {
      char visual[16];
      std::snprintf(visual, sizeof visual, "0x%08x", static_cast<unsigned>(native_visual_id));
      return make_error(ErrorCode::kPlatform,
                        std::string("no GLES 3.2 context: no EGL config with OpenGL ES 3 rendering of visual ") + visual);
    }
  } else if (eglChooseConfig(display, config_attribs, &setup.config, 1, &count) != EGL_TRUE || count < 1) {
    // Surfaceless displays may expose no configs at all; EGL_KHR_no_config_context covers that.
    const char* ext = eglQueryString(display, EGL_EXTENSIONS);
    if (want_window || !has_extension(ext, "EGL_KHR_no_config_context")) {
      return make_error(ErrorCode::kPlatform,
                        "no GLES 3.2 context: no EGL config with OpenGL ES 3 rendering");
    }
    setup.config = EGL_NO_CONFIG_KHR;
  }
  const EGLint context_attribs[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 2,
                                    EGL_NONE};
  setup.context = eglCreateContext(display, setup.config, EGL_NO_CONTEXT, context_attribs);
  if (setup.context == EGL_NO_CONTEXT) return failure("no GLES 3.2 context: eglCreateContext");
  return setup;
}

Status check_gles32_current() {
  GLint major = 0, minor = 0;
  glGetIntegerv(GL_MAJOR_VERSION, &major);
  glGetIntegerv(GL_MINOR_VERSION, &minor);
  if (major < 3 || (major == 3 && minor < 2)) {
    return make_error(ErrorCode::kPlatform, "no GLES 3.2 context: driver gave OpenGL ES " +
                                                std::to_string(major) + "." + std::to_string(minor));
  }
  return {};
}

}  // namespace egl
}  // namespace svs::display
