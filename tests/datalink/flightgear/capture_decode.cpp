// flightgear_capture_decode CAPTURE — decodes a capture of FlightGear UDP
// datagrams with the display's own decoders and prints one JSON object per
// datagram (the decoded values in display units, or the error), then a
// summary with the Ingest counters of each source. Used by
// scripts/flightgear-e2e.sh to compare against FlightGear's property values.
//
// CAPTURE: one datagram per line, "WALL_TIME_S PROTOCOL HEX", PROTOCOL being
// a name protocol_from_name accepts (fgfs, fgfs-native).
#include <cinttypes>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "svs/datalink/flightgear.h"
#include "svs/datalink/flightgear_native.h"
#include "svs/datalink/ingest.h"

using namespace svs;
using namespace svs::datalink;

namespace {

std::vector<std::uint8_t> unhex(const std::string& h) {
  std::vector<std::uint8_t> b;
  for (std::size_t i = 0; i + 1 < h.size(); i += 2) b.push_back(static_cast<std::uint8_t>(std::stoul(h.substr(i, 2), nullptr, 16)));
  return b;
}

void field(std::ostream& o, const char* name, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, ",\"%s\":%.10g", name, v);
  o << buf;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: flightgear_capture_decode CAPTURE\n";
    return 2;
  }
  std::ifstream in(argv[1]);
  if (!in) {
    std::cerr << "cannot read " << argv[1] << "\n";
    return 2;
  }
  StateStore store;
  std::map<Protocol, std::pair<SourceId, std::unique_ptr<Ingest>>> sources;
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    double t = 0;
    std::string proto_name, hex;
    if (!(ls >> t >> proto_name >> hex)) continue;
    const auto proto = protocol_from_name(proto_name);
    if (!proto) {
      std::cerr << "unknown protocol " << proto_name << "\n";
      return 2;
    }
    auto& src = sources[*proto];
    if (!src.second) {
      src.first = store.add_source({to_string(*proto), 20, 0.0});
      src.second = std::make_unique<Ingest>(store, *proto, src.first);
    }
    const std::vector<std::uint8_t> bytes = unhex(hex);
    src.second->datagram(bytes, Clock::now());
    std::ostringstream o;
    char tb[64];
    std::snprintf(tb, sizeof tb, "{\"t\":%.6f", t);
    o << tb << ",\"protocol\":\"" << to_string(*proto) << "\"";
    if (*proto == Protocol::kFlightGear) {
      auto f = flightgear_decode(bytes);
      if (!f) {
        o << ",\"error\":\"" << datalink::to_string(f.error().kind) << "\"}";
      } else {
        field(o, "lat_deg", f->lat_deg);
        field(o, "lon_deg", f->lon_deg);
        field(o, "alt_ft", f->alt_ft_msl);
        field(o, "agl_ft", f->agl_ft);
        field(o, "pitch_deg", f->pitch_deg);
        field(o, "roll_deg", f->roll_deg);
        field(o, "heading_deg", f->heading_true_deg);
        field(o, "ias_kt", f->ias_kt);
        field(o, "tas_kt", f->tas_kt);
        field(o, "vs_fpm", f->vertical_speed_fpm);
        field(o, "gs_kt", f->ground_speed_kt);
        field(o, "track_deg", f->track_deg);
        field(o, "aoa_deg", f->aoa_deg);
        field(o, "sideslip_deg", f->sideslip_deg);
        field(o, "baro_hpa", f->baro_hpa);
        o << "}";
      }
    } else if (*proto == Protocol::kFlightGearNative) {
      auto n = flightgear_native_decode(bytes);
      if (!n) {
        o << ",\"error\":\"" << datalink::to_string(n.error().kind) << "\"}";
      } else {
        const FlightGearNativeState s = flightgear_native_state(*n);
        field(o, "lat_deg", s.lat_deg);
        field(o, "lon_deg", s.lon_deg);
        field(o, "alt_ft", s.alt_ft_msl);
        if (s.agl_ft) field(o, "agl_ft", *s.agl_ft);
        field(o, "pitch_deg", s.pitch_deg);
        field(o, "roll_deg", s.roll_deg);
        field(o, "heading_deg", s.heading_true_deg);
        field(o, "cas_kt", s.cas_kt);
        field(o, "tas_kt", s.tas_kt);
        field(o, "vs_fpm", s.vertical_speed_fpm);
        field(o, "gs_kt", s.ground_speed_kt);
        if (s.track_deg) field(o, "track_deg", *s.track_deg);
        field(o, "aoa_deg", s.aoa_deg);
        field(o, "sideslip_deg", s.sideslip_deg);
        o << "}";
      }
    } else {
      o << ",\"error\":\"not a FlightGear protocol\"}";
    }
    std::cout << o.str() << "\n";
  }
  const auto snap = store.snapshot(Clock::now());
  for (const auto& [proto, src] : sources) {
    const auto& c = snap.sources[src.first].counters;
    std::cout << "{\"summary\":\"" << to_string(proto) << "\",\"messages\":" << c.messages
              << ",\"decode_errors\":" << c.decode_errors << ",\"errors_by_kind\":{";
    bool first = true;
    for (std::size_t k = 0; k < kDecodeErrorCount; ++k) {
      if (!c.errors_by_kind[k]) continue;
      std::cout << (first ? "" : ",") << "\"" << datalink::to_string(static_cast<DecodeError>(k)) << "\":" << c.errors_by_kind[k];
      first = false;
    }
    std::cout << "}}\n";
  }
  return 0;
}
