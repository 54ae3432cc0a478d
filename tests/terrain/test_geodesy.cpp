// Geodesy: WGS84 <-> ECEF <-> ENU round trips, curvature, and the geoid.
#include <cmath>
#include <cstdint>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "svs/terrain/geodesy.h"
#include "temp_dir.h"
#include "test_data.h"

namespace svs::terrain {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kA = 6378137.0;               // WGS84 semi-major axis
constexpr double kE2 = 6.69437999014e-3;        // WGS84 first eccentricity squared

// Meridional radius of curvature M(phi).
double meridional_radius_m(double lat_deg) {
  const double s = std::sin(lat_deg * kPi / 180.0);
  return kA * (1.0 - kE2) / std::pow(1.0 - kE2 * s * s, 1.5);
}

// Distance between two geodetic points close together, metres (local flat approximation).
double separation_m(const Geodetic& a, const Geodetic& b) {
  const double north = (a.lat_deg - b.lat_deg) * kPi / 180.0 * meridional_radius_m(a.lat_deg);
  const double east = (a.lon_deg - b.lon_deg) * kPi / 180.0 * kA * std::cos(a.lat_deg * kPi / 180.0);
  const double up = a.height_m - b.height_m;
  return std::sqrt(north * north + east * east + up * up);
}

TEST(Geodesy, EnuRoundTripWithinOneMillimetreUpTo100Km) {
  std::mt19937 rng(20240611);
  std::uniform_real_distribution<double> offset_km(-100.0, 100.0);
  std::uniform_real_distribution<double> height_m(-400.0, 9000.0);
  for (const double origin_lat : {-72.0, -33.9, 0.0, 22.06, 46.5, 64.1, 84.0}) {
    const LocalFrame frame(Geodetic{origin_lat, 8.0, 500.0});
    for (int i = 0; i < 200; ++i) {
      const double dn = offset_km(rng) * 1000.0;
      const double de = offset_km(rng) * 1000.0;
      const double r = std::hypot(dn, de);
      const double scale = r > 100000.0 ? 100000.0 / r : 1.0;  // inside the 100 km disc
      Geodetic p;
      p.lat_deg = origin_lat + dn * scale / meridional_radius_m(origin_lat) * 180.0 / kPi;
      p.lon_deg = 8.0 + de * scale / (kA * std::cos(origin_lat * kPi / 180.0)) * 180.0 / kPi;
      p.height_m = height_m(rng);
      const glm::dvec3 enu = frame.to_enu(p);
      EXPECT_LT(glm::length(enu), 110000.0 + 9000.0);
      const Geodetic back = frame.to_geodetic(enu);
      EXPECT_LT(separation_m(p, back), 1e-3) << "origin lat " << origin_lat << " point " << p.lat_deg << ","
                                             << p.lon_deg;
      const Geodetic via_ecef = ecef_to_geodetic(geodetic_to_ecef(p));
      EXPECT_LT(separation_m(p, via_ecef), 1e-3);
    }
  }
}

TEST(Geodesy, EcefOfKnownPoints) {
  const glm::dvec3 equator = geodetic_to_ecef(Geodetic{0.0, 0.0, 0.0});
  EXPECT_NEAR(equator.x, kA, 1e-6);
  EXPECT_NEAR(equator.y, 0.0, 1e-6);
  EXPECT_NEAR(equator.z, 0.0, 1e-6);
  const glm::dvec3 pole = geodetic_to_ecef(Geodetic{90.0, 0.0, 100.0});
  EXPECT_NEAR(pole.z, 6356752.314245 + 100.0, 1e-3);  // WGS84 semi-minor axis b
}

TEST(Geodesy, OriginMapsToZeroEnu) {
  const Geodetic origin{46.5, 8.0, 1234.5};
  const LocalFrame frame(origin);
  const glm::dvec3 enu = frame.to_enu(origin);
  EXPECT_NEAR(glm::length(enu), 0.0, 1e-6);
  EXPECT_DOUBLE_EQ(frame.origin().height_m, 1234.5);
}

TEST(Geodesy, PointOneKilometreNorthDropsByEarthCurvature) {
  for (const double lat : {0.0, 22.0, 46.5, 70.0}) {
    const LocalFrame frame(Geodetic{lat, -159.5, 0.0});
    const double m = meridional_radius_m(lat);
    const double arc_m = 1000.0;
    const glm::dvec3 enu = frame.to_enu(Geodetic{lat + arc_m / m * 180.0 / kPi, -159.5, 0.0});
    // Along a meridian arc s of radius M: north = M sin(s/M), drop = s^2 / 2M (~8 cm).
    EXPECT_NEAR(enu.x, 0.0, 1e-6);
    EXPECT_NEAR(enu.y, m * std::sin(arc_m / m), 1e-3);
    EXPECT_NEAR(enu.z, -arc_m * arc_m / (2.0 * m), 2e-4);
    EXPECT_NEAR(enu.z, -0.0785, 0.0006);
  }
}

TEST(Geodesy, LocalFrameCopiesAndMovesKeepTheOrigin) {
  const LocalFrame a(Geodetic{35.36, 138.73, 0.0});
  LocalFrame b(a);
  const Geodetic p{35.4, 138.8, 1000.0};
  EXPECT_EQ(a.to_enu(p), b.to_enu(p));
  LocalFrame c(Geodetic{0.0, 0.0, 0.0});
  c = b;
  EXPECT_EQ(a.to_enu(p), c.to_enu(p));
  LocalFrame d(std::move(c));
  EXPECT_EQ(a.to_enu(p), d.to_enu(p));
}

// Independent decoding of a GeographicLib PGM node (SOURCES.md: P5, 720x361
// uint16 big-endian, N = offset + scale * v, row 0 at 90N, column 0 at 0E).
struct PgmGrid {
  int width = 0, height = 0;
  double offset = 0.0, scale = 0.0;
  std::vector<std::uint16_t> raw;
  double node_m(int row, int col) const { return offset + scale * raw[static_cast<std::size_t>(row) * width + col]; }
};

PgmGrid read_pgm(const std::string& path) {
  PgmGrid g;
  std::ifstream f(path, std::ios::binary);
  std::string line;
  std::getline(f, line);  // P5
  while (f.peek() == '#') {
    std::getline(f, line);
    std::istringstream is(line);
    std::string hash, key;
    is >> hash >> key;
    if (key == "Offset") is >> g.offset;
    if (key == "Scale") is >> g.scale;
  }
  int maxval = 0;
  f >> g.width >> g.height >> maxval;
  f.get();
  g.raw.resize(static_cast<std::size_t>(g.width) * g.height);
  for (auto& v : g.raw) {
    const int hi = f.get();
    const int lo = f.get();
    v = static_cast<std::uint16_t>((hi << 8) | lo);
  }
  return g;
}

TEST(Geoid, UndulationAtKauaiMatchesEgm84Node) {
  SVS_REQUIRE_SHARED_FILE("geoid/egm84-30.pgm");
  const std::string path = test::shared_file("geoid/egm84-30.pgm");
  Result<GeoidModel> geoid = GeoidModel::load(path);
  ASSERT_TRUE(geoid.ok()) << geoid.error().message;
  EXPECT_NE(geoid->description().find("EGM84"), std::string::npos) << geoid->description();
  // SOURCES.md: the node nearest Kauai (22N 159.5W) holds 10.7 m. GeographicLib's
  // cubic is a smoothing fit (max error 0.27 m on this grid per its docs), so 1 m.
  EXPECT_NEAR(geoid->undulation_m(22.0, -159.5), 10.7, 1.0);
  EXPECT_NEAR(geoid->undulation_m(22.058, -159.498), 10.7, 1.0);

  const PgmGrid pgm = read_pgm(path);
  ASSERT_EQ(pgm.width, 720);
  ASSERT_EQ(pgm.height, 361);
  ASSERT_NE(pgm.scale, 0.0);
  // Kauai node: row (90-22)*2, column (360-159.5)*2.
  EXPECT_NEAR(pgm.node_m(136, 401), 10.7, 0.05);
  EXPECT_NEAR(geoid->undulation_m(22.0, -159.5), pgm.node_m(136, 401), 0.3);

  // Over a spread of nodes the fit passes close to the node values.
  double worst_m = 0.0, sum_abs_m = 0.0;
  int n = 0;
  for (int row = 20; row < 340; row += 17) {
    for (int col = 0; col < 720; col += 23) {
      const double lat = 90.0 - row * 0.5;
      const double lon = col * 0.5;
      const double err = std::abs(geoid->undulation_m(lat, lon) - pgm.node_m(row, col));
      worst_m = std::max(worst_m, err);
      sum_abs_m += err;
      ++n;
    }
  }
  EXPECT_LT(worst_m, 0.35);
  EXPECT_LT(sum_abs_m / n, 0.05);
  // The converters are H + N and h - N.
  const double nk = geoid->undulation_m(22.0, -159.5);
  EXPECT_DOUBLE_EQ(geoid->orthometric_to_ellipsoidal(22.0, -159.5, 1000.0), 1000.0 + nk);
  EXPECT_DOUBLE_EQ(geoid->ellipsoidal_to_orthometric(22.0, -159.5, 1000.0), 1000.0 - nk);
}

TEST(Geoid, MissingFileIsIoErrorNamingIt) {
  const std::string path = "/nonexistent/dir/egm96-5.pgm";
  Result<GeoidModel> geoid = GeoidModel::load(path);
  ASSERT_FALSE(geoid.ok());
  EXPECT_EQ(geoid.error().code, ErrorCode::kIo);
  EXPECT_NE(geoid.error().message.find(path), std::string::npos);
}

TEST(Geoid, GarbageFileIsErrorNotException) {
  test::TempDir dir;
  const std::string path = dir.file("garbage.pgm");
  std::ofstream(path) << "P5\n# nothing\n9999999 9999999\n65535\nxx";
  Result<GeoidModel> geoid = GeoidModel::load(path);
  ASSERT_FALSE(geoid.ok());
  EXPECT_NE(geoid.error().message.find(path), std::string::npos);
  const std::string not_pgm = dir.file("geoid.txt");
  std::ofstream(not_pgm) << "hello";
  EXPECT_FALSE(GeoidModel::load(not_pgm).ok());
}

}  // namespace
}  // namespace svs::terrain
