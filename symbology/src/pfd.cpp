#include "svs/symbology/pfd.h"
#include "svs/core/units.h"

#include <cassert>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>

namespace svs::symbology {
namespace {

// Colours by the usual PFD convention (ARINC 661 / AC 25-11B habits).
constexpr Rgba kWhite{1.0f, 1.0f, 1.0f, 1.0f};
constexpr Rgba kGreen{0.2f, 1.0f, 0.3f, 1.0f};
constexpr Rgba kMagenta{1.0f, 0.3f, 1.0f, 1.0f};
constexpr Rgba kCyan{0.2f, 0.9f, 1.0f, 1.0f};
constexpr Rgba kAmber{1.0f, 0.75f, 0.0f, 1.0f};
constexpr Rgba kRed{1.0f, 0.1f, 0.1f, 1.0f};
// The display's own caution names its cause: frame deadlines missed in a row.
constexpr const char* kFramesLateFlag = "FRAMES LATE";
constexpr Rgba kAircraftBar{0.0f, 0.0f, 0.0f, 1.0f};  // the aircraft symbol: black in a white rim
constexpr float kAircraftBarPx = 3.5f;                  // bar width at 1024x768
constexpr float kAircraftRimPx = 1.25f;
constexpr Rgba kGhostGreen{0.2f, 1.0f, 0.3f, 0.45f};  // the FPM pinned at the attitude area's edge
constexpr Rgba kTapeBackground{0.05f, 0.05f, 0.08f, 0.55f};
constexpr Rgba kReadoutBackground{0.0f, 0.0f, 0.0f, 1.0f};
// The attitude background without the synthetic terrain (a conventional PFD's).
constexpr Rgba kReversionSky{0.10f, 0.38f, 0.78f, 1.0f};
constexpr Rgba kReversionGround{0.45f, 0.29f, 0.13f, 1.0f};

std::string format(const char* fmt, double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, fmt, v);
  return buf;
}

double wrap360(double deg) {
  double d = std::fmod(deg, 360.0);
  return d < 0.0 ? d + 360.0 : d;
}
double wrap180(double deg) { return wrap360(deg + 180.0) - 180.0; }

// Collects geometry per colour so the display draws few batches.
class Canvas {
 public:
  Canvas(const Font& font, float unit) : font_(font), unit_(unit) {
    overlay_.atlas = font.atlas();
    overlay_.halo.width_px = std::clamp(unit, 1.0f, 2.0f);  // one to two pixels at any size
  }

  void line(const Rgba& c, float width, Point a, Point b) { lines(c, width).segments.push_back({a, b}); }
  void polyline(const Rgba& c, float width, std::initializer_list<Point> pts) {
    LineGroup& g = lines(c, width);
    for (auto it = pts.begin(); it + 1 != pts.end(); ++it) g.segments.push_back({*it, *(it + 1)});
  }
  void outline(const Rgba& c, float width, const Box& b) {
    polyline(c, width, {{b.x0, b.y0}, {b.x1, b.y0}, {b.x1, b.y1}, {b.x0, b.y1}, {b.x0, b.y0}});
  }
  void fill(const Rgba& c, const Box& b) { fills(c).add_rect(b.x0, b.y0, b.x1, b.y1); }
  // A filled symbol (a pointer, an arrow head) is outlined by the halo; a
  // backdrop (the reversion sky and ground, a tape's notch) is not.
  void triangle(const Rgba& c, Point a, Point b, Point d, bool backdrop = false) {
    FillGroup& g = fills(c, !backdrop && !dark(c));
    g.triangles.insert(g.triangles.end(), {a, b, d});
  }
  void text(const Rgba& c, const std::string& s, float x, float centre_y, Anchor anchor, float scale = 1.0f) {
    auto quads = font_.layout_centred(s, x, centre_y, anchor, scale);
    if (!quads.empty()) {
      Box b{quads[0].x0, quads[0].y0, quads[0].x1, quads[0].y1};
      for (const auto& q : quads) b = {std::min(b.x0, q.x0), std::min(b.y0, q.y0), std::max(b.x1, q.x1), std::max(b.y1, q.y1)};
      claim(b);
    }
    TextGroup& g = texts(c);
    g.quads.insert(g.quads.end(), quads.begin(), quads.end());
  }
  // Who the next elements belong to (Overlay::claims); conformal ones move with the view.
  void own(std::string owner, bool conformal = false) {
    owner_ = std::move(owner);
    conformal_ = conformal;
  }
  void claim(const Box& b) { overlay_.claims.push_back({owner_, b, conformal_}); }
  float text_width(const std::string& s, float scale = 1.0f) const { return font_.measure(s, scale); }
  // A red X across a box and the flag naming what failed: the instrument is gone.
  // The diagonals stop at the flag's box: lines are drawn above fills.
  // A flag wider than its box (the VS scale's) is stacked a word a line, so
  // it stays over its own instrument and off its neighbour's readout.
  void fail_flag(const Box& b, const std::string& label) {
    const float cx = (b.x0 + b.x1) / 2.0f, cy = (b.y0 + b.y1) / 2.0f;
    const float hx = (b.x1 - b.x0) / 2.0f, hy = (b.y1 - b.y0) / 2.0f;
    Box f = flag_box(label, cx, cy, 1.0f);
    const std::size_t space = label.find(' ');
    const bool stacked = f.x1 - f.x0 > b.x1 - b.x0 && space != std::string::npos;
    const std::string first = stacked ? label.substr(0, space) : label, second = stacked ? label.substr(space + 1) : "";
    const float line_h = f.y1 - f.y0;
    if (stacked) {
      const Box a = flag_box(first, cx, cy - line_h / 2.0f, 0.9f), d = flag_box(second, cx, cy + line_h / 2.0f, 0.9f);
      f = {std::min(a.x0, d.x0), a.y0, std::max(a.x1, d.x1), d.y1};
    }
    const float t0 = std::min(1.0f, std::min((f.x1 - cx + 2.0f * unit_) / hx, (f.y1 - cy + 2.0f * unit_) / hy));
    for (float sy : {1.0f, -1.0f}) {
      line(kRed, 3.0f * unit_, {b.x0, cy - sy * hy}, {cx - t0 * hx, cy - sy * t0 * hy});
      line(kRed, 3.0f * unit_, {cx + t0 * hx, cy + sy * t0 * hy}, {b.x1, cy + sy * hy});
    }
    if (!stacked) {
      flag(label, kRed, cx, cy);
      return;
    }
    flag(first, kRed, cx, cy - line_h / 2.0f, 0.9f);
    flag(second, kRed, cx, cy + line_h / 2.0f, 0.9f);
  }
  Box flag_box(const std::string& label, float x, float y, float scale) const {
    const float w = text_width(label, scale) + 12.0f * unit_;
    const float h = static_cast<float>(font_.pixel_size()) * scale * 1.2f;
    return {x - w / 2.0f, y - h / 2.0f, x + w / 2.0f, y + h / 2.0f};
  }
  void flag(const std::string& label, const Rgba& c, float x, float y, float scale = 1.0f) {
    const Box box = flag_box(label, x, y, scale);
    claim(box);
    fill(kReadoutBackground, box);
    outline(c, 1.5f * unit_, box);
    text(c, label, x, y, Anchor::kCentre, scale);
  }
  Overlay take() { return std::move(overlay_); }

 private:
  static bool same(const Rgba& a, const Rgba& b) { return a == b; }
  LineGroup& lines(const Rgba& c, float width) {
    for (auto& g : overlay_.groups) {
      if (same(g.rgba, c) && g.width_px == width) return g;
    }
    overlay_.groups.push_back({c, width, {}, !dark(c)});
    return overlay_.groups.back();
  }
  // Backgrounds (halo false) keep drawing order: a new group unless the last
  // one has this colour and kind.
  FillGroup& fills(const Rgba& c, bool symbol = false) {
    if (overlay_.fills.empty() || !same(overlay_.fills.back().rgba, c) || overlay_.fills.back().halo != symbol) {
      overlay_.fills.push_back({c, {}, symbol});
    }
    return overlay_.fills.back();
  }
  // Black on black needs no outline.
  static bool dark(const Rgba& c) { return c[0] + c[1] + c[2] < 0.3f; }
  TextGroup& texts(const Rgba& c) {
    for (auto& g : overlay_.texts) {
      if (same(g.rgba, c)) return g;
    }
    overlay_.texts.push_back({c, {}});
    return overlay_.texts.back();
  }

