#!/usr/bin/env bash
# Records a real FlightGear flight as an svs recording (docs/replay-ci.md).
# Opt-in, like scripts/flightgear-e2e.sh: Debian's flightgear package (about
# 1.8 GB) is installed when missing. FlightGear 2020.3 flies the c172p at
# 5,500 ft north-west of Lihue (Kauai) towards Waialeale, sending both its
# generic protocol (sim/flightgear/svs.xml, port 5500) and its native FDM (port
# 5501) at 30 Hz; once its scenery is loaded `svs record` records both for
# SECONDS while the aircraft banks gently right and back, with the Kauai DEM named in the
# manifest. Runs under its own Xvfb.
#
#   bash scripts/record-flightgear.sh OUT_DIR [SECONDS]     (default 20; root or sudo)
#   SVS_FG_RATE=10: FlightGear's output rate (default 30 Hz)
set -euo pipefail
cd "$(dirname "$0")/.."
OUT=${1:?usage: record-flightgear.sh OUT_DIR [SECONDS]}
SECS=${2:-20}
SVS=${SVS:-$PWD/build/release/app/svs}
DEM=${SVS_DEM:-$PWD/../shared/data/dem/N22W160.hgt}
FG_ROOT=${FG_ROOT:-/usr/share/games/flightgear}
SUDO=""; [[ $(id -u) -eq 0 ]] || SUDO=sudo
[[ -x $SVS ]] || { echo "record-flightgear: $SVS not built"; exit 1; }
[[ -f $DEM ]] || { echo "record-flightgear: no DEM at $DEM (../shared/data)"; exit 1; }
if [[ ! -x /usr/games/fgfs || ! -d $FG_ROOT/Aircraft/c172p ]]; then
  echo "record-flightgear: installing flightgear (about 1.8 GB)"
  $SUDO apt-get install -y --no-install-recommends flightgear xvfb >/dev/null
fi
$SUDO install -m 0644 sim/flightgear/svs.xml "$FG_ROOT/Protocol/svs.xml"
rm -rf "$OUT"; mkdir -p "$(dirname "$OUT")"
XVFB=""
trap '[[ -n $XVFB ]] && kill $XVFB 2>/dev/null || true' EXIT
for n in $(seq 110 119); do
  [[ -e /tmp/.X11-unix/X$n || -e /tmp/.X$n-lock ]] && continue
  DISP=:$n
  Xvfb "$DISP" -screen 0 640x480x24 -nolisten tcp >/dev/null 2>&1 &
  XVFB=$!
  break
done
[[ -n $XVFB ]] || { echo "record-flightgear: no free X display in :110..:119"; exit 1; }
sleep 1
LOG=${TMPDIR:-/tmp}/record-flightgear.fgfs.log
DISPLAY=$DISP python3 scripts/flightgear_e2e.py record --lat 22.05 --lon -159.36 --altitude 5500 --heading 280 \
  --elevator-trim "${SVS_FG_TRIM:-0.05}" --rate "${SVS_FG_RATE:-30}" --log "$LOG" --fly-s "$SECS" -- \
  "$SVS" record --udp "fgfs-native:5501,fgfs:5500" --dem "$DEM" --out-dir "$OUT"
echo "record-flightgear: $(du -sh "$OUT" | cut -f1) in $OUT"
