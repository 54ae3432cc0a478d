// svs/terrain/geodesy.h — WGS84 geodetic <-> ECEF <-> local East-North-Up,
// and geoid undulation (orthometric <-> ellipsoidal heights).
//
// Everything here is double precision; only display/ turns camera-relative
// offsets into float for the GPU. Built on GeographicLib.
#pragma once

#include <memory>
#include <string>

#include <glm/vec3.hpp>
#include <glm/ext/vector_double3.hpp>

#include "svs/core/result.h"
#include "svs/core/units.h"

namespace svs::terrain {

using units::kFeetToMetres;
using units::kMetresToFeet;

// Geodetic position. height_m is above the WGS84 ellipsoid unless the caller
// says otherwise (SRTM heights are orthometric, above EGM96).
struct Geodetic {
  double lat_deg = 0.0;
  double lon_deg = 0.0;
  double height_m = 0.0;
};

// ECEF, metres.
glm::dvec3 geodetic_to_ecef(const Geodetic& g);
Geodetic ecef_to_geodetic(const glm::dvec3& ecef);

// A local East-North-Up frame tangent to the ellipsoid at an origin
// (GeographicLib::LocalCartesian). x = east, y = north, z = up, metres.
class LocalFrame {
 public:
  explicit LocalFrame(const Geodetic& origin);
  ~LocalFrame();
  LocalFrame(const LocalFrame&);
  LocalFrame& operator=(const LocalFrame&);
  LocalFrame(LocalFrame&&) noexcept;
  LocalFrame& operator=(LocalFrame&&) noexcept;

  const Geodetic& origin() const { return origin_; }
  glm::dvec3 to_enu(const Geodetic& g) const;
  Geodetic to_geodetic(const glm::dvec3& enu) const;

 private:
  struct Impl;
  Geodetic origin_;
  std::unique_ptr<Impl> impl_;
};

// Geoid undulation N (metres): h_ellipsoid = H_orthometric + N.
class GeoidModel {
 public:
  // Loads a GeographicLib geoid .pgm file (e.g. egm84-30.pgm, egm96-5.pgm).
  static Result<GeoidModel> load(const std::string& pgm_path);

  ~GeoidModel();
  GeoidModel(GeoidModel&&) noexcept;
  GeoidModel& operator=(GeoidModel&&) noexcept;

  double undulation_m(double lat_deg, double lon_deg) const;
  double orthometric_to_ellipsoidal(double lat_deg, double lon_deg, double orthometric_m) const {
    return orthometric_m + undulation_m(lat_deg, lon_deg);
  }
  double ellipsoidal_to_orthometric(double lat_deg, double lon_deg, double ellipsoidal_m) const {
    return ellipsoidal_m - undulation_m(lat_deg, lon_deg);
  }
  const std::string& description() const;

 private:
  struct Impl;
  explicit GeoidModel(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace svs::terrain
