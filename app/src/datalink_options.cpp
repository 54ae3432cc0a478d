#include "svs/app/datalink_options.h"

#include <arpa/inet.h>

#include <charconv>

namespace svs::app {

namespace {

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::size_t b = 0;
  while (b <= s.size()) {
    const auto e = s.find(sep, b);
    out.push_back(s.substr(b, e == std::string::npos ? std::string::npos : e - b));
    if (e == std::string::npos) break;
    b = e + 1;
  }
  return out;
}

Result<std::uint16_t> parse_port(const std::string& text, const std::string& what) {
  unsigned port = 0;
  const auto r = std::from_chars(text.data(), text.data() + text.size(), port);
  if (r.ec != std::errc() || r.ptr != text.data() + text.size() || port == 0 || port > 65535) {
    return make_error(ErrorCode::kConfig, what + ": port must be 1..65535, got '" + text + "'");
  }
  return static_cast<std::uint16_t>(port);
}

}  // namespace

Result<datalink::UdpPeer> parse_peer(const std::string& text) {
  const auto colon = text.rfind(':');
  if (colon == std::string::npos) return make_error(ErrorCode::kConfig, "no :PORT in '" + text + "'");
  if (colon == 0) return make_error(ErrorCode::kConfig, "no HOST in '" + text + "'");
  std::string host = text.substr(0, colon);
  if (host.size() > 2 && host.front() == '[' && host.back() == ']') host = host.substr(1, host.size() - 2);
  in6_addr a6{};
  in_addr a4{};
  if (::inet_pton(AF_INET, host.c_str(), &a4) != 1 && ::inet_pton(AF_INET6, host.c_str(), &a6) != 1) {
    return make_error(ErrorCode::kConfig, "'" + host + "' is not a numeric IPv4/IPv6 address (in '" + text + "')");
  }
  auto port = parse_port(text.substr(colon + 1), "'" + text + "'");
  if (!port) return port.error();
  return datalink::UdpPeer{host, *port};
}

Result<std::vector<datalink::UdpEndpoint>> parse_udp_list(const std::vector<std::string>& items, const std::string& bind,
                                                          bool allow_bare, const datalink::UdpPeer& xplane) {
  std::vector<datalink::UdpEndpoint> out;
  for (const std::string& item : items) {
    for (const std::string& one : split(item, ',')) {
      const auto colon = one.find(':');
      std::string proto = colon == std::string::npos ? "" : one.substr(0, colon);
      const std::string port_text = colon == std::string::npos ? one : one.substr(colon + 1);
      datalink::UdpEndpoint ep;
      ep.bind_address = bind;
      if (proto.empty()) {
        if (!allow_bare) return make_error(ErrorCode::kConfig, "--udp: expected PROTO:PORT, got '" + one + "'");
        ep.protocol = datalink::Protocol::kGdl90;  // unused when not decoding
      } else {
        const auto p = datalink::protocol_from_name(proto);
        if (!p || datalink::is_can(*p)) {
          return make_error(ErrorCode::kConfig, "--udp: unknown protocol '" + proto + "' (" + datalink::protocol_name_list(false) + ")");
        }
        ep.protocol = *p;
      }
      auto port = parse_port(port_text, "--udp");
      if (!port) return port.error();
      ep.port = *port;
      if (ep.protocol == datalink::Protocol::kXPlaneRref) ep.subscribe_to = xplane;
      out.push_back(ep);
    }
  }
  return out;
}

Result<datalink::CanEndpoint> parse_can(const std::string& item, bool allow_bare) {
  const auto colon = item.find(':');
  datalink::CanEndpoint ep;
  if (colon == std::string::npos) {
    if (!allow_bare) return make_error(ErrorCode::kConfig, "--can: expected PROTO:IFACE, got '" + item + "'");
    ep.interface = item;
    return ep;
  }
  const auto p = datalink::protocol_from_name(item.substr(0, colon));
  if (!p || !datalink::is_can(*p)) {
    return make_error(ErrorCode::kConfig, "--can: unknown protocol '" + item.substr(0, colon) + "' (" + datalink::protocol_name_list(true) + ")");
  }
  ep.protocol = *p;
  ep.interface = item.substr(colon + 1);
  if (ep.interface.empty()) return make_error(ErrorCode::kConfig, "--can: no interface in '" + item + "'");
  return ep;
}

void add_udp_options(CLI::App& cmd, UdpOptions& o, bool allow_bare) {
  cmd.add_option("--udp", o.udp,
                 allow_bare ? "[PROTO:]PORT[,...]: UDP ports to record (to OUT/udp.pcap); PROTO one of " + datalink::protocol_name_list(false)
                            : "PROTO:PORT[,PROTO:PORT...], PROTO one of " + datalink::protocol_name_list(false));
  cmd.add_option("--bind", o.bind, "local address for --udp (default :: = all IPv6 and IPv4)");
  cmd.add_option("--xplane-address", o.xplane_address,
                 "HOST:PORT where X-Plane receives, for xplane-rref endpoints to subscribe at (default 127.0.0.1:49000)");
}

Result<std::vector<datalink::UdpEndpoint>> udp_endpoints(const UdpOptions& o, bool allow_bare) {
  auto xplane = parse_peer(o.xplane_address);
  if (!xplane) return make_error(xplane.error().code, "--xplane-address: " + xplane.error().message);
  return parse_udp_list(o.udp, o.bind, allow_bare, *xplane);
}

}  // namespace svs::app
