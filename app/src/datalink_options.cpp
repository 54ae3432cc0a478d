#include "svs/app/datalink_options.h"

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

}  // namespace

Result<std::vector<datalink::UdpEndpoint>> parse_udp_list(const std::vector<std::string>& items, const std::string& bind,
                                                          bool allow_bare) {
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
      unsigned port = 0;
      const auto r = std::from_chars(port_text.data(), port_text.data() + port_text.size(), port);
      if (r.ec != std::errc() || r.ptr != port_text.data() + port_text.size() || port == 0 || port > 65535) {
        return make_error(ErrorCode::kConfig, "--udp: port must be 1..65535, got '" + port_text + "'");
      }
      ep.port = static_cast<std::uint16_t>(port);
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


}  // namespace svs::app
