// svs/display/display_health.h — the display's own health: a frame deadline
// missed N times in a row raises the DISPLAY caution (and the fault
// discrete); it clears only after a run of met deadlines, so a display
// hovering at its budget does not blink the caution on and off.
#pragma once

#include <cstdint>

namespace svs::display {

struct DisplayHealthSettings {
  std::int64_t caution_after_misses = 3;   // consecutive missed deadlines that raise the caution
  std::int64_t clear_after_frames = 30;    // consecutive met deadlines that clear it
};

class DisplayHealth {
 public:
  explicit DisplayHealth(DisplayHealthSettings settings = {}) : settings_(settings) {}
  // One frame's outcome; returns whether the caution is up after it.
  bool record(bool deadline_met);
  // Slots the clock skipped after an overrun: each is a missed deadline (no
  // new frame was shown in it), recorded before the frame that follows them.
  bool record_skipped(std::uint64_t slots);
  bool caution() const { return caution_; }
  std::uint64_t cautions_raised() const { return raised_; }

 private:
  DisplayHealthSettings settings_;
  std::int64_t missed_in_a_row_ = 0;
  std::int64_t met_in_a_row_ = 0;
  bool caution_ = false;
  std::uint64_t raised_ = 0;
};

}  // namespace svs::display
