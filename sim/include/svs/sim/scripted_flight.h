// svs/sim/scripted_flight.h — the demo's short scripted flight.
//
// From a start pose the aircraft flies at constant ground speed with a gentle
// S-turn (bank following a sine, heading rate from the coordinated-turn
// relation ψ̇ = g·tan(φ)/V) and a slow climb/descent wave, so the view pans
// across ridges and valleys. Deterministic: a pure function of elapsed time.
#pragma once

#include "svs/datalink/ownship.h"
#include "svs/terrain/geodesy.h"

namespace svs::sim {

struct ScriptedFlightParams {
  datalink::Position start;
  double start_heading_deg = 0.0;
  double start_pitch_deg = 0.0;
  double ground_speed_kt = 160.0;
  double max_bank_deg = 15.0;
  double bank_period_s = 20.0;     // one full left-right cycle
  double climb_amplitude_ft = 250.0;
  double climb_period_s = 60.0;    // flight-path angle peaks at about ±4° at 160 kt
};

struct FlightState {
  datalink::Position position;
  datalink::Attitude attitude;
  double ground_speed_kt = 0.0;
};

class ScriptedFlight {
 public:
  explicit ScriptedFlight(const ScriptedFlightParams& params);
  // State at elapsed time t (seconds), integrated with a fixed 10 ms step so the
  // path is the same however often it is sampled.
  FlightState at(double t_s);

 private:
  void step(double dt_s);
  FlightState state() const;
  ScriptedFlightParams params_;
  terrain::LocalFrame frame_;
  double t_s_ = 0.0;
  double east_m_ = 0.0, north_m_ = 0.0;
  double heading_rad_ = 0.0;
};

}  // namespace svs::sim
