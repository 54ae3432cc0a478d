// svs/datalink/state_store.h — the latest value of everything the datalink
// received. Producers (decoders on the datalink threads, the simulator)
// publish; the frame takes one snapshot per frame. Thread-safe: one short
// mutex; a message's values are published together and the snapshot copies
// everything under the same lock, so a frame never sees half a message.
//
// Per value the store keeps the latest sample of every source. The snapshot
// picks, per value, the highest-priority source whose sample is valid (falling
// back to the best non-valid one, so a loss is visible) and records the choice.
//
// Plausibility (docs/protocols/README.md "Plausibility"): the range check of
// each value is Ingest's (values.h); the rate-of-change check of the position
// is the store's, per source, because it needs the source's last fix:
//
//   A fix is this source's latest latitude and longitude (both needed; a
//   source that sends them in separate messages, as CAN does, forms a fix
//   with each of them). It is *implausible* when it lies farther from the
//   source's last accepted fix than an aircraft could have flown since then:
//       great-circle distance > max(kPositionJumpFloorM, kPositionJumpMaxSpeedKt x dt)
//   with dt the time between the two fixes' receive times. An implausible
//   fix's latitude/longitude are stored *invalid* (so the position is not
//   valid) and counted in SourceCounters::position_jumps. kPositionConfirmFixes
//   successive implausible fixes that are consistent with each other (each
//   within the same bound of the one before) confirm the new position: the
//   last of them is stored valid, becomes the accepted fix, and
//   position_reacquired counts it. A source's first fix is accepted as is.
//   Source 0 ("local": the scripted flight, the free camera, tests) is the
//   program itself and not checked; only the datalink sources are.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "svs/datalink/decode.h"
#include "svs/datalink/fisb.h"
#include "svs/datalink/gdl90.h"
#include "svs/datalink/ownship.h"
#include "svs/datalink/protocol.h"
#include "svs/datalink/values.h"
#include "svs/datalink/weather.h"

