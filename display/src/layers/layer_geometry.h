// CPU geometry of the geo-spatial layers (trajectory tube and pathway boxes,
// halo, distance lines, runways) and the rules of the 2D conformal symbols
// (airport signs by distance, traffic symbols and their relative-altitude
// labels). Pure maths in double precision, no GL: the passes upload what this
// builds, and tests check it as numbers.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <glm/ext/vector_double3.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "svs/display/airports.h"
#include "svs/display/render_settings.h"
#include "svs/display/traffic.h"
#include "svs/display/trajectory.h"
#include "svs/symbology/overlay.h"
#include "svs/symbology/text.h"
#include "svs/terrain/geodesy.h"
#include "svs/terrain/grid_mesh.h"
#include "svs/core/units.h"

namespace svs::display::layers {

using units::kMetresPerNm;

// Triangles in world space (tube, boxes, runway surfaces); positions relative
// to the mesh's double-precision origin.
struct MeshVertex {
  glm::vec3 position{0.0f};
  glm::vec3 normal{0.0f, 0.0f, 1.0f};  // lighting (flat per face)
  glm::vec3 radial{0.0f};              // smooth outward direction (outline ghosting); 0 = none
  glm::vec4 colour{1.0f};
};
struct Mesh {
  glm::dvec3 origin{0.0};
  std::vector<MeshVertex> vertices;
  std::vector<std::uint32_t> indices;
  std::size_t triangles() const { return indices.size() / 3; }
};

// A line segment drawn with a width in pixels: half-width each side =
// world_half_m projected + a pixel term growing linearly from near_px at the eye
// to far_px at far_m (the halo's "wider with distance"). Built per frame
// relative to the eye after clipping at the near plane.
struct RibbonSegment {
  glm::dvec3 a{0.0}, b{0.0};  // scene ENU
  glm::vec4 colour{1.0f};
  float world_half_m = 0.0f;
  float near_px = 1.0f, far_px = 1.0f, far_m = 1.0f;
  float along_a = 0.0f, along_b = 0.0f;  // metres along the line (dashes)
};

// ---- Trajectory ----

// A path point in the scene frame, attributes normalised to 0..1 by their
// scales (NaN = no value), s = arc length from the first point.
struct PathPoint {
  glm::dvec3 enu{0.0};
  float a = kNoAttribute, b = kNoAttribute, w = kNoAttribute;
  double s_m = 0.0;
};

struct Path {
  std::vector<PathPoint> points;
  double length_m() const { return points.empty() ? 0.0 : points.back().s_m; }
  // The point at arc length s (clamped), attributes interpolated linearly.
  PathPoint at(double s_m) const;
  // Unit direction of the segment holding s.
  glm::dvec3 direction_at(double s_m) const;
};

using ToEnu = std::function<glm::dvec3(double lat_deg, double lon_deg, double altitude_m_msl)>;

// Places the trajectory (Camera::to_enu), drops repeated points, normalises
// attributes and sets arc lengths.
Path place_path(const Trajectory& trajectory, const ToEnu& to_enu);

// Douglas–Peucker on position and attributes together: a point stays when
// leaving it out moves the path by more than tolerance_m or an attribute by
// more than attribute_tolerance (of its 0..1 scale), or changes whether an
// attribute has a value. Ends always stay. A 25 m-sampled approach keeps its
// turns and outliers with a few hundred points.
Path simplify_path(const Path& path, double tolerance_m = 2.0, double attribute_tolerance = 0.02);

// Colour on a two-colour scale at t in 0..1; NaN gives the neutral grey.
glm::vec3 scale_colour(float t, const Rgb& low, const Rgb& high);
// Radius (or box size) factor for a normalised width value: 1 .. width_max_scale.
double width_factor(float w, const TrajectorySettings& s);

// The tube: a `tube_sides`-gon cross-section (corners at 0°, 360°/n, ... from
// the path's right), one flat-shaded quad strip per side, mitred at the
// joints. With colour_by_attributes the upper faces take scale a, the lower
// faces scale b; with width_by_attribute the radius follows the width channel.
// 2 * sides * (points - 1) triangles.
Mesh build_tube(const Path& path, const TrajectorySettings& s);

// Pathway boxes: an upright rectangular frame (8 triangles) every
// box_spacing_m along the path, centred on it and facing along it.
// Attribute colours: upper corners scale a, lower corners scale b.
Mesh build_boxes(const Path& path, const TrajectorySettings& s);

// The halo: one ribbon segment per path segment, as wide as the tube plus
// halo_near_px → halo_far_px each side.
std::vector<RibbonSegment> build_halo(const Path& path, const TrajectorySettings& s);

// Arc lengths of the distance lines: every spacing, offset by phase_m (the
// moving lines), from the start of the path to its end.
std::vector<double> distance_line_stations(double length_m, double spacing_m, double phase_m);

// ---- Terrain heights (distance lines) ----

// Bilinear orthometric terrain height from the renderer's grid mesh: exactly
// the surface the G-buffer shows at its vertices.
class HeightField {
 public:
  static std::optional<HeightField> from_grid_mesh(const terrain::GridMesh& mesh, const terrain::LocalFrame& frame);
  std::optional<double> height_m(double lat_deg, double lon_deg) const;

 private:
  std::vector<double> row_lat_;  // north to south
  std::vector<double> col_lon_;  // west to east
  std::vector<float> heights_;   // rows x cols
};

// ---- Runways ----

struct RunwayGeometry {
  Mesh surfaces;                       // every runway, dark quads on the ground
  std::vector<RibbonSegment> lines;    // outlines and centrelines; the landing one highlighted
  std::vector<RibbonSegment> extended; // extended centreline of the landing runway (dashed)
};
RunwayGeometry build_runways(const std::vector<terrain::Runway>& runways, const LandingRunway& landing,
                             const RunwaySettings& s, const ToEnu& to_enu);

struct AirportMark {
  std::string ident;
  glm::dvec3 enu{0.0};  // reference point: mean of the runway ends, on the ground
};
std::vector<AirportMark> airport_marks(const std::vector<terrain::Runway>& runways, const ToEnu& to_enu);

// ---- 2D conformal symbols ----

enum class SignStage { kNone, kSign, kSignAndIdent };
// Certified-SVS rule: a sign from sign_nm in, the identifier from ident_nm in, nothing inside sign_min_nm.
SignStage airport_sign_stage(double distance_nm, const RunwaySettings& s);

// A sign on a post above the airport's reference point, base at (x, y) pixels.
void add_airport_sign(symbology::Overlay& overlay, const symbology::Font* font, float x, float y, float scale,
                      SignStage stage, const std::string& ident);

enum class TrafficKind { kNone, kOther, kProximate, kAlert };
TrafficKind traffic_kind(const TrafficTarget& t, double distance_nm, const TrafficSettings& s);

// TCAS-style relative altitude in hundreds of feet with its sign: "+05", "-12", "00".
std::string relative_altitude_label(double relative_ft);

// The traffic symbol centred at (x, y): hollow diamond (other), filled diamond
// (proximate), filled circle (alert); the relative altitude above it when the
// target is above, below it otherwise; a climb/descent arrow at >= 500 fpm.
void add_traffic_symbol(symbology::Overlay& overlay, const symbology::Font* font, float x, float y, float size_px,
                        TrafficKind kind, const TrafficTarget& t, const TrafficSettings& s);

}  // namespace svs::display::layers
