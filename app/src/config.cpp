#include "svs/app/config.h"

#include <algorithm>
#include <charconv>
#include <fstream>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>
#include <type_traits>

#include <toml++/toml.h>

#include "svs/app/datalink_options.h"
#include "svs/datalink/protocol.h"

namespace svs::app {

// Moved from display/ with the program: the renderer's vocabulary unqualified.
using namespace svs::display;  // NOLINT(google-build-using-namespace)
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

// One of a fixed set of names, mapped to an enum.
template <typename Enum, typename Member>
ConfigField choice(std::string section, std::string key, std::string flag, std::string help,
                   std::vector<std::pair<std::string, Enum>> names, Member member) {
  std::string expected = "one of";
  for (const auto& [name, value] : names) expected += " \"" + name + "\"";
  ConfigField f = describe(std::move(section), std::move(key), std::move(flag), std::move(help),
                           ConfigField::Type::kChoice, expected);
  f.set = [member, names](Config& cfg, const std::string& t, std::string& why) {
    for (const auto& [name, value] : names) {
      if (t == name) {
        member(cfg) = value;
        return true;
      }
    }
    why = "got '" + t + "'";
    return false;
  };
  f.get = [member, names](const Config& cfg) {
    for (const auto& [name, value] : names) {
      if (member(cfg) == value) return quote(name);
    }
    return quote("?");
  };
  return f;
}

std::vector<std::string> split_list(const std::string& text) {
  std::vector<std::string> items;
  std::string item;
  std::istringstream in(text);
  while (std::getline(in, item, ',')) {
    const auto b = item.find_first_not_of(" \t"), e = item.find_last_not_of(" \t");
    items.push_back(b == std::string::npos ? "" : item.substr(b, e - b + 1));
  }
  return items;
}

// An RGB colour: TOML [r, g, b] or "r,g,b" on the command line, each in [0, 1].
template <typename Member>
ConfigField colour(std::string section, std::string key, std::string flag, std::string help, Member member) {
  ConfigField f = describe(std::move(section), std::move(key), std::move(flag), std::move(help),
                           ConfigField::Type::kColour, "three numbers in [0, 1], e.g. [1.0, 0.5, 0.0]");
  f.set = [member](Config& cfg, const std::string& t, std::string& why) {
    const auto items = split_list(t);
    Rgb rgb{};
    bool ok = items.size() == 3;
    for (std::size_t i = 0; ok && i < 3; ++i) {
      double v = 0.0;
      ok = parse_double(items[i], v) && v >= 0.0 && v <= 1.0;
      rgb[i] = static_cast<float>(v);
    }
    if (!ok) {
      why = "got '" + t + "'";
      return false;
    }
    member(cfg) = rgb;
    return true;
  };
  f.get = [member](const Config& cfg) {
    const Rgb& c = member(cfg);
    return "[" + format_double(c[0]) + ", " + format_double(c[1]) + ", " + format_double(c[2]) + "]";
  };
  return f;
}

// Every name the datalink's protocol table accepts for UDP (can = false) or CAN endpoints.
std::vector<std::string> protocol_names_for(bool can) {
  std::vector<std::string> out;
  for (const datalink::ProtocolName& n : datalink::protocol_names()) {
    if (datalink::is_can(n.protocol) == can) out.emplace_back(n.name);
  }
  return out;
}

// [datalink] udp / can: "PROTO:WHERE" items with a known protocol and a non-empty WHERE.
template <typename Member>
ConfigField endpoint_list(const std::string& key, const std::string& help, std::vector<std::string> protocols,
                          Member member) {
  std::string expected = "a list of PROTO:" + std::string(key == "udp" ? "PORT" : "IFACE") + " with PROTO one of";
  for (const auto& p : protocols) expected += " " + p;
  ConfigField f = describe("datalink", key, key, help, ConfigField::Type::kStringList, expected);
  f.set = [member, protocols](Config& cfg, const std::string& t, std::string& why) {
    const auto items = split_list(t);
    for (const auto& item : items) {
      const auto colon = item.find(':');
      const bool known = colon != std::string::npos &&
                         std::find(protocols.begin(), protocols.end(), item.substr(0, colon)) != protocols.end();
      if (!known || colon + 1 >= item.size()) {
        why = "got '" + item + "'";
        return false;
      }
    }
    member(cfg) = items;
    return true;
  };
  f.get = [member](const Config& cfg) {
    std::string out = "[";
    const auto& items = member(const_cast<Config&>(cfg));
    for (std::size_t i = 0; i < items.size(); ++i) out += (i ? ", " : "") + quote(items[i]);
    return out + "]";
  };
  return f;
}

// A freshness limit in seconds that may be left to the derived rule: 0 = unset.
template <typename Member>
ConfigField optional_limit(std::string section, std::string key, std::string help, Member member) {
  ConfigField f = describe(std::move(section), std::move(key), "", std::move(help), ConfigField::Type::kNumber,
                           "seconds, a number in [0, 3600] (0 = the derived limit)");
  f.set = [member](Config& cfg, const std::string& text, std::string& why) {
    double v = 0.0;
    if (!parse_double(text, v) || v < 0.0 || v > 3600.0) {
      why = "got '" + text + "'";
      return false;
    }
    member(cfg) = v > 0.0 ? std::optional<double>(v) : std::nullopt;
    return true;
  };
  f.get = [member](const Config& cfg) { return format_double(member(cfg).value_or(0.0)); };
  return f;
}

// [datalink.freshness] and its per-source / per-value tables (FreshnessLimits).
void add_freshness_fields(std::vector<ConfigField>& f) {
  auto fr = [](auto& c) -> auto& { return c.datalink.freshness; };
  f.push_back(number("datalink.freshness", "periods", "", 1.0, 100.0,
                     "a valid value is held, then stale after this many of its periods (nominal or as received) ...",
                     [fr](auto& c) -> auto& { return fr(c).periods; }));
  f.push_back(number("datalink.freshness", "allowance_s", "", 0.0, 60.0, "... plus this many seconds (scheduling jitter)",
                     [fr](auto& c) -> auto& { return fr(c).allowance_s; }));
  for (const datalink::ProtocolInfo& p : datalink::protocols()) {
    const std::size_t i = static_cast<std::size_t>(p.protocol);
    f.push_back(optional_limit("datalink.freshness.sources", std::string(p.name),
                               "stale limit of every value from a " + std::string(p.name) + " source",
                               [fr, i](auto& c) -> auto& { return fr(c).protocol_limit_s[i]; }));
  }
  for (std::size_t i = 0; i < datalink::kValueCount; ++i) {
    const auto& info = datalink::value_info(datalink::value_at(i));
    f.push_back(optional_limit("datalink.freshness.values", std::string(info.name),
                               "stale limit of " + std::string(info.name) + " from any source (wins over sources)",
                               [fr, i](auto& c) -> auto& { return fr(c).limit_s[i]; }));
  }
}

// A list of distinct names from `known`, in order (the pass order, the degrade steps).
template <typename Member>
ConfigField name_list(std::string section, std::string key, std::string flag, std::string help, std::string expected,
                      const std::vector<std::string>& known, Member member) {
  for (const auto& n : known) expected += " \"" + n + "\"";
  ConfigField f = describe(std::move(section), std::move(key), std::move(flag), std::move(help),
                           ConfigField::Type::kStringList, expected);
  f.set = [known, member](Config& cfg, const std::string& t, std::string& why) {
    const auto items = split_list(t);
    for (std::size_t i = 0; i < items.size(); ++i) {
      const auto before = items.begin() + static_cast<std::ptrdiff_t>(i);
      if (std::find(known.begin(), known.end(), items[i]) == known.end() || std::find(items.begin(), before, items[i]) != before) {
        why = "got '" + items[i] + "'";
        return false;
      }
    }
    member(cfg) = items;
    return true;
  };
  f.get = [member](const Config& cfg) {
    const std::vector<std::string>& items = member(cfg);
    std::string out = "[";
    for (std::size_t i = 0; i < items.size(); ++i) out += (i ? ", " : "") + quote(items[i]);
    return out + "]";
  };
  return f;
}

// The post-processing order: names from post_pass_names(), each at most once, "shading" first.
ConfigField pass_order() {
  ConfigField f = name_list("passes", "order", "passes", "post-processing passes in order (absent = not run)",
                            "a list of distinct pass names starting with \"shading\", from", post_pass_names(),
                            [](auto& c) -> auto& { return c.render.order; });
  f.set = [names = f.set](Config& cfg, const std::string& t, std::string& why) {
    const auto items = split_list(t);
    if (items.empty() || items.front() != "shading") {
      why = "got '" + t + "'";
      return false;
    }
    return names(cfg, t, why);
  };
  return f;
}

void add_render_fields(std::vector<ConfigField>& f) {
  // [shading]
  f.push_back(boolean("shading", "enabled", "", "local illumination (false: unlit colour)",
                      [](auto& c) -> auto& { return c.render.shading.enabled; }));
  f.push_back(choice<ShadingModel>("shading", "model", "shading", "illumination model",
                                   {{"lambert", ShadingModel::kLambert}, {"phong", ShadingModel::kPhong}},
                                   [](auto& c) -> auto& { return c.render.shading.model; }));
  f.push_back(number("shading", "ambient", "ambient", 0.0, 1.0, "ambient light fraction",
                     [](auto& c) -> auto& { return c.render.shading.ambient; }));
  f.push_back(boolean("shading", "ambient_occlusion", "", "ambient occlusion from horizon angles",
                      [](auto& c) -> auto& { return c.render.shading.ambient_occlusion; }));
  f.push_back(number("shading", "ao_strength", "", 0.0, 1.0, "ambient occlusion strength",
                     [](auto& c) -> auto& { return c.render.shading.ao_strength; }));
  f.push_back(boolean("shading", "shadows", "", "sun shadows from horizon angles",
                      [](auto& c) -> auto& { return c.render.shading.shadows; }));
  f.push_back(number("shading", "shadow_strength", "", 0.0, 1.0, "1 = shadowed terrain gets ambient light only",
                     [](auto& c) -> auto& { return c.render.shading.shadow_strength; }));
  f.push_back(number("shading", "specular", "", 0.0, 1.0, "Phong specular weight",
                     [](auto& c) -> auto& { return c.render.shading.specular; }));
  f.push_back(number("shading", "shininess", "", 1.0, 512.0, "Phong exponent",
                     [](auto& c) -> auto& { return c.render.shading.shininess; }));
  // [colouring]
  f.push_back(choice<ColourScheme>("colouring", "scheme", "colouring", "terrain colour scheme",
                                   {{"hypsometric", ColourScheme::kHypsometric},
                                    {"natural", ColourScheme::kNatural},
                                    {"relative_altitude", ColourScheme::kRelativeAltitude}},
                                   [](auto& c) -> auto& { return c.render.colouring.scheme; }));
  f.push_back(number("colouring", "red_below_ft", "", 0.0, 10000.0, "red: terrain above or within this below the aircraft",
                     [](auto& c) -> auto& { return c.render.colouring.red_below_ft; }));
  f.push_back(number("colouring", "yellow_below_ft", "", 0.0, 20000.0, "yellow: terrain down to this below the aircraft",
                     [](auto& c) -> auto& { return c.render.colouring.yellow_below_ft; }));
  // [edges]
  f.push_back(boolean("edges", "enabled", "", "edge enhancement pass",
                      [](auto& c) -> auto& { return c.render.edges.enabled; }));
  f.push_back(boolean("edges", "silhouettes", "", "silhouettes from depth discontinuities (3x3)",
                      [](auto& c) -> auto& { return c.render.edges.silhouettes; }));
  f.push_back(number("edges", "silhouette_threshold", "", 0.0, 10.0, "relative depth jump that makes a silhouette",
                     [](auto& c) -> auto& { return c.render.edges.silhouette_threshold; }));
  f.push_back(colour("edges", "silhouette_colour", "", "silhouette line colour",
                     [](auto& c) -> auto& { return c.render.edges.silhouette_colour; }));
  f.push_back(number("edges", "silhouette_width_px", "", 0.5, 8.0, "silhouette width, pixels",
                     [](auto& c) -> auto& { return c.render.edges.silhouette_width_px; }));
  f.push_back(boolean("edges", "ridges", "", "ridge and valley lines from curvature",
                      [](auto& c) -> auto& { return c.render.edges.ridges; }));
  f.push_back(number("edges", "ridge_threshold", "", 0.0, 4.0, "curvature (normal change) that makes a ridge/valley line",
                     [](auto& c) -> auto& { return c.render.edges.ridge_threshold; }));
  f.push_back(colour("edges", "ridge_colour", "", "ridge line colour",
                     [](auto& c) -> auto& { return c.render.edges.ridge_colour; }));
  f.push_back(colour("edges", "valley_colour", "", "valley line colour",
                     [](auto& c) -> auto& { return c.render.edges.valley_colour; }));
  f.push_back(number("edges", "ridge_width_px", "", 0.5, 8.0, "ridge/valley sampling width, pixels",
                     [](auto& c) -> auto& { return c.render.edges.ridge_width_px; }));
  f.push_back(boolean("edges", "suggestive_contours", "", "suggestive contours (image-space minima of n.v)",
                      [](auto& c) -> auto& { return c.render.edges.suggestive_contours; }));
  f.push_back(number("edges", "contour_threshold", "", 0.0, 1.0, "n.v below which a minimum draws a contour",
                     [](auto& c) -> auto& { return c.render.edges.contour_threshold; }));
  f.push_back(colour("edges", "contour_colour", "", "suggestive contour colour",
                     [](auto& c) -> auto& { return c.render.edges.contour_colour; }));
  f.push_back(number("edges", "contour_width_px", "", 0.5, 8.0, "contour sampling width, pixels",
                     [](auto& c) -> auto& { return c.render.edges.contour_width_px; }));
  f.push_back(number("edges", "opacity", "", 0.0, 1.0, "line opacity",
                     [](auto& c) -> auto& { return c.render.edges.opacity; }));
  f.push_back(number("edges", "fade_distance_m", "", 100.0, 1.0e6, "lines fade out towards this distance",
                     [](auto& c) -> auto& { return c.render.edges.fade_distance_m; }));
  // [grid]
  f.push_back(boolean("grid", "enabled", "", "geo-referenced grid",
                      [](auto& c) -> auto& { return c.render.grid.enabled; }));
  f.push_back(boolean("grid", "arc_minutes", "", "grid in arc-minutes of lat/lon (false: metres)",
                      [](auto& c) -> auto& { return c.render.grid.arc_minutes; }));
  f.push_back(number("grid", "spacing_m", "", 10.0, 1.0e6, "grid spacing, metres",
                     [](auto& c) -> auto& { return c.render.grid.spacing_m; }));
  f.push_back(number("grid", "spacing_arcmin", "", 0.05, 600.0, "grid spacing, arc-minutes",
                     [](auto& c) -> auto& { return c.render.grid.spacing_arcmin; }));
  f.push_back(number("grid", "width_px", "", 0.25, 8.0, "line width, pixels",
                     [](auto& c) -> auto& { return c.render.grid.width_px; }));
  f.push_back(colour("grid", "colour", "", "line colour",
                     [](auto& c) -> auto& { return c.render.grid.colour; }));
  f.push_back(number("grid", "opacity", "", 0.0, 1.0, "line opacity",
                     [](auto& c) -> auto& { return c.render.grid.opacity; }));
  f.push_back(number("grid", "fade_distance_m", "", 100.0, 1.0e6, "lines fade out towards this distance",
                     [](auto& c) -> auto& { return c.render.grid.fade_distance_m; }));
  // [fog]
  f.push_back(boolean("fog", "enabled", "", "exponential height fog",
                      [](auto& c) -> auto& { return c.render.fog.enabled; }));
  f.push_back(number("fog", "density_per_km", "", 0.0, 10.0, "extinction at sea level, per km",
                     [](auto& c) -> auto& { return c.render.fog.density_per_km; }));
  f.push_back(number("fog", "height_falloff_per_km", "", 0.001, 10.0, "density falls by e per 1/this km of height",
                     [](auto& c) -> auto& { return c.render.fog.height_falloff_per_km; }));
  f.push_back(colour("fog", "colour", "", "fog colour",
                     [](auto& c) -> auto& { return c.render.fog.colour; }));
  // [aerial]
  f.push_back(boolean("aerial", "enabled", "", "aerial perspective and physical sky",
                      [](auto& c) -> auto& { return c.render.aerial.enabled; }));
  f.push_back(number("aerial", "turbidity", "", 0.0, 20.0, "haze (Mie) multiplier, 1 = clear air",
                     [](auto& c) -> auto& { return c.render.aerial.turbidity; }));
  f.push_back(number("aerial", "sun_intensity", "", 0.0, 1000.0, "sun irradiance scale",
                     [](auto& c) -> auto& { return c.render.aerial.sun_intensity; }));
  f.push_back(number("aerial", "exposure", "", 0.0, 100.0, "tone-mapping exposure",
                     [](auto& c) -> auto& { return c.render.aerial.exposure; }));
  // [dof]
  f.push_back(boolean("dof", "enabled", "", "depth of field",
                      [](auto& c) -> auto& { return c.render.dof.enabled; }));
  f.push_back(number("dof", "focus_distance_m", "", 1.0, 1.0e6, "focus distance, metres",
                     [](auto& c) -> auto& { return c.render.dof.focus_distance_m; }));
  f.push_back(number("dof", "focus_range_m", "", 0.0, 1.0e6, "sharp within this of the focus distance",
                     [](auto& c) -> auto& { return c.render.dof.focus_range_m; }));
  f.push_back(number("dof", "max_blur_px", "", 0.0, 32.0, "largest blur radius, pixels",
                     [](auto& c) -> auto& { return c.render.dof.max_blur_px; }));
  // [volumetric]
  f.push_back(boolean("volumetric", "enabled", "", "volumetric light (light shafts, shadows in the air)",
                      [](auto& c) -> auto& { return c.render.volumetric.enabled; }));
  f.push_back(number("volumetric", "strength", "", 0.0, 1.0, "effect strength",
                     [](auto& c) -> auto& { return c.render.volumetric.strength; }));
  f.push_back(ranged<std::int64_t>("volumetric", "samples", "", 4, 128, "samples towards the sun",
                                   [](auto& c) -> auto& { return c.render.volumetric.samples; }));
  f.push_back(number("volumetric", "decay", "", 0.5, 1.0, "per-sample weight decay",
                     [](auto& c) -> auto& { return c.render.volumetric.decay; }));
  // [datalink]
  f.push_back(endpoint_list("udp", "PROTO:PORT receive endpoints, e.g. [\"xplane:49003\", \"gdl90:4000\"] (svs run; empty = no datalink)",
                            protocol_names_for(false), [](auto& c) -> auto& { return c.datalink.udp; }));
  f.push_back(endpoint_list("can", "PROTO:IFACE SocketCAN endpoints, e.g. [\"canaerospace:can0\"]",
                            protocol_names_for(true), [](auto& c) -> auto& { return c.datalink.can; }));
  f.push_back(text("datalink", "bind", "bind", "local address of the UDP endpoints (:: = all IPv6 and IPv4)",
                   [](auto& c) -> auto& { return c.datalink.bind; }));
  {
    ConfigField x = text("datalink", "xplane_address", "xplane-address",
                         "HOST:PORT where X-Plane receives (its UDP port, 49000): xplane-rref endpoints subscribe there",
                         [](auto& c) -> auto& { return c.datalink.xplane_address; });
    x.expected = "HOST:PORT with a numeric IPv4/IPv6 address, e.g. \"192.168.1.20:49000\" or \"[::1]:49000\"";
    const auto store = x.set;
    x.set = [store](Config& cfg, const std::string& t, std::string& why) {
      if (auto peer = parse_peer(t); !peer) {
        why = peer.error().message;
        return false;
      }
      return store(cfg, t, why);
    };
    f.push_back(std::move(x));
  }
  f.push_back(number("datalink", "heading_alignment_deg", "heading-alignment", -180.0, 180.0,
                     "the AHRS installation's heading correction, degrees added to every received heading (0: aligned)",
                     [](auto& c) -> auto& { return c.datalink.heading_alignment_deg; }));
  add_freshness_fields(f);
  // [discretes]
  f.push_back(boolean("discretes", "enabled", "", "use GPIO discretes (libgpiod)",
                      [](auto& c) -> auto& { return c.discretes.enabled; }));
  f.push_back(text("discretes", "chip", "gpio-chip", "GPIO chip: name, /dev path, label or number",
                   [](auto& c) -> auto& { return c.discretes.chip; }));
  f.push_back(text("discretes", "heartbeat_line", "heartbeat-line", "output toggled once per presented frame",
                   [](auto& c) -> auto& { return c.discretes.heartbeat_line; }));
  f.push_back(text("discretes", "fault_line", "fault-line", "output set while the display is degraded",
                   [](auto& c) -> auto& { return c.discretes.fault_line; }));
  f.push_back(text("discretes", "svs_enable_line", "", "input: low removes the synthetic terrain",
                   [](auto& c) -> auto& { return c.discretes.svs_enable_line; }));
  f.push_back(text("discretes", "declutter_line", "", "input: declutter step",
                   [](auto& c) -> auto& { return c.discretes.declutter_line; }));
  f.push_back(text("discretes", "day_night_line", "", "input: night",
                   [](auto& c) -> auto& { return c.discretes.day_night_line; }));
  f.push_back(number("discretes", "debounce_s", "", 0.0, 1.0, "input debounce, seconds",
                     [](auto& c) -> auto& { return c.discretes.debounce_s; }));
  f.push_back(boolean("discretes", "active_low", "", "inputs are active low",
                      [](auto& c) -> auto& { return c.discretes.active_low; }));
  // [passes]
  f.push_back(pass_order());
  f.push_back(boolean("passes", "profile", "", "time every pass (glFinish after each)",
                      [](auto& c) -> auto& { return c.render.profile_passes; }));
  f.push_back(boolean("passes", "fuse", "", "run consecutive pointwise passes as one generated shader (same image, faster)",
                      [](auto& c) -> auto& { return c.render.fuse_passes; }));
  f.push_back(choice<FramePath>("passes", "frame", "",
                                "forward: the terrain shades itself, lean targets, dynamic resolution; deferred: the "
                                "G-buffer and the post chain at full size (depth of field and volumetric light need it "
                                "and switch to it)",
                                {{"forward", FramePath::kForward}, {"deferred", FramePath::kDeferred}},
                                [](auto& c) -> auto& { return c.render.frame; }));
  f.push_back(number("passes", "upscale_sharpness", "", 0.0, 1.0,
                     "unsharp mask of the forward frame's upscale when the scene is drawn below the output size",
                     [](auto& c) -> auto& { return c.render.upscale_sharpness; }));
}

// [weather]: the weather layers (docs/rendering.md "Weather").
void add_weather_fields(std::vector<ConfigField>& f) {
  auto w = [](auto& c) -> auto& { return c.render.weather; };
  f.push_back(text("weather", "file", "weather", "weather to show: a .svwx file from `svs weather` (render, run, gallery)",
                   [](auto& c) -> auto& { return c.weather_file; }));
  f.push_back(text("weather", "uat_file", "uat",
                   "a dump978 or Stratux capture (.txt or .txt.gz): its FIS-B NEXRAD blocks drawn as the weather, around the "
                   "camera (render, gallery: all of it; run: replayed as a live receiver, paced by the capture's times)",
                   [](auto& c) -> auto& { return c.uat_file; }));
  f.push_back(number("weather", "uat_rate_hz", "uat-rate", 0.001, 100000.0,
                     "svs run --uat: uplinks per second for a capture without reception times (UAT sends one a second)",
                     [](auto& c) -> auto& { return c.uat_rate_hz; }));
  f.push_back(boolean("weather", "enabled", "", "weather layers (drawn once weather data is set)",
                      [w](auto& c) -> auto& { return w(c).enabled; }));
  f.push_back(boolean("weather", "intrinsic", "", "colour the terrain by the weather value",
                      [w](auto& c) -> auto& { return w(c).intrinsic; }));
  f.push_back(choice<WeatherQuantity>("weather", "quantity", "", "value coloured into the terrain",
                                      {{"reflectivity", WeatherQuantity::kReflectivity},
                                       {"wind_speed", WeatherQuantity::kWindSpeed},
                                       {"turbulence", WeatherQuantity::kTurbulence}},
                                      [w](auto& c) -> auto& { return w(c).quantity; }));
  f.push_back(choice<WeatherSlice>("weather", "slice", "", "which value of a column: its maximum or the aircraft's layer",
                                   {{"column_max", WeatherSlice::kColumnMax},
                                    {"aircraft_altitude", WeatherSlice::kAircraftAltitude}},
                                   [w](auto& c) -> auto& { return w(c).slice; }));
  f.push_back(choice<WeatherBlend>("weather", "blend", "", "shaded: data colour under the terrain's light; multiply; mix",
                                   {{"shaded", WeatherBlend::kShaded}, {"multiply", WeatherBlend::kMultiply},
                                    {"mix", WeatherBlend::kMix}},
                                   [w](auto& c) -> auto& { return w(c).blend; }));
  f.push_back(number("weather", "opacity", "", 0.0, 1.0, "weight of the data colour",
                     [w](auto& c) -> auto& { return w(c).opacity; }));
  f.push_back(boolean("weather", "wind_glyphs", "", "3D wind arrows (direction, length and colour by speed)",
                      [w](auto& c) -> auto& { return w(c).wind_glyphs; }));
  f.push_back(integer("weather", "max_glyphs", "", 0, 100000, "arrows per frame at most (thinned evenly beyond)",
                      [w](auto& c) -> auto& { return w(c).max_glyphs; }));
  f.push_back(number("weather", "glyph_spacing_m", "", 100.0, 100000.0, "arrows at least this far apart",
                     [w](auto& c) -> auto& { return w(c).glyph_spacing_m; }));
  f.push_back(number("weather", "glyph_range_m", "", 1000.0, 300000.0, "no arrows farther than this",
                     [w](auto& c) -> auto& { return w(c).glyph_range_m; }));
  f.push_back(number("weather", "glyph_min_ft", "", -2000.0, 60000.0, "lowest layer (middle altitude) with arrows",
                     [w](auto& c) -> auto& { return w(c).glyph_min_ft; }));
  f.push_back(number("weather", "glyph_max_ft", "", -2000.0, 60000.0, "highest layer (middle altitude) with arrows",
                     [w](auto& c) -> auto& { return w(c).glyph_max_ft; }));
  f.push_back(number("weather", "glyph_m_per_kt", "", 1.0, 1000.0, "arrow length per knot, metres",
                     [w](auto& c) -> auto& { return w(c).glyph_m_per_kt; }));
  f.push_back(number("weather", "wind_scale_max_kt", "", 10.0, 400.0, "wind speed at the red end of the scale",
                     [w](auto& c) -> auto& { return w(c).wind_scale_max_kt; }));
  f.push_back(boolean("weather", "cells", "", "hazard (storm) cells as volumes with outlines",
                      [w](auto& c) -> auto& { return w(c).cells; }));
  f.push_back(number("weather", "cell_opacity", "", 0.0, 1.0, "opacity of the cells' walls",
                     [w](auto& c) -> auto& { return w(c).cell_opacity; }));
  f.push_back(boolean("weather", "highlight", "", "hazards in the hazard colour, everything else de-emphasised",
                      [w](auto& c) -> auto& { return w(c).highlight; }));
  f.push_back(number("weather", "hazard_dbz", "", 0.0, 90.0, "hazard: reflectivity at or above this",
                     [w](auto& c) -> auto& { return w(c).hazard_dbz; }));
  f.push_back(number("weather", "hazard_wind_kt", "", 0.0, 400.0, "hazard: wind at or above this (arrows; terrain when quantity = wind_speed)",
                     [w](auto& c) -> auto& { return w(c).hazard_wind_kt; }));
  f.push_back(boolean("weather", "hazard_growing", "", "hazard: cells whose trend is growing",
                      [w](auto& c) -> auto& { return w(c).hazard_growing; }));
  f.push_back(colour("weather", "hazard_colour", "", "the hazard colour",
                     [w](auto& c) -> auto& { return w(c).hazard_colour; }));
  f.push_back(number("weather", "deemphasis", "", 0.0, 1.0, "how far everything else is greyed and dimmed",
                     [w](auto& c) -> auto& { return w(c).deemphasis; }));
  f.push_back(boolean("weather", "lens", "", "magnifying lens over the image",
                      [w](auto& c) -> auto& { return w(c).lens; }));
  f.push_back(number("weather", "lens_x", "", 0.0, 1.0, "lens centre, fraction of the width from the left",
                     [w](auto& c) -> auto& { return w(c).lens_x; }));
  f.push_back(number("weather", "lens_y", "", 0.0, 1.0, "lens centre, fraction of the height from the top",
                     [w](auto& c) -> auto& { return w(c).lens_y; }));
  f.push_back(number("weather", "lens_radius", "", 0.02, 0.5, "lens radius, fraction of the image height",
                     [w](auto& c) -> auto& { return w(c).lens_radius; }));
  f.push_back(number("weather", "lens_zoom", "", 1.0, 16.0, "lens magnification",
                     [w](auto& c) -> auto& { return w(c).lens_zoom; }));
  f.push_back(boolean("weather", "legend", "", "a legend per active colour scale",
                      [w](auto& c) -> auto& { return w(c).legend; }));
}

// [trajectory] [runways] [traffic]: the geo-spatial layers (docs/rendering.md
// "Trajectory, runways and traffic").
void add_layer_fields(std::vector<ConfigField>& f) {
  auto t = [](auto& c) -> auto& { return c.render.trajectory; };
  f.push_back(text("trajectory", "file", "trajectory-file", "recorded track (OpenSky CSV or G1000 log) to draw as the trajectory",
                   [](auto& c) -> auto& { return c.layers.trajectory_file; }));
  f.push_back(boolean("trajectory", "enabled", "", "draw the trajectory when one is set",
                      [t](auto& c) -> auto& { return t(c).enabled; }));
  f.push_back(choice<TrajectoryStyle>("trajectory", "style", "trajectory-style", "tube, or Garmin-style pathway boxes",
                                      {{"tube", TrajectoryStyle::kTube}, {"boxes", TrajectoryStyle::kBoxes}},
                                      [t](auto& c) -> auto& { return t(c).style; }));
  f.push_back(integer("trajectory", "tube_sides", "", 3, 32, "sides of the tube's cross-section (6 = hexagon)",
                      [t](auto& c) -> auto& { return t(c).tube_sides; }));
  f.push_back(number("trajectory", "tube_radius_m", "", 1.0, 1000.0, "tube radius, metres",
                     [t](auto& c) -> auto& { return t(c).tube_radius_m; }));
  f.push_back(colour("trajectory", "tube_colour", "", "tube colour (without attribute colouring)",
                     [t](auto& c) -> auto& { return t(c).tube_colour; }));
  f.push_back(number("trajectory", "near_fade_m", "", 0.0, 10000.0, "the path fades out this close to the eye",
                     [t](auto& c) -> auto& { return t(c).near_fade_m; }));
  f.push_back(boolean("trajectory", "halo", "", "semi-transparent halo, wider on screen with distance",
                      [t](auto& c) -> auto& { return t(c).halo; }));
  f.push_back(colour("trajectory", "halo_colour", "", "halo colour",
                     [t](auto& c) -> auto& { return t(c).halo_colour; }));
  f.push_back(number("trajectory", "halo_opacity", "", 0.0, 1.0, "halo opacity at its centre",
                     [t](auto& c) -> auto& { return t(c).halo_opacity; }));
  f.push_back(number("trajectory", "halo_near_px", "", 0.0, 100.0, "halo width beyond the tube each side at the eye, pixels",
                     [t](auto& c) -> auto& { return t(c).halo_near_px; }));
  f.push_back(number("trajectory", "halo_far_px", "", 0.0, 100.0, "halo width beyond the tube each side at halo_far_m, pixels",
                     [t](auto& c) -> auto& { return t(c).halo_far_px; }));
  f.push_back(number("trajectory", "halo_far_m", "", 100.0, 1.0e6, "distance where the halo reaches halo_far_px",
                     [t](auto& c) -> auto& { return t(c).halo_far_m; }));
  f.push_back(choice<GhostStyle>("trajectory", "ghost", "ghost", "parts hidden by terrain: dropped, translucent or outlined",
                                 {{"off", GhostStyle::kOff}, {"translucent", GhostStyle::kTranslucent},
                                  {"outline", GhostStyle::kOutline}},
                                 [t](auto& c) -> auto& { return t(c).ghost; }));
  f.push_back(number("trajectory", "ghost_opacity", "", 0.0, 1.0, "opacity of ghosted parts",
                     [t](auto& c) -> auto& { return t(c).ghost_opacity; }));
  f.push_back(boolean("trajectory", "colour_by_attributes", "", "colour channel a on the upper faces, b on the lower",
                      [t](auto& c) -> auto& { return t(c).colour_by_attributes; }));
  f.push_back(colour("trajectory", "colour_a_low", "", "scale a at its minimum (yellow)",
                     [t](auto& c) -> auto& { return t(c).colour_a_low; }));
  f.push_back(colour("trajectory", "colour_a_high", "", "scale a at its maximum (red)",
                     [t](auto& c) -> auto& { return t(c).colour_a_high; }));
  f.push_back(colour("trajectory", "colour_b_low", "", "scale b at its minimum (light blue)",
                     [t](auto& c) -> auto& { return t(c).colour_b_low; }));
  f.push_back(colour("trajectory", "colour_b_high", "", "scale b at its maximum (dark blue)",
                     [t](auto& c) -> auto& { return t(c).colour_b_high; }));
  f.push_back(boolean("trajectory", "width_by_attribute", "", "tube radius (box size) follows the width channel",
                      [t](auto& c) -> auto& { return t(c).width_by_attribute; }));
  f.push_back(number("trajectory", "width_max_scale", "", 1.0, 20.0, "radius factor at the top of the width channel",
                     [t](auto& c) -> auto& { return t(c).width_max_scale; }));
  f.push_back(boolean("trajectory", "distance_lines", "", "vertical lines from the path down to the terrain",
                      [t](auto& c) -> auto& { return t(c).distance_lines; }));
  f.push_back(number("trajectory", "distance_line_spacing_m", "", 10.0, 1.0e5, "distance lines every this along the path",
                     [t](auto& c) -> auto& { return t(c).distance_line_spacing_m; }));
  f.push_back(number("trajectory", "distance_line_width_px", "", 0.5, 16.0, "distance line width, pixels",
                     [t](auto& c) -> auto& { return t(c).distance_line_width_px; }));
  f.push_back(colour("trajectory", "distance_line_colour", "", "distance line colour",
                     [t](auto& c) -> auto& { return t(c).distance_line_colour; }));
  f.push_back(number("trajectory", "distance_line_opacity", "", 0.0, 1.0, "distance line opacity",
                     [t](auto& c) -> auto& { return t(c).distance_line_opacity; }));
  f.push_back(number("trajectory", "distance_line_speed_mps", "", 0.0, 1000.0, "lines move along the path at this speed (0 = fixed)",
                     [t](auto& c) -> auto& { return t(c).distance_line_speed_mps; }));
  f.push_back(number("trajectory", "box_width_m", "", 1.0, 5000.0, "pathway box width, metres",
                     [t](auto& c) -> auto& { return t(c).box_width_m; }));
  f.push_back(number("trajectory", "box_height_m", "", 1.0, 5000.0, "pathway box height, metres",
                     [t](auto& c) -> auto& { return t(c).box_height_m; }));
  f.push_back(number("trajectory", "box_bar_m", "", 0.1, 500.0, "pathway box frame thickness, metres",
                     [t](auto& c) -> auto& { return t(c).box_bar_m; }));
  f.push_back(number("trajectory", "box_spacing_m", "", 10.0, 1.0e5, "a box every this along the path",
                     [t](auto& c) -> auto& { return t(c).box_spacing_m; }));
  f.push_back(number("trajectory", "box_range_m", "", 100.0, 1.0e6, "no boxes farther than this",
                     [t](auto& c) -> auto& { return t(c).box_range_m; }));
  f.push_back(colour("trajectory", "box_colour", "", "pathway box colour (without attribute colouring)",
                     [t](auto& c) -> auto& { return t(c).box_colour; }));
  auto r = [](auto& c) -> auto& { return c.render.runways; };
  f.push_back(text("runways", "file", "runways", "OurAirports runways.csv to draw runways and airport signs from",
                   [](auto& c) -> auto& { return c.layers.runways_file; }));
  f.push_back(text("runways", "landing_airport", "landing-airport", "airport of the landing runway (e.g. PHLI)",
                   [](auto& c) -> auto& { return c.layers.landing_airport; }));
  f.push_back(text("runways", "landing_runway", "landing-runway", "runway end landed on (e.g. 17): highlighted, extended centreline",
                   [](auto& c) -> auto& { return c.layers.landing_runway; }));
  f.push_back(boolean("runways", "enabled", "", "draw runways when a list is set",
                      [r](auto& c) -> auto& { return r(c).enabled; }));
  f.push_back(colour("runways", "surface_colour", "", "runway surface colour",
                     [r](auto& c) -> auto& { return r(c).surface_colour; }));
  f.push_back(colour("runways", "marking_colour", "", "runway outline and centreline colour",
                     [r](auto& c) -> auto& { return r(c).marking_colour; }));
  f.push_back(colour("runways", "landing_colour", "", "landing runway outline and extended centreline colour",
                     [r](auto& c) -> auto& { return r(c).landing_colour; }));
  f.push_back(number("runways", "line_width_px", "", 0.5, 16.0, "runway line width, pixels",
                     [r](auto& c) -> auto& { return r(c).line_width_px; }));
  f.push_back(number("runways", "extended_centreline_nm", "", 0.0, 50.0, "extended centreline length (0 = none)",
                     [r](auto& c) -> auto& { return r(c).extended_centreline_nm; }));
  f.push_back(boolean("runways", "signs", "", "airport signs by distance",
                      [r](auto& c) -> auto& { return r(c).signs; }));
  f.push_back(number("runways", "sign_nm", "", 0.0, 200.0, "airport sign from this distance in, NM",
                     [r](auto& c) -> auto& { return r(c).sign_nm; }));
  f.push_back(number("runways", "ident_nm", "", 0.0, 200.0, "airport identifier from this distance in, NM",
                     [r](auto& c) -> auto& { return r(c).ident_nm; }));
  f.push_back(number("runways", "sign_min_nm", "", 0.0, 200.0, "no sign inside this distance, NM",
                     [r](auto& c) -> auto& { return r(c).sign_min_nm; }));
  auto tr = [](auto& c) -> auto& { return c.render.traffic; };
  f.push_back(boolean("traffic", "enabled", "", "traffic symbols (GDL90 traffic reports)",
                      [tr](auto& c) -> auto& { return tr(c).enabled; }));
  f.push_back(colour("traffic", "colour", "", "other and proximate traffic colour",
                     [tr](auto& c) -> auto& { return tr(c).colour; }));
  f.push_back(colour("traffic", "alert_colour", "", "traffic alert colour",
                     [tr](auto& c) -> auto& { return tr(c).alert_colour; }));
  f.push_back(number("traffic", "symbol_px", "", 4.0, 100.0, "symbol size at 768 px image height, pixels",
                     [tr](auto& c) -> auto& { return tr(c).symbol_px; }));
  f.push_back(boolean("traffic", "labels", "", "relative-altitude digits by each symbol (declutter removes them)",
                      [tr](auto& c) -> auto& { return tr(c).labels; }));
  f.push_back(number("traffic", "range_nm", "", 0.1, 200.0, "no traffic drawn beyond this, NM",
                     [tr](auto& c) -> auto& { return tr(c).range_nm; }));
  f.push_back(number("traffic", "proximate_nm", "", 0.0, 200.0, "proximate (filled) within this...",
                     [tr](auto& c) -> auto& { return tr(c).proximate_nm; }));
  f.push_back(number("traffic", "proximate_ft", "", 0.0, 60000.0, "...and within this relative altitude",
                     [tr](auto& c) -> auto& { return tr(c).proximate_ft; }));
}

// [degrade]: the degrade policy (svs/display/degrade.h, docs/performance.md "Degrade policy").
void add_degrade_fields(std::vector<ConfigField>& f) {
  f.push_back(boolean("degrade", "enabled", "", "shed rendering work when frames run long, restore it with headroom",
                      [](auto& c) -> auto& { return c.degrade.enabled; }));
  f.push_back(name_list("degrade", "order", "", "what the policy sheds, in order (\"tau\" repeats up to tau_cap_px)",
                        "a list of distinct step names from", degrade_step_names(),
                        [](auto& c) -> auto& { return c.degrade.order; }));
  f.push_back(number("degrade", "shed_above", "", 0.1, 2.0, "a frame over this fraction of the period counts towards shedding",
                     [](auto& c) -> auto& { return c.degrade.shed_above; }));
  f.push_back(integer("degrade", "shed_after", "", 1, 100000, "frames in a row over shed_above that shed one step",
                      [](auto& c) -> auto& { return c.degrade.shed_after; }));
  f.push_back(number("degrade", "restore_below", "", 0.05, 2.0, "a frame under this fraction of the period counts towards restoring",
                     [](auto& c) -> auto& { return c.degrade.restore_below; }));
  f.push_back(integer("degrade", "restore_after", "", 1, 1000000, "frames in a row under restore_below that restore one step",
                      [](auto& c) -> auto& { return c.degrade.restore_after; }));
  f.push_back(number("degrade", "tau_step", "", 1.01, 10.0, "each \"tau\" step multiplies the LOD error bound by this",
                     [](auto& c) -> auto& { return c.degrade.tau_step; }));
  f.push_back(number("degrade", "tau_cap_px", "", 0.25, 16.0, "the \"tau\" steps never raise the bound above this, pixels",
                     [](auto& c) -> auto& { return c.degrade.tau_cap_px; }));
  f.push_back(boolean("degrade", "dynamic_scale", "",
                      "lower the 3D scene's resolution (forward frame) before shedding any cue, raise it with headroom",
                      [](auto& c) -> auto& { return c.degrade.dynamic_scale; }));
  f.push_back(number("degrade", "scale_min", "", 0.25, 1.0, "the scene's lowest linear scale of the output",
                     [](auto& c) -> auto& { return c.degrade.scale_min; }));
  f.push_back(number("degrade", "scale_max", "", 0.25, 1.0,
                     "the scene's highest scale, where it starts, and the fixed scale where the policy does not run "
                     "(svs replay)",
                     [](auto& c) -> auto& { return c.degrade.scale_max; }));
  f.push_back(number("degrade", "scale_step", "", 0.01, 0.5, "the scale moves in steps of this",
                     [](auto& c) -> auto& { return c.degrade.scale_step; }));
  f.push_back(number("degrade", "scale_aim", "", 0.1, 1.0,
                     "a long frame lowers the scale so the next takes about this fraction of the period",
                     [](auto& c) -> auto& { return c.degrade.scale_aim; }));
  f.push_back(number("degrade", "scale_raise_below", "", 0.05, 1.0,
                     "a frame under this fraction of the period counts towards raising the scale",
                     [](auto& c) -> auto& { return c.degrade.scale_raise_below; }));
  f.push_back(integer("degrade", "scale_raise_after", "", 1, 1000000,
                      "frames in a row under scale_raise_below that raise the scale one step",
                      [](auto& c) -> auto& { return c.degrade.scale_raise_after; }));
}

std::vector<ConfigField> make_fields() {
  constexpr double kMaxAltFt = 60000.0;
  std::vector<ConfigField> f;
  f.push_back(text("terrain", "dem", "dem", "DEM file (.hgt or GeoTIFF); empty = built-in procedural terrain",
                   [](auto& c) -> auto& { return c.terrain.dem; }));
  f.push_back(text("terrain", "geoid", "geoid", "GeographicLib geoid .pgm (e.g. egm96-5.pgm); empty = none",
                   [](auto& c) -> auto& { return c.terrain.geoid; }));
  f.push_back(boolean("terrain", "assume_latlon", "assume-latlon",
                      "take a GeoTIFF without GeoKeys (no CRS) as geographic lat/lon degrees; false = refuse it",
                      [](auto& c) -> auto& { return c.terrain.assume_latlon; }));
  f.push_back(text("terrain", "pyramid", "pyramid",
                   "tile pyramid from `svs prep`: chunked LOD terrain (drawn instead of dem; dem, if given, is the "
                   "ground under it for the below-terrain check and the simulator)",
                   [](auto& c) -> auto& { return c.terrain.pyramid; }));
  f.push_back(choice<TerrainMesh>("terrain", "mesh", "terrain-mesh",
                                  "how a DEM is drawn: its tile pyramid, built on first use into cache_dir, error <= "
                                  "tau_px on screen (lod); or one mesh of radius_m within max_triangles, error not "
                                  "bounded (grid)",
                                  {{"lod", TerrainMesh::kLod}, {"grid", TerrainMesh::kGrid}},
                                  [](auto& c) -> auto& { return c.terrain.mesh; }));
  f.push_back(text("terrain", "cache_dir", "terrain-cache",
                   "folder for the pyramids of DEMs drawn with mesh = lod; empty = $SVS_CACHE_DIR, else "
                   "$XDG_CACHE_HOME/svs, else ~/.cache/svs",
                   [](auto& c) -> auto& { return c.terrain.cache_dir; }));
  f.push_back(number("terrain", "tau_px", "tau", 0.25, 16.0, "LOD screen-space error bound, pixels",
                     [](auto& c) -> auto& { return c.terrain.tau_px; }));
  f.push_back(integer("terrain", "cache_mb", "cache-mb", 8, 65536, "LOD tile cache budget, MiB",
                      [](auto& c) -> auto& { return c.terrain.cache_mb; }));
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
                     [](auto& c) -> auto& { return c.render.shading.sun_azimuth_deg; }));
  f.push_back(number("sun", "elevation_deg", "sun-elevation", -90.0, 90.0, "sun elevation, degrees",
                     [](auto& c) -> auto& { return c.render.shading.sun_elevation_deg; }));
  add_render_fields(f);
  add_layer_fields(f);
  add_weather_fields(f);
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
  f.push_back(integer("run", "caution_after_misses", "", 1, 100000, "missed frame deadlines in a row that raise the DISPLAY caution",
                      [](auto& c) -> auto& { return c.run.health.caution_after_misses; }));
  f.push_back(integer("run", "caution_clear_frames", "", 1, 100000, "met frame deadlines in a row that clear it",
                      [](auto& c) -> auto& { return c.run.health.clear_after_frames; }));
  f.push_back(boolean("run", "watch_config", "", "reload the --config file when it changes (svs run)",
                      [](auto& c) -> auto& { return c.run.watch_config; }));
  f.push_back(choice<DisplayPlatform>("display", "platform", "",
                                      "where frames go: headless (EGL surfaceless), x11 (a window, as --window), kms "
                                      "(full screen on a DRM/KMS connector, as --kms; the mode's size is the view size)",
                                      {{"headless", DisplayPlatform::kHeadless}, {"x11", DisplayPlatform::kX11},
                                       {"kms", DisplayPlatform::kKms}},
                                      [](auto& c) -> auto& { return c.display.platform; }));
  f.push_back(text("display", "connector", "connector", "KMS connector: auto (the first connected) or its name, e.g. HDMI-A-1",
                   [](auto& c) -> auto& { return c.display.connector; }));
  f.push_back(text("display", "mode", "mode", "KMS mode WIDTHxHEIGHT or WIDTHxHEIGHT@HZ (empty: the preferred mode)",
                   [](auto& c) -> auto& { return c.display.mode; }));
  add_degrade_fields(f);
  f.push_back(choice<symbology::Declutter>("symbology", "declutter", "declutter", "PFD declutter level (docs/symbology.md)",
                                           {{"full", symbology::Declutter::kFull},
                                            {"reduced", symbology::Declutter::kReduced},
                                            {"minimal", symbology::Declutter::kMinimal}},
                                           [](auto& c) -> auto& { return c.symbology.declutter; }));
  f.push_back(number("symbology", "minimums_ft", "minimums", 0.0, 2500.0,
                     "radio minimums (decision height), feet above the ground: MIN under the radio height, MINIMUMS at or "
                     "below it; 0 = none",
                     [](auto& c) -> auto& { return c.symbology.minimums_ft; }));
  f.push_back(choice<symbology::BaroUnits>("symbology", "baro_units", "baro-units", "how the baro setting reads",
                                           {{"hpa", symbology::BaroUnits::kHpa}, {"inhg", symbology::BaroUnits::kInHg}},
                                           [](auto& c) -> auto& { return c.symbology.baro_units; }));
  f.push_back(number("symbology", "transition_altitude_ft", "", 0.0, 60000.0,
                     "at or above it the standard setting (1013.25 hPa, 29.92 inHg) reads STD",
                     [](auto& c) -> auto& { return c.symbology.transition_altitude_ft; }));
  f.push_back(boolean("symbology", "heading_tape", "", "the heading tape at the top (the HSI below the attitude shows heading, track and course either way)",
                      [](auto& c) -> auto& { return c.symbology.heading_tape; }));
  const auto speed = [&f](const char* key, const char* help, double symbology::SpeedScale::*member) {
    f.push_back(number("symbology", key, "", 0.0, 999.0, std::string(help) + ", knots IAS; 0 = not set",
                       [member](auto& c) -> auto& { return c.symbology.speeds.*member; }));
  };
  speed("vs0_kt", "stall speed in the landing configuration: top of the red low-speed band, bottom of the white flap band",
        &symbology::SpeedScale::vs0_kt);
  speed("vs1_kt", "stall speed clean: bottom of the green band (top of the red band when vs0_kt is not set)",
        &symbology::SpeedScale::vs1_kt);
  speed("vfe_kt", "maximum flaps-extended speed: top of the white band", &symbology::SpeedScale::vfe_kt);
  speed("vno_kt", "maximum structural cruising speed: top of the green band, bottom of the amber one",
        &symbology::SpeedScale::vno_kt);
  speed("vne_kt", "never-exceed speed: top of the amber band, red and white above", &symbology::SpeedScale::vne_kt);
  {
    ConfigField v = describe("symbology", "v_speeds", "", "V-speed bugs on the airspeed tape, label and knots IAS, e.g. \"R 55, Y 74, G 68\"",
                             ConfigField::Type::kString, "a string of \"LABEL KNOTS\" entries separated by commas");
    v.set = [](Config& cfg, const std::string& t, std::string& why) {
      auto bugs = symbology::parse_speed_bugs(t);
      if (!bugs) {
        why = bugs.error().message;
        return false;
      }
      cfg.symbology.speeds.bugs = std::move(*bugs);
      return true;
    };
    v.get = [](const Config& cfg) { return quote(symbology::format_speed_bugs(cfg.symbology.speeds.bugs)); };
    f.push_back(std::move(v));
  }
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
  if (const auto* array = node.as_array()) {  // lists become "a,b,c", parsed by the field
    std::string out;
    for (std::size_t i = 0; i < array->size(); ++i) {
      bool item_ok = false;
      const std::string item = node_text(*array->get(i), item_ok);
      if (!item_ok || array->get(i)->is_array()) return ok = false, std::string();
      out += (i ? "," : "") + item;
    }
    return out;
  }
  ok = false;
  return {};
}