  const Font& font_;
  float unit_;
  Overlay overlay_;
  std::string owner_;
  bool conformal_ = false;
};

// Conformal point: elevation elev_deg, azimuth offset az_deg from the heading,
// in the rolled screen frame (the attitude module's ladder_point, generalised).
Point conformal(const PfdView& v, const PfdLayout& l, double pitch_deg, double roll_deg, double elev_deg,
                double along_px) {
  const double phi = roll_deg * units::kDeg;
  const double dx = std::cos(phi), dy = -std::sin(phi);
  const double nx = std::sin(phi), ny = std::cos(phi);
  const double off = v.pixels_per_radian * std::tan((pitch_deg - elev_deg) * units::kDeg);
  return {static_cast<float>(l.centre.x + off * nx + along_px * dx),
          static_cast<float>(l.centre.y + off * ny + along_px * dy)};
}

bool show(const PfdState& s, PfdSymbol symbol) { return shown(symbol, s.declutter); }

std::string baro_text(const PfdState& s) {
  // The standard setting above the transition altitude reads STD (flight levels).
  if (std::abs(s.baro_hpa.value - kStandardBaroHpa) < 0.05 && s.altitude_ft.good() &&
      s.altitude_ft.value >= s.transition_altitude_ft) {
    return "STD";
  }
  if (s.baro_units == BaroUnits::kInHg) return format("%.2f IN", s.baro_hpa.value / kHpaPerInHg);
  return format("%.0f HPA", s.baro_hpa.value);
}

// The parts of segment s outside every box (each box removes the interval of
// the segment's parameter inside it).
std::vector<Segment> outside_boxes(const Segment& s, std::initializer_list<Box> boxes) {
  std::vector<std::pair<float, float>> cut;
  const float dx = s.b.x - s.a.x, dy = s.b.y - s.a.y;
  for (const Box& b : boxes) {
    float t0 = 0.0f, t1 = 1.0f;
    bool inside = true;
    for (const auto& [p, q] : {std::pair{-dx, s.a.x - b.x0}, std::pair{dx, b.x1 - s.a.x}, std::pair{-dy, s.a.y - b.y0},
                               std::pair{dy, b.y1 - s.a.y}}) {
      if (p == 0.0f) {
        if (q < 0.0f) inside = false;
        continue;
      }
      const float t = q / p;
      if (p < 0.0f) t0 = std::max(t0, t);
      else t1 = std::min(t1, t);
    }
    if (inside && t0 < t1) cut.emplace_back(t0, t1);
  }
  std::sort(cut.begin(), cut.end());
  std::vector<Segment> out;
  float from = 0.0f;
  const auto at = [&](float t) { return Point{s.a.x + t * dx, s.a.y + t * dy}; };
  for (const auto& [t0, t1] : cut) {
    if (t0 > from) out.push_back({at(from), at(t0)});
    from = std::max(from, t1);
  }
  if (from < 1.0f) out.push_back({at(from), at(1.0f)});
  return out;
}

// Blue over brown, split at the conformal horizon, over the whole display:
// two half-planes as quads reaching past every corner at any roll. The
// horizon's offset is clamped so that near ±90° pitch one colour fills the view.
void draw_reversion_background(Canvas& c, const PfdState& s, const PfdView& v, const PfdLayout& l) {
  const double reach = 4.0 * std::max(v.width_px, v.height_px);
  const double phi = s.roll_deg.value * units::kDeg;
  const double dx = std::cos(phi), dy = -std::sin(phi);  // along the horizon
  const double nx = std::sin(phi), ny = std::cos(phi);   // towards the ground
  const double off = std::clamp(v.pixels_per_radian * std::tan(s.pitch_deg.value * units::kDeg), -reach, reach);
  const auto at = [&](double along, double down) {
    return Point{static_cast<float>(l.centre.x + (off + down) * nx + along * dx),
                 static_cast<float>(l.centre.y + (off + down) * ny + along * dy)};
  };
  const Point a = at(-reach, 0.0), b = at(reach, 0.0);
  const Point a_sky = at(-reach, -2.0 * reach), b_sky = at(reach, -2.0 * reach);
  const Point a_ground = at(-reach, 2.0 * reach), b_ground = at(reach, 2.0 * reach);
  c.triangle(kReversionSky, a, b, b_sky, true);
  c.triangle(kReversionSky, a, b_sky, a_sky, true);
  c.triangle(kReversionGround, a, b, b_ground, true);
  c.triangle(kReversionGround, a, b_ground, a_ground, true);
}

void draw_attitude(Canvas& c, const PfdState& s, const PfdView& v, const PfdLayout& l) {
  const float u = l.unit;
  const double pitch = s.pitch_deg.value, roll = s.roll_deg.value;
  const double half_width = (l.attitude.x1 - l.attitude.x0) / 2.0;
  // The zero-pitch line across the whole display at any roll (the usual
  // practice), broken where the tapes are: lines draw above fills, and a line
  // through the digits would hide them (the heading tape's too, at steep pitch).
  const double half_diagonal = std::hypot(v.width_px, v.height_px) / 2.0;
  for (const Segment& seg : outside_boxes({conformal(v, l, pitch, roll, 0.0, -half_diagonal),
                                           conformal(v, l, pitch, roll, 0.0, half_diagonal)},
                                          {l.speed_tape, l.altitude_tape, l.vs_scale, s.heading_tape ? l.heading_tape : Box{}})) {
    c.line(kWhite, 2.0f * u, seg.a, seg.b);
  }

  // Horizon heading marks: conformal azimuths every 10°, labelled every 30°;
  // no label on the aircraft symbol or the flight path marker.
  const Box keep_clear = [&] {
    Box b{l.centre.x - 105.0f * u, l.centre.y - 22.0f * u, l.centre.x + 105.0f * u, l.centre.y + 22.0f * u};
    if (auto fpm = flight_path_marker(s, v)) {
      b = {std::min(b.x0, fpm->x - 40.0f * u), std::min(b.y0, fpm->y - 26.0f * u), std::max(b.x1, fpm->x + 40.0f * u),
           std::max(b.y1, fpm->y + 22.0f * u)};
    }
    return b;
  }();
  if (s.heading_deg.good() && show(s, PfdSymbol::kHorizonHeadingMarks)) {
    const double phi = roll * units::kDeg;
    for (int mark = 0; mark < 360; mark += 10) {
      const double rel = wrap180(mark - s.heading_deg.value);
      if (std::abs(rel) > 50.0) continue;
      // A point on the horizon at azimuth rel lies K tan(rel) / cos(pitch) along it.
      const double along = v.pixels_per_radian * std::tan(rel * units::kDeg) / std::cos(pitch * units::kDeg);
      if (std::abs(along) > half_width - 10.0 * u) continue;
      const Point base = conformal(v, l, pitch, roll, 0.0, along);
      const float len = (mark % 30 == 0 ? 10.0f : 6.0f) * u;
      const Point tip{base.x - len * static_cast<float>(std::sin(phi)), base.y - len * static_cast<float>(std::cos(phi))};
      c.line(kWhite, 1.5f * u, base, tip);
      const Point label{tip.x, tip.y - 9.0f * u};
      if (mark % 30 == 0 && !keep_clear.contains(label)) {
        c.text(kWhite, format("%02.0f", mark / 10.0), label.x, label.y, Anchor::kCentre, 0.7f);
      }
    }
  }

  // Pitch ladder every 5°, labelled every 10°, inside the attitude area.
  const double phi = roll * units::kDeg;
  for (int a = -90; a <= 90 && show(s, PfdSymbol::kPitchLadder); a += 5) {
    if (a == 0 || (a % 10 != 0 && !show(s, PfdSymbol::kMinorLadder))) continue;
    const double off = v.pixels_per_radian * std::tan((pitch - a) * units::kDeg);
    if (std::abs(pitch - a) >= 80.0 || std::abs(off) > 200.0 * u) continue;
    const double half = (a % 10 == 0 ? 60.0 : 30.0) * u;
    const double gap = 30.0 * u;
    const double tick = (a > 0 ? 10.0 : -10.0) * u;
    for (int side : {-1, 1}) {
      const Point inner = conformal(v, l, pitch, roll, a, side * gap);
      const Point outer = conformal(v, l, pitch, roll, a, side * (gap + half));
      c.line(kWhite, 1.5f * u, inner, outer);
      const Point tick_end{static_cast<float>(outer.x + tick * std::sin(phi)), static_cast<float>(outer.y + tick * std::cos(phi))};
      c.line(kWhite, 1.5f * u, outer, tick_end);
      if (a % 10 == 0) {
        const Point at = conformal(v, l, pitch, roll, a, side * (gap + half + 20.0 * u));
        c.text(kWhite, format("%.0f", std::abs(a)), at.x, at.y, Anchor::kCentre, 0.8f);
      }
    }
  }

  // Unusual pitch: red chevrons on the ladder point the way back to the horizon.
  for (const Chevron& ch : pitch_chevrons(s, v)) {
    c.polyline(kRed, 3.0f * u, {ch.left, ch.apex, ch.right});
  }

  // Roll scale (fixed, ticks at 10, 20, 30, 45, 60°) and the sky pointer that
  // turns with the horizon; the slip indicator rides under it.
  if (!show(s, PfdSymbol::kRollScale)) return;
  const float radius = 200.0f * u;
  for (int t : {-60, -45, -30, -20, -10, 10, 20, 30, 45, 60}) {
    const double a = t * units::kDeg;
    const float len = (std::abs(t) == 30 || std::abs(t) == 60 ? 16.0f : 9.0f) * u;
    const Point p0{l.centre.x + radius * static_cast<float>(std::sin(a)), l.centre.y - radius * static_cast<float>(std::cos(a))};
    const Point p1{l.centre.x + (radius + len) * static_cast<float>(std::sin(a)), l.centre.y - (radius + len) * static_cast<float>(std::cos(a))};
    c.line(kWhite, 2.0f * u, p0, p1);
  }
  const Point zero{l.centre.x, l.centre.y - radius};
  c.triangle(kWhite, {zero.x, zero.y - 2.0f * u}, {zero.x - 8.0f * u, zero.y - 16.0f * u}, {zero.x + 8.0f * u, zero.y - 16.0f * u});
  // Pointer: the zenith direction on screen is -(sin φ, cos φ).
  const float sp = static_cast<float>(std::sin(-phi)), cp = static_cast<float>(std::cos(-phi));
  auto rot = [&](float along, float out) {  // along the arc tangent, out from the centre
    return Point{l.centre.x + (radius - out) * sp + along * cp, l.centre.y - (radius - out) * cp + along * sp};
  };
  const Rgba& pointer = std::abs(roll) > 45.0 ? kAmber : kWhite;
  if (show(s, PfdSymbol::kSkyPointer)) c.triangle(pointer, rot(0.0f, 2.0f * u), rot(-9.0f * u, 16.0f * u), rot(9.0f * u, 16.0f * u));
  if (s.sideslip_deg.good() && show(s, PfdSymbol::kSlipIndicator)) {
    const float slip = std::clamp(static_cast<float>(s.sideslip_deg.value) * 5.0f * u, -25.0f * u, 25.0f * u);
    c.polyline(pointer, 2.0f * u, {rot(slip - 11.0f * u, 20.0f * u), rot(slip + 11.0f * u, 20.0f * u), rot(slip + 11.0f * u, 26.0f * u),
                                   rot(slip - 11.0f * u, 26.0f * u), rot(slip - 11.0f * u, 20.0f * u)});
  }
}

// Black bars in a white rim (and the halo outside it), the Boeing way: a
// symbol no other one looks like, in no caution or guidance colour. Drawn after
// the attitude's lines, in widths of its own (line groups draw in the order
// they are first used), so the horizon never crosses it.
void draw_aircraft_symbol(Canvas& c, const PfdLayout& l) {
  const float u = l.unit, cx = l.centre.x, cy = l.centre.y;
  const float w = 70.0f * u, g = 22.0f * u, d = 12.0f * u;
  const float rim = kAircraftRimPx * std::max(u, 1.0f);
  const float half = (kAircraftBarPx * u) / 2.0f + rim;
  c.claim({cx - g - w - half, cy - half, cx + g + w + half, cy + d + half});
  for (const auto& [colour, width] : {std::pair{kWhite, kAircraftBarPx * u + 2.0f * rim}, std::pair{kAircraftBar, kAircraftBarPx * u}}) {
    c.polyline(colour, width, {{cx - g - w, cy}, {cx - g, cy}, {cx - g, cy + d}});
    c.polyline(colour, width, {{cx + g + w, cy}, {cx + g, cy}, {cx + g, cy + d}});
    c.line(colour, width, {cx - 3.0f * u, cy}, {cx + 3.0f * u, cy});
  }
}

void draw_fpm(Canvas& c, Point p, float u, const Rgba& colour) {
  const float r = 8.0f * u;
  constexpr int kSides = 16;
  for (int i = 0; i < kSides; ++i) {
    const double a0 = 2.0 * std::numbers::pi * i / kSides, a1 = 2.0 * std::numbers::pi * (i + 1) / kSides;
    c.line(colour, 2.0f * u, {p.x + r * static_cast<float>(std::cos(a0)), p.y + r * static_cast<float>(std::sin(a0))},
           {p.x + r * static_cast<float>(std::cos(a1)), p.y + r * static_cast<float>(std::sin(a1))});
  }
  c.line(colour, 2.0f * u, {p.x - r - 16.0f * u, p.y}, {p.x - r, p.y});
  c.line(colour, 2.0f * u, {p.x + r, p.y}, {p.x + r + 16.0f * u, p.y});
  c.line(colour, 2.0f * u, {p.x, p.y - r}, {p.x, p.y - r - 10.0f * u});
}

// A vertical moving tape: value at the box centre, ticks every minor, labels every major.
struct TapeScale {
  double span;   // value range over the whole box height
  int minor, major;
  bool labels_left;  // true: ticks on the right edge, labels to their left (speed)
};

void draw_vertical_tape(Canvas& c, const Box& b, double value, const TapeScale& t, float u, double floor_value) {
  c.fill(kTapeBackground, b);
  const float cy = (b.y0 + b.y1) / 2.0f;
  const double px_per = (b.y1 - b.y0) / t.span;
  const int first = static_cast<int>(std::floor((value - t.span / 2.0) / t.minor)) * t.minor;
  for (int v = first; v <= value + t.span / 2.0; v += t.minor) {
    if (v < floor_value) continue;
    const float y = cy - static_cast<float>((v - value) * px_per);
    if (y < b.y0 + 4.0f * u || y > b.y1 - 4.0f * u) continue;
    // The readout box covers the centre; text and lines are drawn above fills,
    // so nothing of the scale may fall inside it.
    const bool major = v % t.major == 0;
    if (std::abs(y - cy) < (major ? 26.0f : 18.0f) * u) continue;
    const float len = (major ? 14.0f : 8.0f) * u;
    if (t.labels_left) {
      c.line(kWhite, 2.0f * u, {b.x1 - len, y}, {b.x1, y});
      if (major) c.text(kWhite, std::to_string(v), b.x1 - 18.0f * u, y, Anchor::kRight, 0.85f);
    } else {
      c.line(kWhite, 2.0f * u, {b.x0, y}, {b.x0 + len, y});
      if (major) c.text(kWhite, std::to_string(v), b.x0 + 18.0f * u, y, Anchor::kLeft, 0.85f);
    }
  }
}

void draw_readout(Canvas& c, const Box& b, const std::string& text, const Rgba& colour, float u, bool pointer_right) {
  c.fill(kReadoutBackground, b);
  const float cy = (b.y0 + b.y1) / 2.0f;
  const float h = (b.y1 - b.y0) / 2.0f;
  if (pointer_right) {
    c.triangle(kReadoutBackground, {b.x1, cy - h / 2.0f}, {b.x1 + 10.0f * u, cy}, {b.x1, cy + h / 2.0f});
  } else {
    c.triangle(kReadoutBackground, {b.x0, cy - h / 2.0f}, {b.x0 - 10.0f * u, cy}, {b.x0, cy + h / 2.0f});
  }
  c.outline(kWhite, 1.5f * u, b);
  c.text(colour, text, (b.x0 + b.x1) / 2.0f, cy, Anchor::kCentre);
}

// The speed bands along the tape's right edge (under its ticks: lines draw
// above fills) and the V-speed bugs outside it, each where its speed is.
void draw_speed_scale(Canvas& c, const SpeedScale& v, const Box& b, double ias, double px_per, float u) {
  const float cy = (b.y0 + b.y1) / 2.0f;
  const auto y_of = [&](double kt) { return std::clamp(cy - static_cast<float>((kt - ias) * px_per), b.y0, b.y1); };
  const float outer = b.x1 - 6.0f * u, inner = b.x1 - 11.0f * u;
  const auto band = [&](const Rgba& colour, double lo_kt, double hi_kt, float x0, float x1) {
    const float top = y_of(hi_kt), bottom = y_of(lo_kt);
    if (bottom - top >= 0.5f) c.fill(colour, {x0, top, x1, bottom});
  };
  constexpr double kOffScale = 1.0e4;  // a band's open end: beyond any tape
  const double low_top = v.vs0_kt > 0.0 ? v.vs0_kt : v.vs1_kt;
  if (low_top > 0.0) band(kRed, -kOffScale, low_top, outer, b.x1);
  if (v.vs0_kt > 0.0 && v.vfe_kt > v.vs0_kt) band(kWhite, v.vs0_kt, v.vfe_kt, inner, outer);
  if (v.vs1_kt > 0.0 && v.vno_kt > v.vs1_kt) band(kGreen, v.vs1_kt, v.vno_kt, outer, b.x1);
  if (v.vno_kt > 0.0 && v.vne_kt > v.vno_kt) band(kAmber, v.vno_kt, v.vne_kt, outer, b.x1);
  if (v.vne_kt > 0.0) {
    // The barber pole: red and white, 4 kt each, from Vne up.
    const double first = std::max(v.vne_kt, ias - 60.0);
    for (double kt = v.vne_kt + std::floor((first - v.vne_kt) / 8.0) * 8.0; kt < ias + 60.0; kt += 8.0) {
      band(kRed, kt, kt + 4.0, outer, b.x1);
      band(kWhite, kt + 4.0, kt + 8.0, outer, b.x1);
    }
  }
  for (const SpeedBug& bug : v.bugs) {
    const float y = cy - static_cast<float>((bug.kt - ias) * px_per);
    if (y < b.y0 || y > b.y1) continue;
    c.line(kCyan, 2.0f * u, {b.x1, y}, {b.x1 + 7.0f * u, y});
    c.text(kCyan, bug.label, b.x1 + 9.0f * u, y, Anchor::kLeft, 0.75f);
  }
}

void draw_speed(Canvas& c, const PfdState& s, const PfdLayout& l) {
  const float u = l.unit;
  const Box& b = l.speed_tape;
  const double ias = s.ias_kt.value;
  const TapeScale scale{100.0, 10, 20, true};
  if (show(s, PfdSymbol::kTapeScales)) draw_vertical_tape(c, b, ias, scale, u, 0.0);
  const float cy = (b.y0 + b.y1) / 2.0f;
  const double px_per = (b.y1 - b.y0) / scale.span;
  if (show(s, PfdSymbol::kTapeScales)) draw_speed_scale(c, s.speeds, b, ias, px_per, u);
  if (s.ias_trend_kt.good() && std::abs(s.ias_trend_kt.value) >= 1.0 && show(s, PfdSymbol::kSpeedTrend)) {
    const float y = std::clamp(cy - static_cast<float>(s.ias_trend_kt.value * px_per), b.y0, b.y1);
    c.line(kGreen, 3.0f * u, {b.x1 - 4.0f * u, cy}, {b.x1 - 4.0f * u, y});
  }
  if (s.selected_ias_kt && show(s, PfdSymbol::kSelectedValues)) {
    const float y = std::clamp(cy - static_cast<float>((*s.selected_ias_kt - ias) * px_per), b.y0, b.y1);
    c.polyline(kMagenta, 2.0f * u, {{b.x1, y - 8.0f * u}, {b.x1 + 8.0f * u, y - 8.0f * u}, {b.x1 + 8.0f * u, y + 8.0f * u},
                                    {b.x1, y + 8.0f * u}, {b.x1 + 4.0f * u, y}, {b.x1, y - 8.0f * u}});
  }
  if (s.selected_ias_kt && show(s, PfdSymbol::kSelectedValues)) {
    c.text(kMagenta, format("%.0f", *s.selected_ias_kt), (b.x0 + b.x1) / 2.0f, b.y0 - 14.0f * u, Anchor::kCentre);
  }
  draw_readout(c, {b.x0 + 4.0f * u, cy - 16.0f * u, b.x1 - 8.0f * u, cy + 16.0f * u}, format("%.0f", std::max(0.0, ias)),
               kWhite, u, true);
}

void draw_altitude(Canvas& c, const PfdState& s, const PfdLayout& l) {
  const float u = l.unit;
  const Box& b = l.altitude_tape;
  const double alt = s.altitude_ft.value;
  const TapeScale scale{1000.0, 100, 200, false};
  if (show(s, PfdSymbol::kTapeScales)) draw_vertical_tape(c, b, alt, scale, u, -2000.0);
  const float cy = (b.y0 + b.y1) / 2.0f;
  const double px_per = (b.y1 - b.y0) / scale.span;
  if (s.selected_altitude_ft && show(s, PfdSymbol::kSelectedAltitude)) {
    const float y = std::clamp(cy - static_cast<float>((*s.selected_altitude_ft - alt) * px_per), b.y0, b.y1);
    c.polyline(kMagenta, 2.0f * u, {{b.x0, y - 8.0f * u}, {b.x0 - 8.0f * u, y - 8.0f * u}, {b.x0 - 8.0f * u, y + 8.0f * u},
                                    {b.x0, y + 8.0f * u}, {b.x0 - 4.0f * u, y}, {b.x0, y - 8.0f * u}});
  }
  draw_readout(c, {b.x0 + 8.0f * u, cy - 16.0f * u, b.x1 - 2.0f * u, cy + 16.0f * u},
               format("%.0f", std::round(alt / 10.0) * 10.0), kWhite, u, false);
}

void draw_vs(Canvas& c, const PfdState& s, const PfdLayout& l) {
  const float u = l.unit;
  const Box& b = l.vs_scale;
  const bool scale = show(s, PfdSymbol::kVsScaleTicks), labels = show(s, PfdSymbol::kVsScaleLabels);
  if (scale) c.fill(kTapeBackground, b);
  const float cy = (b.y0 + b.y1) / 2.0f, half = (b.y1 - b.y0) / 2.0f - 6.0f * u;
  auto y_of = [&](double fpm) { return cy - static_cast<float>(std::clamp(fpm / 2000.0, -1.0, 1.0)) * half; };
  for (int t : {-2000, -1000, -500, 0, 500, 1000, 2000}) {
    if (!scale) break;
    const float len = (t % 1000 == 0 ? 12.0f : 7.0f) * u;
    c.line(kWhite, 2.0f * u, {b.x0, y_of(t)}, {b.x0 + len, y_of(t)});
    if (labels && t != 0 && t % 1000 == 0) c.text(kWhite, format("%.0f", std::abs(t) / 1000.0), b.x0 + 22.0f * u, y_of(t), Anchor::kCentre, 0.7f);
  }
  const double vs = s.vs_fpm.value;
  c.line(kGreen, 3.0f * u, {b.x1, cy}, {b.x0 + 2.0f * u, y_of(vs)});
  if (std::abs(vs) >= 100.0) {
    const std::string digits = format("%.0f", std::round(std::abs(vs) / 50.0) * 50.0);
    c.text(kGreen, digits, (b.x0 + b.x1) / 2.0f, vs > 0 ? b.y0 - 12.0f * u : b.y1 + 12.0f * u, Anchor::kCentre, 0.8f);
  }
}

void draw_heading(Canvas& c, const PfdState& s, const PfdLayout& l) {
  const float u = l.unit;
  const Box& b = l.heading_tape;
  const bool scale = show(s, PfdSymbol::kTapeScales);
  if (scale) c.fill(kTapeBackground, b);
  const double hdg = wrap360(s.heading_deg.value);
  const float cx = (b.x0 + b.x1) / 2.0f;
  const double px_per_deg = (b.x1 - b.x0) / 60.0;
  const int first = static_cast<int>(std::floor((hdg - 30.0) / 5.0)) * 5;
  for (int d = first; scale && d <= hdg + 30.0; d += 5) {
    const float x = cx + static_cast<float>((d - hdg) * px_per_deg);
    if (x < b.x0 + 4.0f * u || x > b.x1 - 4.0f * u) continue;
    const int mark = static_cast<int>(wrap360(d));
    const bool major = mark % 10 == 0;
    c.line(kWhite, 2.0f * u, {x, b.y1}, {x, b.y1 - (major ? 12.0f : 7.0f) * u});
    if (major && std::abs(x - cx) > 30.0f * u) {
      static constexpr const char* kCardinal[] = {"N", "E", "S", "W"};
      const std::string label = mark % 90 == 0 ? kCardinal[mark / 90] : format("%02.0f", mark / 10.0);
      c.text(kWhite, label, x, b.y1 - 24.0f * u, Anchor::kCentre, 0.8f);
    }
  }
  if (s.selected_heading_deg && show(s, PfdSymbol::kSelectedValues)) {
    const double rel = std::clamp(wrap180(*s.selected_heading_deg - hdg), -30.0, 30.0);
    const float x = cx + static_cast<float>(rel * px_per_deg);
    c.polyline(kMagenta, 2.0f * u, {{x - 8.0f * u, b.y1}, {x - 8.0f * u, b.y1 + 8.0f * u}, {x + 8.0f * u, b.y1 + 8.0f * u},
                                    {x + 8.0f * u, b.y1}, {x, b.y1 + 4.0f * u}, {x - 8.0f * u, b.y1}});
  }
  const std::string readout = format("%03.0f", std::fmod(std::round(hdg) + 359.0, 360.0) + 1.0);
  const Box box{cx - 28.0f * u, b.y0 + 2.0f * u, cx + 28.0f * u, b.y1 - 14.0f * u};
  c.fill(kReadoutBackground, box);
  c.outline(kWhite, 1.5f * u, box);
  c.text(kWhite, readout, cx, (box.y0 + box.y1) / 2.0f, Anchor::kCentre);
}

// One dot of the HSI's CDI, as a share of the rose's radius.
constexpr float kCdiDotOfRadius = 0.22f;

// How far the CDI bar sits across the course, pixels (right of the course positive).
float cdi_offset_px(double localizer_dots, const PfdLayout& l) {
  return static_cast<float>(std::clamp(localizer_dots, -kDeviationLimitDots, kDeviationLimitDots)) * kCdiDotOfRadius *
         l.hsi_radius_px;
}

Point hsi_point_at(const PfdLayout& l, double relative_deg, float r) {
  const double a = relative_deg * units::kDeg;
  return {l.hsi_centre.x + r * static_cast<float>(std::sin(a)), l.hsi_centre.y - r * static_cast<float>(std::cos(a))};
}

// The HSI (heading up): a dark disc, ticks every 5°, labels every 30°, a
// lubber triangle at the top; the selected heading bug (magenta, guidance),
// the ground track (a green diamond: the flight path's colour, like the FPM),
// the course pointer and CDI (magenta) and the aircraft at the centre.
void draw_hsi(Canvas& c, const PfdState& s, const PfdLayout& l) {
  const float u = l.unit, r = l.hsi_radius_px;
  const Point o = l.hsi_centre;
  const double hdg = wrap360(s.heading_deg.value);
  constexpr int kSides = 72;
  for (int i = 0; i < kSides; ++i) {
    const Point a = hsi_point_at(l, 360.0 * i / kSides, r), b = hsi_point_at(l, 360.0 * (i + 1) / kSides, r);
    c.triangle(kTapeBackground, o, a, b);
    c.line(kWhite, 1.5f * u, a, b);
  }
  for (int d = 0; d < 360; d += 5) {
    const double rel = d - hdg;
    const bool ten = d % 10 == 0;
    c.line(kWhite, 1.5f * u, hsi_point_at(l, rel, r), hsi_point_at(l, rel, r - (ten ? 10.0f : 6.0f) * u));
    if (d % 30 == 0) {
      static constexpr const char* kCardinal[] = {"N", "E", "S", "W"};
      const std::string label = d % 90 == 0 ? kCardinal[d / 90] : format("%.0f", d / 10.0);
      const Point p = hsi_point_at(l, rel, r - 22.0f * u);
      c.text(kWhite, label, p.x, p.y, Anchor::kCentre, 0.75f);
    }
  }
  const Point top = hsi_point_at(l, 0.0, r);
  c.triangle(kWhite, {top.x - 6.0f * u, top.y - 10.0f * u}, {top.x + 6.0f * u, top.y - 10.0f * u}, {top.x, top.y});
  if (s.selected_heading_deg && show(s, PfdSymbol::kSelectedValues)) {
    const double rel = *s.selected_heading_deg - hdg;
    const Point a = hsi_point_at(l, rel - 4.0, r), b = hsi_point_at(l, rel + 4.0, r);
    const Point a2 = hsi_point_at(l, rel - 4.0, r + 6.0f * u), b2 = hsi_point_at(l, rel + 4.0, r + 6.0f * u);
    const Point notch = hsi_point_at(l, rel, r + 2.0f * u);
    c.polyline(kMagenta, 2.0f * u, {a, a2, b2, b, notch, a});
  }
  if (s.track_deg.good() && s.ground_speed_kt.good() && s.ground_speed_kt.value >= kFpmMinGroundSpeedKt) {
    const double rel = s.track_deg.value - hdg;
    const Point in = hsi_point_at(l, rel, r - 12.0f * u), out = hsi_point_at(l, rel, r + 4.0f * u);
    const Point left = hsi_point_at(l, rel - 3.5, r - 4.0f * u), right = hsi_point_at(l, rel + 3.5, r - 4.0f * u);
    c.polyline(kGreen, 2.0f * u, {in, left, out, right, in});
  }
  if (s.selected_course_deg) {
    // Course pointer: head and tail through the centre; the CDI bar between
    // them, moved across the course by the deviation, and its dots.
    const double rel = *s.selected_course_deg - hdg;
    const double a = rel * units::kDeg;
    const Point along{static_cast<float>(std::sin(a)), static_cast<float>(-std::cos(a))};
    const Point across{-along.y, along.x};  // to the right of the course
    const float dot = kCdiDotOfRadius * r, half = 0.32f * r;
    const auto at = [&](float s_along, float s_across) {
      return Point{o.x + along.x * s_along + across.x * s_across, o.y + along.y * s_along + across.y * s_across};
    };
    c.line(kMagenta, 3.0f * u, at(half + 4.0f * u, 0.0f), at(r - 14.0f * u, 0.0f));
    c.triangle(kMagenta, at(r - 6.0f * u, 0.0f), at(r - 18.0f * u, -6.0f * u), at(r - 18.0f * u, 6.0f * u));
    c.line(kMagenta, 3.0f * u, at(-r + 14.0f * u, 0.0f), at(-half - 4.0f * u, 0.0f));
    for (int k : {-2, -1, 1, 2}) {
      const Point d = at(0.0f, static_cast<float>(k) * dot);
      c.outline(kWhite, 1.5f * u, {d.x - 2.5f * u, d.y - 2.5f * u, d.x + 2.5f * u, d.y + 2.5f * u});
    }
    if (s.localizer_dots) {
      const float off = cdi_offset_px(*s.localizer_dots, l);
      c.line(kMagenta, 3.0f * u, at(-half, off), at(half, off));
    }
  }
  // The aircraft, nose up, at the centre.
  c.line(kWhite, 2.0f * u, {o.x, o.y - 10.0f * u}, {o.x, o.y + 9.0f * u});
  c.line(kWhite, 2.0f * u, {o.x - 9.0f * u, o.y - 1.0f * u}, {o.x + 9.0f * u, o.y - 1.0f * u});
  c.line(kWhite, 2.0f * u, {o.x - 4.0f * u, o.y + 8.0f * u}, {o.x + 4.0f * u, o.y + 8.0f * u});
}

// Two magenta bars either side of the FPM's column at the selected flight-path
// angle: flying the FPM between them holds that angle.
void draw_fpa_reference(Canvas& c, Point p, double roll_deg, float u) {
  const float dx = static_cast<float>(std::cos(roll_deg * units::kDeg)), dy = static_cast<float>(-std::sin(roll_deg * units::kDeg));
  for (float side : {-1.0f, 1.0f}) {
    const float a = side * 34.0f * u, b = side * 58.0f * u;
    c.line(kMagenta, 3.0f * u, {p.x + a * dx, p.y + a * dy}, {p.x + b * dx, p.y + b * dy});
  }
}

// A magenta diamond (filled within 2 dots, hollow when pegged beyond).
void draw_diamond(Canvas& c, Point p, float u, bool pegged) {
  const float r = 9.0f * u;
  const Point n{p.x, p.y - r}, e{p.x + r, p.y}, so{p.x, p.y + r}, w{p.x - r, p.y};
  if (pegged) {
    c.polyline(kMagenta, 2.0f * u, {n, e, so, w, n});
  } else {
    c.triangle(kMagenta, n, e, so);
    c.triangle(kMagenta, n, so, w);
  }
}

void draw_deviation_scale(Canvas& c, const Box& b, bool horizontal, float dot_px, float u) {
  const float cx = (b.x0 + b.x1) / 2.0f, cy = (b.y0 + b.y1) / 2.0f;
  c.fill(kTapeBackground, b);
  // Centre line, dots at 1 and 2 (circles as short polygons).
  if (horizontal) c.line(kWhite, 2.0f * u, {cx, b.y0 + 2.0f * u}, {cx, b.y1 - 2.0f * u});
  else c.line(kWhite, 2.0f * u, {b.x0 + 2.0f * u, cy}, {b.x1 - 2.0f * u, cy});
  for (int k : {-2, -1, 1, 2}) {
    const Point at = horizontal ? Point{cx + static_cast<float>(k) * dot_px, cy} : Point{cx, cy + static_cast<float>(k) * dot_px};
    const float r = 4.0f * u;
    constexpr int kSides = 10;
    for (int i = 0; i < kSides; ++i) {
      const double a0 = 2.0 * std::numbers::pi * i / kSides, a1 = 2.0 * std::numbers::pi * (i + 1) / kSides;
      c.line(kWhite, 1.5f * u, {at.x + r * static_cast<float>(std::cos(a0)), at.y + r * static_cast<float>(std::sin(a0))},
             {at.x + r * static_cast<float>(std::cos(a1)), at.y + r * static_cast<float>(std::sin(a1))});
    }
  }
}

void draw_marker(Canvas& c, MarkerBeacon m, const Box& b) {
  // Outer marker cyan (blue lamp), middle amber, inner white: the lamp colours.
  const char* label = m == MarkerBeacon::kOuter ? "OM" : m == MarkerBeacon::kMiddle ? "MM" : "IM";
  const Rgba& colour = m == MarkerBeacon::kOuter ? kCyan : m == MarkerBeacon::kMiddle ? kAmber : kWhite;
  c.fill(kReadoutBackground, b);
  c.outline(colour, 2.0f, b);
  c.text(colour, label, (b.x0 + b.x1) / 2.0f, (b.y0 + b.y1) / 2.0f, Anchor::kCentre);
}

void draw_modes(Canvas& c, const PfdState& s, const PfdLayout& l) {
  const Box& b = l.modes;
  const float u = l.unit, mid = (b.x0 + b.x1) / 2.0f;
  const float active_y = b.y0 + (b.y1 - b.y0) * 0.3f, armed_y = b.y0 + (b.y1 - b.y0) * 0.76f;
  c.fill(kTapeBackground, b);
  c.line(kWhite, 1.5f * u, {mid, b.y0 + 3.0f * u}, {mid, b.y1 - 3.0f * u});
  const float left = (b.x0 + mid) / 2.0f, right = (mid + b.x1) / 2.0f;
  if (show(s, PfdSymbol::kActiveModes)) {
    if (!s.modes.lateral.empty()) c.text(kGreen, s.modes.lateral, left, active_y, Anchor::kCentre);
    if (!s.modes.vertical.empty()) c.text(kGreen, s.modes.vertical, right, active_y, Anchor::kCentre);
  }
  if (show(s, PfdSymbol::kArmedModes)) {
    if (!s.modes.lateral_armed.empty()) c.text(kWhite, s.modes.lateral_armed, left, armed_y, Anchor::kCentre, 0.8f);
    if (!s.modes.vertical_armed.empty()) c.text(kWhite, s.modes.vertical_armed, right, armed_y, Anchor::kCentre, 0.8f);
  }
}

std::string flag_for(const char* name, Validity v) {
  return std::string(name) + (v == Validity::kStale ? " STALE" : " FAIL");
}

bool attitude_good(const PfdState& s) { return s.pitch_deg.good() && s.roll_deg.good(); }
Validity attitude_validity(const PfdState& s) {
  if (attitude_good(s)) return Validity::kValid;
  return (s.pitch_deg.validity == Validity::kFailed || s.roll_deg.validity == Validity::kFailed) ? Validity::kFailed
                                                                                                 : Validity::kStale;
}

}  // namespace

