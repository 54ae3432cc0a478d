#include "svs/symbology/attitude.h"
#include "svs/core/units.h"

#include <cmath>
#include <numbers>

namespace svs::symbology {
namespace {
constexpr std::array<float, 4> kWhite{1.0f, 1.0f, 1.0f, 0.95f};
constexpr std::array<float, 4> kAircraftYellow{1.0f, 0.85f, 0.1f, 1.0f};
constexpr std::array<float, 4> kFailureRed{1.0f, 0.15f, 0.1f, 1.0f};
constexpr double kLadderLimitDeg = 30.0;  // lines beyond ±30° of the current pitch are not drawn

}  // namespace

Point ladder_point(const AttitudeView& view, double elevation_deg, double along_px) {
  const double phi = view.roll_deg * units::kDeg;
  // Horizon direction on screen (right wing down tilts the horizon's right end up),
  // and the downward normal.
  const double dx = std::cos(phi), dy = -std::sin(phi);
  const double nx = std::sin(phi), ny = std::cos(phi);
  const double off = view.pixels_per_radian * std::tan((view.pitch_deg - elevation_deg) * units::kDeg);
  const double cx = view.width_px / 2.0, cy = view.height_px / 2.0;
  return {static_cast<float>(cx + off * nx + along_px * dx),
          static_cast<float>(cy + off * ny + along_px * dy)};
}

Overlay make_attitude_overlay(const AttitudeView& view) {
  Overlay overlay;
  const float cx = static_cast<float>(view.width_px) / 2.0f;
  const float cy = static_cast<float>(view.height_px) / 2.0f;
  const float unit = static_cast<float>(view.width_px) / 1024.0f;  // symbol scale

  if (!view.attitude_valid) {
    // Attitude failed: remove the horizon and ladder, show a red cross (ARINC 661 habit).
    LineGroup cross{kFailureRed, 3.0f * unit, {}};
    const float s = 120.0f * unit;
    cross.segments.push_back({{cx - s, cy - s}, {cx + s, cy + s}});
    cross.segments.push_back({{cx - s, cy + s}, {cx + s, cy - s}});
    overlay.groups.push_back(std::move(cross));
    return overlay;
  }

  LineGroup horizon{kWhite, 2.0f * unit, {}};
  const double half_width = view.width_px * 1.5;  // reaches the corners at any roll
  horizon.segments.push_back({ladder_point(view, 0.0, -half_width), ladder_point(view, 0.0, half_width)});
  overlay.groups.push_back(std::move(horizon));

  LineGroup ladder{kWhite, 1.5f * unit, {}};
  for (int a = -85; a <= 85; a += 5) {
    if (a == 0 || std::abs(a - view.pitch_deg) > kLadderLimitDeg) continue;
    const double half = (a % 10 == 0 ? 60.0 : 30.0) * unit;
    const double gap = 18.0 * unit;
    // Two halves with a centre gap; ticks point towards the horizon.
    const double tick = (a > 0 ? 10.0 : -10.0) * unit;
    for (int side : {-1, 1}) {
      const Point inner = ladder_point(view, a, side * gap);
      const Point outer = ladder_point(view, a, side * (gap + half));
      ladder.segments.push_back({inner, outer});
      const double phi = view.roll_deg * units::kDeg;
      const Point tick_end{static_cast<float>(outer.x + tick * std::sin(phi)),
                           static_cast<float>(outer.y + tick * std::cos(phi))};
      ladder.segments.push_back({outer, tick_end});
    }
  }
  overlay.groups.push_back(std::move(ladder));

  // Fixed aircraft reference ("W"): wings and a centre dot marking the boresight.
  LineGroup aircraft{kAircraftYellow, 3.0f * unit, {}};
  const float w = 70.0f * unit, g = 22.0f * unit, d = 12.0f * unit;
  aircraft.segments.push_back({{cx - g - w, cy}, {cx - g, cy}});
  aircraft.segments.push_back({{cx - g, cy}, {cx - g, cy + d}});
  aircraft.segments.push_back({{cx + g, cy}, {cx + g + w, cy}});
  aircraft.segments.push_back({{cx + g, cy}, {cx + g, cy + d}});
  aircraft.segments.push_back({{cx - 3.0f * unit, cy}, {cx + 3.0f * unit, cy}});
  overlay.groups.push_back(std::move(aircraft));
  return overlay;
}

}  // namespace svs::symbology
