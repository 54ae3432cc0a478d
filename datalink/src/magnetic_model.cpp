#include "svs/datalink/magnetic_model.h"

#include <cassert>
#include <charconv>
#include <chrono>
#include <cmath>
#include <type_traits>
#include <vector>

#include "svs/core/units.h"
#include "wmm2025_cof.h"  // generated: kWmm2025Cof, datalink/data/wmm/WMM2025.COF

namespace svs::datalink {

namespace {

// WMM technical report: WGS84 ellipsoid, geomagnetic reference radius.
constexpr double kWgs84A_km = 6378.137;
constexpr double kWgs84F = 1.0 / 298.257223563;
constexpr double kReferenceRadius_km = 6371.2;
constexpr double kValidityYears = 5.0;

std::vector<std::string_view> tokens(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
    const std::size_t b = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r') ++i;
    if (i > b) out.push_back(line.substr(b, i - b));
  }
  return out;
}

template <typename T>
bool number(std::string_view s, T& v) {
  const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if constexpr (std::is_floating_point_v<T>) {
    if (ec == std::errc() && !std::isfinite(v)) return false;
  }
  return ec == std::errc() && p == s.data() + s.size();
}

}  // namespace

Result<MagneticModel> MagneticModel::parse(std::string_view text, const std::string& name) {
  MagneticModel model;
  std::array<bool, kTerms> seen{};
  int line_no = 0;
  bool header = false, terminated = false;
  auto bad = [&](const std::string& what) {
    return make_error(ErrorCode::kFormat, name + ":" + std::to_string(line_no) + ": " + what);
  };
  while (!text.empty() && !terminated) {
    const std::size_t nl = text.find('\n');
    const std::string_view line = text.substr(0, nl);
    text = nl == std::string_view::npos ? std::string_view() : text.substr(nl + 1);
    ++line_no;
    const auto t = tokens(line);
    if (t.empty()) continue;
    if (!header) {
      if (t.size() < 2 || !number(t[0], model.epoch_)) return bad("header needs \"EPOCH NAME [DATE]\"");
      model.name_ = std::string(t[1]);
      header = true;
      continue;
    }
    if (t[0].starts_with("9999")) {
      terminated = true;
      continue;
    }
    int n = 0, m = 0;
    double c[4] = {};
    if (t.size() != 6 || !number(t[0], n) || !number(t[1], m)) return bad("expected \"n m g h g_dot h_dot\"");
    for (int i = 0; i < 4; ++i) {
      if (!number(t[static_cast<std::size_t>(2 + i)], c[i])) return bad("coefficient " + std::string(t[static_cast<std::size_t>(2 + i)]) + " is not a number");
    }
    if (n < 1 || n > kDegree || m < 0 || m > n) return bad("degree/order " + std::to_string(n) + "/" + std::to_string(m) + " outside 1..12");
    const std::size_t k = index(n, m);
    if (seen[k]) return bad("degree/order " + std::to_string(n) + "/" + std::to_string(m) + " given twice");
    seen[k] = true;
    model.g_[k] = c[0];
    model.h_[k] = c[1];
    model.g_dot_[k] = c[2];
    model.h_dot_[k] = c[3];
  }
  if (!header) return make_error(ErrorCode::kFormat, name + ": empty coefficient file");
  if (!terminated) return make_error(ErrorCode::kFormat, name + ": no terminating line of 9s (truncated?)");
  for (int n = 1; n <= kDegree; ++n) {
    for (int m = 0; m <= n; ++m) {
      if (!seen[index(n, m)]) {
        return make_error(ErrorCode::kFormat, name + ": degree/order " + std::to_string(n) + "/" + std::to_string(m) + " missing");
      }
    }
  }
  return model;
}

const MagneticModel& MagneticModel::wmm2025() {
  static const MagneticModel model = [] {
    auto m = parse(kWmm2025Cof, "WMM2025.COF");
    assert(m && "the embedded WMM2025.COF does not parse");
    return m ? std::move(m).value() : MagneticModel{};
  }();
  return model;
}

