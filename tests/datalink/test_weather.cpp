#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <random>

#include "svs/datalink/weather.h"

using namespace svs::datalink;

namespace {
WeatherGrid sample_grid(std::uint16_t nx, std::uint16_t ny, std::size_t nz) {
  WeatherGrid g;
  g.sequence = 7;
  g.south_lat_deg = 21.5;
  g.west_lon_deg = -160.5;
  g.cell_lat_deg = 0.01;
  g.cell_lon_deg = 0.02;
  g.nx = nx;
  g.ny = ny;
  for (std::size_t z = 0; z < nz; ++z) g.layer_base_ft.push_back(static_cast<float>(z * 2000));
  for (std::size_t i = 0; i < std::size_t{nx} * ny * nz; ++i) {
    const float f = static_cast<float>(i);
    g.cells.push_back({f * 0.5f, f, -f, 0.1f * f, 0.01f * f});
  }
  return g;
}

HazardSet sample_hazards() {
  HazardSet s;
  s.sequence = 3;
  s.cells.push_back({42, 2000.0f, 35000.0f, 5, HazardTrend::kGrowing, {{22.0, -159.5}, {22.1, -159.5}, {22.1, -159.4}}});
  s.cells.push_back({43, 0.0f, 12000.0f, 2, HazardTrend::kDecaying, {{21.0, -158.0}, {21.2, -158.0}, {21.2, -157.8}, {21.0, -157.8}}});
  return s;
}

struct Fed {
  bool complete = false;
  WeatherKind kind = WeatherKind::kGrid;
  std::uint16_t sequence = 0;
  std::vector<std::uint8_t> payload;
  const Fed* operator->() const { return this; }
  bool has_value() const { return complete; }
};

Fed feed(WeatherReassembler& r, const std::vector<std::vector<std::uint8_t>>& dgrams) {
  Fed out;
  for (const auto& d : dgrams) {
    auto c = weather_decode_chunk(d);
    EXPECT_TRUE(c.ok()) << (c ? "" : c.error().detail);
    auto done = r.add(*c);
    EXPECT_TRUE(done.ok());
    if (done.ok() && done->has_value()) {
      out.complete = true;
      out.kind = done.value()->kind;
      out.sequence = done.value()->sequence;
      out.payload = done.value()->payload;
    }
  }
  return out;
}
}  // namespace

TEST(Weather, GridRoundTripsThroughSeveralChunks) {
  const auto grid = sample_grid(20, 15, 4);  // 1200 cells, ~24 kB -> 18 datagrams
  const auto dgrams = weather_encode_grid(grid, 1400);
  ASSERT_GT(dgrams.size(), 10u);
  for (const auto& d : dgrams) EXPECT_LE(d.size(), 1400u);
  WeatherReassembler r;
  auto done = feed(r, dgrams);
  ASSERT_TRUE(done.has_value());
  auto g = weather_decode_grid(done->payload, done->sequence);
  ASSERT_TRUE(g.ok()) << g.error().detail;
  EXPECT_EQ(g->sequence, 7);
  EXPECT_EQ(g->nx, 20);
  EXPECT_EQ(g->layer_base_ft.size(), 4u);
  EXPECT_EQ(g->cells, grid.cells);
  EXPECT_FLOAT_EQ(g->at(3, 2, 1).wind_u_mps, static_cast<float>((1 * 15 + 2) * 20 + 3));
}

TEST(Weather, ReassemblesChunksArrivingOutOfOrderAndDuplicated) {
  auto dgrams = weather_encode_grid(sample_grid(10, 10, 3), 500);
  std::mt19937 rng(5);
  std::shuffle(dgrams.begin(), dgrams.end(), rng);
  dgrams.insert(dgrams.begin() + 2, dgrams[0]);
  WeatherReassembler r;
  auto done = feed(r, dgrams);
  ASSERT_TRUE(done.has_value());
  EXPECT_TRUE(weather_decode_grid(done->payload, done->sequence).ok());
  EXPECT_EQ(r.duplicates(), 1u);
}

