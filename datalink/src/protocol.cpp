#include "svs/datalink/protocol.h"

#include <array>
#include <cassert>
#include <vector>

#include "svs/datalink/flightgear_native.h"
#include "svs/datalink/gdl90.h"
#include "svs/datalink/weather.h"
#include "svs/datalink/xplane.h"
#include "svs/datalink/xplane_rref.h"

namespace svs::datalink {

namespace {

constexpr std::string_view kFlightGearAliases[] = {"flightgear"};
constexpr std::string_view kFlightGearNativeAliases[] = {"native-fdm"};

// The one table. Priorities: CAN avionics over simulator feeds over the EFB's GDL 90.
constexpr ProtocolInfo kProtocols[] = {
    {Protocol::kGdl90, "gdl90", {}, false, kGdl90DefaultPort, 10, 1.0,
     "GDL 90 + ForeFlight AHRS (EFB hardware, Stratux): ownship, traffic, FIS-B"},
    {Protocol::kXPlane, "xplane", {}, false, kXPlaneDefaultPort, 20, 0.05, "X-Plane DATA output rows"},
    {Protocol::kFlightGear, "fgfs", kFlightGearAliases, false, 5500, 20, 1.0 / 30.0,
     "FlightGear generic protocol with sim/flightgear/svs.xml"},
    {Protocol::kWeather, "weather", {}, false, kWeatherDefaultPort, 0, 5.0, "SVS weather grid and hazard messages"},
    {Protocol::kCanAerospace, "canaerospace", {}, true, 0, 30, 0.0, "CANaerospace (SocketCAN)"},
    {Protocol::kCanFix, "canfix", {}, true, 0, 30, 0.0, "CAN-FIX (SocketCAN)"},
    {Protocol::kFlightGearNative, "fgfs-native", kFlightGearNativeAliases, false, kFlightGearNativeDefaultPort, 20,
     1.0 / 30.0, "FlightGear native FDM (FGNetFDM v24), also JSBSim's FLIGHTGEAR output"},
    {Protocol::kXPlaneRref, "xplane-rref", {}, false, kXPlaneRrefDefaultPort, 20, 1.0 / kXPlaneRrefRateHz,
     "X-Plane 11/12 dataref subscription (RREF): the display asks X-Plane for what it needs"},
};
static_assert(std::size(kProtocols) == kProtocolCount);

}  // namespace

std::span<const ProtocolInfo> protocols() { return kProtocols; }

const ProtocolInfo& protocol_info(Protocol p) {
  const auto i = static_cast<std::size_t>(p);
  assert(i < kProtocolCount && kProtocols[i].protocol == p);
  return kProtocols[i];
}

const char* to_string(Protocol p) { return protocol_info(p).name.data(); }

std::span<const ProtocolName> protocol_names() {
  static const std::vector<ProtocolName> names = [] {
    std::vector<ProtocolName> v;
    for (const ProtocolInfo& p : kProtocols) v.push_back({p.name, p.protocol, false});
    for (const ProtocolInfo& p : kProtocols) {
      for (std::string_view a : p.aliases) v.push_back({a, p.protocol, true});
    }
    return v;
  }();
  return names;
}

std::optional<Protocol> protocol_from_name(std::string_view name) {
  for (const ProtocolName& n : protocol_names()) {
    if (name == n.name) return n.protocol;
  }
  return std::nullopt;
}

std::string protocol_name_list(bool can) {
  std::string out;
  for (const ProtocolInfo& p : kProtocols) {
    if (p.can != can) continue;
    out += (out.empty() ? "" : ", ") + std::string(p.name);
    for (std::size_t i = 0; i < p.aliases.size(); ++i) {
      out += (i == 0 ? " (or " : ", ") + std::string(p.aliases[i]) + (i + 1 == p.aliases.size() ? ")" : "");
    }
  }
  return out;
}

}  // namespace svs::datalink