bool svs_available(const PfdState& s) {
  return attitude_good(s) && s.heading_deg.good() && s.position == Validity::kValid && !s.below_terrain;
}

PfdLayout pfd_layout(const PfdView& view) {
  PfdLayout l;
  const float w = static_cast<float>(view.width_px), h = static_cast<float>(view.height_px);
  const float u = std::min(w / 1024.0f, h / 768.0f);
  l.unit = u;
  l.centre = {w / 2.0f, h / 2.0f};
  const float cx = l.centre.x, cy = l.centre.y;
  l.heading_tape = {cx - 180.0f * u, 10.0f * u, cx + 180.0f * u, 52.0f * u};
  l.speed_tape = {cx - 420.0f * u, cy - 200.0f * u, cx - 330.0f * u, cy + 200.0f * u};
  l.altitude_tape = {cx + 320.0f * u, cy - 200.0f * u, cx + 420.0f * u, cy + 200.0f * u};
  l.vs_scale = {cx + 428.0f * u, cy - 150.0f * u, cx + 478.0f * u, cy + 150.0f * u};
  l.attitude = {cx - 310.0f * u, cy - 230.0f * u, cx + 300.0f * u, cy + 230.0f * u};
  // Lower right of the attitude, off the pitch ladder, near the altitude tape it belongs with.
  l.radar_altitude = {cx + 190.0f * u, cy + 148.0f * u, cx + 280.0f * u, cy + 178.0f * u};
  // Left of the HSI, under the speed tape's column: the rose holds the centre below the attitude.
  l.svs_flag = {cx - 330.0f * u, h - 100.0f * u, cx - 90.0f * u, h - 70.0f * u};
  l.modes = {cx - 200.0f * u, 64.0f * u, cx + 200.0f * u, 106.0f * u};
  l.dot_px = 50.0f * u;
  l.localizer_scale = {cx - 130.0f * u, cy + 192.0f * u, cx + 130.0f * u, cy + 216.0f * u};
  l.glideslope_scale = {cx + 278.0f * u, cy - 130.0f * u, cx + 302.0f * u, cy + 130.0f * u};
  l.marker = {cx + 228.0f * u, cy - 226.0f * u, cx + 292.0f * u, cy - 196.0f * u};
  l.display_flag = {cx - 500.0f * u, 12.0f * u, cx - 340.0f * u, 44.0f * u};
  // The SVS status place: TERRAIN UNAVAILABLE / PARTIAL where SVS UNAVAILABLE
  // would be (never both), off the pitch ladder and the aircraft symbol.
  l.terrain_flag = l.svs_flag;
  l.declutter_flag = {cx + 340.0f * u, 12.0f * u, cx + 500.0f * u, 44.0f * u};
  l.legend = {cx + 100.0f * u, cy + 236.0f * u, w - 8.0f * u, h - 8.0f * u};
  l.hsi_radius_px = 76.0f * u;
  l.hsi_centre = {cx, h - 78.0f * u};  // its lubber clear of the localizer scale above
  l.hsi = {cx - l.hsi_radius_px, l.hsi_centre.y - l.hsi_radius_px - 10.0f * u, cx + l.hsi_radius_px,
           l.hsi_centre.y + l.hsi_radius_px};
  return l;
}

