#include "svs/display/atmosphere.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace svs::display {
namespace {

constexpr double kEarthRadius_m = 6360000.0;
constexpr double kTopRadius_m = 6460000.0;
constexpr double kRayleighHeight_m = 8000.0;
constexpr double kMieHeight_m = 1200.0;
constexpr std::array<double, 3> kRayleighScattering{5.802e-6, 13.558e-6, 33.1e-6};  // per metre
constexpr double kMieScattering = 3.996e-6;
constexpr double kMieExtinction = 4.40e-6;

struct Medium {
  double turbidity;
  std::array<double, 3> extinction(double h) const {
    const double r = std::exp(-h / kRayleighHeight_m);
    const double m = std::exp(-h / kMieHeight_m) * kMieExtinction * turbidity;
    return {kRayleighScattering[0] * r + m, kRayleighScattering[1] * r + m, kRayleighScattering[2] * r + m};
  }
};

// Altitude of the point t metres along a ray leaving radius r0 at elevation sin_e.
double altitude(double r0, double sin_e, double t) {
  const double cos_e = std::sqrt(std::max(0.0, 1.0 - sin_e * sin_e));
  const double x = t * cos_e, z = r0 + t * sin_e;
  return std::sqrt(x * x + z * z) - kEarthRadius_m;
}

// Distance along the ray to the atmosphere's top, or to the ground if it hits it.
double ray_length(double r0, double sin_e, bool& hits_ground) {
  const double b = r0 * sin_e;
  const double ground_disc = b * b - (r0 * r0 - kEarthRadius_m * kEarthRadius_m);
  hits_ground = sin_e < 0.0 && ground_disc >= 0.0;
  if (hits_ground) return -b - std::sqrt(ground_disc);
  const double top_disc = b * b - (r0 * r0 - kTopRadius_m * kTopRadius_m);
  return -b + std::sqrt(std::max(0.0, top_disc));
}

// Transmittance from altitude h towards the sun (zero when the Earth blocks it).
std::array<double, 3> sun_transmittance(const Medium& medium, double h, double sin_sun) {
  const double r0 = kEarthRadius_m + std::max(h, 0.0);
  bool ground = false;
  const double length = ray_length(r0, sin_sun, ground);
  if (ground) return {0.0, 0.0, 0.0};
  constexpr int kSteps = 24;
  std::array<double, 3> depth{0, 0, 0};
  for (int i = 0; i < kSteps; ++i) {
    const double t = (i + 0.5) / kSteps * length;
    const auto e = medium.extinction(altitude(r0, sin_sun, t));
    for (int c = 0; c < 3; ++c) depth[c] += e[c] * length / kSteps;
  }
  return {std::exp(-depth[0]), std::exp(-depth[1]), std::exp(-depth[2])};
}

// Sun transmittance tabulated by altitude (it depends on nothing else for a
// fixed sun), so the view-ray marches stay cheap enough to redo in a frame.
class SunTable {
 public:
  SunTable(const Medium& medium, double sin_sun) {
    for (int i = 0; i < kN; ++i) table_[i] = sun_transmittance(medium, i * kStep_m, sin_sun);
  }
  std::array<double, 3> at(double h) const {
    const double x = std::clamp(h / kStep_m, 0.0, static_cast<double>(kN - 1));
    const int i = std::min(static_cast<int>(x), kN - 2);
    const double f = x - i;
    return {table_[i][0] * (1 - f) + table_[i + 1][0] * f, table_[i][1] * (1 - f) + table_[i + 1][1] * f,
            table_[i][2] * (1 - f) + table_[i + 1][2] * f};
  }

