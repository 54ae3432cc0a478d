// Fuzz helper: a datagram through the real Ingest into a real StateStore, the
// path with the per-value range check and the position rate check
// (state_store.h). Each input is fed three times at 50 ms intervals and then
// once more after a long gap, so the check sees a repeated "fix" and a jump
// candidate; the snapshot must hold no NaN in a value.
#pragma once

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <span>

#include "svs/datalink/ingest.h"

namespace svs::fuzz {

inline void through_ingest(datalink::Protocol protocol, std::span<const std::uint8_t> bytes) {
  using namespace std::chrono_literals;
  datalink::StateStore store;
  const datalink::SourceId src = store.add_source({"fuzz", 1, 0.0});
  datalink::Ingest in(store, protocol, src);
  TimePoint t{};
  for (int i = 0; i < 3; ++i, t += 50ms) in.datagram(bytes, t);
  in.datagram(bytes, t + 3600s);
  const datalink::StateSnapshot s = store.snapshot(t + 3600s);
  for (const auto& v : s.values) {
    if (!std::isfinite(v.value)) std::abort();  // the store never holds a NaN
    if (v.quality == datalink::Quality::kValid && v.source == src &&
        !datalink::in_range(datalink::value_at(static_cast<std::size_t>(&v - s.values.data())), v.value)) {
      std::abort();  // a valid value outside its range
    }
  }
}

}  // namespace svs::fuzz
