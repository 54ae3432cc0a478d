// `svs prep`: DEM files -> terrain tile pyramid (terrain/prep.h), with a
// progress bar on a terminal and a one-line summary.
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
};

// Registers the subcommand on app; returns it (check ->parsed()).
CLI::App* add_prep_command(CLI::App& app, PrepArgs& args);

int command_prep(const PrepArgs& args);

}  // namespace svs::app
