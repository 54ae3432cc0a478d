#!/bin/sh
# check_recording_goldens.sh SVS RECORDING OUT DEM — a committed recording
# replayed against its goldens (RECORDING/golden), exactly the CI job of
# docs/replay-ci.md; 77 (skip) when the recording's DEM is not here.
#   SVS_UPDATE_GOLDEN=1 accepts the frames instead (look at them, then commit).
set -u
svs=$1 rec=$2 out=$3 dem=$4
[ -f "$dem" ] || { echo "SKIP: no $dem (../shared/data absent): the recording's DEM"; exit 77; }
rm -rf "$out"
if [ -n "${SVS_UPDATE_GOLDEN:-}" ]; then
  exec "$svs" replay "$rec" --size 320x240 --rate 10 --every 2 --out "$out" --golden "$rec/golden" --update-golden
fi
"$svs" replay "$rec" --size 320x240 --rate 10 --every 2 --out "$out" --golden "$rec/golden"
rc=$?
[ "$rc" -eq 0 ] || { echo "FAIL: exit $rc; the report: $out/golden/report.html"; exit 1; }
grep -q '"passed": true' "$out/golden/report.json" || { echo "FAIL: report.json does not say passed"; exit 1; }
grep -q '"frames_without_terrain": 0' "$out/stats.json" || { echo "FAIL: frames without terrain in a recording of normal flight"; grep -A3 annunciated "$out/stats.json"; exit 1; }
echo "PASS: $(basename "$rec") matches its goldens"
