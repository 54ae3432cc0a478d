// Shared EGL steps of every platform: choose a config, create a GLES 3.2
// context, name errors.
#pragma once

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <string>

#include "svs/core/result.h"

namespace svs::display::egl {

const char* error_name(EGLint error);

// "what failed: EGL_ERROR_NAME"
Error failure(const std::string& what);

struct ContextSetup {
  EGLConfig config = nullptr;
  EGLContext context = EGL_NO_CONTEXT;
};

// Binds GLES, chooses a config (window-capable when want_window) and creates a
// GLES 3.2 context. Errors say "no GLES 3.2 context: ..." in one line.
// native_visual_id != 0: only a config of that visual (GBM: the surface's
// fourcc format), since a GBM window surface must match its config exactly.
Result<ContextSetup> create_gles32_context(EGLDisplay display, bool want_window, EGLint native_visual_id = 0);

// Fails when the current context reports less than OpenGL ES 3.2.
Status check_gles32_current();

bool has_extension(const char* extension_list, const char* name);

// Sanitizer builds only (no-op otherwise): marks every shared object loaded so
// far as RTLD_NODELETE. eglTerminate makes Mesa dlclose its driver; leak
// reports from an unloaded driver cannot be symbolised and so cannot be
// matched by tests/lsan.supp. Call after eglInitialize has loaded the driver.
void keep_drivers_loaded_for_sanitizers();

}  // namespace svs::display::egl
