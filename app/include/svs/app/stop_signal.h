// svs/app/stop_signal.h — SIGINT / SIGTERM as a request to stop, not an abort:
// the long-running commands (run, replay, bench) poll it once per frame, end
// their loop and still write their summary and timing files for what ran.
#pragma once

namespace svs::app {

// Installs the handlers (idempotent). A second signal while stopping ends the
// process at once, as a user pressing Ctrl-C twice expects.
void install_stop_handlers();
// The signal that asked to stop (SIGINT, SIGTERM), or 0.
int stop_requested();
// 128 + the signal: the exit status of a command stopped by it.
int stopped_exit_status();
// "SIGINT" / "SIGTERM".
const char* stop_signal_name();

}  // namespace svs::app
