// PFD symbology as numbers: what is drawn where, and what a bad value becomes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <numbers>
#include <optional>
#include <tuple>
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
    // The synthetic view needs the heading (not the air data): its loss is SVS UNAVAILABLE too.
    EXPECT_EQ(has_flag(s, "SVS UNAVAILABLE"), c.field == &PfdState::heading_deg) << c.flag;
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

namespace {
constexpr Rgba kMagenta{1.0f, 0.3f, 1.0f, 1.0f};
constexpr Rgba kAmber{1.0f, 0.75f, 0.0f, 1.0f};
constexpr Rgba kGreen{0.2f, 1.0f, 0.3f, 1.0f};

// Filled triangles of a colour whose centroid lies in the box.
std::size_t fills_in(const Overlay& o, const Box& b, const Rgba& colour) {
  std::size_t n = 0;
  for (const auto& f : o.fills) {
    if (f.rgba != colour) continue;
    for (std::size_t i = 0; i + 2 < f.triangles.size(); i += 3) {
      const Point c{(f.triangles[i].x + f.triangles[i + 1].x + f.triangles[i + 2].x) / 3.0f,
                    (f.triangles[i].y + f.triangles[i + 1].y + f.triangles[i + 2].y) / 3.0f};
      n += b.contains(c);
    }
  }
  return n;
}

// Segments of a colour with both ends in the box.
std::size_t segments_in(const Overlay& o, const Box& b, const Rgba* colour = nullptr) {
  std::size_t n = 0;
  for (const auto& g : o.groups) {
    if (colour != nullptr && g.rgba != *colour) continue;
    for (const auto& s : g.segments) n += b.contains(s.a) && b.contains(s.b);
  }
  return n;
}

Box around(Point p, float r) { return {p.x - r, p.y - r, p.x + r, p.y + r}; }

PfdState on_final() {
  PfdState s = level_flight();
  s.pitch_deg = valid(-1.0);
  s.fpa_deg = valid(-3.0);
  s.fpa_reference_deg = -3.0;
  s.localizer_dots = 0.8;
  s.glideslope_dots = -1.2;
  s.marker = MarkerBeacon::kOuter;
  s.modes = {"LOC", "G/S", "", ""};
  return s;
}
}  // namespace

TEST(PfdApproach, DeviationDiamondsSitAtTheirDotsAndStayOffOutsideAnApproach) {
  const PfdLayout l = pfd_layout(view());
  const PfdState s = on_final();
  const auto loc = localizer_diamond(s, view());
  const auto gs = glideslope_diamond(s, view());
  ASSERT_TRUE(loc && gs);
  // Course right of the aircraft: diamond right of the scale centre; path below: diamond down.
  EXPECT_NEAR(loc->x, (l.localizer_scale.x0 + l.localizer_scale.x1) / 2.0f + 0.8f * l.dot_px, 0.01);
  EXPECT_NEAR(gs->y, (l.glideslope_scale.y0 + l.glideslope_scale.y1) / 2.0f + 1.2f * l.dot_px, 0.01);
  EXPECT_TRUE(l.localizer_scale.contains(*loc));
  EXPECT_TRUE(l.glideslope_scale.contains(*gs));
  const Overlay o = make_pfd_overlay(s, view(), font());
  EXPECT_GE(fills_in(o, around(*loc, 10.0f), kMagenta), 2u);  // a filled diamond
  EXPECT_GE(fills_in(o, around(*gs, 10.0f), kMagenta), 2u);

  // Pegged beyond the scale: clamped, drawn hollow.
  PfdState far = s;
  far.localizer_dots = 4.0;
  const auto pegged = localizer_diamond(far, view());
  ASSERT_TRUE(pegged);
  EXPECT_NEAR(pegged->x, (l.localizer_scale.x0 + l.localizer_scale.x1) / 2.0f + kDeviationLimitDots * l.dot_px, 0.01);
  const Overlay po = make_pfd_overlay(far, view(), font());
  EXPECT_EQ(fills_in(po, around(*pegged, 10.0f), kMagenta), 0u);
  EXPECT_GE(segments_in(po, around(*pegged, 11.0f), &kMagenta), 4u);

  PfdState cruise = level_flight();
  EXPECT_FALSE(localizer_diamond(cruise, view()));
  EXPECT_FALSE(glideslope_diamond(cruise, view()));
  const Overlay co = make_pfd_overlay(cruise, view(), font());
  // No scale (four dots of ten segments each); a conformal horizon mark may cross the box.
  EXPECT_LT(segments_in(co, l.localizer_scale), 3u);
  EXPECT_LT(segments_in(co, l.glideslope_scale), 3u);
  EXPECT_GE(segments_in(o, l.localizer_scale), 40u);
  EXPECT_GE(segments_in(o, l.glideslope_scale), 40u);
  EXPECT_EQ(fills_in(co, l.localizer_scale, kMagenta) + fills_in(co, l.glideslope_scale, kMagenta), 0u);
  // Without attitude the deviation has no frame of reference.
  PfdState no_att = s;
  no_att.roll_deg.validity = Validity::kFailed;
  EXPECT_FALSE(localizer_diamond(no_att, view()));
}

