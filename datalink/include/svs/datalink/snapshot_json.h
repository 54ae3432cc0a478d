// svs/datalink/snapshot_json.h — one JSON line describing a snapshot: every
// received value with unit, source, quality and age; per-source counters.
// What `svs monitor` prints; tests parse it.
//
// With the Datalink's channel stats, each source received on a channel also
// has "channel" (packets received, queue and kernel drops, decoded), and an
// X-Plane RREF source "rref": the subscription requests sent (and refused),
// the replies received and decoded, the values decoded, the indices outside
// the table, and the bad packets (too short, bad magic, bad length: dropped).
#pragma once

#include <span>
#include <string>

#include "svs/datalink/state_store.h"
#include "svs/datalink/transport.h"

namespace svs::datalink {

std::string snapshot_to_json(const StateSnapshot& s, double elapsed_s, std::span<const ChannelStats> channels = {});

}  // namespace svs::datalink