std::vector<std::string> pfd_flags(const PfdState& s) {
  std::vector<std::string> flags;
  if (!attitude_good(s)) flags.push_back(flag_for("ATT", attitude_validity(s)));
  if (!s.heading_deg.good()) flags.push_back(flag_for("HDG", s.heading_deg.validity));
  if (!s.ias_kt.good()) flags.push_back(flag_for("IAS", s.ias_kt.validity));
  if (!s.altitude_ft.good()) flags.push_back(flag_for("ALT", s.altitude_ft.validity));
  if (!s.vs_fpm.good()) flags.push_back(flag_for("VS", s.vs_fpm.validity));
  if (s.position != Validity::kValid) flags.push_back(flag_for("GPS", s.position));
  if (!svs_available(s)) flags.emplace_back("SVS UNAVAILABLE");
  else if (s.terrain_unavailable) flags.emplace_back("TERRAIN UNAVAILABLE");  // moot once the terrain is removed
  else if (s.terrain_partial) flags.emplace_back("TERRAIN PARTIAL");
  if (s.below_terrain) flags.emplace_back("BELOW TERRAIN");
  if (s.display_degraded) flags.emplace_back(kFramesLateFlag);
  return flags;
}

namespace {

// Whether the values the FPM is made of are good (and the aircraft moves enough for a track).
bool fpm_inputs_good(const PfdState& s) {
  return attitude_good(s) && s.heading_deg.good() && s.ground_speed_kt.good() && s.track_deg.good() && s.fpa_deg.good() &&
         s.ground_speed_kt.value >= kFpmMinGroundSpeedKt;
}

// The FPM's conformal place for a flight-path angle: drift across, the angle down the ladder.
Point fpm_point(const PfdState& s, const PfdView& view, const PfdLayout& l, double fpa_deg) {
  const double drift = wrap180(s.track_deg.value - s.heading_deg.value);
  const double along = view.pixels_per_radian * std::tan(std::clamp(drift, -30.0, 30.0) * units::kDeg);
  return conformal(view, l, s.pitch_deg.value, s.roll_deg.value, fpa_deg, along);
}

}  // namespace

