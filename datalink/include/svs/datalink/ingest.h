// svs/datalink/ingest.h — decode -> validate -> store, for one source. Each
// received datagram or CAN frame goes through the protocol's pure decoder;
// the result is range-checked and published to the StateStore as one unit,
// errors are counted per source and kind. Runs on the datalink's decode
// thread (or a test's); not thread-safe itself.
#pragma once

#include <memory>
#include <optional>
#include <span>
#include <string_view>

#include "svs/datalink/canaerospace.h"
#include "svs/datalink/state_store.h"
#include "svs/datalink/weather.h"

namespace svs::datalink {

// kFlightGear: the generic protocol with sim/flightgear/svs.xml ("fgfs", alias
// "flightgear"); kFlightGearNative: FGNetFDM v24, FlightGear's --native-fdm and
// JSBSim's FLIGHTGEAR output ("fgfs-native", alias "native-fdm").
enum class Protocol : std::uint8_t { kGdl90, kXPlane, kFlightGear, kWeather, kCanAerospace, kCanFix, kFlightGearNative };
inline constexpr std::size_t kProtocolCount = 7;

const char* to_string(Protocol p);  // the canonical name
// The canonical name or an alias ("flightgear" = fgfs, "native-fdm" = fgfs-native).
std::optional<Protocol> protocol_from_name(std::string_view name);

// Every name protocol_from_name accepts, canonical names first in Protocol
// order, then the aliases: the one table for --help texts and config checks.
struct ProtocolName {
  std::string_view name;
  Protocol protocol;
  bool alias;
};
std::span<const ProtocolName> protocol_names();
inline bool is_can(Protocol p) { return p == Protocol::kCanAerospace || p == Protocol::kCanFix; }
std::uint16_t default_port(Protocol p);  // 0 for CAN protocols

class Ingest {
 public:
  Ingest(StateStore& store, Protocol protocol, SourceId source);

  void datagram(std::span<const std::uint8_t> bytes, TimePoint receive_time);  // UDP protocols
  void can_frame(const CanFrame& frame, TimePoint receive_time);              // CAN protocols

  Protocol protocol() const { return protocol_; }
  SourceId source() const { return source_; }

 private:
  void gdl90(std::span<const std::uint8_t> bytes, TimePoint rx);
  void weather(std::span<const std::uint8_t> bytes, TimePoint rx);
  void flightgear(std::span<const std::uint8_t> bytes, TimePoint rx);
  void flightgear_native(std::span<const std::uint8_t> bytes, TimePoint rx);
  void publish_checked(std::span<Sample> samples, TimePoint rx);
  void fail(DecodeError kind);

  StateStore& store_;
  Protocol protocol_;
  SourceId source_;
  std::unique_ptr<CanasSequence> canas_sequence_;
  WeatherReassembler reassembler_;
  std::uint64_t abandoned_seen_ = 0;
};

}  // namespace svs::datalink