TEST(PfdApproach, MarkerBeaconsAreNamedBoxesInTheirLampColours) {
  const PfdLayout l = pfd_layout(view());
  const Rgba cyan{0.2f, 0.9f, 1.0f, 1.0f};
  const Rgba white{1.0f, 1.0f, 1.0f, 1.0f};
  for (auto [marker, colour] : {std::pair{MarkerBeacon::kOuter, cyan}, std::pair{MarkerBeacon::kMiddle, kAmber},
                                std::pair{MarkerBeacon::kInner, white}}) {
    PfdState s = on_final();
    s.marker = marker;
    const Overlay o = make_pfd_overlay(s, view(), font());
    EXPECT_EQ(glyphs_in(o, l.marker, &colour), 2u);  // "OM" / "MM" / "IM"
  }
  PfdState none = on_final();
  none.marker = MarkerBeacon::kNone;
  EXPECT_EQ(glyphs_in(make_pfd_overlay(none, view(), font()), l.marker), 0u);
}

TEST(PfdModes, ActiveModesGreenArmedModesWhiteInTheirHalves) {
  const PfdLayout l = pfd_layout(view());
  PfdState s = level_flight();
  s.modes = {"HDG", "ALT", "LOC", "G/S"};
  const Overlay o = make_pfd_overlay(s, view(), font());
  const float mid = (l.modes.x0 + l.modes.x1) / 2.0f;
  const Box left{l.modes.x0, l.modes.y0, mid, l.modes.y1}, right{mid, l.modes.y0, l.modes.x1, l.modes.y1};
  const Rgba white{1.0f, 1.0f, 1.0f, 1.0f};
  EXPECT_EQ(glyphs_in(o, left, &kGreen), 3u);   // HDG
  EXPECT_EQ(glyphs_in(o, right, &kGreen), 3u);  // ALT
  EXPECT_EQ(glyphs_in(o, left, &white), 3u);    // LOC
  EXPECT_EQ(glyphs_in(o, right, &white), 3u);   // G/S
  EXPECT_EQ(glyphs_in(make_pfd_overlay(level_flight(), view(), font()), l.modes), 0u);  // no modes, no strip
}

TEST(PfdFlightPath, FpaReferenceCueSitsInTheFpmColumnAtTheSelectedAngle) {
  PfdState s = on_final();
  const auto fpm = flight_path_marker(s, view());
  const auto cue = fpa_reference_cue(s, view());
  ASSERT_TRUE(fpm && cue);
  EXPECT_NEAR(cue->x, fpm->x, 0.01);
  EXPECT_NEAR(cue->y, fpm->y, 0.01);  // flying the reference angle: FPM between the bars
  s.fpa_reference_deg = -5.0;
  const auto steeper = fpa_reference_cue(s, view());
  ASSERT_TRUE(steeper);
  EXPECT_NEAR(steeper->y - fpm->y, 803.6 * (std::tan(4.0 * M_PI / 180.0) - std::tan(2.0 * M_PI / 180.0)), 0.5);
  const Overlay o = make_pfd_overlay(s, view(), font());
  EXPECT_GE(segments_in(o, {steeper->x - 60.0f, steeper->y - 3.0f, steeper->x + 60.0f, steeper->y + 3.0f}, &kMagenta), 2u);
  // No FPM (slow), no cue; no reference, no cue.
  s.ground_speed_kt = valid(20.0);
  EXPECT_FALSE(fpa_reference_cue(s, view()));
  EXPECT_FALSE(fpa_reference_cue(level_flight(), view()));
}

TEST(PfdAttitude, RedChevronsAtLargePitchPointTowardsTheHorizon) {
  EXPECT_TRUE(pitch_chevrons(level_flight(), view()).empty());
  PfdState s = level_flight();
  s.pitch_deg = valid(30.0);
  EXPECT_TRUE(pitch_chevrons(s, view()).empty());  // only beyond 30°
  for (double pitch : {45.0, -45.0, 60.0, -35.0}) {
    s.pitch_deg = valid(pitch);
    s.roll_deg = valid(pitch > 0 ? 10.0 : -20.0);
    const auto chevrons = pitch_chevrons(s, view());
    ASSERT_FALSE(chevrons.empty()) << pitch;
    // The horizon's screen point and the downward-to-horizon direction.
    const PfdLayout l = pfd_layout(view());
    const double phi = s.roll_deg.value * M_PI / 180.0;
    const double off = 803.6 * std::tan(pitch * M_PI / 180.0);
    const Point horizon{static_cast<float>(l.centre.x + off * std::sin(phi)), static_cast<float>(l.centre.y + off * std::cos(phi))};
    for (const Chevron& c : chevrons) {
      EXPECT_EQ(c.elevation_deg > 0, pitch > 0);
      auto dist = [&](Point p) { return std::hypot(p.x - horizon.x, p.y - horizon.y); };
      EXPECT_LT(dist(c.apex), dist(c.left)) << pitch;
      EXPECT_LT(dist(c.apex), dist(c.right)) << pitch;
      EXPECT_NEAR(dist(c.left), dist(c.right), 0.5) << pitch;  // symmetric about the ladder's centre line
    }
    // Drawn in red.
    const Overlay o = make_pfd_overlay(s, view(), font());
    const Box box = around(chevrons.front().apex, 2.0f);
    bool red_at_apex = false;
    for (const auto& g : o.groups)
      for (const auto& seg : g.segments) red_at_apex |= g.rgba == kRed && (box.contains(seg.a) || box.contains(seg.b));
    EXPECT_TRUE(red_at_apex) << pitch;
  }
}