std::optional<Point> flight_path_marker(const PfdState& s, const PfdView& view) {
  if (!fpm_inputs_good(s)) return std::nullopt;
  const PfdLayout l = pfd_layout(view);
  const Point p = fpm_point(s, view, l, s.fpa_deg.value);
  // Off the attitude area it would mislead; it is not drawn there (it is pinned at the edge instead).
  if (!l.attitude.contains(p)) return std::nullopt;
  return p;
}

std::optional<Point> pinned_flight_path_marker(const PfdState& s, const PfdView& view) {
  if (!fpm_inputs_good(s)) return std::nullopt;
  const PfdLayout l = pfd_layout(view);
  if (l.attitude.contains(fpm_point(s, view, l, s.fpa_deg.value))) return std::nullopt;  // the FPM itself is drawn
  // The flight path's elevation relative to the pitch, within ±80° so the tangent stays finite.
  const double fpa = std::clamp(s.fpa_deg.value, s.pitch_deg.value - 80.0, s.pitch_deg.value + 80.0);
  const Point p = fpm_point(s, view, l, fpa);
  // Along the line from the boresight towards it, to the attitude area's edge less the symbol's size.
  const float inset = 30.0f * l.unit;
  const float dx = p.x - l.centre.x, dy = p.y - l.centre.y;
  float t = 1.0f;
  if (dx > 0.0f) t = std::min(t, (l.attitude.x1 - inset - l.centre.x) / dx);
  if (dx < 0.0f) t = std::min(t, (l.attitude.x0 + inset - l.centre.x) / dx);
  if (dy > 0.0f) t = std::min(t, (l.attitude.y1 - inset - l.centre.y) / dy);
  if (dy < 0.0f) t = std::min(t, (l.attitude.y0 + inset - l.centre.y) / dy);
  return Point{l.centre.x + t * dx, l.centre.y + t * dy};
}

