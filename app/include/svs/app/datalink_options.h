// Shared by `svs monitor` and `svs record`: PROTO:PORT / PROTO:IFACE lists.
#pragma once

#include <string>
#include <vector>

#include "svs/app/stop_signal.h"  // SIGINT / SIGTERM end monitor, record and sim cleanly
#include "svs/core/result.h"
#include "svs/datalink/transport.h"

namespace svs::app {

// "gdl90:4000,xplane:49003" (PROTO may be omitted where allow_bare: "4000").
Result<std::vector<datalink::UdpEndpoint>> parse_udp_list(const std::vector<std::string>& items, const std::string& bind,
                                                          bool allow_bare);
Result<datalink::CanEndpoint> parse_can(const std::string& item, bool allow_bare);

}  // namespace svs::app
