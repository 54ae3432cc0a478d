#!/usr/bin/env bash
# End-to-end test against the real FlightGear and JSBSim (Debian 12's
# flightgear 2020.3 package, about 1.8 GB with its data: opt-in, never part of
# the default test run). `SVS_FLIGHTGEAR=1 bash scripts/test.sh` runs it; alone:
#   bash scripts/flightgear-e2e.sh [PRESET]          (default release; root or sudo)
#
# 1. installs flightgear when /usr/games/fgfs is missing, builds the small
#    flightgear_capture_decode tool (the display's own decoders + Ingest);
# 2. FlightGear: installs sim/flightgear/svs.xml into FG_ROOT/Protocol, flies the
#    c172p headless under Xvfb near PHLI (Kauai) with both outputs
#    (--generic ... svs on 5500 and --native-fdm on 5501, 10 Hz), records every
#    datagram and samples FlightGear's own property values over --telnet, flying
#    and then frozen; decodes the capture and prints messages received, decode
#    errors and the max error per field per format (scripts/flightgear_e2e.py);
# 3. JSBSim (the JSBSim program of the same package) flies FlightGear's c172p
#    alone (sim/flightgear/jsbsim/) with <output type="FLIGHTGEAR"> to 5501 and
#    its own values as CSV; the decoded datagrams are compared with the CSV.
# Exit status non-zero when anything fails. Outputs in build/flightgear-e2e/.
set -euo pipefail
cd "$(dirname "$0")/.."
ROOT=$PWD
PRESET=${1:-release}
OUT=$ROOT/build/flightgear-e2e
FG_ROOT=${FG_ROOT:-/usr/share/games/flightgear}
SUDO=""; [[ $(id -u) -eq 0 ]] || SUDO=sudo

if [[ ! -x /usr/games/fgfs || ! -x /usr/games/JSBSim || ! -d $FG_ROOT/Aircraft/c172p ]]; then
  echo "flightgear-e2e: installing flightgear (about 1.8 GB)"
  $SUDO apt-get install -y --no-install-recommends flightgear xvfb >/dev/null
fi
[[ -f build/$PRESET/build.ninja ]] || cmake --preset "$PRESET" >/dev/null
cmake --build "build/$PRESET" --target flightgear_capture_decode -j "$(nproc)" >/dev/null
DECODE=$ROOT/build/$PRESET/tests/datalink/flightgear_capture_decode
rm -rf "$OUT"; mkdir -p "$OUT"
fail=0

# --- FlightGear, both formats ---
$SUDO install -m 0644 sim/flightgear/svs.xml "$FG_ROOT/Protocol/svs.xml"
# Its own Xvfb on a free display (scripts/test.sh's is 90..99), nothing else drawn on it.
XVFB=""
trap '[[ -n $XVFB ]] && kill $XVFB 2>/dev/null || true' EXIT
for n in $(seq 100 109); do
  [[ -e /tmp/.X11-unix/X$n || -e /tmp/.X$n-lock ]] && continue
  DISP=:$n
  Xvfb "$DISP" -screen 0 640x480x24 -nolisten tcp >"$OUT/xvfb.log" 2>&1 &
  XVFB=$!
  break
done
[[ -n $XVFB ]] || { echo "flightgear-e2e: no free X display in :100..:109"; exit 1; }
sleep 1
if DISPLAY=$DISP python3 scripts/flightgear_e2e.py fly --fg-root "$FG_ROOT" --capture "$OUT/fgfs.cap" \
     --samples "$OUT/fgfs.samples" --log "$OUT/fgfs.log" --fly-s "${SVS_FG_FLY_S:-20}" --frozen-s 5; then
  "$DECODE" "$OUT/fgfs.cap" >"$OUT/fgfs.decoded"
  python3 scripts/flightgear_e2e.py compare --decoded "$OUT/fgfs.decoded" --samples "$OUT/fgfs.samples" || fail=1
else
  echo "flightgear-e2e: FlightGear run failed (see $OUT/fgfs.log)"; fail=1
fi
kill $XVFB 2>/dev/null || true
XVFB=""

# --- JSBSim alone, native FDM ---
J=$OUT/jsbsim
mkdir -p "$J/aircraft/c172p" "$J/systems"
for f in "$FG_ROOT"/Aircraft/c172p/*; do ln -s "$f" "$J/aircraft/c172p/"; done
rm "$J/aircraft/c172p/c172p.xml"
# FlightGear's c172p reads ~90 properties FlightGear provides: declare them first.
# Then the approach autopilot (sim/flightgear/jsbsim/svs-approach-ap.xml).
sed 's|    <system file="bushkit"/>|    <system file="svs-fg-props"/>\n    <system file="svs-approach-ap"/>\n    <system file="bushkit"/>|' \
  "$FG_ROOT/Aircraft/c172p/c172p.xml" >"$J/aircraft/c172p/c172p.xml"
for f in "$FG_ROOT"/Aircraft/Generic/JSBSim/Systems/*; do ln -s "$f" "$J/systems/"; done
cp sim/flightgear/jsbsim/svs-fg-props.xml sim/flightgear/jsbsim/svs-approach-ap.xml "$J/systems/"
cp sim/flightgear/jsbsim/init.xml "$J/aircraft/c172p/init.xml"
cp sim/flightgear/jsbsim/script.xml sim/flightgear/jsbsim/output-native-fdm.xml sim/flightgear/jsbsim/output-truth-csv.xml "$J/"
if python3 scripts/flightgear_e2e.py jsbsim --capture "$OUT/jsbsim.cap" --log "$OUT/jsbsim.log" --fly-s 40 --jsbsim-cwd "$J" -- \
     /usr/games/JSBSim --root="$J" --script="$J/script.xml" --logdirectivefile="$J/output-native-fdm.xml" \
     --logdirectivefile="$J/output-truth-csv.xml" --end=20 --realtime --nohighlight; then
  "$DECODE" "$OUT/jsbsim.cap" >"$OUT/jsbsim.decoded"
  python3 scripts/flightgear_e2e.py compare-jsbsim --decoded "$OUT/jsbsim.decoded" --truth "$J/truth.csv" || fail=1
else
  echo "flightgear-e2e: JSBSim run failed (see $OUT/jsbsim.log)"; fail=1
fi
[[ $fail -eq 0 ]] && echo "flightgear-e2e: ok" || echo "flightgear-e2e: FAILED"
exit $fail