 private:
  static constexpr int kN = 512;
  static constexpr double kStep_m = (kTopRadius_m - kEarthRadius_m) / (kN - 1);
  std::array<std::array<double, 3>, kN> table_{};
};

// Marches a view ray, calling record(t, inscatter_rgb, mie, transmittance_rgb) at each step end.
template <typename Record>
void march(const Medium& medium, double r0, double sin_e, double length, int steps, const SunTable& sun,
           Record record) {
  std::array<double, 3> optical{0, 0, 0};
  std::array<double, 3> rayleigh{0, 0, 0};
  double mie = 0.0;
  // Quadratic step spacing (like the LUT's distance axis): short steps near
  // the eye, where the first bins are metres long, long ones far away.
  for (int i = 0; i < steps; ++i) {
    const double u0 = static_cast<double>(i) / steps, u1 = static_cast<double>(i + 1) / steps;
    const double t0 = u0 * u0 * length, t1 = u1 * u1 * length;
    const double dt = t1 - t0;
    const double t = 0.5 * (t0 + t1);
    const double h = altitude(r0, sin_e, t);
    const auto e = medium.extinction(h);
    std::array<double, 3> view_t{};
    for (int c = 0; c < 3; ++c) {
      view_t[c] = std::exp(-(optical[c] + 0.5 * e[c] * dt));
      optical[c] += e[c] * dt;
    }
    const auto sun_t = sun.at(h);
    const double density_r = std::exp(-h / kRayleighHeight_m);
    const double density_m = std::exp(-h / kMieHeight_m);
    for (int c = 0; c < 3; ++c) rayleigh[c] += kRayleighScattering[c] * density_r * view_t[c] * sun_t[c] * dt;
    // Mie is grey; weight by the green channel's transmittance.
    mie += kMieScattering * medium.turbidity * density_m * view_t[1] * sun_t[1] * dt;
    record(t1, rayleigh, mie,
           std::array<double, 3>{std::exp(-optical[0]), std::exp(-optical[1]), std::exp(-optical[2])});
  }
}

}  // namespace

double elevation_coord(double s) { return 0.5 + 0.5 * (s < 0 ? -1.0 : 1.0) * std::sqrt(std::abs(s)); }

double sin_elevation_from_coord(double x) {
  const double u = 2.0 * x - 1.0;
  return (u < 0 ? -1.0 : 1.0) * u * u;
}

AtmosphereLuts build_atmosphere_luts(const AtmosphereParams& params) {
  AtmosphereLuts luts;
  luts.max_distance_m = params.max_distance_m;
  const Medium medium{params.turbidity};
  const double r0 = kEarthRadius_m + std::max(params.eye_height_m, 1.0);
  const double sin_sun = std::sin(params.sun_elevation_deg * std::numbers::pi / 180.0);
  constexpr int kE = AtmosphereLuts::kElevations, kD = AtmosphereLuts::kDistances;
  luts.inscatter.assign(static_cast<std::size_t>(kE) * kD * 4, 0.0f);
  luts.transmittance.assign(static_cast<std::size_t>(kE) * kD * 4, 1.0f);
  const SunTable sun(medium, sin_sun);
  constexpr int kSteps = 256;
  for (int ei = 0; ei < kE; ++ei) {
    const double sin_e = sin_elevation_from_coord((ei + 0.5) / kE);
    // Bin j covers distance ((j+0.5)/kD)^2 * max; record the march when it passes each bin.
    int next_bin = 0;
    auto bin_distance = [&](int j) {
      const double y = (j + 0.5) / kD;
      return y * y * params.max_distance_m;
    };
    auto store = [&](int j, const std::array<double, 3>& r, double m, const std::array<double, 3>& t) {
      const std::size_t k = (static_cast<std::size_t>(j) * kE + ei) * 4;  // row = distance
      for (int c = 0; c < 3; ++c) {
        luts.inscatter[k + c] = static_cast<float>(r[c]);
        luts.transmittance[k + c] = static_cast<float>(t[c]);
      }
      luts.inscatter[k + 3] = static_cast<float>(m);
    };
    const double length = bin_distance(kD - 1);
    std::array<double, 3> last_r{0, 0, 0}, last_t{1, 1, 1};
    double last_m = 0.0;
    march(medium, r0, sin_e, length, kSteps, sun,
          [&](double t, const std::array<double, 3>& r, double m, const std::array<double, 3>& tr) {
            while (next_bin < kD && bin_distance(next_bin) <= t) store(next_bin++, r, m, tr);
            last_r = r;
            last_m = m;
            last_t = tr;
          });
    while (next_bin < kD) store(next_bin++, last_r, last_m, last_t);
  }
  constexpr int kS = AtmosphereLuts::kSkyElevations;
  luts.sky.assign(static_cast<std::size_t>(kS) * 4, 0.0f);
  for (int ei = 0; ei < kS; ++ei) {
    const double sin_e = sin_elevation_from_coord((ei + 0.5) / kS);
    bool ground = false;
    const double length = ray_length(r0, sin_e, ground);
    std::array<double, 3> r{0, 0, 0};
    double m = 0.0;
    march(medium, r0, sin_e, length, kSteps, sun,
          [&](double, const std::array<double, 3>& rr, double mm, const std::array<double, 3>&) {
            r = rr;
            m = mm;
          });
    const std::size_t k = static_cast<std::size_t>(ei) * 4;
    for (int c = 0; c < 3; ++c) luts.sky[k + c] = static_cast<float>(r[c]);
    luts.sky[k + 3] = static_cast<float>(m);
  }
  return luts;
}

}  // namespace svs::display