namespace svs::datalink {

using SourceId = std::uint8_t;
inline constexpr std::size_t kMaxSources = 16;

// The position rate-of-change check (above).
inline constexpr double kPositionJumpFloorM = 500.0;        // GNSS noise, one late datagram at low speed
inline constexpr double kPositionJumpMaxSpeedKt = 1000.0;   // faster than anything the display serves
inline constexpr int kPositionConfirmFixes = 3;             // consistent fixes that confirm a jump

// Great-circle distance on the mean Earth sphere (R = 6,371,008.8 m), metres.
double great_circle_m(double lat1_deg, double lon1_deg, double lat2_deg, double lon2_deg) noexcept;

struct SourceConfig {
  std::string name;                // e.g. "canaerospace:can0", "gdl90:4000"
  int priority = 0;                // higher wins when two sources give the same value
  double expected_period_s = 0.0;  // > 0: this source's nominal period, overrides the value's
  std::optional<Protocol> protocol{};  // selects FreshnessLimits::protocol_limit_s
};

// Freshness (docs/protocols/README.md "Freshness"). A valid value is *held*
// (shown as it last arrived, still valid) until its age exceeds its limit,
// then it is stale. The limit of value v from source s is, first match:
//   limit_s[v]                            (config: [datalink.freshness.values])
//   protocol_limit_s[s's protocol]        (config: [datalink.freshness.sources])
//   periods x period + allowance_s        (config: [datalink.freshness])
// with period the larger of the nominal one (the source's declared period,
// else the value's own, values.h) and the interval the source is seen sending
// v at (a running mean of its receive intervals; an interval over
// kOutageIntervals times the mean is an outage, not a rate, and is not
// averaged in). 2.5 periods tolerate one datagram arriving up to 1.5 periods
// late; the allowance covers scheduling jitter on a loaded machine that a
// fast source's period cannot (at 50 Hz 2.5 periods are only 50 ms).
struct FreshnessLimits {
  static constexpr double kDefaultPeriods = 2.5;
  static constexpr double kDefaultAllowanceS = 0.1;
  static constexpr double kOutageIntervals = 8.0;
  static constexpr double kIntervalWeight = 0.1;  // of each new interval in the running mean
  double periods = kDefaultPeriods;
  double allowance_s = kDefaultAllowanceS;
  std::array<std::optional<double>, kValueCount> limit_s{};
  std::array<std::optional<double>, kProtocolCount> protocol_limit_s{};
  void set(ValueId id, double seconds) { limit_s[index_of(id)] = seconds; }
  void set(Protocol p, double seconds) { protocol_limit_s[static_cast<std::size_t>(p)] = seconds; }
};

struct Sample {
  Sample() = default;
  Sample(ValueId id_, double value_, Quality quality_ = Quality::kValid, std::optional<TimePoint> source_time_ = {})
      : id(id_), value(value_), quality(quality_), source_time(source_time_) {}
  ValueId id = ValueId::kLatitude;
  double value = 0.0;
  Quality quality = Quality::kValid;
  std::optional<TimePoint> source_time;
};

struct SourceCounters {
  std::uint64_t messages = 0;        // decoded without error
  std::uint64_t decode_errors = 0;   // sum of errors_by_kind
  std::uint64_t range_errors = 0;    // values published as invalid by the range check (one per value)
  std::uint64_t position_jumps = 0;  // fixes stored invalid by the position rate check
  std::uint64_t position_reacquired = 0;  // jumps confirmed by kPositionConfirmFixes consistent fixes
  std::uint64_t magnetic_unconverted = 0;  // magnetic headings published invalid: no position (or date) for the model
  std::uint64_t drops = 0;           // lost before decoding (queue overflow, kernel buffer)
  std::uint64_t sequence_gaps = 0;   // messages missing according to a sequence counter
  std::uint64_t sequence_repeats = 0;
  std::uint64_t values = 0;          // values its decoded messages published (valid or not)
  std::uint64_t unknown_items = 0;   // items of a decoded message we do not read, one each (X-Plane RREF: indices outside the table)
  std::array<std::uint64_t, kDecodeErrorCount> errors_by_kind{};
};

// Why the snapshot took a value from the source it did.
enum class Selection : std::uint8_t {
  kNone,             // nobody ever sent this value
  kOnlySource,       // one source gives it
  kHighestPriority,  // several do; the highest-priority one is valid
  kFallback,         // a higher-priority source is not valid; a lower one is used
  kBestOfInvalid,    // no source valid; the highest-priority one shown with its quality
};
const char* to_string(Selection s);

struct ValueSnapshot {
  double value = 0.0;
  Quality quality = Quality::kNeverReceived;
  SourceId source = 0;
  Selection selection = Selection::kNone;
  std::uint8_t candidates = 0;       // sources that ever gave this value
  TimePoint receive_time{};
  std::optional<TimePoint> source_time;
  double age_s = 0.0;                // snapshot time - receive time
  double freshness_limit_s = 0.0;
  std::uint64_t source_switches = 0; // times the chosen source changed
};

struct SourceSnapshot {
  std::string name;
  int priority = 0;
  SourceCounters counters;
  std::optional<TimePoint> last_receive;
  std::optional<Protocol> protocol;
};

struct TrafficSnapshot {
  Gdl90Traffic report;
  SourceId source = 0;
  double age_s = 0.0;
};

// The plain value the frame loop reads: a copy, never a reference into the store.
struct StateSnapshot {
  TimePoint taken_at{};
  std::array<ValueSnapshot, kValueCount> values{};
  const ValueSnapshot& operator[](ValueId id) const { return values[index_of(id)]; }

  // Composites for the frame: quality is the worst component's, receive time
  // the oldest component's, age the largest.
  Timed<Position> position;   // latitude, longitude, altitude MSL (pressure altitude if no MSL)
  Timed<Attitude> attitude;   // heading, pitch, roll
  Timed<double> ground_speed_kt;

  std::vector<SourceSnapshot> sources;  // indexed by SourceId
  std::vector<TrafficSnapshot> traffic;
  std::shared_ptr<const WeatherGrid> weather_grid;
  std::shared_ptr<const HazardSet> hazards;
  std::shared_ptr<const std::map<std::uint32_t, NexradBlock>> nexrad;  // by block key
};
using OwnshipSnapshot = StateSnapshot;

class StateStore {
 public:
  static constexpr std::size_t kMaxTraffic = 64;
  static constexpr std::size_t kMaxNexradBlocks = 20000;

