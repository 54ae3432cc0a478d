// svs/datalink/protocol.h — the protocols the datalink speaks, as one table
// (datalink/src/protocol.cpp): canonical name and aliases, transport (UDP or
// CAN), default port, source priority, nominal period (the default freshness
// is derived from it) and a one-line summary for --help. Ingest, the
// transports, the simulator and the program's config all read this table, so
// a protocol is named and described in one place; its codec is svs/datalink/
// <protocol>.h and its ingest entry point Ingest::datagram / can_frame.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace svs::datalink {

// kFlightGear: the generic protocol with sim/flightgear/svs.xml ("fgfs", alias
// "flightgear"); kFlightGearNative: FGNetFDM v24, FlightGear's --native-fdm and
// JSBSim's FLIGHTGEAR output ("fgfs-native", alias "native-fdm"). kXPlaneRref:
// X-Plane's dataref subscription, which the receiving endpoint asks for
// (UdpEndpoint::subscribe_to).
enum class Protocol : std::uint8_t { kGdl90, kXPlane, kFlightGear, kWeather, kCanAerospace, kCanFix, kFlightGearNative, kXPlaneRref };
inline constexpr std::size_t kProtocolCount = 8;

struct ProtocolInfo {
  Protocol protocol;
  std::string_view name;                  // canonical: what to_string() returns and files record
  std::span<const std::string_view> aliases;
  bool can = false;                       // CAN frames (SocketCAN / candump), else UDP datagrams
  std::uint16_t default_port = 0;         // UDP; 0 for CAN
  int priority = 0;                       // higher wins when several sources give a value
  double nominal_period_s = 0.0;          // the source's update period; 0 = per value (CAN: each id has its own)
  std::string_view summary;
};

// Every protocol, in Protocol order.
std::span<const ProtocolInfo> protocols();
const ProtocolInfo& protocol_info(Protocol p);

const char* to_string(Protocol p);  // the canonical name
// The canonical name or an alias ("flightgear" = fgfs, "native-fdm" = fgfs-native).
std::optional<Protocol> protocol_from_name(std::string_view name);

// Every name protocol_from_name accepts, canonical names first in Protocol
// order, then the aliases: for --help texts and config checks.
struct ProtocolName {
  std::string_view name;
  Protocol protocol;
  bool alias;
};
std::span<const ProtocolName> protocol_names();
// "gdl90, xplane, fgfs (or flightgear), ..." for the UDP or the CAN protocols.
std::string protocol_name_list(bool can);

inline bool is_can(Protocol p) { return protocol_info(p).can; }
inline std::uint16_t default_port(Protocol p) { return protocol_info(p).default_port; }  // 0 for CAN protocols
inline int default_priority(Protocol p) { return protocol_info(p).priority; }
// The nominal period a source of this protocol is registered with (0 = per value).
inline double default_expected_period_s(Protocol p) { return protocol_info(p).nominal_period_s; }

}  // namespace svs::datalink
