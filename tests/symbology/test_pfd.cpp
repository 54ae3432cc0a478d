// PFD symbology as numbers: what is drawn where, and what a bad value becomes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <utility>

#include "svs/symbology/pfd.h"

using namespace svs::symbology;

namespace {
const Font& font() {
  static const Font f = [] {
    auto loaded = Font::load(kDefaultFontPath, 18);
    if (!loaded) ADD_FAILURE() << loaded.error().message;
    return std::move(*loaded);
  }();
  return f;
}

constexpr Rgba kRed{1.0f, 0.1f, 0.1f, 1.0f};

PfdState level_flight() {
  PfdState s;
  s.pitch_deg = valid(2.0);
  s.roll_deg = valid(0.0);
  s.heading_deg = valid(90.0);
  s.sideslip_deg = valid(0.0);
  s.ias_kt = valid(140.0);
  s.ias_trend_kt = valid(0.0);
  s.altitude_ft = valid(6000.0);
  s.baro_hpa = valid(1013.0);
  s.vs_fpm = valid(0.0);
  s.radar_alt_ft = valid(3400.0);
  s.ground_speed_kt = valid(150.0);
  s.track_deg = valid(92.0);
  s.fpa_deg = valid(0.0);
  s.position = Validity::kValid;
  return s;
}

PfdView view() { return {1024, 768, 803.6}; }

std::size_t glyphs_in(const Overlay& o, const Box& b, const Rgba* colour = nullptr) {
  std::size_t n = 0;
  for (const auto& t : o.texts) {
    if (colour != nullptr && t.rgba != *colour) continue;
    for (const auto& q : t.quads) n += b.contains({(q.x0 + q.x1) / 2.0f, (q.y0 + q.y1) / 2.0f});
  }
  return n;
}

bool has_flag(const PfdState& s, const std::string& f) {
  const auto flags = pfd_flags(s);
  return std::find(flags.begin(), flags.end(), f) != flags.end();
}

// True when red segments reach all four corners of the box and point at its
// centre (the failure X, interrupted where its flag sits).
bool red_cross_over(const Overlay& o, const Box& b) {
  const Point corners[4] = {{b.x0, b.y0}, {b.x1, b.y0}, {b.x1, b.y1}, {b.x0, b.y1}};
  const Point c{(b.x0 + b.x1) / 2.0f, (b.y0 + b.y1) / 2.0f};
  int found = 0;
  for (const Point& k : corners) {
    bool hit = false;
    for (const auto& g : o.groups) {
      if (g.rgba != kRed) continue;
      for (const auto& s : g.segments) {
        for (auto [end, other] : {std::pair{s.a, s.b}, std::pair{s.b, s.a}}) {
          if (std::abs(end.x - k.x) > 1 || std::abs(end.y - k.y) > 1) continue;
          // The other end lies on the corner-centre line, most of the way in.
          const float cross = (other.x - k.x) * (c.y - k.y) - (other.y - k.y) * (c.x - k.x);
          const float len2 = (c.x - k.x) * (c.x - k.x) + (c.y - k.y) * (c.y - k.y);
          const float along = ((other.x - k.x) * (c.x - k.x) + (other.y - k.y) * (c.y - k.y)) / len2;
          hit |= std::abs(cross) / std::sqrt(len2) < 1.0f && along > 0.6f;
        }
      }
    }
    found += hit;
  }
  return found == 4;
}
}  // namespace

TEST(Pfd, LayoutScalesWithTheDisplaySize) {
  const PfdLayout small = pfd_layout({1024, 768, 800});
  const PfdLayout big = pfd_layout({2048, 1536, 1600});
  EXPECT_FLOAT_EQ(small.unit, 1.0f);
  EXPECT_FLOAT_EQ(big.unit, 2.0f);
  EXPECT_FLOAT_EQ(big.speed_tape.x1 - big.speed_tape.x0, 2.0f * (small.speed_tape.x1 - small.speed_tape.x0));
  // Everything on screen; tapes either side of the attitude area.
  for (const Box& b : {small.heading_tape, small.speed_tape, small.altitude_tape, small.vs_scale, small.attitude}) {
    EXPECT_GE(b.x0, 0.0f);
    EXPECT_LE(b.x1, 1024.0f);
    EXPECT_GE(b.y0, 0.0f);
    EXPECT_LE(b.y1, 768.0f);
  }
  EXPECT_LT(small.speed_tape.x1, small.attitude.x0);
  EXPECT_GT(small.altitude_tape.x0, small.attitude.x1);
}

TEST(Pfd, GoodStateRaisesNoFlagAndCarriesTheAtlas) {
  const PfdState s = level_flight();
  EXPECT_TRUE(pfd_flags(s).empty());
  const Overlay o = make_pfd_overlay(s, view(), font());
  EXPECT_EQ(o.atlas, font().atlas());
  EXPECT_GT(o.glyph_count(), 40u);
  EXPECT_GT(o.segment_count(), 50u);
  EXPECT_FALSE(o.fills.empty());
  EXPECT_FALSE(red_cross_over(o, pfd_layout(view()).attitude));
}

TEST(Pfd, FlightPathMarkerOnlyAtOrAbove30KnotsGroundSpeed) {
  PfdState s = level_flight();
  s.ground_speed_kt = valid(29.0);
  EXPECT_FALSE(flight_path_marker(s, view()).has_value());
  s.ground_speed_kt = valid(30.0);
  EXPECT_TRUE(flight_path_marker(s, view()).has_value());
  s.ground_speed_kt = {150.0, Validity::kStale};
  EXPECT_FALSE(flight_path_marker(s, view()).has_value());
  s = level_flight();
  s.track_deg.validity = Validity::kFailed;
  EXPECT_FALSE(flight_path_marker(s, view()).has_value());
}

