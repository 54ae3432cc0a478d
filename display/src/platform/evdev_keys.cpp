// Linux evdev key codes as X keysym names: the KMS platform's keys then mean
// what they mean in the X11 window (svs/app/interactive.h binds keysym names),
// with no second binding table. US layout, unshifted, as XLookupKeysym(.., 0).
#include <linux/input-event-codes.h>

#include "svs/display/platform.h"

namespace svs::display {

const char* evdev_key_name(unsigned code) {
  switch (code) {
    case KEY_ESC: return "Escape";
    case KEY_1: return "1";
    case KEY_2: return "2";
    case KEY_3: return "3";
    case KEY_4: return "4";
    case KEY_5: return "5";
    case KEY_6: return "6";
    case KEY_7: return "7";
    case KEY_8: return "8";
    case KEY_9: return "9";
    case KEY_0: return "0";
    case KEY_MINUS: return "minus";
    case KEY_EQUAL: return "equal";
    case KEY_BACKSPACE: return "BackSpace";
    case KEY_TAB: return "Tab";
    case KEY_Q: return "q";
    case KEY_W: return "w";
    case KEY_E: return "e";
    case KEY_R: return "r";
    case KEY_T: return "t";
    case KEY_Y: return "y";
    case KEY_U: return "u";
    case KEY_I: return "i";
    case KEY_O: return "o";
    case KEY_P: return "p";
    case KEY_LEFTBRACE: return "bracketleft";
    case KEY_RIGHTBRACE: return "bracketright";
    case KEY_ENTER: return "Return";
    case KEY_A: return "a";
    case KEY_S: return "s";
    case KEY_D: return "d";
    case KEY_F: return "f";
    case KEY_G: return "g";
    case KEY_H: return "h";
    case KEY_J: return "j";
    case KEY_K: return "k";
    case KEY_L: return "l";
    case KEY_SEMICOLON: return "semicolon";
    case KEY_APOSTROPHE: return "apostrophe";
    case KEY_GRAVE: return "grave";
    case KEY_BACKSLASH: return "backslash";
    case KEY_Z: return "z";
    case KEY_X: return "x";
    case KEY_C: return "c";
    case KEY_V: return "v";
    case KEY_B: return "b";
    case KEY_N: return "n";
    case KEY_M: return "m";
    case KEY_COMMA: return "comma";
    case KEY_DOT: return "period";
    case KEY_SLASH: return "slash";
    case KEY_SPACE: return "space";
    case KEY_F1: return "F1";
    case KEY_F2: return "F2";
    case KEY_F3: return "F3";
    case KEY_F4: return "F4";
    case KEY_F5: return "F5";
    case KEY_F6: return "F6";
    case KEY_F7: return "F7";
    case KEY_F8: return "F8";
    case KEY_F9: return "F9";
    case KEY_F10: return "F10";
    case KEY_F11: return "F11";
    case KEY_F12: return "F12";
    case KEY_HOME: return "Home";
    case KEY_UP: return "Up";
    case KEY_PAGEUP: return "Prior";
    case KEY_LEFT: return "Left";
    case KEY_RIGHT: return "Right";
    case KEY_END: return "End";
    case KEY_DOWN: return "Down";
    case KEY_PAGEDOWN: return "Next";
    case KEY_INSERT: return "Insert";
    case KEY_DELETE: return "Delete";
    default: return nullptr;
  }
}

}  // namespace svs::display
