// svs/app/config.h — the one human-readable configuration file (TOML).
//
// Every option of the svs program lives here; CLI flags override the file.
// Loading validates: an unknown key or a bad value is an Error naming the key
// and the expected form. docs/config.md is the reference.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "svs/core/result.h"
#include "svs/datalink/state_store.h"
#include "svs/display/camera.h"
#include "svs/display/degrade.h"
#include "svs/display/display_health.h"
#include "svs/display/render_settings.h"
#include "svs/symbology/declutter.h"
#include "svs/symbology/pfd.h"

namespace svs::app {

// How a DEM file (terrain.dem) is drawn.
enum class TerrainMesh {
  kLod,   // its tile pyramid, built by prep into cache_dir on first use: chunked LOD, error <= tau_px
  kGrid,  // one grid mesh of radius_m around the camera within max_triangles (error not bounded)
};

struct TerrainConfig {
  std::string dem;              // DEM file (.hgt / .tif); empty = built-in procedural terrain
  std::string geoid;            // GeographicLib .pgm geoid; empty = heights taken as ellipsoidal
  std::string pyramid;          // `svs prep` tile pyramid: chunked LOD (the DEM, if given too, is the ground below it)
  TerrainMesh mesh = TerrainMesh::kLod;
  std::string cache_dir;        // where a DEM's pyramid is kept; empty = $SVS_CACHE_DIR, $XDG_CACHE_HOME/svs, ~/.cache/svs
  // Not a config key: set by the offline commands (render, gallery, replay) so
  // that each frame waits for every tile it wants (complete, deterministic).
  bool complete_frames = false;
  bool assume_latlon = false;   // a GeoTIFF without GeoKeys taken as lat/lon degrees (else refused)
  double tau_px = 1.0;          // LOD screen-space error bound, pixels
  std::int64_t cache_mb = 192;  // LOD tile cache budget
  double radius_m = 40000.0;    // half side of the meshed window around the camera
  std::int64_t max_triangles = 200000;  // mesh budget (see README: llvmpipe at 30 Hz)
  std::int64_t procedural_seed = 7;
};

struct ViewConfig {
  std::int64_t width_px = 1024;
  std::int64_t height_px = 768;
  double horizontal_fov_deg = 65.0;
};

struct RunConfig {
  double rate_hz = 30.0;
  std::int64_t frames = 150;
  bool window = false;
  std::string output_dir = "svs-out";   // captured frames + timing JSON
  std::int64_t capture_every = 50;      // write every Nth frame as PNG; 0 = none
  std::string timing_json = "timing.json";  // inside output_dir
  bool scripted_flight = true;  // fly the built-in scripted path from the camera pose
  display::DisplayHealthSettings health;  // DISPLAY caution after N missed deadlines in a row
  bool watch_config = true;      // reload the --config file when it changes
};

// [display]: where frames go. kms: full screen on a DRM/KMS connector (the
// mode's size replaces [view] width/height); x11 is what [run] window = true asks.
enum class DisplayPlatform { kHeadless, kX11, kKms };
struct DisplayConfig {
  DisplayPlatform platform = DisplayPlatform::kHeadless;
  std::string connector = "auto";  // KMS connector name ("HDMI-A-1", "Virtual-1") or auto: the first connected
  std::string mode;                // KMS mode "WxH" or "WxH@HZ"; "" = the connector's preferred mode
};

struct SymbologyConfig {
  symbology::Declutter declutter = symbology::Declutter::kFull;
  double minimums_ft = 0.0;  // radio minimums (decision height); 0 = none set
  symbology::BaroUnits baro_units = symbology::BaroUnits::kHpa;
  double transition_altitude_ft = 18000.0;
  symbology::SpeedScale speeds;  // the airspeed tape's bands and V-speed bugs; none by default (no airframe known)
  bool heading_tape = true;      // the heading tape at the top (the HSI shows heading either way)
};

// The live datalink of `svs run`: receive endpoints, as `svs monitor` takes them.
// Empty: no datalink (the scripted flight or the held pose drives the view).
struct DatalinkSettings {
  std::vector<std::string> udp;  // "xplane:49003", "gdl90:4000", "weather:4010"
  std::vector<std::string> can;  // "canaerospace:can0"
  std::string bind = "::";      // local address of the UDP endpoints
  std::string xplane_address = "127.0.0.1:49000";  // X-Plane's receive port: where xplane-rref endpoints subscribe
  datalink::FreshnessLimits freshness;  // [datalink.freshness]: when a held value becomes stale
  double heading_alignment_deg = 0.0;   // the AHRS installation's heading correction, added to the received heading
  bool enabled() const { return !udp.empty() || !can.empty(); }
};

// GPIO discretes (libgpiod): names or offsets of lines on one chip; empty = not wired.
struct DiscretesSettings {
  bool enabled = false;
  std::string chip = "gpiochip0";
  std::string heartbeat_line;   // output: toggled once per presented frame
  std::string fault_line;       // output: set while the display is degraded (deadline missed, pose invalid)
  std::string svs_enable_line;  // input: low removes the synthetic terrain
  std::string declutter_line;   // input: declutter step (counted)
  std::string day_night_line;   // input: night
  double debounce_s = 0.02;
  bool active_low = false;
};

// Where the geo-spatial layers' data comes from ([runways] file/landing_*, [trajectory] file).
struct LayerFiles {
  std::string runways_file;      // OurAirports runways.csv; empty = no runways
  std::string landing_airport;   // "PHLI": with landing_runway, the runway highlighted
  std::string landing_runway;    // "17"
  std::string trajectory_file;   // a recorded track (OpenSky CSV or G1000 log) drawn as the trajectory
};

struct Config {
  TerrainConfig terrain;
  DiscretesSettings discretes;
  DatalinkSettings datalink;
  ViewConfig view;
  display::RenderSettings render;  // [sun] [shading] [colouring] [edges] [grid] [fog] [aerial] [dof] [volumetric] [passes]
  display::AircraftPose camera{46.42, 7.87, 12000.0, 60.0, -4.0, 0.0};  // above the demo terrain's 3200 m peaks
  RunConfig run;
  DisplayConfig display;
  LayerFiles layers;
  std::string weather_file;  // [weather] file: a .svwx from `svs weather`; empty = no weather
  std::string uat_file;      // [weather] uat_file: a dump978 / Stratux capture whose FIS-B NEXRAD is drawn
  double uat_rate_hz = 1.0;  // [weather] uat_rate_hz: svs run's pace for a capture without times (uplinks/s; UAT: 1)
  SymbologyConfig symbology;
  display::DegradeSettings degrade;  // [degrade]: the frame-budget degrade policy (svs run, svs bench)
  std::string render_output = "svs-render.png";  // `svs render` output image
  std::string source_path;  // the --config file it was loaded from ("" = none); not a key
  // "section.key" of every field a config file or flag set, in order; not a key.
  // Lets defaults that depend on the data (terrain_pose.h) tell given from default.
  std::vector<std::string> given_keys;
  bool given(const std::string& section_key) const;
};

// One option: where it lives in TOML and on the command line, and how to parse it.
struct ConfigField {
  enum class Type { kNumber, kInteger, kString, kBoolean, kChoice, kColour, kStringList };
  std::string section;      // TOML table
  std::string key;          // TOML key
  std::string flag;         // CLI flag without dashes ("" = file only)
  Type type = Type::kNumber;
  std::string expected;     // "a number in [-90, 90]"
  std::string help;
  // Parses text into the field of cfg; false + message on a bad value.
  std::function<bool(Config& cfg, const std::string& text, std::string& why)> set;
  std::function<std::string(const Config& cfg)> get;  // TOML literal
};

const std::vector<ConfigField>& config_fields();

// Reads and validates a TOML file over the defaults already in cfg.
Status load_config_file(const std::string& path, Config& cfg);
// Same from text (name used in messages).
Status load_config_text(const std::string& text, const std::string& name, Config& cfg);
// Sets one field by "section.key" or CLI flag name from text.
Status set_config_value(Config& cfg, const std::string& name, const std::string& text);
// Serialises every field (round-trips through load_config_text).
std::string config_to_toml(const Config& cfg);
// A Markdown table of every key: flag, expected form, default, meaning (docs/config.md).
std::string config_reference_markdown();

}  // namespace svs::app