Result<MagneticField> MagneticModel::field(double lat_deg, double lon_deg, double height_km, double year) const {
  if (!std::isfinite(lat_deg) || !std::isfinite(lon_deg) || !std::isfinite(height_km) || !std::isfinite(year)) {
    return make_error(ErrorCode::kRange, "magnetic model: position or date is not finite");
  }
  if (std::abs(lat_deg) > 90.0 - 1e-9) {
    return make_error(ErrorCode::kRange, "magnetic model: no declination at a geographic pole");
  }
  if (height_km < -1.0 || height_km > 850.0) {
    return make_error(ErrorCode::kRange, "magnetic model: height " + std::to_string(height_km) + " km outside [-1, 850]");
  }
  if (year < epoch_ || year > epoch_ + kValidityYears) {
    return make_error(ErrorCode::kRange, "magnetic model: " + name_ + " is valid " + std::to_string(epoch_) + " to " +
                                             std::to_string(epoch_ + kValidityYears) + ", not " + std::to_string(year));
  }
  // Geodetic -> geocentric spherical (report eq. 7-8).
  const double phi = lat_deg * units::kDeg, lambda = lon_deg * units::kDeg;
  const double e2 = kWgs84F * (2.0 - kWgs84F);
  const double sin_phi = std::sin(phi), cos_phi = std::cos(phi);
  const double rc = kWgs84A_km / std::sqrt(1.0 - e2 * sin_phi * sin_phi);
  const double p = (rc + height_km) * cos_phi, z = (rc * (1.0 - e2) + height_km) * sin_phi;
  const double r = std::hypot(p, z);
  const double phi_c = std::asin(z / r);
  // Legendre functions of colatitude theta: cos(theta) = sin(phi_c).
  const double ct = std::sin(phi_c), st = std::cos(phi_c);
  std::array<double, kTerms> P{}, dP{};  // Schmidt semi-normalised P_n^m and dP/dtheta
  P[0] = 1.0;
  for (int n = 1; n <= kDegree; ++n) {
    for (int m = 0; m <= n; ++m) {
      const std::size_t k = index(n, m);
      if (m == n) {
        const double s = n == 1 ? 1.0 : std::sqrt((2.0 * n - 1.0) / (2.0 * n));
        const std::size_t d = index(n - 1, n - 1);
        P[k] = s * st * P[d];
        dP[k] = s * (ct * P[d] + st * dP[d]);
      } else {
        const double a = 2.0 * n - 1.0, b = std::sqrt(static_cast<double>((n - 1) * (n - 1) - m * m));
        const double c = std::sqrt(static_cast<double>(n * n - m * m));
        const std::size_t k1 = index(n - 1, m);
        const double p2 = n >= 2 && m <= n - 2 ? P[index(n - 2, m)] : 0.0;
        const double dp2 = n >= 2 && m <= n - 2 ? dP[index(n - 2, m)] : 0.0;
        P[k] = (a * ct * P[k1] - b * p2) / c;
        dP[k] = (a * (ct * dP[k1] - st * P[k1]) - b * dp2) / c;
      }
    }
  }
  // The field in geocentric spherical components (report eq. 10-12), with
  // the coefficients at the date (eq. 9).
  const double dt = year - epoch_;
  double xs = 0.0, ys = 0.0, zs = 0.0;
  const double ratio = kReferenceRadius_km / r;
  double ratio_pow = ratio * ratio;  // (a/r)^(n+2), n = 0
  for (int n = 1; n <= kDegree; ++n) {
    ratio_pow *= ratio;
    for (int m = 0; m <= n; ++m) {
      const std::size_t k = index(n, m);
      const double g = g_[k] + dt * g_dot_[k], h = h_[k] + dt * h_dot_[k];
      const double cm = std::cos(m * lambda), sm = std::sin(m * lambda);
      xs += ratio_pow * (g * cm + h * sm) * dP[k];  // -dP/dphi' = +dP/dtheta
      ys += ratio_pow * m * (g * sm - h * cm) * P[k];
      zs -= ratio_pow * (n + 1) * (g * cm + h * sm) * P[k];
    }
  }
  ys /= st;
  // Back to the geodetic frame (eq. 17).
  const double psi = phi_c - phi;
  MagneticField f;
  f.north_nt = xs * std::cos(psi) - zs * std::sin(psi);
  f.east_nt = ys;
  f.down_nt = xs * std::sin(psi) + zs * std::cos(psi);
  f.horizontal_nt = std::hypot(f.north_nt, f.east_nt);
  f.total_nt = std::hypot(f.horizontal_nt, f.down_nt);
  f.declination_deg = std::atan2(f.east_nt, f.north_nt) * units::kRadToDeg;
  f.inclination_deg = std::atan2(f.down_nt, f.horizontal_nt) * units::kRadToDeg;
  return f;
}

double decimal_year_from_unix(double unix_seconds) {
  using namespace std::chrono;
  const auto day = floor<days>(sys_seconds(seconds(static_cast<long long>(std::floor(unix_seconds)))));
  const year y = year_month_day(day).year();
  const double start = static_cast<double>(duration_cast<seconds>(sys_days(y / January / 1).time_since_epoch()).count());
  const double end = static_cast<double>(duration_cast<seconds>(sys_days((y + years(1)) / January / 1).time_since_epoch()).count());
  return static_cast<int>(y) + (unix_seconds - start) / (end - start);
}

}  // namespace svs::datalink