bool type_matches(const ConfigField& field, const toml::node& node) {
  switch (field.type) {
    case ConfigField::Type::kString: return node.is_string();
    case ConfigField::Type::kBoolean: return node.is_boolean();
    case ConfigField::Type::kInteger: return node.is_integer();
    case ConfigField::Type::kNumber: return node.is_number();
    case ConfigField::Type::kChoice: return node.is_string();
    case ConfigField::Type::kColour: return node.is_array();
    case ConfigField::Type::kStringList: return node.is_array();
  }
  return false;
}

// "[terrain] [camera] ...": every section of the schema, in its order.
std::string section_list() {
  std::string out;
  std::vector<std::string> seen;
  for (const ConfigField& f : config_fields()) {
    if (std::find(seen.begin(), seen.end(), f.section) != seen.end()) continue;
    seen.push_back(f.section);
    out += (out.empty() ? "[" : " [") + f.section + "]";
  }
  return out;
}

}  // namespace

const std::vector<ConfigField>& config_fields() {
  static const std::vector<ConfigField> fields = make_fields();
  return fields;
}

namespace {

bool is_section(const std::string& section) {
  return std::any_of(config_fields().begin(), config_fields().end(), [&](const ConfigField& f) { return f.section == section; });
}

// One table's keys; a sub-table that is a section of its own ([datalink.freshness]) recursively.
Status load_table(const toml::table& table, const std::string& section, const std::string& name, Config& next) {
  for (const auto& [key_key, node] : table) {
    const std::string key(key_key.str());
    if (const auto* sub = node.as_table(); sub != nullptr && is_section(section + "." + key)) {
      if (Status s = load_table(*sub, section + "." + key, name, next); !s) return s;
      continue;
    }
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
    next.given_keys.push_back(section + "." + key);
  }
  return {};
}

}  // namespace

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
                                                "' is not a table; expected one of " + section_list());
    }
    if (Status s = load_table(*table, section, name, next); !s) return s;
  }
  // A restore threshold at or over the shed one would shed and restore in turn.
  if (next.degrade.restore_below >= next.degrade.shed_above) {
    return make_error(ErrorCode::kConfig, name + ": degrade.restore_below (" + format_double(next.degrade.restore_below) +
                                              ") must be below degrade.shed_above (" + format_double(next.degrade.shed_above) + ")");
  }
  if (const std::string why = symbology::speed_scale_problem(next.symbology.speeds); !why.empty()) {
    return make_error(ErrorCode::kConfig, name + ": symbology." + why);
  }
  cfg = next;
  return {};
}

bool Config::given(const std::string& section_key) const {
  return std::find(given_keys.begin(), given_keys.end(), section_key) != given_keys.end();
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
      cfg.given_keys.push_back(f.section + "." + f.key);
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

std::string config_reference_markdown() {
  const Config defaults;
  std::string out = "| key | flag | expected | default | meaning |\n|---|---|---|---|---|\n";
  for (const auto& f : config_fields()) {
    std::string expected = f.expected;
    for (std::size_t i = 0; (i = expected.find('|', i)) != std::string::npos; i += 2) expected.insert(i, "\\");
    out += "| `" + f.section + "." + f.key + "` | " + (f.flag.empty() ? "" : "`--" + f.flag + "`") + " | " + expected +
           " | `" + f.get(defaults) + "` | " + f.help + " |\n";
  }
  return out;
}

}  // namespace svs::app
