// svs/datalink/state_store.h — the latest value of everything the datalink
// received, with freshness. Producers (decoders, the simulator) publish; the
// frame clock takes a snapshot per frame. Thread-safe; publishers never block
// on the renderer (a short mutex only).
#pragma once

#include <mutex>

#include "svs/datalink/ownship.h"

namespace svs::datalink {

// How old a value may be before it is stale, per value (seconds).
struct FreshnessLimits {
  double position_s = 2.0;     // GPS at 5 Hz: ten periods
  double attitude_s = 0.2;     // AHRS at 50 Hz: ten periods
  double ground_speed_s = 2.0;
};

class StateStore {
 public:
  explicit StateStore(FreshnessLimits limits = {}) : limits_(limits) {}

  void publish_position(const Position& p, TimePoint source_time, TimePoint receive_time,
                        Quality quality = Quality::kValid);
  void publish_attitude(const Attitude& a, TimePoint source_time, TimePoint receive_time,
                        Quality quality = Quality::kValid);
  void publish_ground_speed(double kt, TimePoint source_time, TimePoint receive_time,
                            Quality quality = Quality::kValid);

  // Copy of the current state as of `now`: valid values older than their
  // limit come back stale.
  OwnshipSnapshot snapshot(TimePoint now) const;

  const FreshnessLimits& limits() const { return limits_; }

 private:
  FreshnessLimits limits_;
  mutable std::mutex mutex_;
  OwnshipSnapshot state_;
};

}  // namespace svs::datalink
