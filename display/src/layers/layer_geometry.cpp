#include "layers/layer_geometry.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>

#include <glm/geometric.hpp>

namespace svs::display::layers {
namespace {

constexpr glm::dvec3 kUp{0.0, 0.0, 1.0};
constexpr Rgb kNeutral{0.62f, 0.62f, 0.62f};

float lerp_attribute(float x, float y, double t) {
  if (std::isnan(x) || std::isnan(y)) return t < 0.5 ? x : y;
  return static_cast<float>(x + (y - x) * t);
}

glm::vec4 rgba(const Rgb& c, double alpha = 1.0) { return {c[0], c[1], c[2], static_cast<float>(alpha)}; }

// Right-pointing horizontal unit vector for a direction (previous one when vertical).
glm::dvec3 side_of(const glm::dvec3& direction, const glm::dvec3& previous) {
  const glm::dvec3 c = glm::cross(direction, kUp);
  const double n = glm::length(c);
  return n > 1e-6 ? c / n : previous;
}

// Attribute error of leaving out p between a and b at fraction t, in tolerance units.
double attribute_error(float pa, float a, float b, double t, double tolerance) {
  const float expected = lerp_attribute(a, b, t);
  if (std::isnan(pa) != std::isnan(expected)) return 1e9;
  if (std::isnan(pa)) return 0.0;
  return std::abs(pa - expected) / tolerance;
}

}  // namespace

PathPoint Path::at(double s_m) const {
  if (points.empty()) return {};
  if (s_m <= points.front().s_m) return points.front();
  if (s_m >= points.back().s_m) return points.back();
  const auto it = std::upper_bound(points.begin(), points.end(), s_m,
                                   [](double s, const PathPoint& p) { return s < p.s_m; });
  const PathPoint& b = *it;
  const PathPoint& a = *(it - 1);
  const double span = b.s_m - a.s_m;
  const double t = span > 0.0 ? (s_m - a.s_m) / span : 0.0;
  PathPoint p;
  p.enu = a.enu + (b.enu - a.enu) * t;
  p.a = lerp_attribute(a.a, b.a, t);
  p.b = lerp_attribute(a.b, b.b, t);
  p.w = lerp_attribute(a.w, b.w, t);
  p.s_m = s_m;
  return p;
}

glm::dvec3 Path::direction_at(double s_m) const {
  if (points.size() < 2) return {0.0, 1.0, 0.0};
  auto it = std::upper_bound(points.begin(), points.end(), s_m,
                             [](double s, const PathPoint& p) { return s < p.s_m; });
  if (it == points.begin()) ++it;
  if (it == points.end()) --it;
  return glm::normalize(it->enu - (it - 1)->enu);
}

Path place_path(const Trajectory& trajectory, const ToEnu& to_enu) {
  Path path;
  for (const TrajectoryPoint& tp : trajectory.points) {
    if (!std::isfinite(tp.lat_deg) || !std::isfinite(tp.lon_deg) || !std::isfinite(tp.altitude_m_msl)) continue;
    PathPoint p;
    p.enu = to_enu(tp.lat_deg, tp.lon_deg, tp.altitude_m_msl);
    p.a = trajectory.colour_a.normalise(tp.colour_a);
    p.b = trajectory.colour_b.normalise(tp.colour_b);
    p.w = trajectory.width.normalise(tp.width);
    if (!path.points.empty()) {
      const double step = glm::length(p.enu - path.points.back().enu);
      if (step < 0.01) continue;  // repeated point
      p.s_m = path.points.back().s_m + step;
    }
    path.points.push_back(p);
  }
  return path;
}

Path simplify_path(const Path& path, double tolerance_m, double attribute_tolerance) {
  const auto& pts = path.points;
  if (pts.size() < 3) return path;
  std::vector<bool> keep(pts.size(), false);
  keep.front() = keep.back() = true;
  std::vector<std::pair<std::size_t, std::size_t>> stack{{0, pts.size() - 1}};
  while (!stack.empty()) {
    const auto [first, last] = stack.back();
    stack.pop_back();
    if (last <= first + 1) continue;
    const glm::dvec3 a = pts[first].enu, b = pts[last].enu;
    const glm::dvec3 ab = b - a;
    const double ab2 = glm::dot(ab, ab);
    double worst = 0.0;
    std::size_t worst_i = first;
    for (std::size_t i = first + 1; i < last; ++i) {
      const double t = ab2 > 0.0 ? std::clamp(glm::dot(pts[i].enu - a, ab) / ab2, 0.0, 1.0) : 0.0;
      double e = glm::length(pts[i].enu - (a + ab * t)) / tolerance_m;
      e = std::max(e, attribute_error(pts[i].a, pts[first].a, pts[last].a, t, attribute_tolerance));
      e = std::max(e, attribute_error(pts[i].b, pts[first].b, pts[last].b, t, attribute_tolerance));
      e = std::max(e, attribute_error(pts[i].w, pts[first].w, pts[last].w, t, attribute_tolerance));
      if (e > worst) {
        worst = e;
        worst_i = i;
      }
    }
    if (worst > 1.0) {
      keep[worst_i] = true;
      stack.emplace_back(first, worst_i);
      stack.emplace_back(worst_i, last);
    }
  }
  Path out;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (keep[i]) out.points.push_back(pts[i]);
  }
  return out;
}

