// svs/display/input_event.h — a window-system-neutral input event. The
// platform (display/src/platform/x11_platform.cpp) only translates and
// delivers these; what they do is svs/app/interactive.h's business.
#pragma once

#include <string>

namespace svs::display {

struct InputEvent {
  enum class Type { kKeyPress, kKeyRelease, kPointerMotion, kButtonPress, kButtonRelease };
  Type type = Type::kKeyPress;
  std::string key;  // keys: the X keysym name, unshifted ("1", "d", "bracketright", "Up", "Prior", "Escape")
  int x = 0, y = 0; // pointer position in window pixels (motion and buttons)
  int button = 0;   // 1 left, 2 middle, 3 right, 4/5 wheel up/down
};

}  // namespace svs::display