TEST(Pfd, FlightPathMarkerIsConformal) {
  PfdState s = level_flight();  // pitch 2°, FPA 0°, track 2° right of heading
  const auto p = flight_path_marker(s, view());
  ASSERT_TRUE(p);
  EXPECT_NEAR(p->x, 512.0 + 803.6 * std::tan(2.0 * M_PI / 180.0), 0.5);
  EXPECT_NEAR(p->y, 384.0 + 803.6 * std::tan(2.0 * M_PI / 180.0), 0.5);  // 2° below the boresight
  s.fpa_deg = valid(5.0);
  s.pitch_deg = valid(5.0);
  const auto climb = flight_path_marker(s, view());
  ASSERT_TRUE(climb);
  EXPECT_NEAR(climb->y, 384.0, 0.5);  // flying where the nose points
}

TEST(Pfd, FailedAttitudeRemovesTheHorizonForARedCrossAndSvs) {
  PfdState s = level_flight();
  s.pitch_deg.validity = Validity::kFailed;
  EXPECT_TRUE(has_flag(s, "ATT FAIL"));
  EXPECT_TRUE(has_flag(s, "SVS UNAVAILABLE"));
  EXPECT_FALSE(flight_path_marker(s, view()).has_value());
  const Overlay o = make_pfd_overlay(s, view(), font());
  const PfdLayout l = pfd_layout(view());
  EXPECT_TRUE(red_cross_over(o, l.attitude));
  // No pitch-ladder numbers remain in the attitude area: its only white text is gone.
  const Rgba white{1.0f, 1.0f, 1.0f, 1.0f};
  const Box inner{l.attitude.x0, l.attitude.y0 + 40.0f, l.attitude.x1, l.centre.y - 30.0f};
  EXPECT_EQ(glyphs_in(o, inner, &white), 0u);
  EXPECT_GT(glyphs_in(make_pfd_overlay(level_flight(), view(), font()), inner, &white), 0u);
}

TEST(Pfd, EachFailedTapeIsCrossedAndNamed) {
  const PfdLayout l = pfd_layout(view());
  struct Case {
    PfdValue PfdState::*field;
    const char* flag;
    Box box;
  };
  for (const Case& c : {Case{&PfdState::heading_deg, "HDG FAIL", l.heading_tape}, Case{&PfdState::ias_kt, "IAS FAIL", l.speed_tape},
                        Case{&PfdState::altitude_ft, "ALT FAIL", l.altitude_tape}, Case{&PfdState::vs_fpm, "VS FAIL", l.vs_scale}}) {
    PfdState s = level_flight();
    (s.*c.field).validity = Validity::kFailed;
    EXPECT_TRUE(has_flag(s, c.flag)) << c.flag;
    EXPECT_FALSE(has_flag(s, "SVS UNAVAILABLE")) << c.flag;
    const Overlay o = make_pfd_overlay(s, view(), font());
    EXPECT_TRUE(red_cross_over(o, c.box)) << c.flag;
    EXPECT_GE(glyphs_in(o, c.box, &kRed), 4u) << c.flag;  // the flag's letters sit on the tape
    (s.*c.field).validity = Validity::kStale;
    EXPECT_TRUE(has_flag(s, std::string(c.flag).replace(std::string(c.flag).find("FAIL"), 4, "STALE")));
  }
}

TEST(Pfd, StaleGpsIsNamedAndRemovesTheSyntheticVision) {
  PfdState s = level_flight();
  s.position = Validity::kStale;
  EXPECT_TRUE(has_flag(s, "GPS STALE"));
  EXPECT_TRUE(has_flag(s, "SVS UNAVAILABLE"));
  const Overlay o = make_pfd_overlay(s, view(), font());
  const Rgba amber{1.0f, 0.75f, 0.0f, 1.0f};
  EXPECT_GE(glyphs_in(o, pfd_layout(view()).svs_flag, &amber), 14u);  // S V S U N A V A I L A B L E
}

TEST(Pfd, AltitudeTapeShowsTheRoundedAltitudeInItsReadout) {
  PfdState s = level_flight();
  s.altitude_ft = valid(6234.0);
  const Overlay o = make_pfd_overlay(s, view(), font());
  const PfdLayout l = pfd_layout(view());
  const Box readout{l.altitude_tape.x0, l.centre.y - 16.0f, l.altitude_tape.x1, l.centre.y + 16.0f};
  EXPECT_EQ(glyphs_in(o, readout), 4u);  // "6230"
  const Overlay failed = make_pfd_overlay([&] { auto f = s; f.altitude_ft.validity = Validity::kFailed; return f; }(), view(), font());
  const Rgba white{1.0f, 1.0f, 1.0f, 1.0f};
  EXPECT_EQ(glyphs_in(failed, l.altitude_tape, &white), 0u);  // no number survives a failure
}

TEST(Pfd, RadarAltitudeOnlyBelow2500Feet) {
  const PfdLayout l = pfd_layout(view());
  PfdState s = level_flight();
  s.radar_alt_ft = valid(3400.0);
  EXPECT_EQ(glyphs_in(make_pfd_overlay(s, view(), font()), l.radar_altitude), 0u);
  s.radar_alt_ft = valid(1234.0);
  EXPECT_EQ(glyphs_in(make_pfd_overlay(s, view(), font()), l.radar_altitude), 4u);  // "1230"
}
