// approach.cpp — approach path geometry and guidance (svs/sim/approach.h).
#include "svs/sim/approach.h"
#include "svs/core/units.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

namespace svs::sim {
namespace {

constexpr double kG = 9.80665;
constexpr double kSampleM = 25.0;

glm::dvec2 direction(double heading_rad) { return {std::sin(heading_rad), std::cos(heading_rad)}; }

}  // namespace

ApproachPath::ApproachPath(const RunwaySpec& runway)
    : frame_(terrain::Geodetic{runway.lat_deg, runway.lon_deg, 0.0}) {}

ApproachPath ApproachPath::straight_in(const RunwaySpec& runway, const ApproachSpec& a, double ground_speed_mps) {
  ApproachPath path(runway);
  const double course = runway.heading_true_deg * units::kDeg;
  const glm::dvec2 c = direction(course);  // towards the threshold, along the final course
  const double tan_gs = std::tan(a.glideslope_deg * units::kDeg);
  const double thr_height = runway.elevation_ft * units::kFeetToMetres + a.threshold_crossing_height_ft * units::kFeetToMetres;
  const double final_m = a.final_nm * units::kMetresPerNm;
  const double faf_height = thr_height + final_m * tan_gs;
  std::vector<glm::dvec3> pts;  // from the start towards the threshold

  const double delta = std::abs(a.intercept_deg) * units::kDeg;  // the turn onto final
  if (a.intermediate_nm > 0.0 && delta > 1e-6) {
    const double radius = ground_speed_mps * ground_speed_mps / (kG * std::tan(a.turn_bank_deg * units::kDeg));
    const double tangent = radius * std::tan(delta / 2.0);
    // The legs meet at a vertex `tangent` before the FAF, so the turn ends at the FAF.
    const glm::dvec2 vertex = -c * (final_m + tangent);
    // Positive intercept: the intermediate leg comes from the left of the final
    // course (seen facing the runway) and the aircraft turns left onto final.
    const double sign = a.intercept_deg > 0.0 ? 1.0 : -1.0;
    const double inbound = course + sign * delta;  // intermediate leg heading
    const glm::dvec2 d_in = direction(inbound);
    const glm::dvec2 turn_start = vertex - d_in * tangent;
    const glm::dvec2 start = turn_start - d_in * (a.intermediate_nm * units::kMetresPerNm);
    const double leg = a.intermediate_nm * units::kMetresPerNm;
    for (double s = 0.0; s < leg; s += kSampleM) {
      const glm::dvec2 p = start + d_in * s;
      pts.push_back({p.x, p.y, faf_height});
    }
    // The arc: the centre is `radius` to the turning side of the inbound leg at the turn start.
    // Turning from `inbound` to `course` (a left turn when sign > 0).
    const glm::dvec2 left_normal{-d_in.y, d_in.x};
    const glm::dvec2 centre = turn_start + left_normal * (sign * radius);
    const double arc = radius * delta;
    for (double s = 0.0; s < arc; s += kSampleM) {
      const double turned = s / radius;                 // radians turned so far
      const double heading = inbound - sign * turned;   // heading along the arc
      const glm::dvec2 from_centre = -glm::dvec2{-std::cos(heading), std::sin(heading)} * (sign * radius);
      // Perpendicular to the heading, pointing away from the centre.
      const glm::dvec2 p = centre + from_centre;
      pts.push_back({p.x, p.y, faf_height});
    }
  }
  for (double d = final_m; d > 0.0; d -= kSampleM) {
    const glm::dvec2 p = -c * d;
    pts.push_back({p.x, p.y, thr_height + d * tan_gs});
  }
  pts.push_back({0.0, 0.0, thr_height});
  path.points_.reserve(pts.size());
  for (const glm::dvec3& p : pts) path.points_.push_back({p, 0.0});
  path.finish();
  path.final_fix_remaining_m_ = final_m;
  return path;
}

ApproachPath ApproachPath::through(const RunwaySpec& runway, std::vector<glm::dvec3> enu_points) {
  ApproachPath path(runway);
  for (const glm::dvec3& p : enu_points) path.points_.push_back({p, 0.0});
  path.finish();
  path.final_fix_remaining_m_ = path.length_m();
  return path;
}

void ApproachPath::finish() {
  double remaining = 0.0;
  for (std::size_t i = points_.size(); i-- > 0;) {
    if (i + 1 < points_.size()) remaining += glm::length(glm::dvec2(points_[i + 1].enu - points_[i].enu));
    points_[i].remaining_m = remaining;
  }
}

std::vector<terrain::Geodetic> ApproachPath::geodetic() const {
  std::vector<terrain::Geodetic> out;
  out.reserve(points_.size());
  for (const PathPoint& p : points_) {
    terrain::Geodetic g = frame_.to_geodetic({p.enu.x, p.enu.y, 0.0});
    g.height_m = p.enu.z;
    out.push_back(g);
  }
  return out;
}

glm::dvec3 ApproachPath::at_remaining(double remaining_m) const {
  if (points_.empty()) return glm::dvec3(0.0);
  if (remaining_m >= points_.front().remaining_m) return points_.front().enu;
  for (std::size_t i = 0; i + 1 < points_.size(); ++i) {
    const PathPoint& a = points_[i];
    const PathPoint& b = points_[i + 1];
    if (remaining_m <= a.remaining_m && remaining_m >= b.remaining_m) {
      const double len = a.remaining_m - b.remaining_m;
      const double t = len > 0.0 ? (a.remaining_m - remaining_m) / len : 0.0;
      return a.enu + (b.enu - a.enu) * t;
    }
  }
  return points_.back().enu;
}

PathGuidance ApproachPath::guide(const glm::dvec3& enu, double lookahead_m, std::size_t hint) const {
  PathGuidance g;
  if (points_.size() < 2) return g;
  const glm::dvec2 p(enu);
  double best = 1e300;
  std::size_t best_i = 0;
  double best_t = 0.0;
  // Forward search from the hint (the path never loops back on itself within a few km).
  const std::size_t first = std::min(hint, points_.size() - 2);
  for (std::size_t i = first; i + 1 < points_.size(); ++i) {
    const glm::dvec2 a(points_[i].enu), b(points_[i + 1].enu);
    const glm::dvec2 ab = b - a;
    const double len2 = glm::dot(ab, ab);
    const double t = len2 > 0.0 ? std::clamp(glm::dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
    const double d = glm::length(p - (a + ab * t));
    if (d < best) {
      best = d;
      best_i = i;
      best_t = t;
    }
    if (d > best + 2000.0) break;  // moved well past the nearest part
  }
  const PathPoint& a = points_[best_i];
  const PathPoint& b = points_[best_i + 1];
  const glm::dvec2 ab = glm::dvec2(b.enu) - glm::dvec2(a.enu);
  const double len = glm::length(ab);
  const glm::dvec2 foot = glm::dvec2(a.enu) + ab * best_t;
  const double cross = len > 0.0 ? (ab.x * (p.y - foot.y) - ab.y * (p.x - foot.x)) / len : 0.0;
  g.segment = best_i;
  g.cross_track_m = -cross;  // the 2D cross product is positive to the left
  g.remaining_m = a.remaining_m - best_t * (a.remaining_m - b.remaining_m);
  g.desired_height_m = a.enu.z + (b.enu.z - a.enu.z) * best_t;
  g.path_angle_rad = len > 0.0 ? std::atan2(b.enu.z - a.enu.z, len) : 0.0;
  const double aim_remaining = g.remaining_m - lookahead_m;
  if (aim_remaining > 0.0) {
    g.aim = glm::dvec2(at_remaining(aim_remaining));
  } else {
    // Beyond the threshold: continue along the last segment's direction.
    const glm::dvec2 last = glm::dvec2(points_.back().enu);
    const glm::dvec2 dir = glm::normalize(last - glm::dvec2(points_[points_.size() - 2].enu));
    g.aim = last + dir * (-aim_remaining);
  }
  return g;
}

}  // namespace svs::sim
