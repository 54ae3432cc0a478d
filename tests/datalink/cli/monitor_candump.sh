#!/usr/bin/env bash
# svs monitor decoding a candump log of CANaerospace frames: body pitch 311
# (0x137) = 5°, body roll 312 (0x138) = -10° (FLOAT, big-endian), and a
# truncated frame that must be counted as a decode error.
set -euo pipefail
svs=$1
log=$(mktemp --suffix=.log)
trap 'rm -f "$log"' EXIT
cat >"$log" <<'LOG'
(1436509052.249713) vcan0 137#0102000040A00000
(1436509052.269713) vcan0 137#0102000140A00000
(1436509052.289713) vcan0 138#01020000C1200000
(1436509052.309713) vcan0 137#0102
LOG
last=$("$svs" monitor --candump "canaerospace:$log" --for 0.5 --interval 0.2 | tail -n 1)
echo "$last"
grep -Eq '"pitch":\{"value":5[,.]' <<<"$last" || { echo "FAIL: pitch is not 5"; exit 1; }
grep -Eq '"roll":\{"value":-10[,.]' <<<"$last" || { echo "FAIL: roll is not -10"; exit 1; }
grep -q '"messages":3' <<<"$last" || { echo "FAIL: expected 3 decoded messages"; exit 1; }
grep -q '"too_short":1' <<<"$last" || { echo "FAIL: the truncated frame was not counted"; exit 1; }
echo "monitor_candump: ok"