glm::vec3 scale_colour(float t, const Rgb& low, const Rgb& high) {
  if (std::isnan(t)) return {kNeutral[0], kNeutral[1], kNeutral[2]};
  const float u = std::clamp(t, 0.0f, 1.0f);
  return {low[0] + (high[0] - low[0]) * u, low[1] + (high[1] - low[1]) * u, low[2] + (high[2] - low[2]) * u};
}

double width_factor(float w, const TrajectorySettings& s) {
  if (!s.width_by_attribute || std::isnan(w)) return 1.0;
  return 1.0 + (s.width_max_scale - 1.0) * std::clamp(static_cast<double>(w), 0.0, 1.0);
}

Mesh build_tube(const Path& path, const TrajectorySettings& s) {
  Mesh mesh;
  const auto& pts = path.points;
  const int sides = static_cast<int>(std::clamp<std::int64_t>(s.tube_sides, 3, 32));
  if (pts.size() < 2) return mesh;
  mesh.origin = pts.front().enu;
  const std::size_t n = pts.size();
  // Per ring: tangent (mean of the adjacent segment directions), side, up, mitre.
  std::vector<glm::dvec3> seg(n - 1);
  for (std::size_t i = 0; i + 1 < n; ++i) seg[i] = glm::normalize(pts[i + 1].enu - pts[i].enu);
  glm::dvec3 side{1.0, 0.0, 0.0};
  const glm::vec3 tube_colour(s.tube_colour[0], s.tube_colour[1], s.tube_colour[2]);
  mesh.vertices.reserve(n * static_cast<std::size_t>(sides) * 2);
  for (std::size_t i = 0; i < n; ++i) {
    glm::dvec3 t = i == 0 ? seg[0] : (i == n - 1 ? seg[n - 2] : seg[i - 1] + seg[i]);
    t = glm::length(t) > 1e-9 ? glm::normalize(t) : seg[std::min(i, n - 2)];
    side = side_of(t, side);
    const glm::dvec3 up = glm::cross(side, t);
    double mitre = 1.0;
    if (i > 0 && i < n - 1) mitre = 1.0 / std::max(glm::dot(seg[i], t), 0.66);
    const double r = s.tube_radius_m * width_factor(pts[i].w, s) * mitre;
    const glm::vec3 colour_a = s.colour_by_attributes ? scale_colour(pts[i].a, s.colour_a_low, s.colour_a_high) : tube_colour;
    const glm::vec3 colour_b = s.colour_by_attributes ? scale_colour(pts[i].b, s.colour_b_low, s.colour_b_high) : tube_colour;
    for (int k = 0; k < sides; ++k) {
      const double th0 = 2.0 * std::numbers::pi * k / sides;
      const double th1 = 2.0 * std::numbers::pi * (k + 1) / sides;
      const double mid = 0.5 * (th0 + th1);
      const glm::dvec3 d0 = std::cos(th0) * side + std::sin(th0) * up;
      const glm::dvec3 d1 = std::cos(th1) * side + std::sin(th1) * up;
      const glm::vec3 normal(std::cos(mid) * side + std::sin(mid) * up);
      const glm::vec4 colour(std::sin(mid) > 0.0 ? colour_a : colour_b, 1.0f);
      mesh.vertices.push_back({glm::vec3(pts[i].enu + d0 * r - mesh.origin), normal, glm::vec3(d0), colour});
      mesh.vertices.push_back({glm::vec3(pts[i].enu + d1 * r - mesh.origin), normal, glm::vec3(d1), colour});
    }
  }
  const auto ring = static_cast<std::uint32_t>(2 * sides);
  for (std::uint32_t i = 0; i + 1 < n; ++i) {
    for (std::uint32_t k = 0; k < static_cast<std::uint32_t>(sides); ++k) {
      const std::uint32_t v00 = i * ring + 2 * k, v01 = v00 + 1, v10 = v00 + ring, v11 = v10 + 1;
      mesh.indices.insert(mesh.indices.end(), {v00, v10, v11, v00, v11, v01});  // CCW seen from outside
    }
  }
  return mesh;
}