  explicit StateStore(FreshnessLimits limits = {});

  // Registers a source; asserts fewer than kMaxSources. Source 0 is "local"
  // (priority 0), which the publish_position/attitude helpers use.
  SourceId add_source(SourceConfig config);
  std::optional<SourceId> find_source(const std::string& name) const;

  // All samples of one message, under one lock.
  void publish(SourceId source, std::span<const Sample> samples, TimePoint receive_time);

  void publish_position(const Position& p, TimePoint source_time, TimePoint receive_time,
                        Quality quality = Quality::kValid);
  void publish_attitude(const Attitude& a, TimePoint source_time, TimePoint receive_time,
                        Quality quality = Quality::kValid);
  void publish_ground_speed(double kt, TimePoint source_time, TimePoint receive_time,
                            Quality quality = Quality::kValid);

  void publish_traffic(SourceId source, const Gdl90Traffic& t, TimePoint receive_time);
  void publish_weather_grid(SourceId source, std::shared_ptr<const WeatherGrid> grid, TimePoint receive_time);
  void publish_hazards(SourceId source, std::shared_ptr<const HazardSet> hazards, TimePoint receive_time);
  void publish_nexrad(SourceId source, std::span<const NexradBlock> blocks, TimePoint receive_time);

  void count_message(SourceId source, TimePoint receive_time);
  void count_error(SourceId source, DecodeError kind);
  void count_range_errors(SourceId source, std::uint64_t values);
  void count_magnetic_unconverted(SourceId source);
  void count_drops(SourceId source, std::uint64_t n);
  void count_sequence(SourceId source, std::uint64_t gaps, std::uint64_t repeats);
  void count_values(SourceId source, std::uint64_t published, std::uint64_t unknown_items);

  // Not const: choosing a value's source records the choice (switch counts).
  StateSnapshot snapshot(TimePoint now);  // ValueSnapshot::freshness_limit_s: each value's limit


 private:
  struct Slot {
    bool present = false;
    double value = 0.0;
    Quality quality = Quality::kNeverReceived;
    TimePoint receive_time{};
    std::optional<TimePoint> source_time;
    bool held_by_position_check = false;  // stored invalid by the rate check, not by its source
    double interval_s = 0.0;  // running mean of this source's receive intervals for the value; 0 = none yet
  };
  struct Fix {
    double lat_deg = 0.0, lon_deg = 0.0;
    TimePoint t{};
  };
  struct PositionCheck {
    std::optional<double> lat_deg, lon_deg;  // latest valid components received, before the check
    std::optional<Fix> accepted;
    Fix last_candidate;
    int consistent_candidates = 0;           // the run of implausible fixes consistent with each other
  };
  struct Source {
    SourceConfig config;
    SourceCounters counters;
    std::optional<TimePoint> last_receive;
    PositionCheck position;
  };
  struct TrafficSlot {
    Gdl90Traffic report;
    SourceId source = 0;
    TimePoint receive_time{};
  };

  void store_sample(SourceId source, const Sample& s, TimePoint receive_time, bool held = false);
  // FreshnessLimits' rule for one value of one source (under the lock).
  double freshness_limit_s(ValueId id, SourceId source) const;
  // The source's declared period, else the value's.
  double nominal_period_s(ValueId id, SourceId source) const;
  // The rate check of one fix; true: plausible (or confirmed), store it valid.
  bool check_fix(Source& src, double lat_deg, double lon_deg, TimePoint t);

  FreshnessLimits limits_;
  mutable std::mutex mutex_;
  std::vector<Source> sources_;
  std::array<std::array<Slot, kMaxSources>, kValueCount> slots_{};
  std::array<std::optional<SourceId>, kValueCount> last_choice_{};
  std::array<std::uint64_t, kValueCount> switches_{};
  std::map<std::uint32_t, TrafficSlot> traffic_;
  std::shared_ptr<const WeatherGrid> weather_grid_;
  std::shared_ptr<const HazardSet> hazards_;
  std::shared_ptr<const std::map<std::uint32_t, NexradBlock>> nexrad_;
};

}  // namespace svs::datalink