TEST(Weather, AbandonsOldestIncompleteProductBeyondTheLimit) {
  WeatherReassembler r(2);
  for (std::uint16_t seq = 0; seq < 3; ++seq) {
    auto g = sample_grid(10, 10, 3);
    g.sequence = seq;
    auto d = weather_encode_grid(g, 500);
    feed(r, {d[0]});  // only the first chunk of each
  }
  EXPECT_EQ(r.abandoned(), 1u);
}

TEST(Weather, HazardCellsRoundTrip) {
  const auto set = sample_hazards();
  WeatherReassembler r;
  auto done = feed(r, weather_encode_hazards(set));
  ASSERT_TRUE(done.has_value());
  EXPECT_EQ(done->kind, WeatherKind::kHazards);
  auto h = weather_decode_hazards(done->payload, done->sequence);
  ASSERT_TRUE(h.ok()) << h.error().detail;
  ASSERT_EQ(h->cells.size(), 2u);
  EXPECT_EQ(h->cells[0].id, 42u);
  EXPECT_EQ(h->cells[0].trend, HazardTrend::kGrowing);
  EXPECT_EQ(h->cells[1].polygon.size(), 4u);
  EXPECT_NEAR(h->cells[1].polygon[2][1], -157.8, 1e-7);
}

TEST(Weather, RejectsMalformedChunks) {
  auto d = weather_encode_hazards(sample_hazards())[0];
  EXPECT_EQ(weather_decode_chunk(std::span(d).first(10)).error().kind, DecodeError::kTooShort);
  auto magic = d;
  magic[0] = 'X';
  EXPECT_EQ(weather_decode_chunk(magic).error().kind, DecodeError::kBadMagic);
  auto version = d;
  version[4] = 2;
  EXPECT_EQ(weather_decode_chunk(version).error().kind, DecodeError::kBadVersion);
  auto kind = d;
  kind[5] = 9;
  EXPECT_EQ(weather_decode_chunk(kind).error().kind, DecodeError::kUnknownId);
  auto index = d;
  index[9] = 5;  // index 5 of 1
  EXPECT_EQ(weather_decode_chunk(index).error().kind, DecodeError::kOutOfRange);
  auto longer = d;
  longer.push_back(0);
  EXPECT_EQ(weather_decode_chunk(longer).error().kind, DecodeError::kTooLong);
  auto shorter = d;
  shorter.pop_back();
  EXPECT_EQ(weather_decode_chunk(shorter).error().kind, DecodeError::kTooShort);
}

TEST(Weather, RejectsMalformedProducts) {
  auto g = sample_grid(2, 2, 1);
  g.cells[1].reflectivity_dbz = std::numeric_limits<float>::quiet_NaN();
  WeatherReassembler r;
  auto done = feed(r, weather_encode_grid(g));
  EXPECT_EQ(weather_decode_grid(done->payload, 0).error().kind, DecodeError::kNonFinite);
  auto p = done->payload;
  p.pop_back();
  EXPECT_EQ(weather_decode_grid(p, 0).error().kind, DecodeError::kTooShort);
  EXPECT_EQ(weather_decode_grid(std::span(p).first(10), 0).error().kind, DecodeError::kTooShort);
  auto bad = sample_hazards();
  bad.cells[0].intensity = 9;
  done = feed(r, weather_encode_hazards(bad));
  EXPECT_EQ(weather_decode_hazards(done->payload, 0).error().kind, DecodeError::kOutOfRange);
  bad = sample_hazards();
  bad.cells[0].polygon.resize(2);
  done = feed(r, weather_encode_hazards(bad));
  EXPECT_EQ(weather_decode_hazards(done->payload, 0).error().kind, DecodeError::kOutOfRange);
}
