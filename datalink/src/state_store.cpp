#include "svs/datalink/state_store.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace svs::datalink {

const char* to_string(Quality q) {
  switch (q) {
    case Quality::kValid: return "valid";
    case Quality::kStale: return "stale";
    case Quality::kInvalid: return "invalid";
    case Quality::kFailed: return "failed";
    case Quality::kNeverReceived: return "never_received";
  }
  return "unknown";
}

const char* to_string(Selection s) {
  switch (s) {
    case Selection::kNone: return "none";
    case Selection::kOnlySource: return "only_source";
    case Selection::kHighestPriority: return "highest_priority";
    case Selection::kFallback: return "fallback";
    case Selection::kBestOfInvalid: return "best_of_invalid";
  }
  return "unknown";
}

double great_circle_m(double lat1_deg, double lon1_deg, double lat2_deg, double lon2_deg) noexcept {
  constexpr double kR = 6371008.8, kRad = 3.14159265358979323846 / 180.0;
  const double p1 = lat1_deg * kRad, p2 = lat2_deg * kRad;
  const double dp = p2 - p1, dl = (lon2_deg - lon1_deg) * kRad;
  const double a = std::sin(dp / 2) * std::sin(dp / 2) + std::cos(p1) * std::cos(p2) * std::sin(dl / 2) * std::sin(dl / 2);
  return 2.0 * kR * std::asin(std::sqrt(std::clamp(a, 0.0, 1.0)));
}

namespace {

constexpr double kKnotMps = 1852.0 / 3600.0;

// b could have been reached from a in the time between them.
bool consistent_fixes(double lat_a, double lon_a, TimePoint ta, double lat_b, double lon_b, TimePoint tb) {
  const double dt = std::max(0.0, std::abs(seconds_between(ta, tb)));
  const double bound = std::max(kPositionJumpFloorM, kPositionJumpMaxSpeedKt * kKnotMps * dt);
  return great_circle_m(lat_a, lon_a, lat_b, lon_b) <= bound;
}

}  // namespace

StateStore::StateStore(FreshnessLimits limits) : limits_(limits) {
  sources_.push_back(Source{SourceConfig{"local", 0, 0.0}, {}, std::nullopt, {}});
}

SourceId StateStore::add_source(SourceConfig config) {
  std::lock_guard lock(mutex_);
  assert(sources_.size() < kMaxSources && "too many datalink sources");
  sources_.push_back(Source{std::move(config), {}, std::nullopt, {}});
  return static_cast<SourceId>(sources_.size() - 1);
}

std::optional<SourceId> StateStore::find_source(const std::string& name) const {
  std::lock_guard lock(mutex_);
  for (std::size_t i = 0; i < sources_.size(); ++i) {
    if (sources_[i].config.name == name) return static_cast<SourceId>(i);
  }
  return std::nullopt;
}

double StateStore::nominal_period_s(ValueId id, SourceId source) const {
  if (source < sources_.size() && sources_[source].config.expected_period_s > 0.0) {
    return sources_[source].config.expected_period_s;
  }
  return value_info(id).expected_period_s;
}

double StateStore::freshness_limit_s(ValueId id, SourceId source) const {
  if (const auto& l = limits_.limit_s[index_of(id)]) return *l;
  if (source < sources_.size()) {
    if (const auto p = sources_[source].config.protocol) {
      if (const auto& l = limits_.protocol_limit_s[static_cast<std::size_t>(*p)]) return *l;
    }
  }
  const double period = std::max(nominal_period_s(id, source), slots_[index_of(id)][source].interval_s);
  return limits_.periods * period + limits_.allowance_s;
}

void StateStore::store_sample(SourceId source, const Sample& s, TimePoint receive_time, bool held) {
  assert(source < sources_.size());
  Slot& slot = slots_[index_of(s.id)][source];
  if (slot.present) {
    // The rate the source really sends at (a FlightGear told to send at 10 Hz
    // against the protocol's nominal 30 Hz), seeded with the nominal period;
    // a gap far over both is an outage, not a rate.
    const double nominal = nominal_period_s(s.id, source);
    const double mean = slot.interval_s > 0.0 ? slot.interval_s : nominal;
    const double dt = seconds_between(slot.receive_time, receive_time);
    if (dt >= 0.0 && dt <= FreshnessLimits::kOutageIntervals * std::max(nominal, mean)) {
      slot.interval_s = mean + FreshnessLimits::kIntervalWeight * (dt - mean);
    }
  }
  slot.present = true;
  slot.value = s.value;
  slot.quality = held ? Quality::kInvalid : s.quality;
  slot.receive_time = receive_time;
  slot.source_time = s.source_time;
  slot.held_by_position_check = held;
}

