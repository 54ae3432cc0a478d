// svs/datalink/ingest.h — decode -> validate -> store, for one source. Each
// received datagram or CAN frame goes through the protocol's pure decoder;
// the result is range-checked per value (values.h: a bad field invalidates
// its own value, the rest of the message is published) and published to the
// StateStore as one unit, errors are counted per source and kind. Runs on the datalink's decode
// thread (or a test's); not thread-safe itself.
#pragma once

#include <memory>
#include <optional>
#include <span>
#include <string_view>

#include "svs/datalink/canaerospace.h"
#include "svs/datalink/protocol.h"
#include "svs/datalink/state_store.h"
#include "svs/datalink/weather.h"

namespace svs::datalink {

class Ingest {
 public:
  Ingest(StateStore& store, Protocol protocol, SourceId source);

  void datagram(std::span<const std::uint8_t> bytes, TimePoint receive_time);  // UDP protocols
  void can_frame(const CanFrame& frame, TimePoint receive_time);              // CAN protocols

  // The date the World Magnetic Model is evaluated on (decimal year) for a
  // source's magnetic headings; unset: the system clock's, per message.
  // Replays and tests fix it so a run does not depend on the day.
  void set_decimal_year(double year) { decimal_year_ = year; }

  Protocol protocol() const { return protocol_; }
  SourceId source() const { return source_; }

 private:
  void gdl90(std::span<const std::uint8_t> bytes, TimePoint rx);
  void weather(std::span<const std::uint8_t> bytes, TimePoint rx);
  void flightgear(std::span<const std::uint8_t> bytes, TimePoint rx);
  void flightgear_native(std::span<const std::uint8_t> bytes, TimePoint rx);
  void xplane_rref(std::span<const std::uint8_t> bytes, TimePoint rx);
  // A heading the source calls magnetic, made true with the World Magnetic
  // Model at this source's last valid position (GDL 90 ownship); without one
  // it is published invalid and counted (magnetic_unconverted).
  std::optional<double> true_heading(double magnetic_deg);
  void publish_checked(std::span<Sample> samples, TimePoint rx, std::uint64_t decoder_out_of_range = 0);
  void fail(DecodeError kind);

  StateStore& store_;
  Protocol protocol_;
  SourceId source_;
  std::unique_ptr<CanasSequence> canas_sequence_;
  WeatherReassembler reassembler_;
  std::uint64_t abandoned_seen_ = 0;
  std::optional<double> decimal_year_;
  struct Fix {
    double lat_deg = 0, lon_deg = 0, height_ft = 0;
  };
  std::optional<Fix> last_fix_;  // this source's last valid ownship position, for the magnetic model
};

}  // namespace svs::datalink
