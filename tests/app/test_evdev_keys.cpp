#include <gtest/gtest.h>

#include <linux/input-event-codes.h>

#include <string>

#include "svs/app/interactive.h"
#include "svs/display/platform.h"

using namespace svs;

// Every key the X11 window binds has an evdev key that names it the same way,
// so a KMS keyboard drives the same actions with no second table.
TEST(EvdevKeys, EveryBoundKeyHasAnEvdevKey) {
  for (const app::KeyBinding& b : app::key_bindings()) {
    bool found = false;
    for (unsigned code = 0; code < KEY_MAX && !found; ++code) {
      const char* name = display::evdev_key_name(code);
      found = name != nullptr && std::string(name) == b.key;
    }
    EXPECT_TRUE(found) << "no evdev key for the binding '" << b.key << "'";
  }
}

TEST(EvdevKeys, NamesKeysAsXKeysyms) {
  EXPECT_STREQ(display::evdev_key_name(KEY_Q), "q");
  EXPECT_STREQ(display::evdev_key_name(KEY_ESC), "Escape");
  EXPECT_STREQ(display::evdev_key_name(KEY_RIGHTBRACE), "bracketright");
  EXPECT_STREQ(display::evdev_key_name(KEY_PAGEUP), "Prior");
  EXPECT_EQ(display::evdev_key_name(BTN_LEFT), nullptr);
  EXPECT_EQ(app::action_for_key(display::evdev_key_name(KEY_D)), app::Action::kStepDeclutter);
}
