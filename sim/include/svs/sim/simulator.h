// svs/sim/simulator.h — one scenario run: the aircraft (dynamics + autopilot on
// a generated approach, or a recorded track played back), the weather cells,
// and the transmitters that turn the truth into datalink traffic at each
// stream's rate, with the scenario's failures injected (a failed sensor
// reports its failure the way its protocol can: CANaerospace ERROR, CAN-FIX
// failure bit, ForeFlight AHRS 0x7FFF; X-Plane and FlightGear cannot, so the
// record is left out and the value goes stale). Deterministic: the same
// scenario and seed give the same messages, byte for byte.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "svs/core/result.h"
#include "svs/datalink/can_frame.h"
#include "svs/datalink/ingest.h"
#include "svs/sim/aircraft.h"
#include "svs/sim/approach.h"
#include "svs/sim/scenario.h"
#include "svs/sim/track.h"
#include "svs/sim/weather_cells.h"

namespace svs::sim {

// The nominal update period of what one protocol carries in this scenario:
// the slowest of its state-carrying streams (the receiving StateStore's
// per-source freshness limit derives from it: 2.5 x + 0.1 s by default). 0 when the scenario does not use it.
double expected_period_s(const Scenario& scenario, datalink::Protocol protocol);

// One message to send: a UDP payload, or a CAN frame.
struct Outgoing {
  double t_s = 0.0;                 // when it is due (simulation time)
  datalink::Protocol protocol = datalink::Protocol::kXPlane;
  bool garbage = false;             // injected on purpose: the display must count it as an error
  std::vector<std::uint8_t> bytes;  // UDP protocols
  datalink::CanFrame frame;         // CAN protocols
  bool is_can() const { return datalink::is_can(protocol); }
};

inline constexpr std::size_t kProtocolCount = datalink::kProtocolCount;

struct SimCounters {
  std::array<std::uint64_t, kProtocolCount> messages{};  // by Protocol, garbage included
  std::array<std::uint64_t, kProtocolCount> garbage{};
  std::uint64_t suppressed = 0;     // messages not sent because of a failure (silent bus, stale GPS)
};

class Simulator {
 public:
  // terrain: heights for the radio altimeter (optional).
  static Result<std::unique_ptr<Simulator>> create(const Scenario& scenario, TerrainHeight terrain = {});
  ~Simulator();

  const Scenario& scenario() const { return scenario_; }
  double duration_s() const { return duration_s_; }
  double time_s() const { return t_s_; }
  // Advances to t (>= now) and returns what falls due in (previous t, t], in time order.
  std::vector<Outgoing> advance_to(double t_s);
  // The truth now.
  const AircraftState& state() const { return state_; }
  // The approach path (generated, or the recorded track's ground path).
  const ApproachPath& path() const { return *path_; }
  const SimCounters& counters() const { return counters_; }
  const TrackStats* track_stats() const { return track_ ? &track_->stats : nullptr; }
  // Whether a failure of this kind is active at t (a transmitter leaves out or flags what it carries).
  bool failed(FailureKind k, double t_s) const;
  // Failures active at t, e.g. {"attitude", "gps_stale"}.
  std::vector<std::string> active_failures(double t_s) const;

 private:
  struct Stream {
    StreamSpec spec;
    double offset_s = 0.0;
    std::uint64_t sent = 0;         // due times are offset + sent / rate: no accumulated rounding
    double next_s() const { return offset_s + static_cast<double>(sent) / spec.rate_hz; }
  };
  explicit Simulator(const Scenario& scenario);
  void emit(Stream& s, double t_s, std::vector<Outgoing>& out);
  void emit_garbage(const FailureSpec& f, std::size_t index, double t_s, std::vector<Outgoing>& out);

  Scenario scenario_;
  std::unique_ptr<ApproachPath> path_;
  std::unique_ptr<Aircraft> aircraft_;
  std::unique_ptr<RecordedTrack> track_;
  std::unique_ptr<TrackPlayer> player_;
  std::unique_ptr<WeatherModel> weather_;
  std::vector<Stream> streams_;
  std::vector<std::uint64_t> garbage_sent_;
  std::array<std::uint8_t, 2048> canas_codes_{};
  std::uint16_t weather_sequence_ = 0;
  std::uint64_t garbage_rng_ = 0x853c49e6748fea9bULL;
  double t_s_ = 0.0;
  bool started_ = false;
  double duration_s_ = 0.0;
  AircraftState state_;
  SimCounters counters_;
};

}  // namespace svs::sim
