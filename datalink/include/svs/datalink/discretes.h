// svs/datalink/discretes.h — GPIO discretes through libgpiod (1.6 API):
// input lines (SVS enable, declutter step, day/night) with debounce, an
// output toggled once per presented frame (display-alive heartbeat) and one
// set on a display fault. Chip and lines by name (or line offset) from the
// configuration. No libgpiod type appears here.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "svs/core/clock.h"
#include "svs/core/result.h"

namespace svs::datalink {

// A raw level must hold for `stable_s` before the debounced value follows it.
class Debouncer {
 public:
  explicit Debouncer(double stable_s = 0.02) : stable_s_(stable_s) {}
  bool update(bool raw, TimePoint now);  // returns the debounced value
  bool value() const { return value_; }

 private:
  double stable_s_;
  bool value_ = false;
  bool initialised_ = false;
  bool candidate_ = false;
  TimePoint candidate_since_{};
};

struct DiscretesConfig {
  std::string chip = "gpiochip0";   // name, /dev path, label or number (gpiod_chip_open_lookup)
  std::string svs_enable_line;      // inputs: line name or offset; empty = not wired
  std::string declutter_line;
  std::string day_night_line;
  std::string heartbeat_line;       // outputs
  std::string fault_line;
  double debounce_s = 0.02;
  bool active_low = false;          // all inputs
};

struct DiscreteInputs {
  std::optional<bool> svs_enable;
  std::optional<bool> night;               // day/night switch: true = night
  std::uint32_t declutter_steps = 0;       // debounced presses since the last poll
};

class Discretes {
 public:
  static Result<std::unique_ptr<Discretes>> open(const DiscretesConfig& config);
  ~Discretes();
  Discretes(const Discretes&) = delete;
  Discretes& operator=(const Discretes&) = delete;

  Result<DiscreteInputs> poll(TimePoint now);
  Status frame_presented();     // toggles the heartbeat line
  Status set_fault(bool fault);
  bool heartbeat_level() const;

  struct Impl;

 private:
  explicit Discretes(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace svs::datalink
