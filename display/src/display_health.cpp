#include "svs/display/display_health.h"

namespace svs::display {

bool DisplayHealth::record(bool deadline_met) {
  if (deadline_met) {
    missed_in_a_row_ = 0;
    ++met_in_a_row_;
    if (caution_ && met_in_a_row_ >= settings_.clear_after_frames) caution_ = false;
  } else {
    met_in_a_row_ = 0;
    ++missed_in_a_row_;
    if (!caution_ && missed_in_a_row_ >= settings_.caution_after_misses) {
      caution_ = true;
      ++raised_;
    }
  }
  return caution_;
}

bool DisplayHealth::record_skipped(std::uint64_t slots) {
  for (std::uint64_t i = 0; i < slots; ++i) record(false);
  return caution_;
}

}  // namespace svs::display