bool StateStore::check_fix(Source& src, double lat, double lon, TimePoint t) {
  PositionCheck& pc = src.position;
  const Fix f{lat, lon, t};
  if (!pc.accepted || consistent_fixes(pc.accepted->lat_deg, pc.accepted->lon_deg, pc.accepted->t, lat, lon, t)) {
    pc.accepted = f;
    pc.consistent_candidates = 0;
    return true;
  }
  const Fix& c = pc.last_candidate;
  if (pc.consistent_candidates > 0 && consistent_fixes(c.lat_deg, c.lon_deg, c.t, lat, lon, t)) {
    ++pc.consistent_candidates;
  } else {
    pc.consistent_candidates = 1;
  }
  pc.last_candidate = f;
  if (pc.consistent_candidates >= kPositionConfirmFixes) {
    pc.accepted = f;
    pc.consistent_candidates = 0;
    src.counters.position_reacquired++;
    return true;
  }
  src.counters.position_jumps++;
  return false;
}

void StateStore::publish(SourceId source, std::span<const Sample> samples, TimePoint receive_time) {
  std::lock_guard lock(mutex_);
  assert(source < sources_.size());
  Source& src = sources_[source];
  // The position rate check (state_store.h): datalink sources only.
  bool has_fix = false, hold = false;
  bool lat_here = false, lon_here = false;
  if (source != 0) {
    for (const Sample& s : samples) {
      if (s.quality != Quality::kValid) continue;
      if (s.id == ValueId::kLatitude) { src.position.lat_deg = s.value; lat_here = true; }
      if (s.id == ValueId::kLongitude) { src.position.lon_deg = s.value; lon_here = true; }
    }
    if ((lat_here || lon_here) && src.position.lat_deg && src.position.lon_deg) {
      has_fix = true;
      hold = !check_fix(src, *src.position.lat_deg, *src.position.lon_deg, receive_time);
    }
  }
  for (const Sample& s : samples) {
    const bool component = s.id == ValueId::kLatitude || s.id == ValueId::kLongitude;
    store_sample(source, s, receive_time, has_fix && hold && component && s.quality == Quality::kValid);
  }
  if (has_fix && !hold) {
    // A component that came in an earlier message and was held there is part
    // of this accepted fix: valid again (CAN sends latitude and longitude apart).
    const auto release = [&](ValueId id, const std::optional<double>& v) {
      Slot& slot = slots_[index_of(id)][source];
      if (slot.held_by_position_check && v && slot.value == *v) {
        slot.quality = Quality::kValid;
        slot.held_by_position_check = false;
      }
    };
    if (!lat_here) release(ValueId::kLatitude, src.position.lat_deg);
    if (!lon_here) release(ValueId::kLongitude, src.position.lon_deg);
  }
  src.last_receive = receive_time;
}

void StateStore::publish_position(const Position& p, TimePoint source_time, TimePoint receive_time,
                                  Quality quality) {
  const Sample s[] = {{ValueId::kLatitude, p.lat_deg, quality, source_time},
                      {ValueId::kLongitude, p.lon_deg, quality, source_time},
                      {ValueId::kAltitudeMsl, p.altitude_ft_msl, quality, source_time}};
  publish(0, s, receive_time);
}

void StateStore::publish_attitude(const Attitude& a, TimePoint source_time, TimePoint receive_time,
                                  Quality quality) {
  const Sample s[] = {{ValueId::kHeading, a.heading_deg, quality, source_time},
                      {ValueId::kPitch, a.pitch_deg, quality, source_time},
                      {ValueId::kRoll, a.roll_deg, quality, source_time}};
  publish(0, s, receive_time);
}