TEST(PfdAnnunciation, TerrainUnavailableInItsFixedPlaceUnlessSvsIsAlreadyRemoved) {
  const PfdLayout l = pfd_layout(view());
  PfdState s = level_flight();
  s.terrain_unavailable = true;
  EXPECT_TRUE(has_flag(s, "TERRAIN UNAVAILABLE"));
  EXPECT_FALSE(has_flag(s, "SVS UNAVAILABLE"));
  // In the SVS status place, wherever the gap is: never in the attitude area
  // (on the ladder or the aircraft symbol).
  for (const Point gap : {Point{512.0f, 384.0f}, Point{300.0f, 250.0f}, Point{5.0f, 760.0f}}) {
    s.terrain_gap_px = gap;
    const Overlay o = make_pfd_overlay(s, view(), font());
    EXPECT_GE(glyphs_in(o, l.terrain_flag, &kAmber), 18u);
    EXPECT_EQ(glyphs_in(o, l.attitude, &kAmber), 0u);
  }
  // Without attitude the terrain is gone anyway: SVS UNAVAILABLE only.
  s.pitch_deg.validity = Validity::kFailed;
  EXPECT_FALSE(has_flag(s, "TERRAIN UNAVAILABLE"));
  EXPECT_TRUE(has_flag(s, "SVS UNAVAILABLE"));
}

TEST(PfdAnnunciation, DisplayCautionIsAnAmberFlag) {
  const PfdLayout l = pfd_layout(view());
  PfdState s = level_flight();
  EXPECT_EQ(glyphs_in(make_pfd_overlay(s, view(), font()), l.display_flag), 0u);
  s.display_degraded = true;
  EXPECT_TRUE(has_flag(s, "FRAMES LATE"));  // the cause, not "DISPLAY"
  EXPECT_EQ(glyphs_in(make_pfd_overlay(s, view(), font()), l.display_flag, &kAmber), 10u);
}

TEST(PfdLayoutAdditions, NewBoxesOnScreenAndClearOfTheTapes) {
  const PfdLayout l = pfd_layout(view());
  auto overlaps = [](const Box& a, const Box& b) { return a.x0 < b.x1 && b.x0 < a.x1 && a.y0 < b.y1 && b.y0 < a.y1; };
  // The terrain cautions share SVS UNAVAILABLE's place (they never show together).
  EXPECT_EQ(std::make_tuple(l.terrain_flag.x0, l.terrain_flag.y0, l.terrain_flag.x1, l.terrain_flag.y1),
            std::make_tuple(l.svs_flag.x0, l.svs_flag.y0, l.svs_flag.x1, l.svs_flag.y1));
  for (const Box& b : {l.modes, l.localizer_scale, l.glideslope_scale, l.marker, l.display_flag}) {
    EXPECT_GE(b.x0, 0.0f);
    EXPECT_LE(b.x1, 1024.0f);
    EXPECT_GE(b.y0, 0.0f);
    EXPECT_LE(b.y1, 768.0f);
    for (const Box& t : {l.heading_tape, l.speed_tape, l.altitude_tape, l.vs_scale, l.radar_altitude, l.svs_flag}) {
      EXPECT_FALSE(overlaps(b, t));
    }
  }
}

TEST(PfdHsi, TheRoseIsHeadingUpAndItsBoxClearOfEveryOtherInstrument) {
  auto overlaps = [](const Box& a, const Box& b) { return a.x0 < b.x1 && b.x0 < a.x1 && a.y0 < b.y1 && b.y0 < a.y1; };
  for (const auto& [w, h] : {std::pair{640, 480}, std::pair{1024, 768}, std::pair{1920, 1080}}) {
    const PfdLayout l = pfd_layout({w, h, 800.0});
    const float r = l.hsi_radius_px;
    // The heading flown at the top, a bearing 90° right of it at the right.
    const Point top = hsi_point(l, 90.0, 90.0, r), right = hsi_point(l, 90.0, 180.0, r), left = hsi_point(l, 350.0, 260.0, r);
    EXPECT_NEAR(top.x, l.hsi_centre.x, 1e-3f);
    EXPECT_NEAR(top.y, l.hsi_centre.y - r, 1e-3f);
    EXPECT_NEAR(right.x, l.hsi_centre.x + r, 1e-3f);
    EXPECT_NEAR(right.y, l.hsi_centre.y, 1e-3f);
    EXPECT_NEAR(left.x, l.hsi_centre.x - r, 1e-3f);  // 260 is 90° left of 350 across north
    EXPECT_GE(l.hsi.y0, 0.0f);
    EXPECT_LE(l.hsi.y1, static_cast<float>(h));
    for (const Box& b : {l.heading_tape, l.speed_tape, l.altitude_tape, l.vs_scale, l.radar_altitude, l.svs_flag, l.modes,
                         l.localizer_scale, l.glideslope_scale, l.marker, l.display_flag, l.terrain_flag, l.declutter_flag}) {
      EXPECT_FALSE(overlaps(l.hsi, b)) << w << "x" << h;
    }
  }
}

