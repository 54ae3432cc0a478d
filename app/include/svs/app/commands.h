// The svs program's commands; each returns a process exit code.
#pragma once

#include <string>

#include "svs/app/config.h"

namespace svs::app {

int command_render(const app::Config& cfg);  // one frame -> cfg.render_output
int command_run(const app::Config& cfg);     // fixed-rate loop, captures + timing JSON
int command_gallery(const app::Config& cfg, const std::string& out_dir);  // one PNG per method

}  // namespace svs::app
