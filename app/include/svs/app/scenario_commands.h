// svs replay and svs sim: the scenario-driven commands.
#pragma once

#include <CLI/CLI.hpp>

namespace svs::app {

void add_replay_command(CLI::App& app);
void add_sim_command(CLI::App& app);

}  // namespace svs::app