Mesh build_boxes(const Path& path, const TrajectorySettings& s) {
  Mesh mesh;
  if (path.points.size() < 2 || !(s.box_spacing_m > 0.0)) return mesh;
  mesh.origin = path.points.front().enu;
  const glm::vec3 box_colour(s.box_colour[0], s.box_colour[1], s.box_colour[2]);
  for (double at = s.box_spacing_m; at < path.length_m(); at += s.box_spacing_m) {
    const PathPoint p = path.at(at);
    glm::dvec3 d = path.direction_at(at);
    d.z = 0.0;
    if (glm::length(d) < 1e-6) continue;  // vertical: no upright box
    d = glm::normalize(d);
    const glm::dvec3 side = glm::normalize(glm::cross(d, kUp));
    const double f = width_factor(p.w, s);
    const double hw = 0.5 * s.box_width_m * f, hh = 0.5 * s.box_height_m * f;
    const double bar = std::min(s.box_bar_m * f, 0.45 * std::min(hw, hh) * 2.0);
    const glm::vec3 upper = s.colour_by_attributes ? scale_colour(p.a, s.colour_a_low, s.colour_a_high) : box_colour;
    const glm::vec3 lower = s.colour_by_attributes ? scale_colour(p.b, s.colour_b_low, s.colour_b_high) : box_colour;
    const glm::vec3 normal(-d);
    const auto base = static_cast<std::uint32_t>(mesh.vertices.size());
    // Outer 0..3 then inner 4..7: bottom-left, bottom-right, top-right, top-left.
    const double xs[4] = {-1.0, 1.0, 1.0, -1.0}, ys[4] = {-1.0, -1.0, 1.0, 1.0};
    for (int ring = 0; ring < 2; ++ring) {
      const double w = ring == 0 ? hw : hw - bar, h = ring == 0 ? hh : hh - bar;
      for (int c = 0; c < 4; ++c) {
        const glm::dvec3 q = p.enu + side * (xs[c] * w) + kUp * (ys[c] * h);
        mesh.vertices.push_back({glm::vec3(q - mesh.origin), normal, glm::vec3(0.0f), glm::vec4(ys[c] > 0 ? upper : lower, 1.0f)});
      }
    }
    for (std::uint32_t c = 0; c < 4; ++c) {
      const std::uint32_t o0 = base + c, o1 = base + (c + 1) % 4, i0 = base + 4 + c, i1 = base + 4 + (c + 1) % 4;
      mesh.indices.insert(mesh.indices.end(), {o0, o1, i1, o0, i1, i0});
    }
  }
  return mesh;
}

