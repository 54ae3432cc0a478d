// svs/datalink/ownship.h — the aircraft state as the datalink delivers it:
// each value with its source time, receive time and quality.
#pragma once

#include "svs/core/clock.h"

namespace svs::datalink {

// FIX-Gateway-style quality: valid; stale (too old); invalid (the source
// flagged it or it failed a range check); failed (the source says failed).
enum class Quality { kValid, kStale, kInvalid, kFailed, kNeverReceived };

const char* to_string(Quality q);

template <typename T>
struct Timed {
  T value{};
  TimePoint source_time{};   // when the source says it measured it
  TimePoint receive_time{};  // when we received it (our monotonic clock)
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

// The plain value the frame loop reads: a copy, never a reference into the store.
struct OwnshipSnapshot {
  TimePoint taken_at{};
  Timed<Position> position;
  Timed<Attitude> attitude;
  Timed<double> ground_speed_kt;
};

}  // namespace svs::datalink
