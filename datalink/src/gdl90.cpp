#include "svs/datalink/gdl90.h"

#include <algorithm>
#include <cmath>

#include "bytes.h"

namespace svs::datalink {

using namespace detail;

namespace {

constexpr std::uint8_t kFlag = 0x7E;
constexpr std::uint8_t kEscape = 0x7D;

constexpr std::array<std::uint16_t, 256> make_crc_table() {
  std::array<std::uint16_t, 256> t{};
  for (std::uint32_t i = 0; i < 256; ++i) {
    std::uint32_t crc = i << 8;
    for (int b = 0; b < 8; ++b) crc = (crc << 1) ^ ((crc & 0x8000u) ? 0x1021u : 0u);
    t[i] = static_cast<std::uint16_t>(crc);
  }
  return t;
}
constexpr auto kCrcTable = make_crc_table();

constexpr double kLatLonLsb = 180.0 / 8388608.0;  // 2^23

std::string trim_callsign(const std::uint8_t* p, std::size_t n) {
  std::string s;
  for (std::size_t i = 0; i < n; ++i) {
    const char c = static_cast<char>(p[i]);
    s.push_back((c >= 0x20 && c < 0x7F) ? c : '?');
  }
  while (!s.empty() && s.back() == ' ') s.pop_back();
  return s;
}

std::string fixed_text(const std::uint8_t* p, std::size_t n) {
  std::size_t len = 0;
  while (len < n && p[len] != 0) ++len;  // NUL-padded
  return trim_callsign(p, len);
}

Decoded<Gdl90Message> decode_heartbeat(std::span<const std::uint8_t> m) {
  if (m.size() < 7) return decode_failure(DecodeError::kTooShort, "gdl90 heartbeat: " + std::to_string(m.size()) + " bytes, need 7");
  if (m.size() > 7) return decode_failure(DecodeError::kTooLong, "gdl90 heartbeat: " + std::to_string(m.size()) + " bytes, need 7");
  Gdl90Heartbeat h;
  h.gps_position_valid = (m[1] & 0x80) != 0;
  h.maintenance_required = (m[1] & 0x40) != 0;
  h.uat_initialized = (m[1] & 0x01) != 0;
  h.utc_ok = (m[2] & 0x01) != 0;
  h.seconds_since_midnight = (static_cast<std::uint32_t>(m[2] & 0x80) << 9) | le16(&m[3]);
  if (h.seconds_since_midnight >= 86400) {
    return decode_failure(DecodeError::kOutOfRange, "gdl90 heartbeat: timestamp " + std::to_string(h.seconds_since_midnight) + " s");
  }
  h.uplinks_received = static_cast<std::uint16_t>(m[5] >> 3);
  h.basic_long_received = static_cast<std::uint16_t>(((m[5] & 0x03) << 8) | m[6]);
  return Gdl90Message{h};
}

Decoded<Gdl90Message> decode_traffic(std::span<const std::uint8_t> m) {
  const char* what = m[0] == 0x0A ? "gdl90 ownship report" : "gdl90 traffic report";
  if (m.size() < 28) return decode_failure(DecodeError::kTooShort, std::string(what) + ": " + std::to_string(m.size()) + " bytes, need 28");
  if (m.size() > 28) return decode_failure(DecodeError::kTooLong, std::string(what) + ": " + std::to_string(m.size()) + " bytes, need 28");
  Gdl90Traffic t;
  t.ownship = m[0] == 0x0A;
  t.alert_status = static_cast<std::uint8_t>(m[1] >> 4);
  t.address_type = static_cast<std::uint8_t>(m[1] & 0x0F);
  t.address = be24(&m[2]);
  t.lat_deg = sign_extend(be24(&m[5]), 24) * kLatLonLsb;
  t.lon_deg = sign_extend(be24(&m[8]), 24) * kLatLonLsb;
  // Latitude beyond +-90 is returned as it is (per-field validity): Ingest
  // publishes an ownship latitude invalid and drops such a traffic target.
  const std::uint32_t alt = (static_cast<std::uint32_t>(m[11]) << 4) | (m[12] >> 4);
  if (alt != 0xFFF) t.pressure_altitude_ft = alt * 25.0 - 1000.0;
  const std::uint8_t misc = m[12] & 0x0F;
  t.track_type = misc & 0x03;
  t.extrapolated = (misc & 0x04) != 0;
  t.airborne = (misc & 0x08) != 0;
  t.nic = static_cast<std::uint8_t>(m[13] >> 4);
  t.nacp = static_cast<std::uint8_t>(m[13] & 0x0F);
  const std::uint32_t hv = (static_cast<std::uint32_t>(m[14]) << 4) | (m[15] >> 4);
  if (hv != 0xFFF) t.ground_speed_kt = static_cast<double>(hv);
  const std::uint32_t vv = (static_cast<std::uint32_t>(m[15] & 0x0F) << 8) | m[16];
  if (vv != 0x800) {
    const std::int32_t v = sign_extend(vv, 12);
    if (v > 510 || v < -510) t.vertical_speed_reserved = true;  // that field only: the report stands
    else t.vertical_speed_fpm = v * 64.0;
  }
  t.track_deg = m[17] * (360.0 / 256.0);
  t.emitter_category = m[18];
  t.callsign = trim_callsign(&m[19], 8);
  t.emergency = static_cast<std::uint8_t>(m[27] >> 4);
  return Gdl90Message{t};
}

Decoded<Gdl90Message> decode_geo_altitude(std::span<const std::uint8_t> m) {
  if (m.size() < 5) return decode_failure(DecodeError::kTooShort, "gdl90 ownship geometric altitude: " + std::to_string(m.size()) + " bytes, need 5");
  if (m.size() > 5) return decode_failure(DecodeError::kTooLong, "gdl90 ownship geometric altitude: " + std::to_string(m.size()) + " bytes, need 5");
  Gdl90GeoAltitude g;
  g.height_ellipsoid_ft = sign_extend(be16(&m[1]), 16) * 5.0;
  const std::uint16_t vm = be16(&m[3]);
  g.vertical_warning = (vm & 0x8000) != 0;
  if ((vm & 0x7FFF) != 0x7FFF) g.vfom_m = static_cast<double>(vm & 0x7FFF);
  return Gdl90Message{g};
}

Decoded<Gdl90Message> decode_uplink(std::span<const std::uint8_t> m) {
  constexpr std::size_t kSize = 4 + kUatUplinkPayloadBytes;
  if (m.size() < kSize) return decode_failure(DecodeError::kTooShort, "gdl90 uplink: " + std::to_string(m.size()) + " bytes, need 436");
  if (m.size() > kSize) return decode_failure(DecodeError::kTooLong, "gdl90 uplink: " + std::to_string(m.size()) + " bytes, need 436");
  Gdl90Uplink u;
  const std::uint32_t tor = m[1] | (static_cast<std::uint32_t>(m[2]) << 8) | (static_cast<std::uint32_t>(m[3]) << 16);
  if (tor != 0xFFFFFF) u.time_of_reception_80ns = tor;
  std::copy(m.begin() + 4, m.end(), u.payload.begin());
  return Gdl90Message{u};
}

Decoded<Gdl90Message> decode_foreflight(std::span<const std::uint8_t> m) {
  if (m.size() < 2) return decode_failure(DecodeError::kTooShort, "foreflight: no sub-id");
  if (m[1] == 0x00) {
    if (m.size() < 39) return decode_failure(DecodeError::kTooShort, "foreflight id: " + std::to_string(m.size()) + " bytes, need 39");
    if (m.size() > 39) return decode_failure(DecodeError::kTooLong, "foreflight id: " + std::to_string(m.size()) + " bytes, need 39");
    ForeFlightId id;
    id.version = m[2];
    if (id.version != 1) return decode_failure(DecodeError::kBadVersion, "foreflight id: version " + std::to_string(id.version));
    id.serial = be64(&m[3]);
    id.name = fixed_text(&m[11], 8);
    id.long_name = fixed_text(&m[19], 16);
    id.capabilities = be32(&m[35]);
    return Gdl90Message{id};
  }
  if (m[1] == 0x01) {
    if (m.size() < 12) return decode_failure(DecodeError::kTooShort, "foreflight ahrs: " + std::to_string(m.size()) + " bytes, need 12");
    if (m.size() > 12) return decode_failure(DecodeError::kTooLong, "foreflight ahrs: " + std::to_string(m.size()) + " bytes, need 12");
    ForeFlightAhrs a;
    const std::uint16_t roll = be16(&m[2]), pitch = be16(&m[4]), hdg = be16(&m[6]);
    const std::uint16_t ias = be16(&m[8]), tas = be16(&m[10]);
    if (roll != 0x7FFF) {
      const double r = sign_extend(roll, 16) / 10.0;
      a.roll_deg = r;
    }
    if (pitch != 0x7FFF) {
      const double p = sign_extend(pitch, 16) / 10.0;
      a.pitch_deg = p;
    }
    if (hdg != 0xFFFF) {
      a.heading_magnetic = (hdg & 0x8000) != 0;
      const double h = sign_extend(hdg & 0x7FFFu, 15) / 10.0;
      a.heading_deg = h;
    }
    if (ias != 0xFFFF) a.ias_kt = static_cast<double>(ias);
    if (tas != 0xFFFF) a.tas_kt = static_cast<double>(tas);
    return Gdl90Message{a};
  }
  return decode_failure(DecodeError::kUnknownId, "foreflight: sub-id " + std::to_string(m[1]));
}

}  // namespace

std::uint16_t gdl90_crc(std::span<const std::uint8_t> bytes) noexcept {
  std::uint16_t crc = 0;
  for (std::uint8_t b : bytes) {
    crc = static_cast<std::uint16_t>(kCrcTable[crc >> 8] ^ static_cast<std::uint16_t>(crc << 8) ^ b);
  }
  return crc;
}

std::vector<std::uint8_t> gdl90_frame(std::span<const std::uint8_t> message) {
  const std::uint16_t crc = gdl90_crc(message);
  std::vector<std::uint8_t> out;
  out.reserve(message.size() + 8);
  out.push_back(kFlag);
  auto put = [&](std::uint8_t b) {
    if (b == kFlag || b == kEscape) {
      out.push_back(kEscape);
      out.push_back(static_cast<std::uint8_t>(b ^ 0x20));
    } else {
      out.push_back(b);
    }
  };
  for (std::uint8_t b : message) put(b);
  put(static_cast<std::uint8_t>(crc & 0xFF));
  put(static_cast<std::uint8_t>(crc >> 8));
  out.push_back(kFlag);
  return out;
}

std::vector<Gdl90Slice> gdl90_split(std::span<const std::uint8_t> datagram) {
  // Frames are maximal runs of non-flag bytes with a flag on both sides;
  // back-to-back frames may share one flag or use two.
  std::vector<Gdl90Slice> frames;
  std::size_t i = 0;
  while (i < datagram.size()) {
    if (datagram[i] == kFlag) { ++i; continue; }
    std::size_t j = i;
    while (j < datagram.size() && datagram[j] != kFlag) ++j;
    const bool opened = i > 0;  // datagram[i - 1] is a flag by construction
    const bool closed = j < datagram.size();
    frames.push_back(Gdl90Slice{datagram.subspan(i, j - i), opened && closed});
    i = j;
  }
  return frames;
}

Decoded<std::vector<std::uint8_t>> gdl90_unframe(std::span<const std::uint8_t> stuffed) {
  std::vector<std::uint8_t> raw;
  raw.reserve(stuffed.size());
  for (std::size_t i = 0; i < stuffed.size(); ++i) {
    std::uint8_t b = stuffed[i];
    if (b == kFlag) return decode_failure(DecodeError::kBadFraming, "gdl90: flag inside frame");
    if (b == kEscape) {
      if (i + 1 == stuffed.size()) return decode_failure(DecodeError::kBadStuffing, "gdl90: escape byte at end of frame");
      const std::uint8_t next = static_cast<std::uint8_t>(stuffed[++i] ^ 0x20);
      if (next != kFlag && next != kEscape) {
        return decode_failure(DecodeError::kBadStuffing, "gdl90: escaped byte 0x" + std::to_string(next) + " needs no escape");
      }
      b = next;
    }
    raw.push_back(b);
  }
  if (raw.size() < 3) return decode_failure(DecodeError::kTooShort, "gdl90: frame of " + std::to_string(raw.size()) + " bytes");
  const std::uint16_t got = static_cast<std::uint16_t>(raw[raw.size() - 2] | (raw[raw.size() - 1] << 8));
  raw.resize(raw.size() - 2);
  const std::uint16_t want = gdl90_crc(raw);
  if (got != want) return decode_failure(DecodeError::kBadCrc, "gdl90: crc " + std::to_string(got) + " != " + std::to_string(want));
  return raw;
}

Decoded<Gdl90Message> gdl90_decode_message(std::span<const std::uint8_t> m) {
  if (m.empty()) return decode_failure(DecodeError::kTooShort, "gdl90: empty message");
  switch (m[0]) {
    case 0x00: return decode_heartbeat(m);
    case 0x07: return decode_uplink(m);
    case 0x0A:
    case 0x14: return decode_traffic(m);
    case 0x0B: return decode_geo_altitude(m);
    case 0x65: return decode_foreflight(m);
    default: return decode_failure(DecodeError::kUnknownId, "gdl90: message id " + std::to_string(m[0]));
  }
}

std::vector<std::uint8_t> gdl90_encode_heartbeat(const Gdl90Heartbeat& h) {
  std::vector<std::uint8_t> m(7, 0);
  m[0] = 0x00;
  m[1] = static_cast<std::uint8_t>((h.gps_position_valid ? 0x80 : 0) | (h.maintenance_required ? 0x40 : 0) |
                                   (h.uat_initialized ? 0x01 : 0));
  m[2] = static_cast<std::uint8_t>(((h.seconds_since_midnight >> 9) & 0x80) | (h.utc_ok ? 0x01 : 0));
  m[3] = static_cast<std::uint8_t>(h.seconds_since_midnight & 0xFF);
  m[4] = static_cast<std::uint8_t>((h.seconds_since_midnight >> 8) & 0xFF);
  m[5] = static_cast<std::uint8_t>(((h.uplinks_received & 0x1F) << 3) | ((h.basic_long_received >> 8) & 0x03));
  m[6] = static_cast<std::uint8_t>(h.basic_long_received & 0xFF);
  return m;
}

std::vector<std::uint8_t> gdl90_encode_traffic(const Gdl90Traffic& t) {
  std::vector<std::uint8_t> m;
  m.reserve(28);
  m.push_back(t.ownship ? 0x0A : 0x14);
  m.push_back(static_cast<std::uint8_t>((t.alert_status << 4) | (t.address_type & 0x0F)));
  put_be24(m, t.address & 0xFFFFFF);
  put_be24(m, static_cast<std::uint32_t>(static_cast<std::int32_t>(std::lround(t.lat_deg / kLatLonLsb))) & 0xFFFFFF);
  put_be24(m, static_cast<std::uint32_t>(static_cast<std::int32_t>(std::lround(t.lon_deg / kLatLonLsb))) & 0xFFFFFF);
  const std::uint32_t alt = t.pressure_altitude_ft
                                ? static_cast<std::uint32_t>(std::clamp(std::lround((*t.pressure_altitude_ft + 1000.0) / 25.0), 0L, 0xFFEL))
                                : 0xFFFu;
  const std::uint8_t misc = static_cast<std::uint8_t>((t.airborne ? 8 : 0) | (t.extrapolated ? 4 : 0) | (t.track_type & 3));
  m.push_back(static_cast<std::uint8_t>(alt >> 4));
  m.push_back(static_cast<std::uint8_t>(((alt & 0x0F) << 4) | misc));
  m.push_back(static_cast<std::uint8_t>((t.nic << 4) | (t.nacp & 0x0F)));
  const std::uint32_t hv = t.ground_speed_kt ? static_cast<std::uint32_t>(std::clamp(std::lround(*t.ground_speed_kt), 0L, 0xFFEL)) : 0xFFFu;
  const std::uint32_t vv = t.vertical_speed_fpm
                               ? static_cast<std::uint32_t>(std::clamp(std::lround(*t.vertical_speed_fpm / 64.0), -510L, 510L)) & 0xFFFu
                               : 0x800u;
  m.push_back(static_cast<std::uint8_t>(hv >> 4));
  m.push_back(static_cast<std::uint8_t>(((hv & 0x0F) << 4) | (vv >> 8)));
  m.push_back(static_cast<std::uint8_t>(vv & 0xFF));
  double trk = std::fmod(t.track_deg, 360.0);
  if (trk < 0) trk += 360.0;
  m.push_back(static_cast<std::uint8_t>(std::lround(trk / (360.0 / 256.0)) & 0xFF));
  m.push_back(t.emitter_category);
  for (std::size_t i = 0; i < 8; ++i) m.push_back(static_cast<std::uint8_t>(i < t.callsign.size() ? t.callsign[i] : ' '));
  m.push_back(static_cast<std::uint8_t>(t.emergency << 4));
  return m;
}

std::vector<std::uint8_t> gdl90_encode_geo_altitude(const Gdl90GeoAltitude& g) {
  std::vector<std::uint8_t> m{0x0B};
  put_be16(m, static_cast<std::uint32_t>(static_cast<std::int32_t>(std::lround(g.height_ellipsoid_ft / 5.0))) & 0xFFFF);
  const std::uint32_t vfom = g.vfom_m ? static_cast<std::uint32_t>(std::clamp(std::lround(*g.vfom_m), 0L, 0x7FFEL)) : 0x7FFFu;
  put_be16(m, (g.vertical_warning ? 0x8000u : 0u) | vfom);
  return m;
}

std::vector<std::uint8_t> gdl90_encode_uplink(const Gdl90Uplink& u) {
  std::vector<std::uint8_t> m;
  m.reserve(4 + u.payload.size());
  m.push_back(0x07);
  const std::uint32_t tor = u.time_of_reception_80ns.value_or(0xFFFFFF);
  m.push_back(static_cast<std::uint8_t>(tor & 0xFF));
  m.push_back(static_cast<std::uint8_t>((tor >> 8) & 0xFF));
  m.push_back(static_cast<std::uint8_t>((tor >> 16) & 0xFF));
  for (std::uint8_t b : u.payload) m.push_back(b);
  return m;
}

std::vector<std::uint8_t> gdl90_encode_foreflight_ahrs(const ForeFlightAhrs& a) {
  std::vector<std::uint8_t> m{0x65, 0x01};
  auto tenths = [](std::optional<double> v, std::uint32_t invalid) {
    return v ? static_cast<std::uint32_t>(static_cast<std::int32_t>(std::lround(*v * 10.0))) & 0xFFFFu : invalid;
  };
  put_be16(m, tenths(a.roll_deg, 0x7FFF));
  put_be16(m, tenths(a.pitch_deg, 0x7FFF));
  put_be16(m, a.heading_deg ? ((tenths(a.heading_deg, 0) & 0x7FFFu) | (a.heading_magnetic ? 0x8000u : 0u)) : 0xFFFFu);
  put_be16(m, a.ias_kt ? static_cast<std::uint32_t>(std::lround(*a.ias_kt)) & 0xFFFF : 0xFFFFu);
  put_be16(m, a.tas_kt ? static_cast<std::uint32_t>(std::lround(*a.tas_kt)) & 0xFFFF : 0xFFFFu);
  return m;
}

std::vector<std::uint8_t> gdl90_encode_foreflight_id(const ForeFlightId& id) {
  std::vector<std::uint8_t> m{0x65, 0x00, id.version};
  put_be64(m, id.serial);
  for (std::size_t i = 0; i < 8; ++i) m.push_back(static_cast<std::uint8_t>(i < id.name.size() ? id.name[i] : 0));
  for (std::size_t i = 0; i < 16; ++i) m.push_back(static_cast<std::uint8_t>(i < id.long_name.size() ? id.long_name[i] : 0));
  put_be32(m, id.capabilities);
  return m;
}

}  // namespace svs::datalink
