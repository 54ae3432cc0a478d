// `svs record` — writes every received datagram/frame, time-stamped, in
// formats that replay: a candump log for CAN, pcap for UDP.
#pragma once

#include <CLI/CLI.hpp>

namespace svs::app {

void add_record_command(CLI::App& app);

}  // namespace svs::app
