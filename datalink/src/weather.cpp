#include "svs/datalink/weather.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>

#include "bytes.h"

namespace svs::datalink {

using namespace detail;

namespace {

constexpr char kMagic[4] = {'S', 'V', 'W', 'X'};

bool finite_all(std::initializer_list<double> v) {
  return std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
}

std::vector<std::vector<std::uint8_t>> chunk(WeatherKind kind, std::uint16_t sequence,
                                             const std::vector<std::uint8_t>& payload, std::size_t max_datagram) {
  const std::size_t per = std::max<std::size_t>(max_datagram, kWeatherHeaderBytes + 1) - kWeatherHeaderBytes;
  const std::size_t count = std::max<std::size_t>(1, (payload.size() + per - 1) / per);
  std::vector<std::vector<std::uint8_t>> out;
  for (std::size_t i = 0; i < count; ++i) {
    const std::size_t begin = i * per;
    const std::size_t n = std::min(per, payload.size() - std::min(begin, payload.size()));
    std::vector<std::uint8_t> d(kMagic, kMagic + 4);
    d.push_back(kWeatherVersion);
    d.push_back(static_cast<std::uint8_t>(kind));
    put_be16(d, sequence);
    put_be16(d, static_cast<std::uint32_t>(i));
    put_be16(d, static_cast<std::uint32_t>(count));
    put_be16(d, static_cast<std::uint32_t>(n));
    put_be16(d, 0);
    d.insert(d.end(), payload.begin() + static_cast<std::ptrdiff_t>(begin),
             payload.begin() + static_cast<std::ptrdiff_t>(begin + n));
    out.push_back(std::move(d));
  }
  return out;
}

}  // namespace

Decoded<WeatherChunk> weather_decode_chunk(std::span<const std::uint8_t> d) {
  if (d.size() < kWeatherHeaderBytes) return decode_failure(DecodeError::kTooShort, "weather: " + std::to_string(d.size()) + " bytes, header needs 16");
  if (std::memcmp(d.data(), kMagic, 4) != 0) return decode_failure(DecodeError::kBadMagic, "weather: magic is not SVWX");
  if (d[4] != kWeatherVersion) return decode_failure(DecodeError::kBadVersion, "weather: version " + std::to_string(d[4]) + ", we speak 1");
  WeatherChunk c;
  if (d[5] != 1 && d[5] != 2) return decode_failure(DecodeError::kUnknownId, "weather: kind " + std::to_string(d[5]));
  c.kind = static_cast<WeatherKind>(d[5]);
  c.sequence = be16(&d[6]);
  c.index = be16(&d[8]);
  c.count = be16(&d[10]);
  const std::uint16_t length = be16(&d[12]);
  if (c.count == 0 || c.count > kWeatherMaxChunks) return decode_failure(DecodeError::kOutOfRange, "weather: chunk count " + std::to_string(c.count));
  if (c.index >= c.count) return decode_failure(DecodeError::kOutOfRange, "weather: chunk " + std::to_string(c.index) + " of " + std::to_string(c.count));
  if (be16(&d[14]) != 0) return decode_failure(DecodeError::kOutOfRange, "weather: reserved header bytes not zero");
  if (d.size() - kWeatherHeaderBytes != length) {
    return decode_failure(d.size() - kWeatherHeaderBytes < length ? DecodeError::kTooShort : DecodeError::kTooLong,
                          "weather: payload length field " + std::to_string(length) + ", datagram carries " +
                              std::to_string(d.size() - kWeatherHeaderBytes));
  }
  c.payload = d.subspan(kWeatherHeaderBytes);
  return c;
}

Decoded<WeatherGrid> weather_decode_grid(std::span<const std::uint8_t> payload, std::uint16_t sequence) {
  BeReader r(payload);
  WeatherGrid g;
  g.sequence = sequence;
  g.south_lat_deg = r.f64v();
  g.west_lon_deg = r.f64v();
  g.cell_lat_deg = r.f32v();
  g.cell_lon_deg = r.f32v();
  g.nx = r.u16();
  g.ny = r.u16();
  const std::uint16_t nz = r.u16();
  if (!r.ok()) return decode_failure(DecodeError::kTooShort, "weather grid: header truncated");
  if (!finite_all({g.south_lat_deg, g.west_lon_deg, g.cell_lat_deg, g.cell_lon_deg})) {
    return decode_failure(DecodeError::kNonFinite, "weather grid: origin or cell size not finite");
  }
  if (g.south_lat_deg < -90 || g.south_lat_deg > 90 || g.west_lon_deg < -180 || g.west_lon_deg > 180) {
    return decode_failure(DecodeError::kOutOfRange, "weather grid: origin outside the globe");
  }
  if (!(g.cell_lat_deg > 0 && g.cell_lat_deg <= 10 && g.cell_lon_deg > 0 && g.cell_lon_deg <= 10)) {
    return decode_failure(DecodeError::kOutOfRange, "weather grid: cell size outside (0, 10] deg");
  }
  const std::size_t cells = std::size_t{g.nx} * g.ny * nz;
  if (cells == 0 || cells > kWeatherMaxCells) return decode_failure(DecodeError::kOutOfRange, "weather grid: " + std::to_string(cells) + " cells");
  const std::size_t need = 4u * nz + 20u * cells;
  if (r.remaining() < need) return decode_failure(DecodeError::kTooShort, "weather grid: cell data truncated");
  if (r.remaining() > need) return decode_failure(DecodeError::kTooLong, "weather grid: bytes after the last cell");
  g.layer_base_ft.resize(nz);
  for (auto& z : g.layer_base_ft) {
    z = r.f32v();
    if (!std::isfinite(z)) return decode_failure(DecodeError::kNonFinite, "weather grid: layer base not finite");
  }
  if (!std::is_sorted(g.layer_base_ft.begin(), g.layer_base_ft.end())) {
    return decode_failure(DecodeError::kOutOfRange, "weather grid: layer bases not ascending");
  }
  g.cells.resize(cells);
  for (auto& c : g.cells) {
    c = {r.f32v(), r.f32v(), r.f32v(), r.f32v(), r.f32v()};
    if (!finite_all({c.reflectivity_dbz, c.wind_u_mps, c.wind_v_mps, c.wind_w_mps, c.turbulence_edr})) {
      return decode_failure(DecodeError::kNonFinite, "weather grid: cell value not finite");
    }
  }
  return g;
}

Decoded<HazardSet> weather_decode_hazards(std::span<const std::uint8_t> payload, std::uint16_t sequence) {
  BeReader r(payload);
  HazardSet set;
  set.sequence = sequence;
  const std::uint16_t n = r.u16();
  if (!r.ok()) return decode_failure(DecodeError::kTooShort, "weather hazards: no count");
  for (std::uint16_t i = 0; i < n; ++i) {
    HazardCell c;
    c.id = r.u32();
    c.base_ft = r.f32v();
    c.top_ft = r.f32v();
    c.intensity = r.u8();
    const auto trend = static_cast<std::int8_t>(r.u8());
    const std::uint8_t nv = r.u8();
    if (!r.ok()) return decode_failure(DecodeError::kTooShort, "weather hazards: cell " + std::to_string(i) + " truncated");
    if (!std::isfinite(c.base_ft) || !std::isfinite(c.top_ft)) return decode_failure(DecodeError::kNonFinite, "weather hazards: base/top not finite");
    if (c.base_ft > c.top_ft) return decode_failure(DecodeError::kOutOfRange, "weather hazards: base above top");
    if (c.intensity > 6) return decode_failure(DecodeError::kOutOfRange, "weather hazards: intensity " + std::to_string(c.intensity));
    if (trend < -1 || trend > 1) return decode_failure(DecodeError::kOutOfRange, "weather hazards: trend " + std::to_string(trend));
    c.trend = static_cast<HazardTrend>(trend);
    if (nv < 3) return decode_failure(DecodeError::kOutOfRange, "weather hazards: polygon of " + std::to_string(nv) + " vertices");
    c.polygon.resize(nv);
    for (auto& v : c.polygon) {
      v[0] = static_cast<std::int32_t>(r.u32()) * 1e-7;
      v[1] = static_cast<std::int32_t>(r.u32()) * 1e-7;
      if (r.ok() && (std::abs(v[0]) > 90.0 || std::abs(v[1]) > 180.0)) {
        return decode_failure(DecodeError::kOutOfRange, "weather hazards: vertex outside the globe");
      }
    }
    if (!r.ok()) return decode_failure(DecodeError::kTooShort, "weather hazards: polygon truncated");
    set.cells.push_back(std::move(c));
  }
  if (r.remaining() != 0) return decode_failure(DecodeError::kTooLong, "weather hazards: bytes after the last cell");
  return set;
}

std::vector<std::vector<std::uint8_t>> weather_encode_grid(const WeatherGrid& g, std::size_t max_datagram_bytes) {
  std::vector<std::uint8_t> p;
  put_f64_be(p, g.south_lat_deg);
  put_f64_be(p, g.west_lon_deg);
  put_f32_be(p, static_cast<float>(g.cell_lat_deg));
  put_f32_be(p, static_cast<float>(g.cell_lon_deg));
  put_be16(p, g.nx);
  put_be16(p, g.ny);
  put_be16(p, static_cast<std::uint32_t>(g.layer_base_ft.size()));
  for (float z : g.layer_base_ft) put_f32_be(p, z);
  for (const WeatherCell& c : g.cells) {
    for (float f : {c.reflectivity_dbz, c.wind_u_mps, c.wind_v_mps, c.wind_w_mps, c.turbulence_edr}) put_f32_be(p, f);
  }
  return chunk(WeatherKind::kGrid, g.sequence, p, max_datagram_bytes);
}

std::vector<std::vector<std::uint8_t>> weather_encode_hazards(const HazardSet& s, std::size_t max_datagram_bytes) {
  std::vector<std::uint8_t> p;
  put_be16(p, static_cast<std::uint32_t>(s.cells.size()));
  for (const HazardCell& c : s.cells) {
    put_be32(p, c.id);
    put_f32_be(p, c.base_ft);
    put_f32_be(p, c.top_ft);
    p.push_back(c.intensity);
    p.push_back(static_cast<std::uint8_t>(static_cast<std::int8_t>(c.trend)));
    p.push_back(static_cast<std::uint8_t>(c.polygon.size()));
    for (const auto& v : c.polygon) {
      put_be32(p, static_cast<std::uint32_t>(static_cast<std::int32_t>(std::lround(v[0] * 1e7))));
      put_be32(p, static_cast<std::uint32_t>(static_cast<std::int32_t>(std::lround(v[1] * 1e7))));
    }
  }
  return chunk(WeatherKind::kHazards, s.sequence, p, max_datagram_bytes);
}

Decoded<std::optional<WeatherReassembler::Complete>> WeatherReassembler::add(const WeatherChunk& c) {
  auto it = std::find_if(pending_.begin(), pending_.end(),
                         [&](const Pending& p) { return p.kind == c.kind && p.sequence == c.sequence; });
  if (it != pending_.end() && it->count != c.count) {
    return decode_failure(DecodeError::kOutOfRange, "weather: chunk count changed within product " + std::to_string(c.sequence));
  }
  if (it == pending_.end()) {
    if (pending_.size() >= max_pending_) {
      pending_.pop_front();
      ++abandoned_;
    }
    pending_.push_back(Pending{c.kind, c.sequence, c.count, 0, std::vector<std::vector<std::uint8_t>>(c.count),
                               std::vector<bool>(c.count, false)});
    it = pending_.end() - 1;
  }
  if (it->have[c.index]) {
    ++duplicates_;
    return std::optional<Complete>{};
  }
  it->have[c.index] = true;
  it->parts[c.index].assign(c.payload.begin(), c.payload.end());
  if (++it->received < it->count) return std::optional<Complete>{};
  Complete done{it->kind, it->sequence, {}};
  for (auto& part : it->parts) done.payload.insert(done.payload.end(), part.begin(), part.end());
  pending_.erase(it);
  return std::optional<Complete>{std::move(done)};
}

}  // namespace svs::datalink
