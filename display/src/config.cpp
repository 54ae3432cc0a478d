#include "svs/display/config.h"

#include <charconv>
#include <fstream>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>
#include <type_traits>

#include <toml++/toml.h>

namespace svs::display {
namespace {

std::string format_double(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  std::string s = buf;
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";  // stay a TOML float
  return s;
}

std::string quote(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

bool parse_double(const std::string& text, double& v) {
  const char* b = text.data();
  const char* e = b + text.size();
  auto [p, ec] = std::from_chars(b, e, v);
  return ec == std::errc() && p == e && std::isfinite(v);
}

bool parse_int(const std::string& text, std::int64_t& v) {
  const char* b = text.data();
  const char* e = b + text.size();
  auto [p, ec] = std::from_chars(b, e, v);
  return ec == std::errc() && p == e;
}

// Where a field lives and what it is for; the value-specific builders below add
// the type, its parser and its serialiser.
ConfigField describe(std::string section, std::string key, std::string flag, std::string help,
                     ConfigField::Type type, std::string expected) {
  ConfigField f;
  f.section = std::move(section);
  f.key = std::move(key);
  f.flag = std::move(flag);
  f.help = std::move(help);
  f.type = type;
  f.expected = std::move(expected);
  return f;
}

// A numeric field (double or int64) checked against [lo, hi].
template <typename Value, typename Member>
ConfigField ranged(std::string section, std::string key, std::string flag, Value lo, Value hi,
                   std::string help, Member member) {
  constexpr bool kIsInteger = std::is_integral_v<Value>;
  auto shown = [](Value v) {
    if constexpr (kIsInteger) return std::to_string(v);
    else return format_double(v);
  };
  ConfigField f = describe(std::move(section), std::move(key), std::move(flag), std::move(help),
                           kIsInteger ? ConfigField::Type::kInteger : ConfigField::Type::kNumber,
                           std::string(kIsInteger ? "an integer" : "a number") + " in [" + shown(lo) +
                               ", " + shown(hi) + "]");
  f.set = [member, lo, hi](Config& cfg, const std::string& text, std::string& why) {
    Value v{};
    bool parsed = false;
    if constexpr (std::is_integral_v<Value>) parsed = parse_int(text, v);
    else parsed = parse_double(text, v);
    if (!parsed || v < lo || v > hi) {
      why = "got '" + text + "'";
      return false;
    }
    member(cfg) = v;
    return true;
  };
  f.get = [member, shown](const Config& cfg) { return shown(member(cfg)); };
  return f;
}

template <typename Member>
ConfigField number(std::string section, std::string key, std::string flag, double lo, double hi,
                   std::string help, Member member) {
  return ranged<double>(std::move(section), std::move(key), std::move(flag), lo, hi, std::move(help), member);
}

template <typename Member>
ConfigField integer(std::string section, std::string key, std::string flag, std::int64_t lo,
                    std::int64_t hi, std::string help, Member member) {
  return ranged<std::int64_t>(std::move(section), std::move(key), std::move(flag), lo, hi, std::move(help),
                              member);
}

template <typename Member>
ConfigField text(std::string section, std::string key, std::string flag, std::string help,
                 Member member) {
  ConfigField f = describe(std::move(section), std::move(key), std::move(flag), std::move(help),
                           ConfigField::Type::kString, "a string");
  f.set = [member](Config& cfg, const std::string& t, std::string&) {
    member(cfg) = t;
    return true;
  };
  f.get = [member](const Config& cfg) { return quote(member(cfg)); };
  return f;
}

template <typename Member>
ConfigField boolean(std::string section, std::string key, std::string flag, std::string help,
                    Member member) {
  ConfigField f = describe(std::move(section), std::move(key), std::move(flag), std::move(help),
                           ConfigField::Type::kBoolean, "true or false");
  f.set = [member](Config& cfg, const std::string& t, std::string& why) {
    if (t != "true" && t != "false") {
      why = "got '" + t + "'";
      return false;
    }
    member(cfg) = t == "true";
    return true;
  };
  f.get = [member](const Config& cfg) { return member(cfg) ? "true" : "false"; };
  return f;
}

std::vector<ConfigField> make_fields() {
  constexpr double kMaxAltFt = 60000.0;
  std::vector<ConfigField> f;
  f.push_back(text("terrain", "dem", "dem", "DEM file (.hgt or GeoTIFF); empty = built-in procedural terrain",
                   [](auto& c) -> auto& { return c.terrain.dem; }));
  f.push_back(text("terrain", "geoid", "geoid", "GeographicLib geoid .pgm (e.g. egm96-5.pgm); empty = none",
                   [](auto& c) -> auto& { return c.terrain.geoid; }));
  f.push_back(number("terrain", "radius_m", "radius", 1000.0, 300000.0, "half side of the meshed window, metres",
                     [](auto& c) -> auto& { return c.terrain.radius_m; }));
  f.push_back(integer("terrain", "max_triangles", "max-triangles", 2, 50000000, "terrain mesh triangle budget",
                      [](auto& c) -> auto& { return c.terrain.max_triangles; }));
  f.push_back(integer("terrain", "procedural_seed", "seed", 0, 4294967295, "seed of the built-in terrain",
                      [](auto& c) -> auto& { return c.terrain.procedural_seed; }));
  f.push_back(number("camera", "lat_deg", "lat", -90.0, 90.0, "latitude, degrees north",
                     [](auto& c) -> auto& { return c.camera.lat_deg; }));
  f.push_back(number("camera", "lon_deg", "lon", -180.0, 180.0, "longitude, degrees east",
                     [](auto& c) -> auto& { return c.camera.lon_deg; }));
  f.push_back(number("camera", "alt_ft", "alt-ft", -1500.0, kMaxAltFt, "altitude, feet MSL",
                     [](auto& c) -> auto& { return c.camera.altitude_ft_msl; }));
  f.push_back(number("camera", "heading_deg", "heading", -360.0, 360.0, "true heading, degrees",
                     [](auto& c) -> auto& { return c.camera.heading_deg; }));
  f.push_back(number("camera", "pitch_deg", "pitch", -90.0, 90.0, "pitch, degrees nose up",
                     [](auto& c) -> auto& { return c.camera.pitch_deg; }));
  f.push_back(number("camera", "roll_deg", "roll", -180.0, 180.0, "roll, degrees right wing down",
                     [](auto& c) -> auto& { return c.camera.roll_deg; }));
  f.push_back(integer("view", "width_px", "", 16, 8192, "image width, pixels",
                      [](auto& c) -> auto& { return c.view.width_px; }));
  f.push_back(integer("view", "height_px", "", 16, 8192, "image height, pixels",
                      [](auto& c) -> auto& { return c.view.height_px; }));
  f.push_back(number("view", "hfov_deg", "hfov", 10.0, 150.0, "horizontal field of view, degrees",
                     [](auto& c) -> auto& { return c.view.horizontal_fov_deg; }));
  f.push_back(number("sun", "azimuth_deg", "sun-azimuth", -360.0, 360.0, "sun azimuth from north, degrees",
                     [](auto& c) -> auto& { return c.sun.azimuth_deg; }));
  f.push_back(number("sun", "elevation_deg", "sun-elevation", -90.0, 90.0, "sun elevation, degrees",
                     [](auto& c) -> auto& { return c.sun.elevation_deg; }));
  f.push_back(number("sun", "ambient", "ambient", 0.0, 1.0, "ambient light fraction",
                     [](auto& c) -> auto& { return c.sun.ambient; }));
  f.push_back(number("run", "rate_hz", "rate", 1.0, 240.0, "fixed frame rate, Hz",
                     [](auto& c) -> auto& { return c.run.rate_hz; }));
  f.push_back(integer("run", "frames", "frames", 1, 100000000, "frames to run",
                      [](auto& c) -> auto& { return c.run.frames; }));
  f.push_back(boolean("run", "window", "", "show an X11 window instead of headless",
                      [](auto& c) -> auto& { return c.run.window; }));
  f.push_back(text("run", "output_dir", "out-dir", "folder for captured frames and timing JSON",
                   [](auto& c) -> auto& { return c.run.output_dir; }));
  f.push_back(integer("run", "capture_every", "capture-every", 0, 100000000, "write every Nth frame as PNG (0 = none)",
                      [](auto& c) -> auto& { return c.run.capture_every; }));
  f.push_back(text("run", "timing_json", "timing-json", "timing file name inside output_dir",
                   [](auto& c) -> auto& { return c.run.timing_json; }));
  f.push_back(boolean("run", "scripted_flight", "", "fly the built-in scripted path (false: hold the camera pose)",
                      [](auto& c) -> auto& { return c.run.scripted_flight; }));
  f.push_back(text("render", "output", "output", "image written by `svs render`",
                   [](auto& c) -> auto& { return c.render_output; }));
  return f;
}

std::string node_text(const toml::node& node, bool& ok) {
  ok = true;
  if (auto s = node.value<std::string>(); s && node.is_string()) return *s;
  if (node.is_integer()) return std::to_string(*node.value<std::int64_t>());
  if (node.is_floating_point()) {
    std::ostringstream os;
    os.precision(17);
    os << *node.value<double>();
    return os.str();
  }
  if (node.is_boolean()) return *node.value<bool>() ? "true" : "false";
  ok = false;
  return {};
}

bool type_matches(const ConfigField& field, const toml::node& node) {
  switch (field.type) {
    case ConfigField::Type::kString: return node.is_string();
    case ConfigField::Type::kBoolean: return node.is_boolean();
    case ConfigField::Type::kInteger: return node.is_integer();
    case ConfigField::Type::kNumber: return node.is_number();
  }
  return false;
}

}  // namespace

const std::vector<ConfigField>& config_fields() {
  static const std::vector<ConfigField> fields = make_fields();
  return fields;
}

Status load_config_text(const std::string& text, const std::string& name, Config& cfg) {
  toml::table root;
  try {
    root = toml::parse(text, name);
  } catch (const toml::parse_error& e) {
    const auto& where = e.source().begin;
    return make_error(ErrorCode::kConfig, name + ":" + std::to_string(where.line) + ":" +
                                              std::to_string(where.column) + ": " +
                                              std::string(e.description()));
  }
  Config next = cfg;
  for (const auto& [section_key, section_node] : root) {
    const std::string section(section_key.str());
    const auto* table = section_node.as_table();
    if (table == nullptr) {
      return make_error(ErrorCode::kConfig, name + ": top-level key '" + section +
                                                "' is not a table; expected one of [terrain] [camera] "
                                                "[view] [sun] [run] [render]");
    }
    for (const auto& [key_key, node] : *table) {
      const std::string key(key_key.str());
      const ConfigField* field = nullptr;
      for (const auto& f : config_fields()) {
        if (f.section == section && f.key == key) field = &f;
      }
      if (field == nullptr) {
        return make_error(ErrorCode::kConfig, name + ": unknown key '" + section + "." + key + "'");
      }
      bool ok = false;
      const std::string value = node_text(node, ok);
      std::string why;
      if (!ok || !type_matches(*field, node) || !field->set(next, value, why)) {
        return make_error(ErrorCode::kConfig, name + ": " + section + "." + key + ": expected " +
                                                  field->expected + (why.empty() ? "" : ", " + why));
      }
    }
  }
  cfg = next;
  return {};
}

Status load_config_file(const std::string& path, Config& cfg) {
  std::ifstream in(path);
  if (!in) return make_error(ErrorCode::kIo, "cannot read config file " + path);
  std::ostringstream ss;
  ss << in.rdbuf();
  return load_config_text(ss.str(), path, cfg);
}

Status set_config_value(Config& cfg, const std::string& name, const std::string& value) {
  for (const auto& f : config_fields()) {
    if (name == f.section + "." + f.key || (!f.flag.empty() && name == f.flag)) {
      std::string why;
      if (!f.set(cfg, value, why)) {
        const std::string shown = f.flag.empty() ? f.section + "." + f.key : "--" + f.flag;
        return make_error(ErrorCode::kConfig, shown + ": expected " + f.expected + ", " + why);
      }
      return {};
    }
  }
  return make_error(ErrorCode::kConfig, "unknown option '" + name + "'");
}

std::string config_to_toml(const Config& cfg) {
  std::string out = "# SVS configuration (docs/config.md)\n";
  std::string section;
  for (const auto& f : config_fields()) {
    if (f.section != section) {
      section = f.section;
      out += "\n[" + section + "]\n";
    }
    out += f.key + " = " + f.get(cfg) + "  # " + f.help + "\n";
  }
  return out;
}

}  // namespace svs::display
