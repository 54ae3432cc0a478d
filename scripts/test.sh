#!/usr/bin/env bash
# The whole test suite: installs what is missing (scripts/setup.sh), starts a
# virtual X server for the window tests, then builds and runs every test under
# both presets (release, debug-asan). Exit status is non-zero on any failure.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh

# Xvfb for the X11 window path (tests/display/test_x11_window.cpp).
xvfb_pid=""
cleanup() { [[ -n "$xvfb_pid" ]] && kill "$xvfb_pid" 2>/dev/null || true; }
trap cleanup EXIT
if [[ -z "${DISPLAY:-}" ]] || ! xdpyinfo >/dev/null 2>&1; then
  for n in $(seq 90 99); do
    [[ -e /tmp/.X11-unix/X$n || -e /tmp/.X$n-lock ]] && continue
    Xvfb ":$n" -screen 0 1280x1024x24 -nolisten tcp >/tmp/svs-xvfb.log 2>&1 &
    xvfb_pid=$!
    export DISPLAY=":$n"
    for _ in $(seq 50); do xdpyinfo >/dev/null 2>&1 && break; sleep 0.1; done
    break
  done
  xdpyinfo >/dev/null 2>&1 || { echo "test.sh: Xvfb did not start (see /tmp/svs-xvfb.log)"; exit 1; }
fi
echo "test.sh: DISPLAY=$DISPLAY"

presets=("$@")
[[ ${#presets[@]} -eq 0 ]] && presets=(release debug-asan)
for preset in "${presets[@]}"; do
  echo "== preset $preset: configure, build, test"
  cmake --preset "$preset" >/dev/null
  cmake --build --preset "$preset" -j "$(nproc)"
  ctest --preset "$preset" -j "$(nproc)"
done

# Datalink against a real kernel (SocketCAN vcan0, gpio-sim) under qemu, using
# the release build's test binary; then every decoder's fuzz target for a
# bounded time (clang-14 + libFuzzer, build/fuzz). Both fail loudly.
if [[ " ${presets[*]} " == *" release "* ]]; then
  echo "== datalink: kernel tests in qemu"
  bash scripts/kernel-tests.sh build/release
fi
echo "== datalink: fuzzing (${SVS_FUZZ_SECONDS:-15} s per target)"
bash tests/fuzz/fuzz.sh "${SVS_FUZZ_SECONDS:-15}"

# Opt-in (installs Debian's FlightGear, about 1.8 GB): both FlightGear output
# formats and JSBSim against the display's decoders (docs/protocols/flightgear.md).
if [[ ${SVS_FLIGHTGEAR:-0} == 1 ]]; then
  echo "== datalink: FlightGear and JSBSim end to end"
  bash scripts/flightgear-e2e.sh release
fi
