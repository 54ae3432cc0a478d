// Shared by `svs monitor` and `svs record`: PROTO:PORT / PROTO:IFACE lists.
#pragma once

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "svs/app/stop_signal.h"  // SIGINT / SIGTERM end monitor, record and sim cleanly
#include "svs/core/result.h"
#include "svs/datalink/transport.h"
#include "svs/datalink/xplane_rref.h"

namespace svs::app {

// X-Plane on this machine: where an xplane-rref endpoint subscribes unless told otherwise.
inline const datalink::UdpPeer kLocalXPlane{"127.0.0.1", datalink::kXPlaneReceivePort};

// "gdl90:4000,xplane:49003" (PROTO may be omitted where allow_bare: "4000").
// An xplane-rref endpoint subscribes at `xplane` (X-Plane's receive port).
Result<std::vector<datalink::UdpEndpoint>> parse_udp_list(const std::vector<std::string>& items, const std::string& bind,
                                                          bool allow_bare, const datalink::UdpPeer& xplane = kLocalXPlane);
// "HOST:PORT" or "[IPV6]:PORT", a numeric address (the datalink resolves no names).
Result<datalink::UdpPeer> parse_peer(const std::string& text);
Result<datalink::CanEndpoint> parse_can(const std::string& item, bool allow_bare);

// The UDP options of `svs monitor` and `svs record`, one definition for both:
// --udp, --bind and --xplane-address (where xplane-rref endpoints send their
// subscriptions; `svs run` has it as the [datalink] xplane_address key).
struct UdpOptions {
  std::vector<std::string> udp;
  std::string bind = "::";
  std::string xplane_address = "127.0.0.1:49000";
};
// allow_bare: a port without PROTO: is accepted (record: the bytes are kept, not decoded).
void add_udp_options(CLI::App& cmd, UdpOptions& o, bool allow_bare);
// The endpoints; an error names the option.
Result<std::vector<datalink::UdpEndpoint>> udp_endpoints(const UdpOptions& o, bool allow_bare);

}  // namespace svs::app
