// svs/display/atmosphere.h — single-scattering lookup tables for aerial
// perspective and the sky (Rayleigh + Mie, exponential density profiles over a
// spherical Earth; parameters from Bruneton & Neyret 2008 / Hillaire 2020).
//
// For one eye altitude and sun elevation, the tables hold, per view-ray
// elevation and length, the in-scattered light without phase function
// (Rayleigh rgb, Mie scalar) and the ray's transmittance. The shader applies
// the phase functions for the angle to the sun, so the tables do not depend
// on azimuth. Recomputed when the eye altitude or the sun changes. Pure CPU.
#pragma once

#include <vector>

namespace svs::display {

struct AtmosphereParams {
  double eye_height_m = 1000.0;
  double sun_elevation_deg = 35.0;
  double turbidity = 2.0;            // Mie multiplier (1 = clear air)
  double max_distance_m = 200000.0;  // longest terrain ray the table covers
};

struct AtmosphereLuts {
  static constexpr int kElevations = 64;  // x: 0.5 + 0.5·sign(s)·sqrt(|s|), s = sin(elevation)
  static constexpr int kDistances = 64;   // y: sqrt(d / max_distance)
  static constexpr int kSkyElevations = 128;
  double max_distance_m = 0.0;
  double mie_g = 0.8;
  std::vector<float> inscatter;      // kElevations*kDistances RGBA: Rayleigh rgb, Mie a
  std::vector<float> transmittance;  // kElevations*kDistances RGBA (a = 1)
  std::vector<float> sky;            // kSkyElevations RGBA: rays to the atmosphere's end
};

AtmosphereLuts build_atmosphere_luts(const AtmosphereParams& params);

// The LUT parameterisations, shared with shaders/aerial.frag.
double elevation_coord(double sin_elevation);
double sin_elevation_from_coord(double x);

}  // namespace svs::display
