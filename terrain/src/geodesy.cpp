// geodesy.cpp — WGS84 conversions and the geoid, on GeographicLib.
//
// GeographicLib reports bad input with GeographicErr exceptions; they stop
// here and become Error values (DESIGN.md: no exception across the frame loop).
#include "svs/terrain/geodesy.h"

#include <cmath>
#include <exception>
#include <filesystem>
#include <limits>
#include <system_error>

#include <GeographicLib/Constants.hpp>
#include <GeographicLib/Geocentric.hpp>
#include <GeographicLib/Geoid.hpp>
#include <GeographicLib/LocalCartesian.hpp>

namespace svs::terrain {

glm::dvec3 geodetic_to_ecef(const Geodetic& g) {
  glm::dvec3 ecef{0.0};
  GeographicLib::Geocentric::WGS84().Forward(g.lat_deg, g.lon_deg, g.height_m, ecef.x, ecef.y,
                                             ecef.z);
  return ecef;
}

Geodetic ecef_to_geodetic(const glm::dvec3& ecef) {
  Geodetic g;
  GeographicLib::Geocentric::WGS84().Reverse(ecef.x, ecef.y, ecef.z, g.lat_deg, g.lon_deg,
                                             g.height_m);
  return g;
}

// ---------------------------------------------------------------------------

struct LocalFrame::Impl {
  GeographicLib::LocalCartesian cartesian;
};

LocalFrame::LocalFrame(const Geodetic& origin)
    : origin_(origin),
      impl_(std::make_unique<Impl>(Impl{GeographicLib::LocalCartesian(
          origin.lat_deg, origin.lon_deg, origin.height_m, GeographicLib::Geocentric::WGS84())})) {}

LocalFrame::~LocalFrame() = default;
LocalFrame::LocalFrame(const LocalFrame& other)
    : origin_(other.origin_), impl_(other.impl_ ? std::make_unique<Impl>(*other.impl_) : nullptr) {}
LocalFrame& LocalFrame::operator=(const LocalFrame& other) {
  if (this != &other) {
    origin_ = other.origin_;
    impl_ = other.impl_ ? std::make_unique<Impl>(*other.impl_) : nullptr;
  }
  return *this;
}
LocalFrame::LocalFrame(LocalFrame&&) noexcept = default;
LocalFrame& LocalFrame::operator=(LocalFrame&&) noexcept = default;

glm::dvec3 LocalFrame::to_enu(const Geodetic& g) const {
  assert(impl_ && "LocalFrame used after move");
  glm::dvec3 enu{0.0};
  impl_->cartesian.Forward(g.lat_deg, g.lon_deg, g.height_m, enu.x, enu.y, enu.z);
  return enu;
}

Geodetic LocalFrame::to_geodetic(const glm::dvec3& enu) const {
  assert(impl_ && "LocalFrame used after move");
  Geodetic g;
  impl_->cartesian.Reverse(enu.x, enu.y, enu.z, g.lat_deg, g.lon_deg, g.height_m);
  return g;
}

// ---------------------------------------------------------------------------

struct GeoidModel::Impl {
  Impl(const std::string& name, const std::string& dir)
      // threadsafe=true caches the whole grid in memory: lookups then never
      // touch the file (so never throw) and are safe from several threads.
      // The cost is the file's size in memory (egm96-5: ~18 MB).
      : geoid(name, dir, /*cubic=*/true, /*threadsafe=*/true),
        description_text(geoid.Description()) {}
  GeographicLib::Geoid geoid;
  std::string description_text;
};

GeoidModel::GeoidModel(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
GeoidModel::~GeoidModel() = default;
GeoidModel::GeoidModel(GeoidModel&&) noexcept = default;
GeoidModel& GeoidModel::operator=(GeoidModel&&) noexcept = default;

Result<GeoidModel> GeoidModel::load(const std::string& pgm_path) {
  namespace fs = std::filesystem;
  const fs::path path(pgm_path);
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) {
    return make_error(ErrorCode::kIo, "geoid file " + pgm_path + ": not found or not a file");
  }
  if (path.extension() != ".pgm") {
    return make_error(ErrorCode::kUnsupported,
                      "geoid file " + pgm_path + ": expected a GeographicLib .pgm grid");
  }
  // GeographicLib::Geoid wants a model name and a directory; it opens
  // <dir>/<name>.pgm itself.
  const fs::path dir = path.has_parent_path() ? path.parent_path() : fs::current_path(ec);
  try {
    return GeoidModel(std::make_unique<Impl>(path.stem().string(), dir.string()));
  } catch (const GeographicLib::GeographicErr& e) {
    return make_error(ErrorCode::kFormat, "geoid file " + pgm_path + ": " + e.what());
  } catch (const std::exception& e) {  // bad_alloc and the like from a bogus header
    return make_error(ErrorCode::kIo, "geoid file " + pgm_path + ": " + e.what());
  }
}

double GeoidModel::undulation_m(double lat_deg, double lon_deg) const {
  assert(impl_ && "GeoidModel used after move");
  try {
    return impl_->geoid(lat_deg, lon_deg);
  } catch (const std::exception&) {
    // Cannot happen with the grid cached in memory; NaN rather than a wrong height.
    return std::numeric_limits<double>::quiet_NaN();
  }
}

const std::string& GeoidModel::description() const {
  assert(impl_);
  return impl_->description_text;
}

}  // namespace svs::terrain