TEST(PfdHsi, CdiBarMovesAcrossTheCourseByTheDeviationAndPegs) {
  PfdState s = level_flight();
  EXPECT_FALSE(hsi_cdi_centre(s, view()).has_value());  // no course selected
  s.selected_course_deg = 90.0;                          // the course flown: up the rose
  EXPECT_FALSE(hsi_cdi_centre(s, view()).has_value());  // no deviation outside an approach
  const PfdLayout l = pfd_layout(view());
  const float dot = 0.22f * l.hsi_radius_px;
  s.localizer_dots = 1.0;  // course to the right: the bar right of the aircraft
  auto bar = hsi_cdi_centre(s, view());
  ASSERT_TRUE(bar);
  EXPECT_NEAR(bar->x, l.hsi_centre.x + dot, 1e-3f);
  EXPECT_NEAR(bar->y, l.hsi_centre.y, 1e-3f);
  s.localizer_dots = -7.0;  // pegged at the scale's end
  bar = hsi_cdi_centre(s, view());
  EXPECT_NEAR(bar->x, l.hsi_centre.x - static_cast<float>(kDeviationLimitDots) * dot, 1e-3f);
  s.selected_course_deg = 180.0;  // course 90° right of the heading: across it is down the rose
  s.localizer_dots = 1.0;
  bar = hsi_cdi_centre(s, view());
  EXPECT_NEAR(bar->x, l.hsi_centre.x, 1e-3f);
  EXPECT_NEAR(bar->y, l.hsi_centre.y + dot, 1e-3f);
}

TEST(PfdHsi, HeadingFailureCrossesTheRoseAndTheTape) {
  PfdState s = level_flight();
  const PfdLayout l = pfd_layout(view());
  EXPECT_FALSE(red_cross_over(make_pfd_overlay(s, view(), font()), l.hsi));
  s.heading_deg.validity = Validity::kFailed;
  const Overlay o = make_pfd_overlay(s, view(), font());
  EXPECT_TRUE(red_cross_over(o, l.hsi));
  EXPECT_TRUE(red_cross_over(o, l.heading_tape));
}

TEST(PfdAttitude, ZeroPitchLineSpansTheDisplayBrokenAtTheTapes) {
  for (double roll : {0.0, 25.0}) {
    PfdState s = level_flight();
    s.roll_deg = valid(roll);
    const Overlay o = make_pfd_overlay(s, view(), font());
    const PfdLayout l = pfd_layout(view());
    // The horizon's segments: white, 2 px, on the line through the conformal horizon point.
    float min_x = 1e9f, max_x = -1e9f;
    for (const auto& g : o.groups) {
      if (g.rgba != Rgba{1.0f, 1.0f, 1.0f, 1.0f} || g.width_px != 2.0f * l.unit) continue;
      for (const Segment& seg : g.segments) {
        const float len = std::hypot(seg.b.x - seg.a.x, seg.b.y - seg.a.y);
        if (len < 150.0f) continue;  // the horizon's pieces are long; ticks, rose and symbols are short
        min_x = std::min({min_x, seg.a.x, seg.b.x});
        max_x = std::max({max_x, seg.a.x, seg.b.x});
        for (const Box& tape : {l.speed_tape, l.altitude_tape, l.vs_scale}) {
          for (float t : {0.25f, 0.5f, 0.75f}) {
            EXPECT_FALSE(tape.contains({seg.a.x + t * (seg.b.x - seg.a.x), seg.a.y + t * (seg.b.y - seg.a.y)})) << roll;
          }
        }
      }
    }
    EXPECT_LE(min_x, 0.0f) << roll;  // to the display's edges, past the attitude box
    EXPECT_GE(max_x, 1024.0f) << roll;
  }
}

TEST(PfdAttitude, HorizonHeadingMarksSitAtTheirConformalAzimuthAtAnyPitch) {
  // K tan(az) / cos(pitch) along the horizon: at 40° nose up the 120 mark
  // (30° right of the heading) lies 31 % farther out than K tan(30°).
  PfdState s = level_flight();
  s.pitch_deg = valid(40.0);
  constexpr double kK = 300.0, kDeg = std::numbers::pi / 180.0;
  const PfdView v{1024, 768, kK};
  const PfdLayout l = pfd_layout(v);
  const Overlay o = make_pfd_overlay(s, v, font());
  const float horizon_y = l.centre.y + static_cast<float>(kK * std::tan(40.0 * kDeg));
  const float conformal = l.centre.x + static_cast<float>(kK * std::tan(30.0 * kDeg) / std::cos(40.0 * kDeg));
  const float flat = l.centre.x + static_cast<float>(kK * std::tan(30.0 * kDeg));
  const Rgba white{1.0f, 1.0f, 1.0f, 1.0f};
  EXPECT_EQ(glyphs_in(o, {conformal - 12.0f, horizon_y - 40.0f, conformal + 12.0f, horizon_y}, &white), 2u);  // "12"
  EXPECT_EQ(glyphs_in(o, {flat - 12.0f, horizon_y - 40.0f, flat + 12.0f, horizon_y}, &white), 0u);
  // Nothing is labelled over the aircraft symbol (the horizon 3° below the boresight).
  s.pitch_deg = valid(3.0);
  EXPECT_EQ(glyphs_in(make_pfd_overlay(s, v, font()), {l.centre.x - 100.0f, l.centre.y - 20.0f, l.centre.x + 100.0f, l.centre.y + 20.0f}, &white), 0u);
}