std::vector<RibbonSegment> build_halo(const Path& path, const TrajectorySettings& s) {
  std::vector<RibbonSegment> out;
  const glm::vec4 colour = rgba(s.halo_colour, s.halo_opacity);
  for (std::size_t i = 0; i + 1 < path.points.size(); ++i) {
    const PathPoint& a = path.points[i];
    const PathPoint& b = path.points[i + 1];
    RibbonSegment seg;
    seg.a = a.enu;
    seg.b = b.enu;
    seg.colour = colour;
    const double r = s.tube_radius_m * 0.5 * (width_factor(a.w, s) + width_factor(b.w, s));
    seg.world_half_m = static_cast<float>(s.style == TrajectoryStyle::kBoxes ? 0.5 * s.box_height_m : r);
    seg.near_px = static_cast<float>(s.halo_near_px);
    seg.far_px = static_cast<float>(s.halo_far_px);
    seg.far_m = static_cast<float>(std::max(1.0, s.halo_far_m));
    seg.along_a = static_cast<float>(a.s_m);
    seg.along_b = static_cast<float>(b.s_m);
    out.push_back(seg);
  }
  return out;
}

std::vector<double> distance_line_stations(double length_m, double spacing_m, double phase_m) {
  std::vector<double> out;
  if (!(spacing_m > 0.0) || !(length_m > 0.0)) return out;
  double phase = std::fmod(phase_m, spacing_m);
  if (phase < 0.0) phase += spacing_m;
  for (double s = phase; s <= length_m && out.size() < 100000; s += spacing_m) out.push_back(s);
  return out;
}

std::optional<HeightField> HeightField::from_grid_mesh(const terrain::GridMesh& mesh, const terrain::LocalFrame& frame) {
  const auto cols = static_cast<std::size_t>(mesh.cols), rows = static_cast<std::size_t>(mesh.rows);
  if (cols < 2 || rows < 2 || mesh.positions.size() != cols * rows || mesh.heights_m.size() != cols * rows) {
    return std::nullopt;
  }
  HeightField f;
  // Every vertex came from LocalFrame::to_enu(lat, lon, h): going back gives its exact lat/lon.
  for (std::size_t r = 0; r < rows; ++r) {
    f.row_lat_.push_back(frame.to_geodetic(mesh.mesh_origin_enu + glm::dvec3(mesh.positions[r * cols])).lat_deg);
  }
  for (std::size_t c = 0; c < cols; ++c) {
    f.col_lon_.push_back(frame.to_geodetic(mesh.mesh_origin_enu + glm::dvec3(mesh.positions[c])).lon_deg);
  }
  f.heights_ = mesh.heights_m;
  return f;
}

std::optional<double> HeightField::height_m(double lat_deg, double lon_deg) const {
  if (row_lat_.size() < 2 || col_lon_.size() < 2) return std::nullopt;
  if (lat_deg > row_lat_.front() || lat_deg < row_lat_.back() || lon_deg < col_lon_.front() ||
      lon_deg > col_lon_.back()) {
    return std::nullopt;
  }
  // Rows run north to south (descending latitude), columns west to east.
  const auto rit = std::upper_bound(row_lat_.begin(), row_lat_.end(), lat_deg, std::greater<>());
  const std::size_t r1 = std::clamp<std::size_t>(static_cast<std::size_t>(rit - row_lat_.begin()), 1, row_lat_.size() - 1);
  const auto cit = std::upper_bound(col_lon_.begin(), col_lon_.end(), lon_deg);
  const std::size_t c1 = std::clamp<std::size_t>(static_cast<std::size_t>(cit - col_lon_.begin()), 1, col_lon_.size() - 1);
  const std::size_t r0 = r1 - 1, c0 = c1 - 1;
  const double ty = (row_lat_[r0] - lat_deg) / (row_lat_[r0] - row_lat_[r1]);
  const double tx = (lon_deg - col_lon_[c0]) / (col_lon_[c1] - col_lon_[c0]);
  const std::size_t cols = col_lon_.size();
  const double h00 = heights_[r0 * cols + c0], h01 = heights_[r0 * cols + c1];
  const double h10 = heights_[r1 * cols + c0], h11 = heights_[r1 * cols + c1];
  return (h00 * (1 - tx) + h01 * tx) * (1 - ty) + (h10 * (1 - tx) + h11 * tx) * ty;
}

