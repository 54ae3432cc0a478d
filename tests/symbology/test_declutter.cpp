// Declutter levels: which symbol each level removes, that nothing the
// regulations require goes with them (at any level, nor under the automatic
// unusual-attitude declutter), the level's annunciation, and the
// unusual-attitude state machine.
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

// What the regulations require on a PFD (14 CFR 23.1311 / 25.1303, AC 25-11B):
// no declutter level, selected or automatic, may remove any of these.
constexpr PfdSymbol kRequired[] = {
    PfdSymbol::kPitchLadder,   PfdSymbol::kRollScale,   PfdSymbol::kSkyPointer,       PfdSymbol::kSlipIndicator,
    PfdSymbol::kTapeScales,    PfdSymbol::kBaroSetting, PfdSymbol::kSelectedAltitude, PfdSymbol::kActiveModes,
    PfdSymbol::kArmedModes,
};
// What declutter may remove, and from which level on.
constexpr PfdSymbol kRemovedAtReduced[] = {PfdSymbol::kHorizonHeadingMarks, PfdSymbol::kMinorLadder, PfdSymbol::kVsScaleLabels};
constexpr PfdSymbol kRemovedAtMinimal[] = {PfdSymbol::kSpeedTrend, PfdSymbol::kFpaReference};
constexpr Declutter kLevels[] = {Declutter::kFull, Declutter::kReduced, Declutter::kMinimal};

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

TEST(Declutter, NeverRemovesARequiredElementAtAnyLevelNorAutomatically) {
  for (PfdSymbol d : kRequired) {
    EXPECT_TRUE(required(d));
    for (Declutter level : kLevels) {
      EXPECT_TRUE(shown(d, level)) << to_string(level);
      // The unusual-attitude declutter over each selected level.
      UnusualAttitudeDeclutter unusual;
      ASSERT_TRUE(unusual.update(true, 45.0, 0.0));
      EXPECT_TRUE(shown(d, unusual.level(level))) << "auto over " << to_string(level);
    }
  }
}

TEST(Declutter, ReducedRemovesOrientationAidsMinimalAlsoTheTrendAndFpaCue) {
  for (PfdSymbol d : kRemovedAtReduced) {
    EXPECT_FALSE(required(d));
    EXPECT_TRUE(shown(d, Declutter::kFull));
    EXPECT_FALSE(shown(d, Declutter::kReduced));
    EXPECT_FALSE(shown(d, Declutter::kMinimal));
  }
  for (PfdSymbol d : kRemovedAtMinimal) {
    EXPECT_FALSE(required(d));
    EXPECT_TRUE(shown(d, Declutter::kFull));
    EXPECT_TRUE(shown(d, Declutter::kReduced));
    EXPECT_FALSE(shown(d, Declutter::kMinimal));
  }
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
    glyphs[static_cast<int>(d)] = o.glyph_count() - glyphs_in(o, l.declutter_flag);  // not the DCLTR annunciation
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
  EXPECT_LE(glyphs[2], glyphs[1]);  // the trend and FPA cue are lines
}

// The drawn overlay, not only shown(): every required element's glyphs are
// there at each level and under the unusual-attitude declutter, as many as at full.
TEST(Declutter, TheOverlayKeepsEveryRequiredElementAtEveryLevel) {
  const PfdLayout l = pfd_layout(kView);
  const Box baro{l.altitude_tape.x0, l.altitude_tape.y1, l.altitude_tape.x1, l.altitude_tape.y1 + 32.0f};
  const Box selected_altitude{l.altitude_tape.x0, l.altitude_tape.y0 - 28.0f, l.altitude_tape.x1, l.altitude_tape.y0};
  const Box ladder_labels{l.centre.x + 90.0f, l.centre.y - 200.0f, l.centre.x + 150.0f, l.centre.y + 190.0f};
  const Box boxes[] = {l.speed_tape, l.altitude_tape, l.heading_tape, l.modes, baro, selected_altitude, ladder_labels};
  for (double pitch : {2.0, 40.0}) {  // level, and nose high enough for the automatic declutter
    PfdState s = busy();
    s.pitch_deg = valid(pitch);
    s.localizer_dots.reset();
    s.glideslope_dots.reset();
    const Overlay full = make_pfd_overlay(s, kView, font());
    EXPECT_EQ(glyphs_in(full, baro), 7u);               // 1013 HPA
    EXPECT_EQ(glyphs_in(full, selected_altitude), 4u);  // 5000
    EXPECT_EQ(glyphs_in(full, l.modes), 14u);           // LOC G/S active, LNAV VNAV armed
    for (Declutter level : kLevels) {
      for (bool automatic : {false, true}) {
        s.declutter = automatic ? Declutter::kMinimal : level;
        s.declutter_auto = automatic;
        const Overlay o = make_pfd_overlay(s, kView, font());
        for (const Box& b : boxes) {
          EXPECT_EQ(glyphs_in(o, b), glyphs_in(full, b)) << to_string(level) << (automatic ? " auto" : "") << " pitch " << pitch
                                                         << " box " << b.x0 << "," << b.y0;
        }
      }
    }
  }
}

