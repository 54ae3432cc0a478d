#include "svs/datalink/ingest.h"

#include <chrono>
#include <cmath>
#include <vector>

#include "svs/datalink/canfix.h"
#include "svs/datalink/fisb.h"
#include "svs/datalink/flightgear.h"
#include "svs/datalink/flightgear_native.h"
#include "svs/datalink/gdl90.h"
#include "svs/datalink/magnetic_model.h"
#include "svs/datalink/xplane.h"
#include "svs/datalink/xplane_rref.h"
#include "svs/core/units.h"

namespace svs::datalink {

namespace {

constexpr std::size_t kMaxSamples = kValueCount;

struct Batch {
  std::array<Sample, kMaxSamples> s{};
  std::size_t n = 0;
  void add(ValueId id, double v, Quality q = Quality::kValid) {
    if (n < s.size()) s[n++] = Sample{id, v, q, std::nullopt};
  }
  void add(ValueId id, const std::optional<double>& v, Quality q = Quality::kValid) {
    if (v) add(id, *v, q);
  }
  void add_or_invalid(ValueId id, const std::optional<double>& v) { add(id, v.value_or(0.0), v ? Quality::kValid : Quality::kInvalid); }
  // A simulator's height above ground as radio height: above the radio
  // altimeter's range it is "no computed data" (invalid, held at the range's
  // top), not a range error.
  void add_height_above_ground(double agl_ft) {
    const double top = value_info(ValueId::kRadioHeight).max;
    if (std::isfinite(agl_ft) && agl_ft > top) add(ValueId::kRadioHeight, top, Quality::kInvalid);
    else add(ValueId::kRadioHeight, agl_ft);
  }
  std::span<Sample> span() { return {s.data(), n}; }
};

}  // namespace

Ingest::Ingest(StateStore& store, Protocol protocol, SourceId source)
    : store_(store), protocol_(protocol), source_(source) {
  if (protocol == Protocol::kCanAerospace) canas_sequence_ = std::make_unique<CanasSequence>();
}

void Ingest::fail(DecodeError kind) { store_.count_error(source_, kind); }

std::optional<double> Ingest::true_heading(double magnetic_deg) {
  if (!std::isfinite(magnetic_deg)) return magnetic_deg;  // the range check counts it as non_finite
  if (last_fix_) {
    const double year = decimal_year_ ? *decimal_year_
                                      : decimal_year_from_unix(std::chrono::duration<double>(
                                            std::chrono::system_clock::now().time_since_epoch()).count());
    auto f = MagneticModel::wmm2025().field(last_fix_->lat_deg, last_fix_->lon_deg,
                                            last_fix_->height_ft / units::kMetresToFeet / 1000.0, year);
    if (f) return magnetic_deg + f->declination_deg;
  }
  store_.count_magnetic_unconverted(source_);
  return std::nullopt;
}

// The range check (values.h): per value, so one bad field takes down only its
// own value. Counted per value in range_errors and once per message and kind
// (non_finite, out_of_range) in errors_by_kind. A value the source already
// marked invalid or failed is not checked (its number means nothing). An
// invalid value is stored as received when finite (svs monitor shows what
// came), as 0 when not: the store never holds a NaN. decoder_out_of_range:
// fields the decoder found outside their format's range and left out (a
// reserved GDL 90 vertical-velocity code), counted the same way.
void Ingest::publish_checked(std::span<Sample> samples, TimePoint rx, std::uint64_t decoder_out_of_range) {
  std::uint64_t non_finite = 0, out_of_range = decoder_out_of_range;
  for (Sample& s : samples) {
    if (in_range(s.id, s.value)) {
      s.value = normalised(s.id, s.value);
      continue;
    }
    const bool finite = std::isfinite(s.value);
    if (!finite) s.value = 0.0;
    if (s.quality != Quality::kValid) continue;
    s.quality = Quality::kInvalid;
    ++(finite ? out_of_range : non_finite);
  }
  store_.publish(source_, samples, rx);
  store_.count_message(source_, rx);
  store_.count_values(source_, samples.size(), 0);
  store_.count_range_errors(source_, non_finite + out_of_range);
  if (non_finite) store_.count_error(source_, DecodeError::kNonFinite);
  if (out_of_range) store_.count_error(source_, DecodeError::kOutOfRange);
}

void Ingest::datagram(std::span<const std::uint8_t> bytes, TimePoint rx) {
  switch (protocol_) {
    case Protocol::kGdl90: gdl90(bytes, rx); return;
    case Protocol::kWeather: weather(bytes, rx); return;
    case Protocol::kXPlane: {
      auto x = xplane_decode(bytes);
      if (!x) return fail(x.error().kind);
      Batch b;
      b.add(ValueId::kIndicatedAirspeed, x->ias_kt);
      b.add(ValueId::kTrueAirspeed, x->tas_kt);
      b.add(ValueId::kGroundSpeed, x->ground_speed_kt);
      b.add(ValueId::kVerticalSpeed, x->vertical_speed_fpm);
      b.add(ValueId::kPitch, x->pitch_deg);
      b.add(ValueId::kRoll, x->roll_deg);
      b.add(ValueId::kHeading, x->heading_true_deg);
      b.add(ValueId::kAngleOfAttack, x->aoa_deg);
      b.add(ValueId::kSideslip, x->sideslip_deg);
      b.add(ValueId::kTrack, x->track_deg);
      b.add(ValueId::kLatitude, x->lat_deg);
      b.add(ValueId::kLongitude, x->lon_deg);
      b.add(ValueId::kAltitudeMsl, x->alt_ft_msl);
      if (x->alt_ft_agl) b.add_height_above_ground(*x->alt_ft_agl);
      publish_checked(b.span(), rx);
      return;
    }
    case Protocol::kFlightGear: flightgear(bytes, rx); return;
    case Protocol::kFlightGearNative: flightgear_native(bytes, rx); return;
    case Protocol::kXPlaneRref: xplane_rref(bytes, rx); return;
    case Protocol::kCanAerospace:
    case Protocol::kCanFix: fail(DecodeError::kUnsupported); return;  // CAN protocol on a datagram source
  }
}

// X-Plane sends the subscribed datarefs in as many datagrams as it likes, each
// with some of them: each publishes what it carries. An index we did not ask
// for (a subscription of an earlier run) is counted once per datagram.
void Ingest::xplane_rref(std::span<const std::uint8_t> bytes, TimePoint rx) {
  auto x = xplane_rref_decode(bytes);
  if (!x) return fail(x.error().kind);
  if (x->unknown_indices) {
    fail(DecodeError::kUnknownId);
    store_.count_values(source_, 0, x->unknown_indices);
  }
  Batch b;
  for (std::size_t i = 0; i < kValueCount; ++i) {
    const auto& v = x->values[i];
    if (!v) continue;
    if (value_at(i) == ValueId::kRadioHeight) b.add_height_above_ground(*v);
    else b.add(value_at(i), *v);
  }
  if (b.n == 0) return;  // only unknown indices: nothing to publish, already counted
  publish_checked(b.span(), rx);
}

void Ingest::flightgear(std::span<const std::uint8_t> bytes, TimePoint rx) {
  auto f = flightgear_decode(bytes);
  if (!f) return fail(f.error().kind);
  Batch b;
  b.add(ValueId::kLatitude, f->lat_deg);
  b.add(ValueId::kLongitude, f->lon_deg);
  b.add(ValueId::kAltitudeMsl, f->alt_ft_msl);
  if (!(f->agl_ft <= kFlightGearAglUnknownBelowFt)) b.add_height_above_ground(f->agl_ft);  // NaN stays an error
  b.add(ValueId::kPitch, f->pitch_deg);
  b.add(ValueId::kRoll, f->roll_deg);
  b.add(ValueId::kHeading, f->heading_true_deg);
  b.add(ValueId::kIndicatedAirspeed, f->ias_kt);
  b.add(ValueId::kTrueAirspeed, f->tas_kt);
  b.add(ValueId::kVerticalSpeed, f->vertical_speed_fpm);
  b.add(ValueId::kGroundSpeed, f->ground_speed_kt);
  b.add(ValueId::kTrack, f->track_deg);
  b.add(ValueId::kAngleOfAttack, f->aoa_deg);
  b.add(ValueId::kSideslip, f->sideslip_deg);
  b.add(ValueId::kBaroSetting, f->baro_hpa);
  publish_checked(b.span(), rx);
}

void Ingest::flightgear_native(std::span<const std::uint8_t> bytes, TimePoint rx) {
  auto n = flightgear_native_decode(bytes);
  if (!n) return fail(n.error().kind);
  const FlightGearNativeState s = flightgear_native_state(*n);
  Batch b;
  b.add(ValueId::kLatitude, s.lat_deg);
  b.add(ValueId::kLongitude, s.lon_deg);
  b.add(ValueId::kAltitudeMsl, s.alt_ft_msl);
  if (s.agl_ft) b.add_height_above_ground(*s.agl_ft);
  b.add(ValueId::kPitch, s.pitch_deg);
  b.add(ValueId::kRoll, s.roll_deg);
  b.add(ValueId::kHeading, s.heading_true_deg);
  b.add(ValueId::kAngleOfAttack, s.aoa_deg);
  // Not published, measured against FlightGear 2020.3's own properties
  // (docs/protocols/flightgear-native.md): it sends beta = 0 (sideslip -1.5 deg
  // in the properties) and fills the air-mass-relative body velocities with
  // ground-relative ones, so their magnitude is off TAS by the wind.
  //   b.add(ValueId::kSideslip, ...); b.add(ValueId::kTrueAirspeed, ...);
  b.add(ValueId::kIndicatedAirspeed, s.cas_kt);  // calibrated: the closest FGNetFDM has
  b.add(ValueId::kGroundSpeed, s.ground_speed_kt);
  b.add(ValueId::kTrack, s.track_deg);
  b.add(ValueId::kVerticalSpeed, s.vertical_speed_fpm);
  publish_checked(b.span(), rx);
}

void Ingest::gdl90(std::span<const std::uint8_t> bytes, TimePoint rx) {
  for (const auto& frame : gdl90_split(bytes)) {
    if (!frame.delimited) { fail(DecodeError::kBadFraming); continue; }
    auto raw = gdl90_unframe(frame.bytes);
    if (!raw) { fail(raw.error().kind); continue; }
    auto msg = gdl90_decode_message(*raw);
    if (!msg) { fail(msg.error().kind); continue; }
    if (const auto* t = std::get_if<Gdl90Traffic>(&*msg)) {
      if (!t->ownship) {
        // A target beyond the pole has no position: counted, not shown. A
        // reserved vertical-velocity code leaves the target without one.
        if (!in_range(ValueId::kLatitude, t->lat_deg)) {
          store_.count_range_errors(source_, 1);
          fail(DecodeError::kOutOfRange);
          continue;
        }
        store_.publish_traffic(source_, *t, rx);
        store_.count_message(source_, rx);
        if (t->vertical_speed_reserved) {
          store_.count_range_errors(source_, 1);
          fail(DecodeError::kOutOfRange);
        }
        continue;
      }
      Batch b;
      const Quality pos_q = t->position_valid() ? Quality::kValid : Quality::kInvalid;
      if (t->position_valid() && in_range(ValueId::kLatitude, t->lat_deg) && in_range(ValueId::kLongitude, t->lon_deg)) {
        // The height matters little to the declination (0.01 deg per km); pressure altitude will do.
        last_fix_ = Fix{t->lat_deg, t->lon_deg, t->pressure_altitude_ft.value_or(0.0)};
      }
      b.add(ValueId::kLatitude, t->lat_deg, pos_q);
      b.add(ValueId::kLongitude, t->lon_deg, pos_q);
      b.add(ValueId::kPressureAltitude, t->pressure_altitude_ft);
      b.add(ValueId::kGroundSpeed, t->ground_speed_kt);
      if (t->vertical_speed_reserved) b.add(ValueId::kVerticalSpeed, 0.0, Quality::kInvalid);
      else b.add(ValueId::kVerticalSpeed, t->vertical_speed_fpm);
      // The ownship's "track/heading" field is a heading for types 2 (magnetic) and 3 (true).
      if (t->track_type == 1) b.add(ValueId::kTrack, t->track_deg);
      if (t->track_type == 3) b.add(ValueId::kHeading, t->track_deg);
      if (t->track_type == 2) b.add_or_invalid(ValueId::kHeading, true_heading(t->track_deg));
      publish_checked(b.span(), rx, t->vertical_speed_reserved ? 1 : 0);
    } else if (const auto* g = std::get_if<Gdl90GeoAltitude>(&*msg)) {
      Batch b;
      b.add(ValueId::kHeightEllipsoid, g->height_ellipsoid_ft, g->vertical_warning ? Quality::kInvalid : Quality::kValid);
      publish_checked(b.span(), rx);
    } else if (const auto* a = std::get_if<ForeFlightAhrs>(&*msg)) {
      Batch b;
      // 0x7FFF is the AHRS saying "invalid": publish that, so the value is flagged
      // now rather than going stale later.
      b.add_or_invalid(ValueId::kRoll, a->roll_deg);
      b.add_or_invalid(ValueId::kPitch, a->pitch_deg);
      if (a->heading_deg && a->heading_magnetic) b.add_or_invalid(ValueId::kHeading, true_heading(*a->heading_deg));
      else b.add_or_invalid(ValueId::kHeading, a->heading_deg);
      b.add(ValueId::kIndicatedAirspeed, a->ias_kt);
      b.add(ValueId::kTrueAirspeed, a->tas_kt);
      publish_checked(b.span(), rx);
    } else if (const auto* u = std::get_if<Gdl90Uplink>(&*msg)) {
      auto nexrad = uat_uplink_nexrad(u->payload);
      if (!nexrad) { fail(nexrad.error().kind); continue; }
      store_.publish_nexrad(source_, nexrad->blocks, rx);
      store_.count_message(source_, rx);
    } else {
      store_.count_message(source_, rx);  // heartbeat, ForeFlight ID
    }
  }
}

void Ingest::weather(std::span<const std::uint8_t> bytes, TimePoint rx) {
  auto chunk = weather_decode_chunk(bytes);
  if (!chunk) return fail(chunk.error().kind);
  auto done = reassembler_.add(*chunk);
  if (reassembler_.abandoned() != abandoned_seen_) {
    store_.count_sequence(source_, reassembler_.abandoned() - abandoned_seen_, 0);
    abandoned_seen_ = reassembler_.abandoned();
  }
  if (!done) return fail(done.error().kind);
  store_.count_message(source_, rx);
  if (!done->has_value()) return;
  const auto& product = **done;
  if (product.kind == WeatherKind::kGrid) {
    auto grid = weather_decode_grid(product.payload, product.sequence);
    if (!grid) return fail(grid.error().kind);
    store_.publish_weather_grid(source_, std::make_shared<const WeatherGrid>(std::move(grid).value()), rx);
  } else {
    auto hz = weather_decode_hazards(product.payload, product.sequence);
    if (!hz) return fail(hz.error().kind);
    store_.publish_hazards(source_, std::make_shared<const HazardSet>(std::move(hz).value()), rx);
  }
}

void Ingest::can_frame(const CanFrame& frame, TimePoint rx) {
  if (protocol_ == Protocol::kCanAerospace) {
    auto m = canas_decode(frame);
    if (!m) return fail(m.error().kind);
    const auto seq = canas_sequence_->update(m->message_id, m->message_code);
    if (seq.gap || seq.repeat) store_.count_sequence(source_, seq.gap, seq.repeat ? 1 : 0);
    if (seq.repeat) {  // the same message again: counted, not re-published
      store_.count_message(source_, rx);
      return;
    }
    Batch b;
    if (m->value) b.add(m->value_id, *m->value);
    else b.add(m->value_id, 0.0, Quality::kFailed);  // NODATA / ERROR: the source has no good value
    publish_checked(b.span(), rx);
    return;
  }
  if (protocol_ == Protocol::kCanFix) {
    auto p = canfix_decode(frame);
    if (!p) return fail(p.error().kind);
    if (p->index != 0) {  // secondary instances (e.g. a second AHRS) are not used yet
      store_.count_message(source_, rx);
      return;
    }
    Batch b;
    b.add(p->value_id, p->value, p->quality());
    publish_checked(b.span(), rx);
    return;
  }
  fail(DecodeError::kUnsupported);  // datagram protocol on a CAN source
}

}  // namespace svs::datalink