TEST(PfdFlightPath, FpmBeyondTheAttitudeAreaIsPinnedGhostedAtItsEdge) {
  PfdState s = level_flight();
  EXPECT_TRUE(flight_path_marker(s, view()).has_value());
  EXPECT_FALSE(pinned_flight_path_marker(s, view()).has_value());
  s.fpa_deg = valid(-25.0);  // a steep descent: conformally below the attitude area
  const PfdLayout l = pfd_layout(view());
  EXPECT_FALSE(flight_path_marker(s, view()).has_value());
  const auto pinned = pinned_flight_path_marker(s, view());
  ASSERT_TRUE(pinned);
  EXPECT_TRUE(l.attitude.contains(*pinned));
  EXPECT_GT(pinned->y, l.centre.y + 150.0f);  // down at the edge, in the FPM's column
  EXPECT_NEAR(pinned->x, l.centre.x + 11.0f, 12.0f);
  bool ghost = false;
  for (const auto& g : make_pfd_overlay(s, view(), font()).groups) ghost = ghost || (g.rgba[1] == 1.0f && g.rgba[3] < 0.5f);
  EXPECT_TRUE(ghost);
  s.ground_speed_kt = valid(20.0);  // below the FPM's speed: neither
  EXPECT_FALSE(pinned_flight_path_marker(s, view()).has_value());
}

TEST(PfdRadarAltitude, LabelledMinimumsCalledAndAFittedOneFlaggedWhenItFails) {
  const PfdLayout l = pfd_layout(view());
  const Rgba green{0.2f, 1.0f, 0.3f, 1.0f}, white{1.0f, 1.0f, 1.0f, 1.0f}, cyan{0.2f, 0.9f, 1.0f, 1.0f};
  PfdState s = level_flight();
  s.radar_alt_ft = valid(450.0);
  s.radar_altimeter_fitted = true;
  s.minimums_ft = 200.0;
  const Box label{l.radar_altitude.x0 - 30.0f, l.radar_altitude.y0, l.radar_altitude.x0, l.radar_altitude.y1};
  const Box below{l.radar_altitude.x0 - 20.0f, l.radar_altitude.y1, l.radar_altitude.x1 + 20.0f, l.radar_altitude.y1 + 24.0f};
  const Box above{l.radar_altitude.x0 - 30.0f, l.radar_altitude.y0 - 24.0f, l.radar_altitude.x1 + 30.0f, l.radar_altitude.y0};
  Overlay o = make_pfd_overlay(s, view(), font());
  EXPECT_EQ(glyphs_in(o, l.radar_altitude, &green), 3u);  // "450"
  EXPECT_EQ(glyphs_in(o, label, &white), 2u);              // "RA"
  EXPECT_EQ(glyphs_in(o, below, &cyan), 6u);               // "MIN200"
  EXPECT_EQ(glyphs_in(o, above, &kAmber), 0u);
  // The pitch ladder's lines stay clear of it (the ladder spans ±90 px of the centre).
  EXPECT_GT(l.radar_altitude.x0, l.centre.x + 100.0f);
  s.radar_alt_ft = valid(195.0);  // at the minimums: amber digits and MINIMUMS
  o = make_pfd_overlay(s, view(), font());
  EXPECT_EQ(glyphs_in(o, l.radar_altitude, &green), 0u);
  EXPECT_EQ(glyphs_in(o, l.radar_altitude, &kAmber), 3u);
  EXPECT_EQ(glyphs_in(o, above, &kAmber), 8u);  // "MINIMUMS"
  s.radar_alt_ft.validity = Validity::kFailed;  // a fitted one fails: RA FAIL
  EXPECT_GE(glyphs_in(make_pfd_overlay(s, view(), font()), l.radar_altitude, &kAmber), 6u);
  s.radar_altimeter_fitted = false;  // none fitted: nothing
  EXPECT_EQ(glyphs_in(make_pfd_overlay(s, view(), font()), l.radar_altitude, &kAmber), 0u);
}

TEST(PfdBaro, HectopascalsInchesAndStdAboveTheTransitionAltitude) {
  const PfdLayout l = pfd_layout(view());
  const Box baro{l.altitude_tape.x0 - 20.0f, l.altitude_tape.y1, l.altitude_tape.x1 + 20.0f, l.altitude_tape.y1 + 32.0f};
  const Rgba cyan{0.2f, 0.9f, 1.0f, 1.0f};
  PfdState s = level_flight();  // 1013 hPa at 6000 ft
  EXPECT_EQ(glyphs_in(make_pfd_overlay(s, view(), font()), baro, &cyan), 7u);  // "1013HPA"
  s.baro_units = BaroUnits::kInHg;
  s.baro_hpa = valid(1016.0);
  EXPECT_EQ(glyphs_in(make_pfd_overlay(s, view(), font()), baro, &cyan), 7u);  // "30.00IN": 1016 hPa / 33.8639
  s.baro_hpa = valid(kStandardBaroHpa);
  EXPECT_EQ(glyphs_in(make_pfd_overlay(s, view(), font()), baro, &cyan), 7u);  // below the transition: "29.92IN"
  s.altitude_ft = valid(21000.0);
  EXPECT_EQ(glyphs_in(make_pfd_overlay(s, view(), font()), baro, &cyan), 3u);  // "STD"
  s.baro_hpa = valid(1013.0);  // not the standard setting: still a number at FL210's height
  EXPECT_EQ(glyphs_in(make_pfd_overlay(s, view(), font()), baro, &cyan), 7u);
}

