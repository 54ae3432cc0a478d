#include "svs/symbology/declutter.h"

#include <cmath>

namespace svs::symbology {

bool required(PfdSymbol symbol) {
  switch (symbol) {
    case PfdSymbol::kHorizonHeadingMarks:
    case PfdSymbol::kMinorLadder:
    case PfdSymbol::kVsScaleLabels:
    case PfdSymbol::kSpeedTrend:
    case PfdSymbol::kFpaReference: return false;
    default: return true;
  }
}

bool shown(PfdSymbol symbol, Declutter level) {
  if (required(symbol)) return true;
  switch (level) {
    case Declutter::kFull: return true;
    case Declutter::kReduced: return symbol == PfdSymbol::kSpeedTrend || symbol == PfdSymbol::kFpaReference;
    case Declutter::kMinimal: return false;  // every removable symbol
  }
  return true;
}

Declutter next(Declutter level) {
  switch (level) {
    case Declutter::kFull: return Declutter::kReduced;
    case Declutter::kReduced: return Declutter::kMinimal;
    case Declutter::kMinimal: return Declutter::kFull;
  }
  return Declutter::kFull;
}

const char* to_string(Declutter level) {
  switch (level) {
    case Declutter::kFull: return "full";
    case Declutter::kReduced: return "reduced";
    case Declutter::kMinimal: return "minimal";
  }
  return "full";
}

std::optional<Declutter> parse_declutter(std::string_view name) {
  for (Declutter d : {Declutter::kFull, Declutter::kReduced, Declutter::kMinimal}) {
    if (name == to_string(d)) return d;
  }
  return std::nullopt;
}

const char* declutter_annunciation(Declutter level, bool automatic) {
  if (automatic) return "DCLTR AUTO";
  switch (level) {
    case Declutter::kFull: return "";
    case Declutter::kReduced: return "DCLTR 1";
    case Declutter::kMinimal: return "DCLTR 2";
  }
  return "";
}

bool UnusualAttitudeDeclutter::update(bool attitude_valid, double pitch_deg, double roll_deg) {
  if (!attitude_valid) {
    active_ = false;
    return active_;
  }
  const double bank = std::abs(roll_deg);
  if (active_) {
    active_ = !(pitch_deg < kExitNoseUpDeg && pitch_deg > kExitNoseDownDeg && bank < kExitBankDeg);
  } else {
    active_ = pitch_deg > kEnterNoseUpDeg || pitch_deg < kEnterNoseDownDeg || bank > kEnterBankDeg;
  }
  return active_;
}

}  // namespace svs::symbology