void StateStore::publish_ground_speed(double kt, TimePoint source_time, TimePoint receive_time, Quality quality) {
  const Sample s[] = {{ValueId::kGroundSpeed, kt, quality, source_time}};
  publish(0, s, receive_time);
}

void StateStore::publish_traffic(SourceId source, const Gdl90Traffic& t, TimePoint receive_time) {
  std::lock_guard lock(mutex_);
  auto it = traffic_.find(t.address);
  if (it == traffic_.end() && traffic_.size() >= kMaxTraffic) {
    // Full: replace the oldest target.
    auto oldest = std::min_element(traffic_.begin(), traffic_.end(), [](const auto& a, const auto& b) {
      return a.second.receive_time < b.second.receive_time;
    });
    traffic_.erase(oldest);
  }
  traffic_[t.address] = TrafficSlot{t, source, receive_time};
  sources_[source].last_receive = receive_time;
}

void StateStore::publish_weather_grid(SourceId source, std::shared_ptr<const WeatherGrid> grid,
                                      TimePoint receive_time) {
  std::lock_guard lock(mutex_);
  weather_grid_ = std::move(grid);
  sources_[source].last_receive = receive_time;
}

void StateStore::publish_hazards(SourceId source, std::shared_ptr<const HazardSet> hazards, TimePoint receive_time) {
  std::lock_guard lock(mutex_);
  hazards_ = std::move(hazards);
  sources_[source].last_receive = receive_time;
}

void StateStore::publish_nexrad(SourceId source, std::span<const NexradBlock> blocks, TimePoint receive_time) {
  if (blocks.empty()) return;
  // Copy-on-write outside the lock: snapshots keep sharing the old map.
  std::shared_ptr<const std::map<std::uint32_t, NexradBlock>> current;
  {
    std::lock_guard lock(mutex_);
    current = nexrad_;
  }
  auto next = current ? std::make_shared<std::map<std::uint32_t, NexradBlock>>(*current)
                      : std::make_shared<std::map<std::uint32_t, NexradBlock>>();
  for (const NexradBlock& b : blocks) {
    if (next->size() >= kMaxNexradBlocks && next->find(b.key()) == next->end()) continue;
    (*next)[b.key()] = b;
  }
  std::lock_guard lock(mutex_);
  nexrad_ = std::move(next);  // only the decode thread publishes NEXRAD, so no lost update
  sources_[source].last_receive = receive_time;
}

void StateStore::count_message(SourceId source, TimePoint receive_time) {
  std::lock_guard lock(mutex_);
  sources_[source].counters.messages++;
  sources_[source].last_receive = receive_time;
}

void StateStore::count_error(SourceId source, DecodeError kind) {
  std::lock_guard lock(mutex_);
  auto& c = sources_[source].counters;
  c.decode_errors++;
  c.errors_by_kind[static_cast<std::size_t>(kind)]++;
}

void StateStore::count_values(SourceId source, std::uint64_t published, std::uint64_t unknown_items) {
  std::lock_guard lock(mutex_);
  sources_[source].counters.values += published;
  sources_[source].counters.unknown_items += unknown_items;
}

void StateStore::count_range_errors(SourceId source, std::uint64_t values) {
  if (values == 0) return;
  std::lock_guard lock(mutex_);
  sources_[source].counters.range_errors += values;
}

void StateStore::count_magnetic_unconverted(SourceId source) {
  std::lock_guard lock(mutex_);
  sources_[source].counters.magnetic_unconverted++;
}

void StateStore::count_drops(SourceId source, std::uint64_t n) {
  std::lock_guard lock(mutex_);
  sources_[source].counters.drops += n;
}

void StateStore::count_sequence(SourceId source, std::uint64_t gaps, std::uint64_t repeats) {
  std::lock_guard lock(mutex_);
  sources_[source].counters.sequence_gaps += gaps;
  sources_[source].counters.sequence_repeats += repeats;
}

namespace {

template <typename T>
void combine(Timed<T>& out, const ValueSnapshot& v, bool first) {
  if (first || severity(v.quality) > severity(out.quality)) out.quality = v.quality;
  if (first || v.receive_time < out.receive_time) {
    out.receive_time = v.receive_time;
    out.source_time = v.source_time.value_or(v.receive_time);
  }
  if (first || v.age_s > out.age_s) out.age_s = v.age_s;
}

}  // namespace

