// The svs program's commands; each returns a process exit code.
#pragma once

#include "svs/display/config.h"

namespace svs::app {

int command_render(const display::Config& cfg);  // one frame -> cfg.render_output
int command_run(const display::Config& cfg);     // fixed-rate loop, captures + timing JSON

}  // namespace svs::app