TEST(Pfd, VsFailFlagStaysOverItsScaleOffTheAltitudeReadout) {
  PfdState s = level_flight();
  s.vs_fpm.validity = Validity::kFailed;
  const PfdLayout l = pfd_layout(view());
  const Overlay o = make_pfd_overlay(s, view(), font());
  const Rgba red{1.0f, 0.1f, 0.1f, 1.0f};
  EXPECT_TRUE(red_cross_over(o, l.vs_scale));
  EXPECT_EQ(glyphs_in(o, l.vs_scale, &red), 6u);  // "VS" over "FAIL"
  // Every red glyph (and so its flag box) clear of the altitude tape's readout column.
  for (const auto& t : o.texts) {
    if (t.rgba != red) continue;
    for (const auto& q : t.quads) EXPECT_GT(q.x0, l.altitude_tape.x1);
  }
}

namespace {

// A Cessna 172S's speeds (POH, knots IAS).
SpeedScale c172s() {
  SpeedScale v;
  v.vs0_kt = 40;
  v.vs1_kt = 48;
  v.vfe_kt = 85;
  v.vno_kt = 129;
  v.vne_kt = 163;
  v.bugs = {{"R", 55}, {"X", 62}, {"Y", 74}, {"G", 68}};
  return v;
}

// The vertical extent of the fills of one colour whose points lie in a column.
std::optional<std::pair<float, float>> fill_extent(const Overlay& o, const Rgba& colour, float x0, float x1) {
  std::optional<std::pair<float, float>> e;
  for (const auto& f : o.fills) {
    if (f.rgba != colour) continue;
    for (const auto& p : f.triangles) {
      if (p.x < x0 || p.x > x1) continue;
      if (!e) e = {p.y, p.y};
      e->first = std::min(e->first, p.y);
      e->second = std::max(e->second, p.y);
    }
  }
  return e;
}

struct SpeedTape {
  PfdLayout l = pfd_layout(view());
  double ias;
  float cy = (l.speed_tape.y0 + l.speed_tape.y1) / 2.0f;
  double px_per = (l.speed_tape.y1 - l.speed_tape.y0) / 100.0;  // the tape spans 100 kt
  float y(double kt) const { return std::clamp(cy - static_cast<float>((kt - ias) * px_per), l.speed_tape.y0, l.speed_tape.y1); }
  float outer0() const { return l.speed_tape.x1 - 6.0f * l.unit; }  // the green/amber/red strip
  float inner0() const { return l.speed_tape.x1 - 11.0f * l.unit; }  // the white flap strip
};

}  // namespace

// IAS 95 shows 45..145 kt: the white band from the tape's bottom (Vs0 = 40 is
// below it) to Vfe, green Vs1..Vno, amber from Vno to the top, no red.
TEST(PfdSpeedBands, EachBandSpansItsSpeedsOnTheTape) {
  PfdState s = level_flight();
  s.ias_kt = valid(95.0);
  s.speeds = c172s();
  const SpeedTape t{.ias = 95.0};
  const float x1 = t.l.speed_tape.x1;
  const Overlay o = make_pfd_overlay(s, view(), font());
  const Rgba green{0.2f, 1.0f, 0.3f, 1.0f}, white{1.0f, 1.0f, 1.0f, 1.0f}, amber{1.0f, 0.75f, 0.0f, 1.0f};
  const auto g = fill_extent(o, green, t.outer0() - 0.1f, x1 + 0.1f);
  ASSERT_TRUE(g);
  EXPECT_NEAR(g->first, t.y(129), 0.5);
  EXPECT_NEAR(g->second, t.y(48), 0.5);
  const auto w = fill_extent(o, white, t.inner0() - 0.1f, t.outer0() + 0.1f);
  ASSERT_TRUE(w);
  EXPECT_NEAR(w->first, t.y(85), 0.5);
  EXPECT_NEAR(w->second, t.l.speed_tape.y1, 0.5);
  const auto a = fill_extent(o, amber, t.outer0() - 0.1f, x1 + 0.1f);
  ASSERT_TRUE(a);
  EXPECT_NEAR(a->first, t.l.speed_tape.y0, 0.5);
  EXPECT_NEAR(a->second, t.y(129), 0.5);
  EXPECT_FALSE(fill_extent(o, kRed, t.outer0() - 0.1f, x1 + 0.1f));

  // Slow (IAS 60: 10..110 kt): the red low-speed band up to Vs0 at the bottom.
  s.ias_kt = valid(60.0);
  const SpeedTape slow{.ias = 60.0};
  const auto r = fill_extent(make_pfd_overlay(s, view(), font()), kRed, slow.outer0() - 0.1f, x1 + 0.1f);
  ASSERT_TRUE(r);
  EXPECT_NEAR(r->first, slow.y(40), 0.5);
  EXPECT_NEAR(r->second, slow.l.speed_tape.y1, 0.5);

  // Fast (IAS 160: 110..210 kt): red and white above Vne, amber below it.
  s.ias_kt = valid(160.0);
  const SpeedTape fast{.ias = 160.0};
  const auto pole = fill_extent(make_pfd_overlay(s, view(), font()), kRed, fast.outer0() - 0.1f, x1 + 0.1f);
  ASSERT_TRUE(pole);
  EXPECT_NEAR(pole->first, fast.l.speed_tape.y0, 4.0 * fast.px_per);  // alternating to the top
  EXPECT_NEAR(pole->second, fast.y(163), 0.5);

  // No speeds configured: no band at all.
  s.speeds = {};
  const Overlay none = make_pfd_overlay(s, view(), font());
  for (const Rgba& c : {green, amber, kRed}) EXPECT_FALSE(fill_extent(none, c, fast.outer0() - 0.1f, x1 + 0.1f));
}

