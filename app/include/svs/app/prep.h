// `svs prep`: DEM files -> terrain tile pyramid (terrain/prep.h), with a
// progress bar on a terminal and a one-line summary. SIGINT / SIGTERM end it
// cleanly: the temporary file removed, the summary of how far it got, exit
// 128 + the signal.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "svs/app/config.h"
#include "svs/core/result.h"

namespace CLI {
class App;
}

namespace svs::app {

struct PrepArgs {
  std::vector<std::string> inputs;
  std::string output;
  int threads = 0;
  bool force = false;
  bool quiet = false;
  std::size_t memory_cap_mb = 0;  // 0: terrain::default_prep_memory_cap_bytes()
  bool assume_latlon = false;  // a GeoTIFF without GeoKeys taken as lat/lon degrees
};

// Registers the subcommand on app; returns it (check ->parsed()).
CLI::App* add_prep_command(CLI::App& app, PrepArgs& args);

int command_prep(const PrepArgs& args);

// The folder DEM pyramids are cached in: terrain.cache_dir, else
// $SVS_CACHE_DIR, else $XDG_CACHE_HOME/svs, else $HOME/.cache/svs.
Result<std::string> terrain_cache_dir(const TerrainConfig& terrain);

// The pyramid a DEM is drawn from with terrain.mesh = lod: CACHE/NAME-HASH.svsp
// (HASH of the DEM's absolute path), built by prep on first use (a progress
// bar on a terminal) and reused while prep finds it up to date (the same
// content, every tile reading back). Concurrent processes are safe: prep
// writes a temporary file and renames it into place.
Result<std::string> dem_pyramid(const TerrainConfig& terrain);

}  // namespace svs::app