StateSnapshot StateStore::snapshot(TimePoint now) {
  StateSnapshot s;
  s.taken_at = now;
  {
    std::lock_guard lock(mutex_);
    for (std::size_t v = 0; v < kValueCount; ++v) {
      ValueSnapshot& out = s.values[v];
      const ValueId id = value_at(v);
      std::optional<SourceId> best_valid, best_any, top;
      std::uint8_t candidates = 0;
      auto effective = [&](SourceId src) {
        const Slot& slot = slots_[v][src];
        if (slot.quality == Quality::kValid && seconds_between(slot.receive_time, now) > freshness_limit_s(id, src)) {
          return Quality::kStale;
        }
        return slot.quality;
      };
      auto better = [&](SourceId a, std::optional<SourceId> b) {
        if (!b) return true;
        const int pa = sources_[a].config.priority, pb = sources_[*b].config.priority;
        if (pa != pb) return pa > pb;
        return slots_[v][a].receive_time > slots_[v][*b].receive_time;
      };
      for (std::size_t src = 0; src < sources_.size(); ++src) {
        const SourceId sid = static_cast<SourceId>(src);
        if (!slots_[v][src].present) continue;
        ++candidates;
        if (better(sid, top)) top = sid;
        if (effective(sid) == Quality::kValid && better(sid, best_valid)) best_valid = sid;
      }
      best_any = top;
      out.candidates = candidates;
      if (!best_any) continue;  // never received
      const SourceId chosen = best_valid ? *best_valid : *best_any;
      if (candidates == 1) {
        out.selection = best_valid ? Selection::kOnlySource : Selection::kBestOfInvalid;
      } else if (!best_valid) {
        out.selection = Selection::kBestOfInvalid;
      } else {
        out.selection = (*best_valid == *top) ? Selection::kHighestPriority : Selection::kFallback;
      }
      const Slot& slot = slots_[v][chosen];
      out.value = slot.value;
      out.quality = effective(chosen);
      out.source = chosen;
      out.receive_time = slot.receive_time;
      out.source_time = slot.source_time;
      out.age_s = seconds_between(slot.receive_time, now);
      out.freshness_limit_s = freshness_limit_s(id, chosen);
      if (last_choice_[v] && *last_choice_[v] != chosen) switches_[v]++;
      last_choice_[v] = chosen;
      out.source_switches = switches_[v];
    }
    s.sources.reserve(sources_.size());
    for (const Source& src : sources_) {
      s.sources.push_back(SourceSnapshot{src.config.name, src.config.priority, src.counters, src.last_receive, src.config.protocol});
    }
    s.traffic.reserve(traffic_.size());
    for (const auto& [addr, t] : traffic_) {
      s.traffic.push_back(TrafficSnapshot{t.report, t.source, seconds_between(t.receive_time, now)});
    }
    s.weather_grid = weather_grid_;
    s.hazards = hazards_;
    s.nexrad = nexrad_;
  }

  const ValueSnapshot& lat = s[ValueId::kLatitude];
  const ValueSnapshot& lon = s[ValueId::kLongitude];
  const ValueSnapshot& alt = s[ValueId::kAltitudeMsl].quality == Quality::kNeverReceived
                                 ? s[ValueId::kPressureAltitude]
                                 : s[ValueId::kAltitudeMsl];
  s.position.value = {lat.value, lon.value, alt.value};
  combine(s.position, lat, true);
  combine(s.position, lon, false);
  combine(s.position, alt, false);

  const ValueSnapshot& hdg = s[ValueId::kHeading];
  const ValueSnapshot& pitch = s[ValueId::kPitch];
  const ValueSnapshot& roll = s[ValueId::kRoll];
  s.attitude.value = {hdg.value, pitch.value, roll.value};
  combine(s.attitude, hdg, true);
  combine(s.attitude, pitch, false);
  combine(s.attitude, roll, false);

  const ValueSnapshot& gs = s[ValueId::kGroundSpeed];
  s.ground_speed_kt.value = gs.value;
  combine(s.ground_speed_kt, gs, true);
  return s;
}

}  // namespace svs::datalink
