// svs/datalink/ownship.h — quality and the composite ownship values (position,
// attitude) the frame uses, each with its times and quality.
#pragma once

#include "svs/core/clock.h"

namespace svs::datalink {

// FIX-Gateway-style quality: valid; stale (older than its freshness limit);
// invalid (a decoder or range check said so); failed (the source says failed).
enum class Quality { kValid, kStale, kInvalid, kFailed, kNeverReceived };

const char* to_string(Quality q);

// How bad a quality is, for combining several values into one (worst wins).
inline int severity(Quality q) {
  switch (q) {
    case Quality::kValid: return 0;
    case Quality::kStale: return 1;
    case Quality::kInvalid: return 2;
    case Quality::kFailed: return 3;
    case Quality::kNeverReceived: return 4;
  }
  return 4;
}

template <typename T>
struct Timed {
  T value{};
  TimePoint source_time{};   // when the source says it measured it (receive time if it does not say)
  TimePoint receive_time{};  // when we received it (our monotonic clock); oldest component for composites
  double age_s = 0.0;        // snapshot time - receive time (largest component for composites)
  Quality quality = Quality::kNeverReceived;
  bool usable() const { return quality == Quality::kValid; }
};

struct Position {
  double lat_deg = 0.0;
  double lon_deg = 0.0;
  double altitude_ft_msl = 0.0;  // orthometric
};

struct Attitude {
  double heading_deg = 0.0;  // true
  double pitch_deg = 0.0;
  double roll_deg = 0.0;
};

}  // namespace svs::datalink