std::optional<Point> fpa_reference_cue(const PfdState& s, const PfdView& view) {
  if (!s.fpa_reference_deg) return std::nullopt;
  const auto fpm = flight_path_marker(s, view);
  if (!fpm) return std::nullopt;
  // Same column as the FPM (its drift offset), at the reference's elevation.
  const PfdLayout l = pfd_layout(view);
  const Point at_fpa = conformal(view, l, s.pitch_deg.value, s.roll_deg.value, s.fpa_deg.value, 0.0);
  const Point at_ref = conformal(view, l, s.pitch_deg.value, s.roll_deg.value, *s.fpa_reference_deg, 0.0);
  const Point p{fpm->x + (at_ref.x - at_fpa.x), fpm->y + (at_ref.y - at_fpa.y)};
  if (!l.attitude.contains(p)) return std::nullopt;
  return p;
}

namespace {
std::optional<Point> diamond(const std::optional<double>& dots, const PfdState& s, const PfdView& view, bool horizontal) {
  if (!dots || !attitude_good(s)) return std::nullopt;
  const PfdLayout l = pfd_layout(view);
  const Box& b = horizontal ? l.localizer_scale : l.glideslope_scale;
  const float d = static_cast<float>(std::clamp(*dots, -kDeviationLimitDots, kDeviationLimitDots)) * l.dot_px;
  const float cx = (b.x0 + b.x1) / 2.0f, cy = (b.y0 + b.y1) / 2.0f;
  // Localizer right of the aircraft: diamond right. Glideslope above: diamond up.
  return horizontal ? Point{cx + d, cy} : Point{cx, cy - d};
}
}  // namespace