TEST(PfdSpeedBands, VSpeedBugsAreCyanLabelsAtTheirSpeed) {
  PfdState s = level_flight();
  s.ias_kt = valid(70.0);
  s.speeds = c172s();
  const SpeedTape t{.ias = 70.0};
  const Overlay o = make_pfd_overlay(s, view(), font());
  const Rgba cyan{0.2f, 0.9f, 1.0f, 1.0f};
  for (const SpeedBug& bug : s.speeds.bugs) {
    const float y = t.y(bug.kt);
    const Box at{t.l.speed_tape.x1, y - 6.0f, t.l.speed_tape.x1 + 30.0f, y + 6.0f};
    EXPECT_GE(glyphs_in(o, at, &cyan), 1u) << bug.label;
  }
  // Off the tape (IAS 160: 110..210): none.
  s.ias_kt = valid(160.0);
  EXPECT_EQ(glyphs_in(make_pfd_overlay(s, view(), font()), {t.l.speed_tape.x1, 0.0f, t.l.speed_tape.x1 + 30.0f, 768.0f}, &cyan), 0u);
}

TEST(PfdSpeedBands, ConfigTextParsesAndBadEntriesAreNamed) {
  auto bugs = parse_speed_bugs("R 55, X 62,Y 74 ,  G 68");
  ASSERT_TRUE(bugs) << bugs.error().message;
  EXPECT_EQ(*bugs, (std::vector<SpeedBug>{{"R", 55}, {"X", 62}, {"Y", 74}, {"G", 68}}));
  EXPECT_EQ(format_speed_bugs(*bugs), "R 55, X 62, Y 74, G 68");
  EXPECT_TRUE(parse_speed_bugs("")->empty());
  for (const char* bad : {"R", "R fast", "R 55,", "TOOLONG 55", "R -5", "R 55 X 62"}) {
    const auto r = parse_speed_bugs(bad);
    EXPECT_FALSE(r) << bad;
    if (!r) {
      EXPECT_NE(r.error().message.find("V-speed"), std::string::npos) << r.error().message;
    }
  }
  SpeedScale v = c172s();
  EXPECT_EQ(speed_scale_problem(v), "");
  v.vno_kt = 45;
  EXPECT_EQ(speed_scale_problem(v), "vno_kt (45) is below vs1_kt (48)");
  v = c172s();
  v.vfe_kt = 30;
  EXPECT_EQ(speed_scale_problem(v), "vfe_kt (30) is below vs0_kt (40)");
}

namespace {

// The font the frame loop loads for a display size (app/src/session.cpp).
const Font& font_for(const PfdView& v) {
  static std::map<int, Font> fonts;
  const int px = std::max(8, static_cast<int>(std::lround(18.0 * pfd_layout(v).unit)));
  auto it = fonts.find(px);
  if (it == fonts.end()) {
    auto f = Font::load(kDefaultFontPath, px);
    EXPECT_TRUE(f) << f.error().message;
    it = fonts.emplace(px, std::move(*f)).first;
  }
  return it->second;
}

// Everything the PFD can show at once that is not a failure: selected values,
// modes, a marker, the approach scales and course, minimums reached, V-speeds.
PfdState busy_approach() {
  PfdState s = level_flight();
  s.ias_kt = valid(95.0);
  s.ias_trend_kt = valid(-4.0);
  s.vs_fpm = valid(-750.0);
  s.radar_alt_ft = valid(180.0);
  s.radar_altimeter_fitted = true;
  s.minimums_ft = 200.0;
  s.selected_altitude_ft = 3000.0;
  s.selected_heading_deg = 95.0;
  s.selected_ias_kt = 90.0;
  s.selected_course_deg = 92.0;
  s.localizer_dots = 0.4;
  s.glideslope_dots = -0.3;
  s.fpa_reference_deg = -3.0;
  s.marker = MarkerBeacon::kMiddle;
  s.modes = {"LOC", "G/S", "", ""};
  s.speeds = c172s();
  return s;
}

// Every caution and failure flag at once (the terrain cautions need SVS available).
PfdState every_flag() {
  PfdState s = busy_approach();
  s.ias_kt.validity = Validity::kFailed;
  s.altitude_ft.validity = Validity::kStale;
  s.vs_fpm.validity = Validity::kFailed;
  s.radar_alt_ft.validity = Validity::kFailed;
  s.baro_hpa.validity = Validity::kFailed;
  s.display_degraded = true;
  s.terrain_unavailable = true;
  return s;
}

}  // namespace