RunwayGeometry build_runways(const std::vector<terrain::Runway>& runways, const LandingRunway& landing,
                             const RunwaySettings& s, const ToEnu& to_enu) {
  RunwayGeometry g;
  bool origin_set = false;
  const auto half_px = static_cast<float>(0.5 * s.line_width_px);
  auto line = [&](std::vector<RibbonSegment>& out, glm::dvec3 a, glm::dvec3 b, glm::vec4 colour, float width_scale) {
    RibbonSegment seg;
    seg.a = a;
    seg.b = b;
    seg.colour = colour;
    seg.near_px = seg.far_px = half_px * width_scale;
    seg.far_m = 1.0f;
    seg.along_b = static_cast<float>(glm::length(b - a));
    out.push_back(seg);
  };
  for (const terrain::Runway& rw : runways) {
    if (rw.closed) continue;
    const glm::dvec3 le = to_enu(rw.le.lat_deg, rw.le.lon_deg, rw.le.elevation_ft * terrain::kFeetToMetres);
    const glm::dvec3 he = to_enu(rw.he.lat_deg, rw.he.lon_deg, rw.he.elevation_ft * terrain::kFeetToMetres);
    glm::dvec3 axis = he - le;
    if (glm::length(glm::dvec3(axis.x, axis.y, 0.0)) < 1.0) continue;
    if (!origin_set) {
      g.surfaces.origin = le;
      origin_set = true;
    }
    axis = glm::normalize(axis);
    const glm::dvec3 side = glm::normalize(glm::cross(axis, kUp));
    const double half_w = 0.5 * (rw.width_ft > 0.0 ? rw.width_ft * terrain::kFeetToMetres : 45.0);
    const glm::dvec3 c[4] = {le - side * half_w, le + side * half_w, he + side * half_w, he - side * half_w};
    const auto base = static_cast<std::uint32_t>(g.surfaces.vertices.size());
    for (const auto& q : c) {
      g.surfaces.vertices.push_back({glm::vec3(q - g.surfaces.origin), glm::vec3(0, 0, 1), glm::vec3(0.0f), rgba(s.surface_colour)});
    }
    g.surfaces.indices.insert(g.surfaces.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});

    const bool landing_le = !landing.empty() && landing.airport == rw.airport && landing.ident == rw.le.ident;
    const bool landing_he = !landing.empty() && landing.airport == rw.airport && landing.ident == rw.he.ident;
    const bool is_landing = landing_le || landing_he;
    const glm::vec4 outline = is_landing ? rgba(s.landing_colour) : rgba(s.marking_colour);
    const float scale = is_landing ? 1.5f : 1.0f;
    for (int k = 0; k < 4; ++k) line(g.lines, c[k], c[(k + 1) % 4], outline, scale);
    line(g.lines, le, he, rgba(s.marking_colour, 0.7), 0.7f);  // centreline

    if (is_landing && s.extended_centreline_nm > 0.0) {
      const glm::dvec3 threshold = landing_le ? le : he;
      glm::dvec3 outward = landing_le ? le - he : he - le;  // from the runway out along the approach
      outward.z = 0.0;
      outward = glm::normalize(outward);
      const double length = s.extended_centreline_nm * kMetresPerNm;
      for (double d = 0.0; d < length; d += kMetresPerNm) {
        const double e = std::min(d + kMetresPerNm, length);
        RibbonSegment seg;
        seg.a = threshold + outward * d;
        seg.b = threshold + outward * e;
        seg.colour = rgba(s.landing_colour);
        seg.near_px = seg.far_px = half_px * 1.2f;
        seg.far_m = 1.0f;
        seg.along_a = static_cast<float>(d);
        seg.along_b = static_cast<float>(e);
        g.extended.push_back(seg);
      }
      // A tick across the line every nautical mile: distance to the threshold at a glance.
      for (double d = kMetresPerNm; d <= length + 1.0; d += kMetresPerNm) {
        const glm::dvec3 at = threshold + outward * d;
        line(g.lines, at - side * 90.0, at + side * 90.0, rgba(s.landing_colour), 1.2f);
      }
    }
  }
  return g;
}

