#!/usr/bin/env bash
# Installs what is missing, builds the release preset and replays the built-in
# default scenario (svs replay default): simulator and display through loopback
# UDP on a virtual clock, procedural terrain, no data files, no network. Frames,
# contact-sheet.png, frame-times.png and stats.json land in ./svs-replay/.
#   bash scripts/demo.sh            the default scenario
#   bash scripts/demo.sh run ...    svs run (scripted flight) with the given options
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake --preset release >/dev/null
cmake --build --preset release -j "$(nproc)"
if [[ $# -gt 0 ]]; then
  exec ./build/release/app/svs "$@"
fi
exec ./build/release/app/svs replay default --out svs-replay
