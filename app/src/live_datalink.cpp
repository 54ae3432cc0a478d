#include "svs/app/live_datalink.h"

#include <cstdio>

#include "svs/app/datalink_options.h"

namespace svs::app {

Result<std::unique_ptr<datalink::Datalink>> start_live_datalink(const app::Config& cfg, datalink::StateStore& store) {
  datalink::DatalinkConfig dl;
  auto xplane = parse_peer(cfg.datalink.xplane_address);
  if (!xplane) return make_error(xplane.error().code, "[datalink] xplane_address: " + xplane.error().message);
  auto udp = parse_udp_list(cfg.datalink.udp, cfg.datalink.bind, false, *xplane);
  if (!udp) return make_error(udp.error().code, "[datalink] udp: " + udp.error().message);
  std::vector<datalink::Protocol> udp_protocols;
  for (const auto& e : *udp) udp_protocols.push_back(e.protocol);
  dl.udp = std::move(*udp);
  for (const std::string& item : cfg.datalink.can) {
    auto can = parse_can(item, false);
    if (!can) return make_error(can.error().code, "[datalink] can: " + can.error().message);
    dl.can.push_back(std::move(*can));
  }
  auto link = datalink::Datalink::start(std::move(dl), store);
  if (!link) return link.error();
  const auto ports = (*link)->udp_ports();
  for (std::size_t i = 0; i < ports.size(); ++i) {
    std::printf("svs run: receiving %s on UDP port %u", datalink::to_string(udp_protocols[i]), ports[i]);
    if (udp_protocols[i] == datalink::Protocol::kXPlaneRref) {
      std::printf(", subscribed at X-Plane %s", cfg.datalink.xplane_address.c_str());
    }
    std::printf("\n");
  }
  for (const std::string& item : cfg.datalink.can) std::printf("svs run: receiving %s\n", item.c_str());
  return link;
}

}  // namespace svs::app