// The layout check of issue 18: at 640x480, 1024x768 and 1920x1080, at every
// declutter level, for a busy approach, every flag at once, the heading and
// attitude failed (SVS UNAVAILABLE), no two instruments' fixed elements overlap
// and none leaves the screen.
TEST(PfdLayoutCheck, NoTwoInstrumentsOverlapAtAnySizeOrDeclutterLevel) {
  PfdState heading_failed = busy_approach();
  heading_failed.heading_deg.validity = Validity::kFailed;
  PfdState attitude_failed = busy_approach();
  attitude_failed.pitch_deg.validity = Validity::kFailed;
  PfdState gps_stale = busy_approach();
  gps_stale.position = Validity::kStale;
  gps_stale.below_terrain = true;
  const std::vector<std::pair<std::string, PfdState>> states{
      {"busy approach", busy_approach()}, {"every flag", every_flag()}, {"heading failed", heading_failed},
      {"attitude failed", attitude_failed}, {"GPS stale, below terrain", gps_stale}};
  std::size_t checked = 0;
  for (const auto& [w, h] : {std::pair{640, 480}, std::pair{1024, 768}, std::pair{1920, 1080}}) {
    const PfdView v{w, h, 803.6 * std::min(w / 1024.0, h / 768.0)};
    for (const Declutter level : {Declutter::kFull, Declutter::kReduced, Declutter::kMinimal}) {
      for (const auto& [name, base] : states) {
        PfdState s = base;
        s.declutter = level;
        const Overlay o = make_pfd_overlay(s, v, font_for(v));
        const std::string where = name + " at " + std::to_string(w) + "x" + std::to_string(h) + ", declutter " +
                                  std::to_string(static_cast<int>(level));
        // The legends' free space (the display fits the weather legend into it) claims it too.
        const Claim legend{"legend area", pfd_layout(v).legend, false};
        std::vector<const Claim*> fixed{&legend};
        for (const Claim& c : o.claims)
          if (!c.conformal) fixed.push_back(&c);
        ASSERT_GE(fixed.size(), 8u) << where;
        if (std::getenv("SVS_DEBUG_CLAIMS") && w == 1024 && level == Declutter::kFull)
          for (const Claim* c : fixed) std::printf("%s | %s %.0f %.0f %.0f %.0f\n", name.c_str(), c->owner.c_str(), c->box.x0, c->box.y0, c->box.x1, c->box.y1);
        for (const Claim* c : fixed) {
          EXPECT_TRUE(c->box.x0 >= 0.0f && c->box.y0 >= 0.0f && c->box.x1 <= static_cast<float>(w) && c->box.y1 <= static_cast<float>(h))
              << where << ": " << c->owner << " leaves the screen (" << c->box.x0 << ", " << c->box.y0 << ", " << c->box.x1
              << ", " << c->box.y1 << ")";
          for (const Claim* d : fixed) {
            if (d <= c || d->owner == c->owner) continue;
            ++checked;
            EXPECT_FALSE(c->box.overlaps(d->box))
                << where << ": " << c->owner << " (" << c->box.x0 << ", " << c->box.y0 << ", " << c->box.x1 << ", " << c->box.y1
                << ") overlaps " << d->owner << " (" << d->box.x0 << ", " << d->box.y0 << ", " << d->box.x1 << ", " << d->box.y1 << ")";
          }
        }
      }
    }
  }
  std::printf("layout check: %zu pairs of fixed elements of different instruments compared\n", checked);
}

// The top tape is optional ([symbology] heading_tape): without it nothing is
// drawn or claimed there, the HSI still shows the heading, and a heading
// failure still crosses the HSI.
TEST(PfdHeadingTape, OptionalTheHsiCarriesTheHeadingWithoutIt) {
  const PfdLayout l = pfd_layout(view());
  PfdState s = level_flight();
  EXPECT_GT(glyphs_in(make_pfd_overlay(s, view(), font()), l.heading_tape), 3u);
  s.heading_tape = false;
  const Overlay o = make_pfd_overlay(s, view(), font());
  EXPECT_EQ(glyphs_in(o, l.heading_tape), 0u);
  for (const Claim& c : o.claims) EXPECT_NE(c.owner, "heading tape");
  EXPECT_GE(glyphs_in(o, l.hsi), 8u);  // N E S W 3 6 12 ...
  for (const auto& g : o.groups)
    for (const auto& seg : g.segments) EXPECT_FALSE(l.heading_tape.contains(seg.a) && l.heading_tape.contains(seg.b));
  s.heading_deg.validity = Validity::kFailed;
  const Overlay failed = make_pfd_overlay(s, view(), font());
  EXPECT_TRUE(red_cross_over(failed, l.hsi));
  EXPECT_EQ(glyphs_in(failed, l.heading_tape), 0u);
}
