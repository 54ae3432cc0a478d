// Declutter levels: which symbol each level removes, and that nothing a pilot
// must never lose goes with them.
#include <gtest/gtest.h>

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

constexpr Decluttered kAll[] = {Decluttered::kHorizonHeadingMarks, Decluttered::kMinorLadder, Decluttered::kBaroSetting,
                                Decluttered::kArmedModes,          Decluttered::kSelectedValues, Decluttered::kVsScale,
                                Decluttered::kPitchLadder,         Decluttered::kRollScale,   Decluttered::kTapeScales,
                                Decluttered::kBugs,                Decluttered::kSpeedTrend,  Decluttered::kFpaReference};

PfdState busy() {
  PfdState s;
  s.pitch_deg = valid(2.0);
  s.roll_deg = valid(10.0);
  s.heading_deg = valid(90.0);
  s.sideslip_deg = valid(0.5);
  s.ias_kt = valid(140.0);
  s.ias_trend_kt = valid(5.0);
  s.altitude_ft = valid(6000.0);
  s.baro_hpa = valid(1013.0);
  s.vs_fpm = valid(-700.0);
  s.radar_alt_ft = valid(1200.0);
  s.ground_speed_kt = valid(150.0);
  s.track_deg = valid(92.0);
  s.fpa_deg = valid(-3.0);
  s.position = Validity::kValid;
  s.selected_altitude_ft = 5000.0;
  s.selected_heading_deg = 100.0;
  s.selected_ias_kt = 135.0;
  s.fpa_reference_deg = -3.0;
  s.localizer_dots = 0.5;
  s.glideslope_dots = 0.5;
  s.marker = MarkerBeacon::kOuter;
  s.modes = {"LOC", "G/S", "LNAV", "VNAV"};
  return s;
}

const PfdView kView{1024, 768, 803.6};

std::size_t glyphs_in(const Overlay& o, const Box& b) {
  std::size_t n = 0;
  for (const auto& t : o.texts)
    for (const auto& q : t.quads) n += b.contains({(q.x0 + q.x1) / 2.0f, (q.y0 + q.y1) / 2.0f});
  return n;
}
}  // namespace

TEST(Declutter, FullShowsEverythingAndEachLevelRemovesASupersetOfThePrevious) {
  for (Decluttered d : kAll) {
    EXPECT_TRUE(shown(d, Declutter::kFull));
    if (!shown(d, Declutter::kReduced)) {
      EXPECT_FALSE(shown(d, Declutter::kMinimal));
    }
  }
  int reduced = 0, minimal = 0;
  for (Decluttered d : kAll) {
    reduced += !shown(d, Declutter::kReduced);
    minimal += !shown(d, Declutter::kMinimal);
  }
  EXPECT_EQ(reduced, 6);
  EXPECT_EQ(minimal, 12);
}

TEST(Declutter, StepsCyclicallyAndParsesItsNames) {
  EXPECT_EQ(next(Declutter::kFull), Declutter::kReduced);
  EXPECT_EQ(next(Declutter::kReduced), Declutter::kMinimal);
  EXPECT_EQ(next(Declutter::kMinimal), Declutter::kFull);
  for (Declutter d : {Declutter::kFull, Declutter::kReduced, Declutter::kMinimal}) {
    EXPECT_EQ(parse_declutter(to_string(d)), d);
  }
  EXPECT_FALSE(parse_declutter("none"));
}

TEST(Declutter, EachLevelDrawsLessButKeepsTheReadoutsFlagsAndApproachGuidance) {
  PfdState s = busy();
  std::size_t segments[3], glyphs[3];
  const PfdLayout l = pfd_layout(kView);
  for (Declutter d : {Declutter::kFull, Declutter::kReduced, Declutter::kMinimal}) {
    s.declutter = d;
    const Overlay o = make_pfd_overlay(s, kView, font());
    segments[static_cast<int>(d)] = o.segment_count();
    glyphs[static_cast<int>(d)] = o.glyph_count();
    // Kept at every level: the readouts, radar altitude, active modes, marker, deviation, FPM.
    const Box alt_readout{l.altitude_tape.x0, l.centre.y - 16.0f, l.altitude_tape.x1, l.centre.y + 16.0f};
    EXPECT_EQ(glyphs_in(o, alt_readout), 4u) << to_string(d);
    EXPECT_EQ(glyphs_in(o, l.radar_altitude), 4u) << to_string(d);
    EXPECT_GE(glyphs_in(o, l.modes), 6u) << to_string(d);  // LOC G/S
    EXPECT_EQ(glyphs_in(o, l.marker), 2u) << to_string(d);
    EXPECT_TRUE(localizer_diamond(s, kView) && glideslope_diamond(s, kView));
    EXPECT_TRUE(flight_path_marker(s, kView));
  }
  EXPECT_LT(segments[1], segments[0]);
  EXPECT_LT(segments[2], segments[1]);
  EXPECT_LT(glyphs[1], glyphs[0]);
  EXPECT_LT(glyphs[2], glyphs[1]);
}

TEST(Declutter, MinimalStillShowsEveryFailureFlag) {
  PfdState s = busy();
  s.declutter = Declutter::kMinimal;
  s.ias_kt.validity = Validity::kFailed;
  s.altitude_ft.validity = Validity::kStale;
  s.display_degraded = true;
  s.terrain_unavailable = true;
  const Overlay o = make_pfd_overlay(s, kView, font());
  const PfdLayout l = pfd_layout(kView);
  EXPECT_EQ(glyphs_in(o, l.speed_tape), 7u);      // IAS FAIL (spaces are no glyphs)
  EXPECT_EQ(glyphs_in(o, l.altitude_tape), 8u);   // ALT STALE
  EXPECT_EQ(glyphs_in(o, l.display_flag), 7u);    // DISPLAY
  EXPECT_GE(glyphs_in(o, l.terrain_flag), 18u);   // TERRAIN UNAVAILABLE
  // A heading failure removes the terrain: HDG FAIL and SVS UNAVAILABLE, also at minimal.
  s.heading_deg.validity = Validity::kFailed;
  const Overlay no_heading = make_pfd_overlay(s, kView, font());
  EXPECT_EQ(glyphs_in(no_heading, l.heading_tape), 7u);  // HDG FAIL
  EXPECT_GE(glyphs_in(no_heading, l.svs_flag), 14u);     // SVS UNAVAILABLE
}

TEST(Declutter, ReducedDropsTheMinorLadderAndHeadingMarksMinimalTheWholeLadder) {
  PfdState s = busy();
  s.localizer_dots.reset();
  s.glideslope_dots.reset();
  const PfdLayout l = pfd_layout(kView);
  // Ladder labels ("10", "20" ...) are the white glyphs right of the boresight inside ±200 px.
  const Box ladder_labels{l.centre.x + 90.0f, l.centre.y - 200.0f, l.centre.x + 150.0f, l.centre.y + 190.0f};
  s.declutter = Declutter::kFull;
  const std::size_t full = glyphs_in(make_pfd_overlay(s, kView, font()), ladder_labels);
  s.declutter = Declutter::kReduced;
  const std::size_t reduced = glyphs_in(make_pfd_overlay(s, kView, font()), ladder_labels);
  s.declutter = Declutter::kMinimal;
  const std::size_t minimal = glyphs_in(make_pfd_overlay(s, kView, font()), ladder_labels);
  EXPECT_GT(full, 0u);
  EXPECT_EQ(reduced, full);  // the labelled 10° lines stay
  EXPECT_EQ(minimal, 0u);
}
