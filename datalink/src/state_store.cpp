#include "svs/datalink/state_store.h"

namespace svs::datalink {

const char* to_string(Quality q) {
  switch (q) {
    case Quality::kValid: return "valid";
    case Quality::kStale: return "stale";
    case Quality::kInvalid: return "invalid";
    case Quality::kFailed: return "failed";
    case Quality::kNeverReceived: return "never received";
  }
  return "unknown";
}

namespace {

template <typename T>
void store(Timed<T>& slot, const T& value, TimePoint source_time, TimePoint receive_time, Quality q) {
  slot.value = value;
  slot.source_time = source_time;
  slot.receive_time = receive_time;
  slot.quality = q;
}

template <typename T>
void age(Timed<T>& slot, TimePoint now, double limit_s) {
  if (slot.quality == Quality::kValid && seconds_between(slot.receive_time, now) > limit_s) {
    slot.quality = Quality::kStale;
  }
}

}  // namespace

void StateStore::publish_position(const Position& p, TimePoint source_time, TimePoint receive_time,
                                  Quality quality) {
  std::lock_guard lock(mutex_);
  store(state_.position, p, source_time, receive_time, quality);
}

void StateStore::publish_attitude(const Attitude& a, TimePoint source_time, TimePoint receive_time,
                                  Quality quality) {
  std::lock_guard lock(mutex_);
  store(state_.attitude, a, source_time, receive_time, quality);
}

void StateStore::publish_ground_speed(double kt, TimePoint source_time, TimePoint receive_time,
                                      Quality quality) {
  std::lock_guard lock(mutex_);
  store(state_.ground_speed_kt, kt, source_time, receive_time, quality);
}

OwnshipSnapshot StateStore::snapshot(TimePoint now) const {
  OwnshipSnapshot s;
  {
    std::lock_guard lock(mutex_);
    s = state_;
  }
  s.taken_at = now;
  age(s.position, now, limits_.position_s);
  age(s.attitude, now, limits_.attitude_s);
  age(s.ground_speed_kt, now, limits_.ground_speed_s);
  return s;
}

}  // namespace svs::datalink