std::vector<AirportMark> airport_marks(const std::vector<terrain::Runway>& runways, const ToEnu& to_enu) {
  std::map<std::string, std::pair<glm::dvec3, int>> sums;
  for (const terrain::Runway& rw : runways) {
    if (rw.airport.empty()) continue;
    auto& [sum, count] = sums[rw.airport];
    sum += to_enu(rw.le.lat_deg, rw.le.lon_deg, rw.le.elevation_ft * terrain::kFeetToMetres);
    sum += to_enu(rw.he.lat_deg, rw.he.lon_deg, rw.he.elevation_ft * terrain::kFeetToMetres);
    count += 2;
  }
  std::vector<AirportMark> out;
  for (const auto& [ident, sc] : sums) out.push_back({ident, sc.first / static_cast<double>(sc.second)});
  return out;
}

SignStage airport_sign_stage(double distance_nm, const RunwaySettings& s) {
  if (!s.signs || distance_nm > s.sign_nm || distance_nm < s.sign_min_nm) return SignStage::kNone;
  return distance_nm <= s.ident_nm ? SignStage::kSignAndIdent : SignStage::kSign;
}

void add_airport_sign(symbology::Overlay& overlay, const symbology::Font* font, float x, float y, float scale,
                      SignStage stage, const std::string& ident) {
  if (stage == SignStage::kNone) return;
  const float post = 30.0f * scale;
  const bool with_text = stage == SignStage::kSignAndIdent && font != nullptr;
  const float text_w = with_text ? font->measure(ident) : 0.0f;
  const float board_w = with_text ? text_w + 10.0f * scale : 14.0f * scale;
  const float board_h = with_text ? font->ascender_px() + 10.0f * scale : 10.0f * scale;
  const float top = y - post - board_h;
  symbology::FillGroup board;
  board.rgba = {0.96f, 0.96f, 0.92f, 0.95f};
  board.add_rect(x - board_w / 2, top, x + board_w / 2, y - post);
  overlay.fills.push_back(std::move(board));
  symbology::LineGroup lines;
  lines.rgba = {0.96f, 0.96f, 0.92f, 1.0f};
  lines.width_px = std::max(1.0f, 2.0f * scale);
  lines.segments.push_back({{x, y}, {x, y - post}});
  overlay.groups.push_back(std::move(lines));
  symbology::LineGroup border;
  border.rgba = {0.1f, 0.1f, 0.12f, 1.0f};
  border.width_px = 1.0f;
  border.halo = false;  // dark on the light board
  const float l = x - board_w / 2, r = x + board_w / 2, b = y - post;
  border.segments = {{{l, top}, {r, top}}, {{r, top}, {r, b}}, {{r, b}, {l, b}}, {{l, b}, {l, top}}};
  overlay.groups.push_back(std::move(border));
  if (with_text) {
    symbology::TextGroup text;
    text.rgba = {0.05f, 0.05f, 0.08f, 1.0f};
    text.halo = false;
    text.quads = font->layout_centred(ident, x, top + board_h / 2, symbology::Anchor::kCentre);
    overlay.texts.push_back(std::move(text));
  }
}

