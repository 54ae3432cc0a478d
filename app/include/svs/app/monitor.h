// `svs monitor` — the datalink's own candump: receives the given sources and
// prints the state store as JSON lines, one per interval and one at exit.
#pragma once

#include <CLI/CLI.hpp>

namespace svs::app {

// Registers the subcommand; when given, it runs from the parse callback and
// ends the program with its exit status (CLI::RuntimeError).
void add_monitor_command(CLI::App& app);

}  // namespace svs::app