TEST(Declutter, TheLevelIsAnnunciatedTopRightClearOfEverythingElse) {
  PfdState s = busy();
  const PfdLayout l = pfd_layout(kView);
  EXPECT_EQ(glyphs_in(make_pfd_overlay(s, kView, font()), l.declutter_flag), 0u);  // full: nothing, nothing else there
  s.declutter = Declutter::kReduced;
  EXPECT_EQ(glyphs_in(make_pfd_overlay(s, kView, font()), l.declutter_flag), 6u);  // DCLTR 1
  s.declutter = Declutter::kMinimal;
  EXPECT_EQ(glyphs_in(make_pfd_overlay(s, kView, font()), l.declutter_flag), 6u);  // DCLTR 2
  s.declutter_auto = true;
  EXPECT_EQ(glyphs_in(make_pfd_overlay(s, kView, font()), l.declutter_flag), 9u);  // DCLTR AUTO
  EXPECT_STREQ(declutter_annunciation(Declutter::kFull, false), "");
  EXPECT_STREQ(declutter_annunciation(Declutter::kReduced, false), "DCLTR 1");
  EXPECT_STREQ(declutter_annunciation(Declutter::kMinimal, false), "DCLTR 2");
  EXPECT_STREQ(declutter_annunciation(Declutter::kFull, true), "DCLTR AUTO");
  // Clear of every other box at both display sizes the goldens use.
  auto overlaps = [](const Box& a, const Box& b) { return a.x0 < b.x1 && b.x0 < a.x1 && a.y0 < b.y1 && b.y0 < a.y1; };
  for (const PfdView v : {kView, PfdView{640, 480, 502.3}}) {
    const PfdLayout at = pfd_layout(v);
    const Box& d = at.declutter_flag;
    EXPECT_GE(d.x0, 0.0f);
    EXPECT_LE(d.x1, static_cast<float>(v.width_px));
    EXPECT_GE(d.y0, 0.0f);
    for (const Box& b : {at.attitude, at.heading_tape, at.speed_tape, at.altitude_tape, at.vs_scale, at.radar_altitude, at.svs_flag,
                         at.modes, at.localizer_scale, at.glideslope_scale, at.marker, at.display_flag, at.terrain_flag}) {
      EXPECT_FALSE(overlaps(d, b)) << v.width_px << ": " << b.x0 << "," << b.y0;
    }
  }
}

// The G1000's rule: in at pitch > +30 / < -20 or bank > 65, out at +25 / -15 and 60.
TEST(UnusualAttitudeDeclutter, EntersAtEachThreshold) {
  struct Case {
    double pitch, roll;
    bool enters;
  };
  for (const Case& c : {Case{30.0, 0.0, false}, Case{30.5, 0.0, true}, Case{-20.0, 0.0, false}, Case{-20.5, 0.0, true},
                        Case{0.0, 65.0, false}, Case{0.0, 65.5, true}, Case{0.0, -65.5, true}, Case{29.0, -64.0, false}}) {
    UnusualAttitudeDeclutter u;
    EXPECT_EQ(u.update(true, c.pitch, c.roll), c.enters) << c.pitch << " " << c.roll;
    EXPECT_EQ(u.level(Declutter::kFull), c.enters ? Declutter::kMinimal : Declutter::kFull);
  }
}

TEST(UnusualAttitudeDeclutter, HoldsThroughTheHysteresisAndReturnsTheSelectedLevel) {
  UnusualAttitudeDeclutter u;
  // A nose-high excursion: in above 30, held down to 25, out below it.
  const std::pair<double, bool> pitch_up[] = {{10, false}, {28, false}, {32, true}, {28, true}, {25.5, true}, {24.5, false}, {28, false}};
  for (auto [pitch, active] : pitch_up) {
    EXPECT_EQ(u.update(true, pitch, 0.0), active) << pitch;
  }
  // Nose low: in below -20, held up to -15.
  const std::pair<double, bool> pitch_down[] = {{-18, false}, {-21, true}, {-16, true}, {-14.5, false}};
  for (auto [pitch, active] : pitch_down) {
    EXPECT_EQ(u.update(true, pitch, 0.0), active) << pitch;
  }
  // A steep turn: in beyond 65, held down to 60, out below it.
  const std::pair<double, bool> bank[] = {{50, false}, {66, true}, {-62, true}, {61, true}, {59, false}, {64, false}};
  for (auto [roll, active] : bank) {
    EXPECT_EQ(u.update(true, 5.0, roll), active) << roll;
  }
  // Back from it the pilot's selection returns, whichever it was.
  ASSERT_TRUE(u.update(true, 5.0, 80.0));
  EXPECT_EQ(u.level(Declutter::kReduced), Declutter::kMinimal);
  ASSERT_FALSE(u.update(true, 5.0, 20.0));
  EXPECT_EQ(u.level(Declutter::kReduced), Declutter::kReduced);
  EXPECT_EQ(u.level(Declutter::kFull), Declutter::kFull);
}

TEST(UnusualAttitudeDeclutter, AnInvalidAttitudeNeverTriggersItAndEndsIt) {
  UnusualAttitudeDeclutter u;
  EXPECT_FALSE(u.update(false, 60.0, 90.0));
  EXPECT_FALSE(u.active());
  ASSERT_TRUE(u.update(true, 60.0, 0.0));
  EXPECT_FALSE(u.update(false, 60.0, 0.0));
  EXPECT_EQ(u.level(Declutter::kFull), Declutter::kFull);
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
  EXPECT_EQ(glyphs_in(o, l.display_flag), 10u);   // FRAMES LATE
  EXPECT_GE(glyphs_in(o, l.terrain_flag), 18u);   // TERRAIN UNAVAILABLE
  // A heading failure removes the terrain: HDG FAIL and SVS UNAVAILABLE, also at minimal.
  s.heading_deg.validity = Validity::kFailed;
  const Overlay no_heading = make_pfd_overlay(s, kView, font());
  EXPECT_EQ(glyphs_in(no_heading, l.heading_tape), 7u);  // HDG FAIL
  EXPECT_GE(glyphs_in(no_heading, l.svs_flag), 14u);     // SVS UNAVAILABLE
}

TEST(Declutter, TheLabelledLadderStaysAtEveryLevel) {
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
  EXPECT_EQ(reduced, full);  // the labelled 10° lines stay...
  EXPECT_EQ(minimal, full);  // ...at every level: the ladder is required
}
