// `svs weather` — real weather into our weather messages: a NEXRAD Level III
// reflectivity product (and optionally GRIB winds and an earlier scan for
// trends) becomes a grid and a hazard-cell set, written as a .svwx file of
// datagrams (docs/protocols/weather.md) that `svs render/run/gallery
// --weather FILE` show and a sender can replay over UDP.
#pragma once

#include <CLI/CLI.hpp>

namespace svs::app {

void add_weather_command(CLI::App& app);

}  // namespace svs::app
