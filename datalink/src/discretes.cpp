#include "svs/datalink/discretes.h"

#include <gpiod.h>

#include <cerrno>
#include <charconv>
#include <cstring>

namespace svs::datalink {

bool Debouncer::update(bool raw, TimePoint now) {
  if (!initialised_) {
    initialised_ = true;
    value_ = candidate_ = raw;
    candidate_since_ = now;
    return value_;
  }
  if (raw != candidate_) {
    candidate_ = raw;
    candidate_since_ = now;
  }
  if (candidate_ != value_ && seconds_between(candidate_since_, now) >= stable_s_) value_ = candidate_;
  return value_;
}

struct Discretes::Impl {
  gpiod_chip* chip = nullptr;
  gpiod_line* enable = nullptr;
  gpiod_line* declutter = nullptr;
  gpiod_line* day_night = nullptr;
  gpiod_line* heartbeat = nullptr;
  gpiod_line* fault = nullptr;
  Debouncer enable_db, declutter_db, day_night_db;
  bool declutter_last = false;
  bool heartbeat_level = false;
  bool active_low = false;
  explicit Impl(double debounce_s) : enable_db(debounce_s), declutter_db(debounce_s), day_night_db(debounce_s) {}
  ~Impl() {
    for (gpiod_line* l : {enable, declutter, day_night, heartbeat, fault}) {
      if (l) gpiod_line_release(l);
    }
    if (chip) gpiod_chip_close(chip);
  }
};

namespace {

Result<gpiod_line*> find_line(gpiod_chip* chip, const std::string& spec) {
  unsigned offset = 0;
  const auto r = std::from_chars(spec.data(), spec.data() + spec.size(), offset);
  gpiod_line* line = nullptr;
  if (r.ec == std::errc() && r.ptr == spec.data() + spec.size()) line = gpiod_chip_get_line(chip, offset);
  else line = gpiod_chip_find_line(chip, spec.c_str());
  if (!line) return make_error(ErrorCode::kConfig, "gpio: no line '" + spec + "' on chip " + gpiod_chip_name(chip));
  return line;
}

Result<gpiod_line*> request_input(gpiod_chip* chip, const std::string& spec, bool active_low) {
  auto line = find_line(chip, spec);
  if (!line) return line;
  const int flags = active_low ? GPIOD_LINE_REQUEST_FLAG_ACTIVE_LOW : 0;
  if (gpiod_line_request_input_flags(*line, "svs", flags) != 0) {
    return make_error(ErrorCode::kPlatform, "gpio: request input '" + spec + "': " + std::strerror(errno));
  }
  return line;
}

Result<gpiod_line*> request_output(gpiod_chip* chip, const std::string& spec) {
  auto line = find_line(chip, spec);
  if (!line) return line;
  if (gpiod_line_request_output(*line, "svs", 0) != 0) {
    return make_error(ErrorCode::kPlatform, "gpio: request output '" + spec + "': " + std::strerror(errno));
  }
  return line;
}

}  // namespace

Discretes::Discretes(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Discretes::~Discretes() = default;

Result<std::unique_ptr<Discretes>> Discretes::open(const DiscretesConfig& c) {
  auto impl = std::make_unique<Impl>(c.debounce_s);
  impl->active_low = c.active_low;
  impl->chip = gpiod_chip_open_lookup(c.chip.c_str());
  if (!impl->chip) return make_error(ErrorCode::kPlatform, "gpio: cannot open chip '" + c.chip + "': " + std::strerror(errno));
  struct In { const std::string& spec; gpiod_line** slot; };
  for (In in : {In{c.svs_enable_line, &impl->enable}, In{c.declutter_line, &impl->declutter}, In{c.day_night_line, &impl->day_night}}) {
    if (in.spec.empty()) continue;
    auto l = request_input(impl->chip, in.spec, c.active_low);
    if (!l) return l.error();
    *in.slot = *l;
  }
  for (In out : {In{c.heartbeat_line, &impl->heartbeat}, In{c.fault_line, &impl->fault}}) {
    if (out.spec.empty()) continue;
    auto l = request_output(impl->chip, out.spec);
    if (!l) return l.error();
    *out.slot = *l;
  }
  return std::unique_ptr<Discretes>(new Discretes(std::move(impl)));
}

Result<DiscreteInputs> Discretes::poll(TimePoint now) {
  DiscreteInputs in;
  auto read = [](gpiod_line* l, const char* what) -> Result<bool> {
    const int v = gpiod_line_get_value(l);
    if (v < 0) return make_error(ErrorCode::kPlatform, std::string("gpio: read ") + what + ": " + std::strerror(errno));
    return v == 1;
  };
  if (impl_->enable) {
    auto v = read(impl_->enable, "svs enable");
    if (!v) return v.error();
    in.svs_enable = impl_->enable_db.update(*v, now);
  }
  if (impl_->day_night) {
    auto v = read(impl_->day_night, "day/night");
    if (!v) return v.error();
    in.night = impl_->day_night_db.update(*v, now);
  }
  if (impl_->declutter) {
    auto v = read(impl_->declutter, "declutter");
    if (!v) return v.error();
    const bool pressed = impl_->declutter_db.update(*v, now);
    if (pressed && !impl_->declutter_last) in.declutter_steps = 1;
    impl_->declutter_last = pressed;
  }
  return in;
}

Status Discretes::frame_presented() {
  if (!impl_->heartbeat) return {};
  impl_->heartbeat_level = !impl_->heartbeat_level;
  if (gpiod_line_set_value(impl_->heartbeat, impl_->heartbeat_level ? 1 : 0) != 0) {
    return make_error(ErrorCode::kPlatform, std::string("gpio: heartbeat: ") + std::strerror(errno));
  }
  return {};
}

Status Discretes::set_fault(bool fault) {
  if (!impl_->fault) return {};
  if (gpiod_line_set_value(impl_->fault, fault ? 1 : 0) != 0) {
    return make_error(ErrorCode::kPlatform, std::string("gpio: fault: ") + std::strerror(errno));
  }
  return {};
}

bool Discretes::heartbeat_level() const { return impl_->heartbeat_level; }

}  // namespace svs::datalink
