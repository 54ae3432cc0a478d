// simulator.cpp — scenario run and transmitters (svs/sim/simulator.h).
#include "svs/sim/simulator.h"

#include <cassert>
#include <algorithm>
#include <cmath>

#include "svs/datalink/canaerospace.h"
#include "svs/datalink/canfix.h"
#include "svs/datalink/flightgear.h"
#include "svs/datalink/flightgear_native.h"
#include "svs/datalink/gdl90.h"
#include "svs/datalink/weather.h"
#include "svs/datalink/xplane.h"
#include "svs/core/units.h"

namespace svs::sim {
namespace {

using datalink::CanFrame;
using datalink::Protocol;

constexpr double kKtToMps = 0.514444;

std::size_t slot(Protocol p) { return static_cast<std::size_t>(p); }

// CANaerospace ids (docs/protocols/canaerospace.md).
enum CanasId : std::uint16_t {
  kCanasPitch = 311, kCanasRoll = 312, kCanasVs = 314, kCanasIas = 315, kCanasTas = 316, kCanasBaro = 319,
  kCanasAltitude = 320, kCanasHeading = 321, kCanasPressureAltitude = 322, kCanasAoa = 328, kCanasLat = 1036,
  kCanasLon = 1037, kCanasHae = 1038, kCanasGs = 1039, kCanasTrack = 1040, kCanasRadioHeight = 1070,
};
// CAN-FIX parameter ids (datalink/src/canfix.cpp's table).
enum CanfixId : std::uint16_t {
  kFixPitch = 384, kFixRoll = 385, kFixAoa = 386, kFixIas = 387, kFixAltitude = 388, kFixHeading = 389, kFixVs = 390,
  kFixLat = 451, kFixLon = 452, kFixGs = 453, kFixTrack = 454,
};

// A CANaerospace ERROR message: the sensor reports it has no valid value.
CanFrame canas_error(std::uint16_t id, std::uint8_t node, std::uint8_t code) {
  CanFrame f;
  f.id = id;
  f.dlc = 8;
  f.data = {node, static_cast<std::uint8_t>(datalink::CanasDataType::kError), 0, code, 0, 0, 0, 1};
  return f;
}

std::vector<std::uint8_t> framed(const std::vector<std::uint8_t>& message) { return datalink::gdl90_frame(message); }

void append(std::vector<std::uint8_t>& to, const std::vector<std::uint8_t>& bytes) {
  to.insert(to.end(), bytes.begin(), bytes.end());
}


}  // namespace

double expected_period_s(const Scenario& scenario, datalink::Protocol protocol) {
  double period = 0.0;
  for (const StreamSpec& s : scenario.datalink.streams) {
    if (s.protocol != protocol || s.group == StreamGroup::kHeartbeat) continue;
    period = std::max(period, 1.0 / s.rate_hz);
  }
  return period;
}

Simulator::Simulator(const Scenario& scenario) : scenario_(scenario) {}
Simulator::~Simulator() = default;

Result<std::unique_ptr<Simulator>> Simulator::create(const Scenario& scenario, TerrainHeight terrain) {
  std::unique_ptr<Simulator> sim(new Simulator(scenario));
  const Scenario& sc = sim->scenario_;
  if (sc.approach.kind == ApproachKind::kStraightIn) {
    // The turn radius follows the speed flown on the intermediate segment.
    const double v = (sc.speeds.back().ias_kt + 10.0) * kKtToMps;
    sim->path_ = std::make_unique<ApproachPath>(ApproachPath::straight_in(sc.runway, sc.approach, v));
    sim->aircraft_ = std::make_unique<Aircraft>(sim->scenario_, *sim->path_, terrain);
    sim->state_ = sim->aircraft_->state();
    sim->duration_s_ = sc.duration_s;
    if (sim->duration_s_ <= 0.0) {
      // Until the threshold: fly a copy ahead (deterministic, so the copy matches).
      Aircraft probe(sim->scenario_, *sim->path_);
      while (!probe.past_threshold() && probe.state().t_s < 3600.0) probe.step();
      sim->duration_s_ = probe.state().t_s;
    }
  } else {
    auto track = read_track(sc.approach.track_file, sc.approach.track_format);
    if (!track) return track.error();
    sim->track_ = std::make_unique<RecordedTrack>(std::move(*track));
    sim->path_ = std::make_unique<ApproachPath>(ApproachPath::straight_in(sc.runway, sc.approach, 70.0));
    std::vector<glm::dvec3> pts;
    for (const TrackSample& s : sim->track_->samples) {
      if (s.t_s < sc.approach.track_start_s) continue;
      glm::dvec3 p = sim->path_->frame().to_enu({s.lat_deg, s.lon_deg, 0.0});
      const auto alt = s.msl_altitude_ft ? s.msl_altitude_ft : s.geo_altitude_ft ? s.geo_altitude_ft : s.baro_altitude_ft;
      p.z = alt.value_or(0.0) * units::kFeetToMetres;
      pts.push_back(p);
    }
    if (pts.size() < 2) return make_error(ErrorCode::kConfig, sc.approach.track_file + ": track_start_s leaves fewer than two samples");
    sim->path_ = std::make_unique<ApproachPath>(ApproachPath::through(sc.runway, std::move(pts)));
    sim->player_ = std::make_unique<TrackPlayer>(*sim->track_, sim->path_->frame(), terrain);
    const double left = sim->track_->duration_s() - sc.approach.track_start_s;
    sim->duration_s_ = sc.duration_s > 0.0 ? std::min(sc.duration_s, left) : left;
    sim->state_ = sim->player_->at(sc.approach.track_start_s);
    sim->state_.t_s = 0.0;
  }
  sim->weather_ = std::make_unique<WeatherModel>(sim->scenario_);
  // Streams start staggered by 1 ms each so a burst never lands in one instant.
  for (std::size_t i = 0; i < sc.datalink.streams.size(); ++i) {
    sim->streams_.push_back({sc.datalink.streams[i], 0.001 * static_cast<double>(i), 0});
  }
  sim->garbage_sent_.assign(sc.failures.size(), 0);
  return sim;
}

bool Simulator::failed(FailureKind k, double t_s) const {
  return std::any_of(scenario_.failures.begin(), scenario_.failures.end(),
                     [&](const FailureSpec& f) { return f.kind == k && f.active(t_s); });
}

std::vector<std::string> Simulator::active_failures(double t_s) const {
  std::vector<std::string> out;
  for (const FailureSpec& f : scenario_.failures) {
    if (f.active(t_s) && std::find(out.begin(), out.end(), to_string(f.kind)) == out.end()) out.emplace_back(to_string(f.kind));
  }
  return out;
}

std::vector<Outgoing> Simulator::advance_to(double t_s) {
  assert(t_s + 1e-9 >= t_s_ && "the simulator's clock only goes forward");
  std::vector<Outgoing> out;
  const auto emit_due = [&] {
    for (Stream& s : streams_) {
      while (s.next_s() <= t_s_ + 1e-9) {
        emit(s, s.next_s(), out);
        ++s.sent;
      }
    }
    for (std::size_t i = 0; i < scenario_.failures.size(); ++i) {
      const FailureSpec& f = scenario_.failures[i];
      if (f.kind != FailureKind::kGarbage) continue;
      for (double due = f.at_s + static_cast<double>(garbage_sent_[i]) / f.rate_hz; due <= t_s_ + 1e-9 && f.active(due);
           due = f.at_s + static_cast<double>(garbage_sent_[i]) / f.rate_hz) {
        emit_garbage(f, i, due, out);
        ++garbage_sent_[i];
      }
    }
  };
  // What is due at the very start goes out with the first call, however early.
  if (!started_) {
    started_ = true;
    emit_due();
  }
  while (t_s_ + 1e-9 < t_s) {
    const double next = std::min(t_s, t_s_ + Aircraft::kStepS);
    if (aircraft_) {
      // The dynamics run on their own fixed grid, independent of how often we are called.
      while (aircraft_->state().t_s + Aircraft::kStepS <= next + 1e-9) aircraft_->step();
      state_ = aircraft_->state();
    } else {
      state_ = player_->at(scenario_.approach.track_start_s + next);
      state_.t_s = next;
    }
    t_s_ = next;
    emit_due();
  }
  std::stable_sort(out.begin(), out.end(), [](const Outgoing& a, const Outgoing& b) { return a.t_s < b.t_s; });
  return out;
}

void Simulator::emit(Stream& stream, double t, std::vector<Outgoing>& out) {
  const AircraftState& s = state_;
  const Protocol p = stream.spec.protocol;
  const std::uint8_t node = scenario_.datalink.node_id;
  if (datalink::is_can(p) && failed(FailureKind::kCanSilent, t)) {
    ++counters_.suppressed;
    return;
  }
  const bool att_fail = failed(FailureKind::kAttitude, t);
  const bool hdg_fail = failed(FailureKind::kHeading, t);
  const bool alt_fail = failed(FailureKind::kAltitude, t);
  const bool gps_stale = failed(FailureKind::kGpsStale, t);
  const auto push_udp = [&](std::vector<std::uint8_t> bytes) {
    Outgoing o;
    o.t_s = t;
    o.protocol = p;
    o.bytes = std::move(bytes);
    ++counters_.messages[slot(p)];
    out.push_back(std::move(o));
  };
  const auto push_can = [&](const CanFrame& f) {
    Outgoing o;
    o.t_s = t;
    o.protocol = p;
    o.frame = f;
    ++counters_.messages[slot(p)];
    out.push_back(std::move(o));
  };
  const auto canas = [&](std::uint16_t id, double value, bool bad) {
    const std::uint8_t code = canas_codes_[id]++;
    push_can(bad ? canas_error(id, node, code) : datalink::canas_encode_float(id, node, code, value));
  };
  const auto canfix = [&](std::uint16_t id, double value, bool bad) { push_can(datalink::canfix_encode(id, node, value, false, bad)); };

  switch (p) {
    case Protocol::kCanAerospace:
      if (stream.spec.group == StreamGroup::kAttitude) {
        canas(kCanasPitch, s.pitch_deg, att_fail);
        canas(kCanasRoll, s.roll_deg, att_fail);
        canas(kCanasHeading, s.heading_deg, hdg_fail);
      } else if (stream.spec.group == StreamGroup::kAirData) {
        canas(kCanasIas, s.ias_kt, false);
        canas(kCanasTas, s.tas_kt, false);
        canas(kCanasAltitude, s.position.altitude_ft_msl, alt_fail);
        canas(kCanasPressureAltitude, s.pressure_altitude_ft, alt_fail);
        canas(kCanasVs, s.vs_fpm, alt_fail);
        canas(kCanasBaro, s.baro_hpa, false);
        canas(kCanasAoa, s.aoa_deg, att_fail);
        if (s.radio_height_ft && *s.radio_height_ft < 2500.0) canas(kCanasRadioHeight, *s.radio_height_ft, false);
      } else if (gps_stale) {
        ++counters_.suppressed;  // the receiver stops reporting
      } else {
        canas(kCanasLat, s.position.lat_deg, false);
        canas(kCanasLon, s.position.lon_deg, false);
        canas(kCanasHae, s.height_ellipsoid_ft, false);
        canas(kCanasGs, s.ground_speed_kt, false);
        canas(kCanasTrack, s.track_deg, false);
      }
      return;
    case Protocol::kCanFix:
      if (stream.spec.group == StreamGroup::kAttitude) {
        canfix(kFixPitch, s.pitch_deg, att_fail);
        canfix(kFixRoll, s.roll_deg, att_fail);
        canfix(kFixHeading, wrap_360(s.heading_deg), hdg_fail);
      } else if (stream.spec.group == StreamGroup::kAirData) {
        canfix(kFixIas, s.ias_kt, false);
        canfix(kFixAltitude, s.position.altitude_ft_msl, alt_fail);
        canfix(kFixVs, s.vs_fpm, alt_fail);
        canfix(kFixAoa, s.aoa_deg, att_fail);
      } else if (gps_stale) {
        ++counters_.suppressed;
      } else {
        canfix(kFixLat, s.position.lat_deg, false);
        canfix(kFixLon, s.position.lon_deg, false);
        canfix(kFixGs, s.ground_speed_kt, false);
        canfix(kFixTrack, wrap_360(s.track_deg), false);
      }
      return;
    case Protocol::kXPlane: {
      // X-Plane cannot flag a failed value: the record that carries it is left out.
      std::vector<datalink::XPlaneRecord> r;
      r.push_back({3, {static_cast<float>(s.ias_kt), 0.0f, static_cast<float>(s.tas_kt), static_cast<float>(s.ground_speed_kt)}});
      if (!alt_fail) r.push_back({4, {0.0f, 0.0f, static_cast<float>(s.vs_fpm)}});
      if (!att_fail && !hdg_fail) {
        r.push_back({17, {static_cast<float>(s.pitch_deg), static_cast<float>(s.roll_deg), static_cast<float>(s.heading_deg),
                          static_cast<float>(s.heading_deg)}});
      }
      r.push_back({18, {static_cast<float>(s.aoa_deg), static_cast<float>(s.sideslip_deg), static_cast<float>(s.track_deg)}});
      if (!gps_stale && !alt_fail) {
        // No terrain under the aircraft (off the simulator's DEM): the AGL slot
        // carries X-Plane's "unused" marker, which the decoder leaves out, so the
        // display shows no radio height rather than 0 ft.
        constexpr float kXPlaneUnused = -999.0f;
        const float agl = s.radio_height_ft ? static_cast<float>(*s.radio_height_ft) : kXPlaneUnused;
        r.push_back({20, {static_cast<float>(s.position.lat_deg), static_cast<float>(s.position.lon_deg),
                          static_cast<float>(s.position.altitude_ft_msl), agl}});
      } else {
        ++counters_.suppressed;
      }
      push_udp(datalink::xplane_encode(r));
      return;
    }
    case Protocol::kFlightGear: {
      // One line carries everything and cannot flag a value: any failure silences it.
      if (att_fail || hdg_fail || alt_fail || gps_stale) {
        ++counters_.suppressed;
        return;
      }
      datalink::FlightGearData d;
      d.lat_deg = s.position.lat_deg;
      d.lon_deg = s.position.lon_deg;
      d.alt_ft_msl = s.position.altitude_ft_msl;
      d.agl_ft = s.radio_height_ft.value_or(datalink::kFlightGearAglUnknownFt);  // no terrain under it: no radio height
      d.pitch_deg = s.pitch_deg;
      d.roll_deg = s.roll_deg;
      d.heading_true_deg = s.heading_deg;
      d.ias_kt = s.ias_kt;
      d.vertical_speed_fpm = s.vs_fpm;
      d.ground_speed_kt = s.ground_speed_kt;
      d.track_deg = s.track_deg;
      d.aoa_deg = s.aoa_deg;
      d.sideslip_deg = s.sideslip_deg;
      d.tas_kt = s.tas_kt;
      d.baro_hpa = s.baro_hpa;
      const std::string line = datalink::flightgear_encode(d);
      push_udp(std::vector<std::uint8_t>(line.begin(), line.end()));
      return;
    }
    case Protocol::kFlightGearNative: {
      // FGNetFDM cannot flag a value either (only AGL has an "unknown" marker).
      if (att_fail || hdg_fail || alt_fail || gps_stale) {
        ++counters_.suppressed;
        return;
      }
      datalink::FlightGearNativeState n;
      n.lat_deg = s.position.lat_deg;
      n.lon_deg = s.position.lon_deg;
      n.alt_ft_msl = s.position.altitude_ft_msl;
      n.agl_ft = s.radio_height_ft;
      n.pitch_deg = s.pitch_deg;
      n.roll_deg = s.roll_deg;
      n.heading_true_deg = s.heading_deg;
      n.aoa_deg = s.aoa_deg;
      n.sideslip_deg = s.sideslip_deg;
      n.cas_kt = s.ias_kt;
      n.tas_kt = s.tas_kt;
      n.ground_speed_kt = s.ground_speed_kt;
      n.track_deg = s.track_deg;
      n.vertical_speed_fpm = s.vs_fpm;
      datalink::FlightGearNativeData d = datalink::flightgear_native_from_state(n);
      d.cur_time = static_cast<std::uint32_t>(std::fmod(t, 86400.0));
      push_udp(datalink::flightgear_native_encode(d));
      return;
    }
    case Protocol::kGdl90: {
      if (stream.spec.group == StreamGroup::kHeartbeat) {
        datalink::Gdl90Heartbeat h;
        h.gps_position_valid = !gps_stale;
        h.uat_initialized = true;
        h.utc_ok = true;
        h.seconds_since_midnight = static_cast<std::uint32_t>(std::fmod(t, 86400.0));
        push_udp(framed(datalink::gdl90_encode_heartbeat(h)));
      } else if (stream.spec.group == StreamGroup::kOwnship) {
        if (gps_stale) {
          ++counters_.suppressed;
          return;
        }
        datalink::Gdl90Traffic o;
        o.ownship = true;
        o.address = 0xADC0DE;
        o.lat_deg = s.position.lat_deg;
        o.lon_deg = s.position.lon_deg;
        if (!alt_fail) o.pressure_altitude_ft = s.pressure_altitude_ft;
        o.airborne = true;
        o.track_type = 1;
        o.nic = 9;
        o.nacp = 10;
        o.ground_speed_kt = s.ground_speed_kt;
        if (!alt_fail) o.vertical_speed_fpm = s.vs_fpm;
        o.track_deg = wrap_360(s.track_deg);
        o.emitter_category = 1;
        o.callsign = "SVSSIM";
        std::vector<std::uint8_t> bytes = framed(datalink::gdl90_encode_traffic(o));
        datalink::Gdl90GeoAltitude g;
        g.height_ellipsoid_ft = s.height_ellipsoid_ft;
        g.vfom_m = 10.0;
        append(bytes, framed(datalink::gdl90_encode_geo_altitude(g)));
        push_udp(std::move(bytes));
      } else {
        datalink::ForeFlightAhrs a;
        if (!att_fail) {
          a.roll_deg = s.roll_deg;
          a.pitch_deg = s.pitch_deg;
        }
        if (!hdg_fail) a.heading_deg = wrap_360(s.heading_deg);
        a.ias_kt = s.ias_kt;
        a.tas_kt = s.tas_kt;
        push_udp(framed(datalink::gdl90_encode_foreflight_ahrs(a)));
      }
      return;
    }
    case Protocol::kWeather: {
      if (weather_->empty()) return;
      for (auto& d : datalink::weather_encode_grid(weather_->grid(t, weather_sequence_++))) push_udp(std::move(d));
      for (auto& d : datalink::weather_encode_hazards(weather_->hazards(t, weather_sequence_++))) push_udp(std::move(d));
      return;
    }
    case Protocol::kXPlaneRref:
      assert(false && "scenario streams never carry xplane-rref (protocol_carries)");
      return;
  }
}

void Simulator::emit_garbage(const FailureSpec& f, std::size_t index, double t, std::vector<Outgoing>& out) {
  // Cycle through the scenario's protocols (or the one named); every frame is
  // built so its decoder must reject it exactly once.
  std::vector<Protocol> targets;
  for (const Stream& s : streams_) {
    if ((!f.protocol || *f.protocol == s.spec.protocol) &&
        std::find(targets.begin(), targets.end(), s.spec.protocol) == targets.end()) {
      targets.push_back(s.spec.protocol);
    }
  }
  if (targets.empty()) return;
  const auto next_random = [&] {
    garbage_rng_ = garbage_rng_ * 6364136223846793005ULL + 1442695040888963407ULL;  // Knuth's MMIX LCG
    return static_cast<std::uint8_t>(garbage_rng_ >> 56);
  };
  const std::uint64_t n = counters_.garbage[0] + counters_.garbage[1] + counters_.garbage[2] + counters_.garbage[3] +
                          counters_.garbage[4] + counters_.garbage[5];
  const Protocol p = targets[(n + index) % targets.size()];
  if (datalink::is_can(p) && failed(FailureKind::kCanSilent, t)) {
    ++counters_.suppressed;
    return;
  }
  Outgoing o;
  o.t_s = t;
  o.protocol = p;
  o.garbage = true;
  if (datalink::is_can(p)) {
    o.frame.id = 0x7F0;  // no CANaerospace or CAN-FIX parameter: rejected as an unknown id
    o.frame.dlc = 8;
    for (auto& b : o.frame.data) b = next_random();
  } else {
    // No 0x7E (a GDL90 flag), no "DATA" / weather magic, not ASCII: one framing/format error.
    o.bytes.resize(24);
    for (auto& b : o.bytes) {
      b = next_random();
      if (b == 0x7E) b = 0x81;
    }
    o.bytes[0] = 0xFF;
  }
  ++counters_.messages[slot(p)];
  ++counters_.garbage[slot(p)];
  out.push_back(std::move(o));
}

}  // namespace svs::sim
