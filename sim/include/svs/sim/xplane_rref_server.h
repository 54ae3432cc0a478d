// svs/sim/xplane_rref_server.h — the simulator acting as X-Plane 11/12 for
// RREF dataref subscriptions (docs/protocols/xplane.md): a client sends
// "RREF\0" + frequency + its index + a dataref path to X-Plane's receive port
// (49000); X-Plane answers, to the port the request came from, "RREF," + n x
// (int32 index, float32 value) at that frequency, until a request for the
// same index with frequency 0 cancels it. Subscriptions are kept per client
// (address and port) and index; a repeated request for an index replaces it.
// Values are the simulated flight's truth in X-Plane's units. A dataref the
// simulator does not model is answered with 0, as X-Plane answers one it does
// not know (and counted); a value whose sensor the scenario has failed is left
// out of the replies (X-Plane cannot flag a value: it goes stale), as the DATA
// transmitter leaves out its record. `svs sim --rref` runs it on a real socket.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "svs/datalink/decode.h"
#include "svs/datalink/transport.h"
#include "svs/datalink/xplane_rref.h"

namespace svs::sim {

class Simulator;

struct RrefServerCounters {
  std::uint64_t requests = 0;          // well-formed requests (subscriptions and cancellations)
  std::uint64_t cancellations = 0;     // ... with frequency 0 for a subscribed index
  std::uint64_t bad_requests = 0;      // datagrams that were no request: dropped, counted by kind below
  std::array<std::uint64_t, datalink::kDecodeErrorCount> bad_by_kind{};
  std::uint64_t unknown_datarefs = 0;  // requests for a dataref the simulator does not model (answered 0)
  std::uint64_t replies = 0;           // RREF datagrams sent
  std::uint64_t values = 0;            // (index, value) pairs in them
  std::uint64_t withheld = 0;          // values left out: the scenario fails their sensor (y_agl: no terrain under the aircraft)
  std::uint64_t send_errors = 0;       // replies the kernel refused
};

struct RrefSubscription {
  datalink::UdpPeer client;
  std::int32_t index = 0;
  std::string dataref;
  std::int32_t frequency_hz = 0;
  double next_s = 0.0;                 // when its next value is due (the server's clock)
};

// One reply datagram and where it goes.
struct RrefReply {
  datalink::UdpPeer to;
  std::vector<std::uint8_t> bytes;
};

// The value of one dataref of the simulated flight at sim.time_s(), in
// X-Plane's units (deg, m, m/s, kt, ft/min, inHg, s). `known` is false when the
// simulator does not model it; `withheld` is set when it does but the scenario
// fails its sensor now (or, for y_agl, no terrain is under the aircraft).
struct DatarefValue {
  bool known = false;
  bool withheld = false;
  float value = 0.0f;
};
DatarefValue xplane_dataref_value(std::string_view path, const Simulator& sim);
bool xplane_dataref_modelled(std::string_view path);

class XPlaneRrefServer {
 public:
  // Most pairs in one reply (X-Plane splits larger sets over datagrams).
  static constexpr std::size_t kMaxPairsPerReply = 128;
  // Highest rate honoured: X-Plane sends at most once a frame; ours is 100 Hz.
  static constexpr std::int32_t kMaxFrequencyHz = 100;

  // One datagram received on the server's port at now_s (seconds, any
  // monotonic origin). A request subscribes (its first value is due at once),
  // replaces or cancels; anything else is counted and returned as the error.
  datalink::Decoded<datalink::XPlaneRrefRequest> request(std::span<const std::uint8_t> datagram,
                                                         const datalink::UdpPeer& from, double now_s);
  // The replies due at now_s, one or more datagrams per client, with the
  // values of the simulated flight now. Each subscription is next due one
  // period later (from its schedule, or from now when it fell behind).
  std::vector<RrefReply> replies_due(double now_s, const Simulator& sim);
  // Reads every waiting request off the socket, then sends what is due: the
  // one step `svs sim` runs each tick. A refused send is counted, not fatal.
  void service(datalink::UdpSocket& socket, double now_s, const Simulator& sim);

  const std::vector<RrefSubscription>& subscriptions() const { return subscriptions_; }
  const RrefServerCounters& counters() const { return counters_; }

 private:
  std::vector<RrefSubscription> subscriptions_;
  RrefServerCounters counters_;
};

}  // namespace svs::sim
