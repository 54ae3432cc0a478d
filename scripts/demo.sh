#!/usr/bin/env bash
# Installs what is missing, builds the release preset and runs the built-in
# demo: a scripted flight over procedurally generated terrain, headless, no data
# files. Frames and timing.json land in ./svs-out/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake --preset release >/dev/null
cmake --build --preset release -j "$(nproc)"
./build/release/display/svs "$@"
