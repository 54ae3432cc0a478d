#!/bin/sh
# check_input_limits.sh SVS OUT_DIR DEFAULT_SCENARIO: every documented size
# cap (docs/config.md "Limits") refuses its input at load with one line on
# stderr naming the limit, and a non-zero exit: the image size (a flag and a
# scenario's), a scenario's weather cells and a runways CSV's rows.
set -u
svs=$1 out=$2 default_scenario=$3
rm -rf "$out"; mkdir -p "$out"
failed=0
# expect NAME PATTERN COMMAND...
expect() {
  name=$1 pattern=$2
  shift 2
  "$@" >"$out/$name.stdout" 2>"$out/$name.stderr"
  rc=$?
  lines=$(grep -c . "$out/$name.stderr")
  if [ "$rc" -eq 0 ] || [ "$lines" -ne 1 ] || ! grep -q "$pattern" "$out/$name.stderr"; then
    echo "FAIL $name: exit $rc, $lines stderr lines, expected one matching '$pattern':"
    cat "$out/$name.stderr"
    failed=1
  else
    echo "ok $name (exit $rc): $(cat "$out/$name.stderr")"
  fi
}

expect image-flag "svs: error: image 8192x4096 is over the image size limit of 16777216 pixels" \
  "$svs" render --size 8192x4096 -o "$out/big.png"

sed 's/^width_px = .*/width_px = 8192/; s/^height_px = .*/height_px = 8192/' "$default_scenario" >"$out/huge.toml"
expect image-scenario "huge.toml.*width_px x height_px must be at most 16777216 pixels (the image size limit" \
  "$svs" replay "$out/huge.toml" --out "$out/huge"

cp "$default_scenario" "$out/cells.toml"
for i in $(seq 65); do
  printf '\n[[weather.cells]]\nname = "cell %d"\nalong_nm = 2.5\nright_nm = 1\nradius_nm = 1\npeak_dbz = 40\n' "$i" >>"$out/cells.toml"
done
expect weather-cells "cells.toml: weather.cells: 66 cells is over the limit of 64 weather cells" \
  "$svs" replay "$out/cells.toml" --out "$out/cells"

{
  echo "id,airport_ident,le_ident,le_latitude_deg,le_longitude_deg,he_ident,he_latitude_deg,he_longitude_deg"
  seq 100001 | awk '{ printf "%d,X%d,09,46.5,8.0,27,46.5,8.01\n", $1, $1 }'
} >"$out/runways.csv"
printf '[runways]\nfile = "%s"\n' "$out/runways.csv" >"$out/runways.toml"
expect runway-rows "runways.csv: runways CSV: more than 100000 rows (the runway rows limit" \
  "$svs" render --config "$out/runways.toml" --size 160x120 -o "$out/runways.png"

exit $failed
