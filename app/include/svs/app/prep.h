// `svs prep`: DEM files -> terrain tile pyramid (terrain/prep.h), with a
// progress bar on a terminal and a one-line summary. SIGINT / SIGTERM end it
// cleanly: the temporary file removed, the summary of how far it got, exit
// 128 + the signal.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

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

}  // namespace svs::app
