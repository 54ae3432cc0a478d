// xplane_rref_server.cpp — the simulator answering X-Plane RREF subscriptions
// (svs/sim/xplane_rref_server.h).
#include "svs/sim/xplane_rref_server.h"

#include <algorithm>
#include <cmath>

#include "svs/core/units.h"
#include "svs/sim/simulator.h"

namespace svs::sim {
namespace {

constexpr double kKtToMps = units::kKnotsToMps;
constexpr double kHpaToInHg = 1.0 / 33.8639;

// Which failure leaves a dataref out: the same records the DATA transmitter
// drops (17 for attitude/heading, 4 and 20 for altitude, 20 for stale GPS).
enum FailMask : unsigned { kNone = 0, kAtt = 1, kAlt = 2, kGps = 4 };

struct DatarefSource {
  std::string_view path;
  unsigned fails;
  double (*value)(const AircraftState& s, double t_s);
};

// X-Plane's own names and units (developer.x-plane.com/datarefs): the
// display's table (datalink/src/xplane_rref.cpp) plus the running time.
constexpr DatarefSource kModelled[] = {
    {"sim/flightmodel/position/latitude", kGps | kAlt, [](const AircraftState& s, double) { return s.position.lat_deg; }},
    {"sim/flightmodel/position/longitude", kGps | kAlt, [](const AircraftState& s, double) { return s.position.lon_deg; }},
    {"sim/flightmodel/position/elevation", kGps | kAlt,
     [](const AircraftState& s, double) { return s.position.altitude_ft_msl * units::kFeetToMetres; }},
    {"sim/flightmodel/position/y_agl", kGps | kAlt,
     [](const AircraftState& s, double) { return s.radio_height_ft.value_or(0.0) * units::kFeetToMetres; }},
    {"sim/flightmodel/position/psi", kAtt, [](const AircraftState& s, double) { return wrap_360(s.heading_deg); }},
    {"sim/flightmodel/position/theta", kAtt, [](const AircraftState& s, double) { return s.pitch_deg; }},
    {"sim/flightmodel/position/phi", kAtt, [](const AircraftState& s, double) { return s.roll_deg; }},
    {"sim/flightmodel/position/indicated_airspeed", kNone, [](const AircraftState& s, double) { return s.ias_kt; }},
    {"sim/flightmodel/position/true_airspeed", kNone, [](const AircraftState& s, double) { return s.tas_kt * kKtToMps; }},
    {"sim/flightmodel/position/vh_ind_fpm", kAlt, [](const AircraftState& s, double) { return s.vs_fpm; }},
    {"sim/flightmodel/position/groundspeed", kNone, [](const AircraftState& s, double) { return s.ground_speed_kt * kKtToMps; }},
    {"sim/flightmodel/position/hpath", kNone, [](const AircraftState& s, double) { return wrap_360(s.track_deg); }},
    {"sim/flightmodel/position/alpha", kNone, [](const AircraftState& s, double) { return s.aoa_deg; }},
    {"sim/flightmodel/position/beta", kNone, [](const AircraftState& s, double) { return s.sideslip_deg; }},
    {"sim/cockpit2/gauges/actuators/barometer_setting_in_hg_pilot", kNone,
     [](const AircraftState& s, double) { return s.baro_hpa * kHpaToInHg; }},
    {"sim/time/total_running_time_sec", kNone, [](const AircraftState&, double t_s) { return t_s; }},
};

const DatarefSource* find_dataref(std::string_view path) {
  const auto it = std::find_if(std::begin(kModelled), std::end(kModelled), [&](const DatarefSource& d) { return d.path == path; });
  return it == std::end(kModelled) ? nullptr : it;
}

bool same_client(const datalink::UdpPeer& a, const datalink::UdpPeer& b) { return a.port == b.port && a.host == b.host; }

}  // namespace

bool xplane_dataref_modelled(std::string_view path) { return find_dataref(path) != nullptr; }

DatarefValue xplane_dataref_value(std::string_view path, const Simulator& sim) {
  const DatarefSource* it = find_dataref(path);
  if (it == nullptr) return {};
  const double t = sim.time_s();
  const AircraftState& s = sim.state();
  const bool att = sim.failed(FailureKind::kAttitude, t) || sim.failed(FailureKind::kHeading, t);
  const bool alt = sim.failed(FailureKind::kAltitude, t);
  const bool gps = sim.failed(FailureKind::kGpsStale, t);
  DatarefValue v;
  v.known = true;
  v.withheld = ((it->fails & kAtt) && att) || ((it->fails & kAlt) && alt) || ((it->fails & kGps) && gps) ||
               (path == "sim/flightmodel/position/y_agl" && !s.radio_height_ft);
  v.value = static_cast<float>(it->value(s, t));
  return v;
}

datalink::Decoded<datalink::XPlaneRrefRequest> XPlaneRrefServer::request(std::span<const std::uint8_t> datagram,
                                                                         const datalink::UdpPeer& from, double now_s) {
  auto r = datalink::xplane_rref_request_decode(datagram);
  if (!r) {
    ++counters_.bad_requests;
    ++counters_.bad_by_kind[static_cast<std::size_t>(r.error().kind)];
    return r;
  }
  ++counters_.requests;
  const auto it = std::find_if(subscriptions_.begin(), subscriptions_.end(), [&](const RrefSubscription& s) {
    return s.index == r->index && same_client(s.client, from);
  });
  if (r->frequency_hz == 0) {
    if (it != subscriptions_.end()) {
      subscriptions_.erase(it);
      ++counters_.cancellations;
    }
    return r;
  }
  RrefSubscription sub{from, r->index, std::string(r->path), std::min(r->frequency_hz, kMaxFrequencyHz), now_s};
  if (it != subscriptions_.end()) {
    // A repeat (the display resubscribes every few seconds) keeps its schedule; a new path or rate replaces it.
    if (it->dataref == sub.dataref && it->frequency_hz == sub.frequency_hz) return r;
    *it = std::move(sub);
  } else {
    subscriptions_.push_back(std::move(sub));
  }
  if (!xplane_dataref_modelled(r->path)) ++counters_.unknown_datarefs;
  return r;
}

std::vector<RrefReply> XPlaneRrefServer::replies_due(double now_s, const Simulator& sim) {
  std::vector<RrefReply> out;
  std::vector<datalink::XPlaneRrefValue> pairs;
  std::vector<bool> done(subscriptions_.size(), false);
  // One client at a time, in the order it subscribed: its due values in as few datagrams as fit.
  for (std::size_t first = 0; first < subscriptions_.size(); ++first) {
    if (done[first]) continue;
    const datalink::UdpPeer& client = subscriptions_[first].client;
    pairs.clear();
    const auto flush = [&] {
      if (pairs.empty()) return;
      out.push_back({client, datalink::xplane_rref_encode(pairs)});
      counters_.values += pairs.size();
      pairs.clear();
    };
    for (std::size_t i = first; i < subscriptions_.size(); ++i) {
      RrefSubscription& sub = subscriptions_[i];
      if (done[i] || !same_client(sub.client, client)) continue;
      done[i] = true;
      if (sub.next_s > now_s + 1e-9) continue;
      const double period = 1.0 / sub.frequency_hz;
      sub.next_s += period;
      if (sub.next_s <= now_s) sub.next_s = now_s + period;  // fell behind (a stall): no burst to catch up
      const DatarefValue v = xplane_dataref_value(sub.dataref, sim);
      if (v.withheld) {
        ++counters_.withheld;
        continue;
      }
      pairs.push_back({sub.index, v.known ? v.value : 0.0f});
      if (pairs.size() == kMaxPairsPerReply) flush();
    }
    flush();
  }
  return out;
}

void XPlaneRrefServer::service(datalink::UdpSocket& socket, double now_s, const Simulator& sim) {
  while (auto d = socket.receive()) (void)request(d->bytes, d->from, now_s);
  for (const RrefReply& r : replies_due(now_s, sim)) {
    if (socket.send_to(r.to, r.bytes)) ++counters_.replies;
    else ++counters_.send_errors;
  }
}

}  // namespace svs::sim