TrafficKind traffic_kind(const TrafficTarget& t, double distance_nm, const TrafficSettings& s) {
  if (!s.enabled || distance_nm > s.range_nm) return TrafficKind::kNone;
  if (t.alert) return TrafficKind::kAlert;
  if (distance_nm <= s.proximate_nm && std::abs(t.relative_altitude_ft) <= s.proximate_ft) return TrafficKind::kProximate;
  return TrafficKind::kOther;
}

std::string relative_altitude_label(double relative_ft) {
  const long hundreds = std::lround(std::abs(relative_ft) / 100.0);
  if (hundreds == 0) return "00";
  char buf[16];
  std::snprintf(buf, sizeof buf, "%c%02ld", relative_ft > 0.0 ? '+' : '-', std::min(hundreds, 999L));
  return buf;
}

void add_traffic_symbol(symbology::Overlay& overlay, const symbology::Font* font, float x, float y, float size_px,
                        TrafficKind kind, const TrafficTarget& t, const TrafficSettings& s) {
  if (kind == TrafficKind::kNone) return;
  const Rgb& c = kind == TrafficKind::kAlert ? s.alert_colour : s.colour;
  const symbology::Rgba colour{c[0], c[1], c[2], 1.0f};
  const float h = size_px / 2;
  const symbology::Point top{x, y - h}, right{x + h, y}, bottom{x, y + h}, left{x - h, y};
  if (kind == TrafficKind::kOther) {
    symbology::LineGroup g;
    g.rgba = colour;
    g.width_px = 2.0f;
    g.segments = {{top, right}, {right, bottom}, {bottom, left}, {left, top}};
    overlay.groups.push_back(std::move(g));
  } else if (kind == TrafficKind::kProximate) {
    symbology::FillGroup f;
    f.rgba = colour;
    f.halo = true;
    f.triangles = {top, right, bottom, top, bottom, left};
    overlay.fills.push_back(std::move(f));
  } else {
    symbology::FillGroup f;
    f.rgba = colour;
    f.halo = true;
    constexpr int kSegments = 16;
    const float r = h * 0.85f;
    for (int k = 0; k < kSegments; ++k) {
      const double a0 = 2.0 * std::numbers::pi * k / kSegments, a1 = 2.0 * std::numbers::pi * (k + 1) / kSegments;
      f.triangles.push_back({x, y});
      f.triangles.push_back({x + r * static_cast<float>(std::cos(a0)), y + r * static_cast<float>(std::sin(a0))});
      f.triangles.push_back({x + r * static_cast<float>(std::cos(a1)), y + r * static_cast<float>(std::sin(a1))});
    }
    overlay.fills.push_back(std::move(f));
  }
  // Climb/descent arrow right of the symbol.
  if (t.vertical_speed_fpm && std::abs(*t.vertical_speed_fpm) >= 500.0) {
    const float ax = x + h + 0.5f * h;
    const float dir = *t.vertical_speed_fpm > 0.0 ? -1.0f : 1.0f;  // screen y grows downward
    const float tip_y = y + dir * h, tail_y = y - dir * h;
    symbology::LineGroup g;
    g.rgba = colour;
    g.width_px = 2.0f;
    g.segments = {{{ax, tail_y}, {ax, tip_y}},
                  {{ax, tip_y}, {ax - 0.4f * h, tip_y - dir * 0.5f * h}},
                  {{ax, tip_y}, {ax + 0.4f * h, tip_y - dir * 0.5f * h}}};
    overlay.groups.push_back(std::move(g));
  }
  if (font != nullptr) {
    const std::string label = relative_altitude_label(t.relative_altitude_ft);
    const float gap = 0.5f * font->ascender_px() + 0.35f * h;
    const float cy = t.relative_altitude_ft > 0.0 ? y - h - gap : y + h + gap;
    symbology::TextGroup text;
    text.rgba = colour;
    text.quads = font->layout_centred(label, x, cy, symbology::Anchor::kCentre);
    overlay.texts.push_back(std::move(text));
  }
}

}  // namespace svs::display::layers
