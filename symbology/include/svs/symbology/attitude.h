// svs/symbology/attitude.h — the conformal attitude reference: horizon line,
// pitch ladder (5° steps) and the fixed aircraft reference symbol.
//
// Conformal means a ladder line at pitch angle a sits where the 3D view shows
// elevation a: its distance from the boresight is K·tan(a − pitch) along the
// rolled vertical, with K = pixels per radian of the camera (Ulrich's factor).
#pragma once

#include "svs/symbology/overlay.h"

namespace svs::symbology {

struct AttitudeView {
  double pitch_deg = 0.0;
  double roll_deg = 0.0;           // right wing down positive
  double pixels_per_radian = 800.0;
  int width_px = 1024;
  int height_px = 768;
  bool attitude_valid = true;      // false: no horizon/ladder, a failure cross instead
};

Overlay make_attitude_overlay(const AttitudeView& view);

// Screen offset (pixels, y down) of the point at elevation elevation_deg on the
// rolled vertical through the boresight; exposed for tests.
Point ladder_point(const AttitudeView& view, double elevation_deg, double along_px);

}  // namespace svs::symbology