Point hsi_point(const PfdLayout& layout, double heading_now_deg, double bearing_deg, float radius_px) {
  return hsi_point_at(layout, bearing_deg - heading_now_deg, radius_px);
}

std::optional<Point> hsi_cdi_centre(const PfdState& s, const PfdView& view) {
  if (!s.selected_course_deg || !s.localizer_dots || !s.heading_deg.good()) return std::nullopt;
  const PfdLayout l = pfd_layout(view);
  const double a = (*s.selected_course_deg - s.heading_deg.value) * units::kDeg;
  const float off = cdi_offset_px(*s.localizer_dots, l);
  return Point{l.hsi_centre.x + static_cast<float>(std::cos(a)) * off, l.hsi_centre.y + static_cast<float>(std::sin(a)) * off};
}

std::optional<Point> localizer_diamond(const PfdState& s, const PfdView& view) {
  return diamond(s.localizer_dots, s, view, true);
}
std::optional<Point> glideslope_diamond(const PfdState& s, const PfdView& view) {
  return diamond(s.glideslope_dots, s, view, false);
}

std::vector<Chevron> pitch_chevrons(const PfdState& s, const PfdView& view) {
  std::vector<Chevron> out;
  if (!attitude_good(s) || std::abs(s.pitch_deg.value) <= kChevronPitchDeg) return out;
  const PfdLayout l = pfd_layout(view);
  const float u = l.unit;
  const double pitch = s.pitch_deg.value, roll = s.roll_deg.value;
  const double sign = pitch > 0.0 ? 1.0 : -1.0;  // nose high: chevrons in the sky, pointing down to the horizon
  for (int a = 40; a <= 80; a += 10) {
    const double elev = sign * a;
    const double off = view.pixels_per_radian * std::tan((pitch - elev) * units::kDeg);
    if (std::abs(pitch - elev) >= 80.0 || std::abs(off) > 200.0 * u) continue;
    // Half-way between ladder lines, so labels stay readable: apex 3.5° towards
    // the horizon, arm ends 3.5° away from it.
    Chevron ch;
    ch.elevation_deg = elev;
    ch.apex = conformal(view, l, pitch, roll, elev - sign * 3.5, 0.0);
    ch.left = conformal(view, l, pitch, roll, elev + sign * 3.5, -40.0 * u);
    ch.right = conformal(view, l, pitch, roll, elev + sign * 3.5, 40.0 * u);
    out.push_back(ch);
  }
  return out;
}

// One instrument: its claim, then its drawing or, when its value is not good, its failure flag.
template <typename Draw>
void instrument(Canvas& c, const char* name, const Box& box, bool good, const std::string& fail, Draw draw) {
  c.own(name);
  c.claim(box);
  if (good) draw();
  else c.fail_flag(box, fail);
}

