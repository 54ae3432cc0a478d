#include "svs/datalink/snapshot_json.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <utility>

namespace svs::datalink {

namespace {

void escape(std::string& out, const std::string& s) {
  out += '"';
  for (char c : s) {
    if (c == '"' || c == '\\') { out += '\\'; out += c; }
    else if (static_cast<unsigned char>(c) < 0x20) {
      char b[8];
      std::snprintf(b, sizeof b, "\\u%04x", static_cast<unsigned>(c));
      out += b;
    } else out += c;
  }
  out += '"';
}

void number(std::string& out, double v, const char* fmt = "%.9g") {
  if (!std::isfinite(v)) { out += "null"; return; }
  char b[64];
  std::snprintf(b, sizeof b, fmt, v);
  out += b;
}

void u64(std::string& out, std::uint64_t v) { out += std::to_string(v); }

// ,"key":v for each pair.
void fields(std::string& o, std::initializer_list<std::pair<const char*, std::uint64_t>> kv) {
  for (const auto& [k, v] : kv) {
    o += ",\"";
    o += k;
    o += "\":";
    u64(o, v);
  }
}

void channel_json(std::string& o, const SourceCounters& c, const ChannelStats* ch, bool rref) {
  if (ch != nullptr) {
    o += ",\"channel\":{\"name\":";
    escape(o, ch->name);
    fields(o, {{"received", ch->received}, {"queue_drops", ch->queue_drops}, {"kernel_drops", ch->kernel_drops},
               {"decoded", ch->decoded}});
    o += '}';
  }
  if (!rref) return;
  const auto kind = [&](DecodeError k) { return c.errors_by_kind[static_cast<std::size_t>(k)]; };
  o += ",\"rref\":{\"replies_decoded\":";
  u64(o, c.messages);
  fields(o, {{"values_decoded", c.values},
             {"unknown_indices", c.unknown_items},
             {"bad_packets", kind(DecodeError::kTooShort) + kind(DecodeError::kBadMagic) + kind(DecodeError::kBadLength)}});
  if (ch != nullptr) {
    fields(o, {{"subscriptions_sent", ch->requests_sent}, {"subscription_errors", ch->send_errors},
               {"replies_received", ch->received}});
  }
  o += '}';
}

}  // namespace

std::string snapshot_to_json(const StateSnapshot& s, double elapsed_s, std::span<const ChannelStats> channels) {
  std::string o = "{\"t\":";
  number(o, elapsed_s, "%.3f");
  o += ",\"values\":{";
  bool first = true;
  for (std::size_t i = 0; i < kValueCount; ++i) {
    const ValueSnapshot& v = s.values[i];
    if (v.quality == Quality::kNeverReceived) continue;
    const ValueInfo& info = value_info(value_at(i));
    if (!first) o += ',';
    first = false;
    escape(o, std::string(info.name));
    o += ":{\"value\":";
    number(o, v.value);
    o += ",\"unit\":";
    escape(o, std::string(info.unit));
    o += ",\"source\":";
    escape(o, v.source < s.sources.size() ? s.sources[v.source].name : "?");
    o += ",\"quality\":";
    escape(o, to_string(v.quality));
    o += ",\"age_s\":";
    number(o, v.age_s, "%.4f");
    o += ",\"limit_s\":";
    number(o, v.freshness_limit_s, "%.4f");
    o += ",\"selection\":";
    escape(o, to_string(v.selection));
    o += ",\"candidates\":";
    u64(o, v.candidates);
    o += '}';
  }
  o += "},\"sources\":{";
  first = true;
  for (std::size_t id = 0; id < s.sources.size(); ++id) {
    const SourceSnapshot& src = s.sources[id];
    const SourceCounters& c = src.counters;
    if (src.name == "local" && c.messages == 0) continue;
    if (!first) o += ',';
    first = false;
    escape(o, src.name);
    o += ":{\"priority\":";
    o += std::to_string(src.priority);
    o += ",\"messages\":";
    u64(o, c.messages);
    o += ",\"decode_errors\":";
    u64(o, c.decode_errors);
    o += ",\"drops\":";
    u64(o, c.drops);
    o += ",\"sequence_gaps\":";
    u64(o, c.sequence_gaps);
    o += ",\"sequence_repeats\":";
    u64(o, c.sequence_repeats);
    o += ",\"range_errors\":";
    u64(o, c.range_errors);
    o += ",\"position_jumps\":";
    u64(o, c.position_jumps);
    o += ",\"position_reacquired\":";
    u64(o, c.position_reacquired);
    o += ",\"magnetic_unconverted\":";
    u64(o, c.magnetic_unconverted);
    o += ",\"values\":";
    u64(o, c.values);
    o += ",\"errors\":{";
    bool fe = true;
    for (std::size_t k = 0; k < kDecodeErrorCount; ++k) {
      if (c.errors_by_kind[k] == 0) continue;
      if (!fe) o += ',';
      fe = false;
      escape(o, to_string(static_cast<DecodeError>(k)));
      o += ':';
      u64(o, c.errors_by_kind[k]);
    }
    o += '}';
    const auto ch = std::find_if(channels.begin(), channels.end(), [&](const ChannelStats& x) { return x.source == id; });
    channel_json(o, c, ch == channels.end() ? nullptr : &*ch, src.protocol == Protocol::kXPlaneRref);
    o += '}';
  }
  o += "},\"traffic\":";
  u64(o, s.traffic.size());
  o += ",\"nexrad_blocks\":";
  u64(o, s.nexrad ? s.nexrad->size() : 0);
  o += ",\"weather_grid_sequence\":";
  if (s.weather_grid) u64(o, s.weather_grid->sequence); else o += "null";
  o += ",\"hazard_cells\":";
  u64(o, s.hazards ? s.hazards->cells.size() : 0);
  o += '}';
  return o;
}

}  // namespace svs::datalink
