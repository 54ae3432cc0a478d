// svs/datalink/snapshot_json.h — one JSON line describing a snapshot: every
// received value with unit, source, quality and age; per-source counters.
// What `svs monitor` prints; tests parse it.
#pragma once

#include <string>

#include "svs/datalink/state_store.h"

namespace svs::datalink {

std::string snapshot_to_json(const StateSnapshot& s, double elapsed_s);

}  // namespace svs::datalink