Overlay make_pfd_overlay(const PfdState& s, const PfdView& view, const Font& font) {
  assert(view.width_px > 0 && view.height_px > 0 && view.pixels_per_radian > 0.0);
  const PfdLayout l = pfd_layout(view);
  const float u = l.unit;
  Canvas c(font, u);

  c.own("attitude", true);
  if (attitude_good(s) && s.terrain_removed) draw_reversion_background(c, s, view, l);  // first: under everything
  if (attitude_good(s)) {
    draw_attitude(c, s, view, l);
    if (auto fpm = flight_path_marker(s, view)) draw_fpm(c, *fpm, u, kGreen);
    // Beyond the attitude area (a large drift or flight-path angle): pinned at its edge, ghosted.
    if (auto pinned = pinned_flight_path_marker(s, view)) draw_fpm(c, *pinned, u, kGhostGreen);
    if (auto cue = fpa_reference_cue(s, view); cue && show(s, PfdSymbol::kFpaReference)) {
      draw_fpa_reference(c, *cue, s.roll_deg.value, u);
    }
    if (auto loc = localizer_diamond(s, view)) {
      c.own("localizer scale");
      c.claim(l.localizer_scale);
      draw_deviation_scale(c, l.localizer_scale, true, l.dot_px, u);
      draw_diamond(c, *loc, u, std::abs(*s.localizer_dots) > 2.0);
    }
    if (auto gs = glideslope_diamond(s, view)) {
      c.own("glideslope scale");
      c.claim(l.glideslope_scale);
      draw_deviation_scale(c, l.glideslope_scale, false, l.dot_px, u);
      draw_diamond(c, *gs, u, std::abs(*s.glideslope_dots) > 2.0);
    }
    c.own("aircraft symbol");
    draw_aircraft_symbol(c, l);
  } else {
    // Without attitude the aircraft reference has nothing to refer to.
    c.fail_flag(l.attitude, flag_for("ATT", attitude_validity(s)));
  }

  const std::string hdg_flag = flag_for("HDG", s.heading_deg.validity);
  if (s.heading_tape) {
    instrument(c, "heading tape", l.heading_tape, s.heading_deg.good(), hdg_flag, [&] { draw_heading(c, s, l); });
  }
  instrument(c, "HSI", l.hsi, s.heading_deg.good(), hdg_flag, [&] { draw_hsi(c, s, l); });
  instrument(c, "speed tape", l.speed_tape, s.ias_kt.good(), flag_for("IAS", s.ias_kt.validity), [&] { draw_speed(c, s, l); });
  instrument(c, "altitude tape", l.altitude_tape, s.altitude_ft.good(), flag_for("ALT", s.altitude_ft.validity),
             [&] { draw_altitude(c, s, l); });
  if (s.selected_altitude_ft && show(s, PfdSymbol::kSelectedAltitude)) {
    c.text(kMagenta, format("%.0f", *s.selected_altitude_ft), (l.altitude_tape.x0 + l.altitude_tape.x1) / 2.0f,
           l.altitude_tape.y0 - 14.0f * u, Anchor::kCentre);
  }
  const float baro_y = l.altitude_tape.y1 + 16.0f * u, baro_x = (l.altitude_tape.x0 + l.altitude_tape.x1) / 2.0f;
  if (!s.baro_hpa.good()) c.text(kAmber, "BARO ----", baro_x, baro_y, Anchor::kCentre, 0.9f);  // a caution: never decluttered
  else if (show(s, PfdSymbol::kBaroSetting)) c.text(kCyan, baro_text(s), baro_x, baro_y, Anchor::kCentre, 0.9f);

  instrument(c, "VS scale", l.vs_scale, s.vs_fpm.good(), flag_for("VS", s.vs_fpm.validity), [&] { draw_vs(c, s, l); });

  c.own("radio altitude");

  const float ra_x = (l.radar_altitude.x0 + l.radar_altitude.x1) / 2.0f, ra_y = (l.radar_altitude.y0 + l.radar_altitude.y1) / 2.0f;
  if (s.radar_alt_ft.good()) {
    if (s.radar_alt_ft.value < kRadarAltitudeMaxFt) {
      const double ra = std::max(0.0, s.radar_alt_ft.value);
      const double shown = ra < 50.0 ? std::round(ra) : ra < 500.0 ? std::round(ra / 5.0) * 5.0 : std::round(ra / 10.0) * 10.0;
      // At or below the minimums the height turns amber and MINIMUMS is called above it.
      const bool at_minimums = s.minimums_ft && ra <= *s.minimums_ft;
      c.text(at_minimums ? kAmber : kGreen, format("%.0f", shown), ra_x, ra_y, Anchor::kCentre, 1.2f);
      c.text(kWhite, "RA", l.radar_altitude.x0 - 12.0f * u, ra_y, Anchor::kCentre, 0.7f);
      if (at_minimums) c.text(kAmber, "MINIMUMS", ra_x, l.radar_altitude.y0 - 12.0f * u, Anchor::kCentre, 0.8f);
    }
  } else if (s.radar_alt_ft.validity == Validity::kStale) {
    c.flag("RA STALE", kAmber, ra_x, ra_y, 0.9f);
  } else if (s.radar_altimeter_fitted) {
    c.flag("RA FAIL", kAmber, ra_x, ra_y, 0.9f);  // one that was there has gone; none fitted shows nothing
  }
  // The pilot's radio minimums (cyan, a pilot-set reference like the baro setting), under the height.
  if (s.minimums_ft) {
    c.text(kCyan, format("MIN %.0f", *s.minimums_ft), ra_x, l.radar_altitude.y1 + 12.0f * u, Anchor::kCentre, 0.7f);
  }

  c.own("GPS caution");
  if (s.position != Validity::kValid) {
    c.flag(flag_for("GPS", s.position), kAmber, (l.speed_tape.x0 + l.speed_tape.x1) / 2.0f + 20.0f * u,
           l.speed_tape.y1 + 50.0f * u, 0.9f);
  }
  c.own("modes");
  if (!s.modes.empty()) {
    c.claim(l.modes);
    draw_modes(c, s, l);
  }
  c.own("marker");
  if (s.marker != MarkerBeacon::kNone) {
    c.claim(l.marker);
    draw_marker(c, s.marker, l.marker);
  }

  c.own("SVS status");
  if (!svs_available(s)) {
    const float x = (l.svs_flag.x0 + l.svs_flag.x1) / 2.0f, y = (l.svs_flag.y0 + l.svs_flag.y1) / 2.0f;
    c.flag("SVS UNAVAILABLE", kAmber, x, y);
    if (s.below_terrain) c.flag("BELOW TERRAIN", kAmber, x, y + 34.0f * u, 0.9f);  // why
  } else if (s.terrain_unavailable || s.terrain_partial) {
    // A fixed place (AC 25-11B: a caution does not move about). Where the gap
    // is shows in the view itself: void terrain is tinted grey.
    const char* text = s.terrain_unavailable ? "TERRAIN UNAVAILABLE" : "TERRAIN PARTIAL";
    c.flag(text, kAmber, (l.terrain_flag.x0 + l.terrain_flag.x1) / 2.0f, (l.terrain_flag.y0 + l.terrain_flag.y1) / 2.0f);
  }
  // The level, when not full: a pilot must see that symbols are missing.
  c.own("declutter level");
  if (const std::string level = declutter_annunciation(s.declutter, s.declutter_auto); !level.empty()) {
    c.text(kWhite, level, (l.declutter_flag.x0 + l.declutter_flag.x1) / 2.0f,
           (l.declutter_flag.y0 + l.declutter_flag.y1) / 2.0f, Anchor::kCentre, 0.9f);
  }
  c.own("display caution");
  if (s.display_degraded) {
    c.flag(kFramesLateFlag, kAmber, (l.display_flag.x0 + l.display_flag.x1) / 2.0f, (l.display_flag.y0 + l.display_flag.y1) / 2.0f);
  }
  return c.take();
}


Result<std::vector<SpeedBug>> parse_speed_bugs(std::string_view text) {
  std::vector<SpeedBug> bugs;
  if (text.find_first_not_of(' ') == std::string_view::npos) return bugs;  // none
  std::size_t at = 0;
  while (at <= text.size()) {
    std::size_t end = text.find(',', at);
    if (end == std::string_view::npos) end = text.size();
    std::string_view item = text.substr(at, end - at);
    at = end + 1;
    while (!item.empty() && item.front() == ' ') item.remove_prefix(1);
    while (!item.empty() && item.back() == ' ') item.remove_suffix(1);
    if (item.empty()) {
      return make_error(ErrorCode::kConfig, "V-speeds: an empty entry in '" + std::string(text) + "' (expected e.g. \"R 55, Y 74\")");
    }
    const std::size_t space = item.find(' ');
    const std::string label(item.substr(0, space));
    const std::string number = space == std::string_view::npos ? "" : std::string(item.substr(item.find_first_not_of(' ', space)));
    if (label.empty() || label.size() > 3 || !std::all_of(label.begin(), label.end(), [](char ch) { return ch >= '!' && ch <= '~'; })) {
      return make_error(ErrorCode::kConfig, "V-speed label '" + label + "' in '" + std::string(item) + "': 1 to 3 printable characters");
    }
    double kt = 0.0;
    char* stop = nullptr;
    kt = std::strtod(number.c_str(), &stop);
    if (number.empty() || stop != number.c_str() + number.size() || !(kt > 0.0 && kt < 1000.0)) {
      return make_error(ErrorCode::kConfig, "V-speed '" + std::string(item) + "': expected a label and knots in (0, 1000), e.g. \"R 55\"");
    }
    bugs.push_back({label, kt});
  }
  return bugs;
}

std::string format_speed_bugs(const std::vector<SpeedBug>& bugs) {
  std::string out;
  for (const SpeedBug& b : bugs) {
    if (!out.empty()) out += ", ";
    out += b.label + " " + format("%g", b.kt);
  }
  return out;
}

std::string speed_scale_problem(const SpeedScale& s) {
  const std::pair<const char*, double> order[] = {{"vs0_kt", s.vs0_kt}, {"vs1_kt", s.vs1_kt}, {"vno_kt", s.vno_kt}, {"vne_kt", s.vne_kt}};
  const char* last_name = nullptr;
  double last = 0.0;
  for (const auto& [name, kt] : order) {
    if (kt <= 0.0) continue;
    if (last_name != nullptr && kt < last) {
      return std::string(name) + " (" + format("%g", kt) + ") is below " + last_name + " (" + format("%g", last) + ")";
    }
    last_name = name;
    last = kt;
  }
  if (s.vfe_kt > 0.0 && s.vs0_kt > 0.0 && s.vfe_kt < s.vs0_kt) {
    return "vfe_kt (" + format("%g", s.vfe_kt) + ") is below vs0_kt (" + format("%g", s.vs0_kt) + ")";
  }
  return {};
}

}  // namespace svs::symbology
