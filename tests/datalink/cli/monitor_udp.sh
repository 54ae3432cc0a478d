#!/usr/bin/env bash
# svs monitor end to end on loopback: X-Plane DATA datagrams (record 17: pitch 5,
# roll 10, true heading 90) sent with bash's /dev/udp reach the state store and
# show up in the JSON lines; a garbage datagram is counted as a decode error.
set -euo pipefail
svs=$1
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
port=$(( 42000 + RANDOM % 2000 ))
"$svs" monitor --udp "xplane:$port" --bind 127.0.0.1 --for 6 --interval 0.5 >"$out/lines" 2>"$out/err" &
pid=$!
# The port is bound once the first line is out (a sanitizer build on a loaded
# machine can take seconds to start; datagrams sent before are lost).
for _ in $(seq 100); do
  [[ -s "$out/lines" ]] && break
  sleep 0.1
done
record17='\x11\x00\x00\x00\x00\x00\xa0\x40\x00\x00\x20\x41\x00\x00\xb4\x42\x00\x00\x70\xc4\x00\x00\x70\xc4\x00\x00\x70\xc4\x00\x00\x70\xc4\x00\x00\x70\xc4'
# Keep sending for 1.5 s so a slow start (sanitizer builds) still receives some.
for _ in $(seq 15); do
  printf "DATA\x00${record17}" >"/dev/udp/127.0.0.1/$port"
  sleep 0.1
done
printf 'not an x-plane datagram' >"/dev/udp/127.0.0.1/$port"
wait "$pid"
last=$(tail -n 1 "$out/lines")
echo "$last"
grep -q '"pitch' <<<"$last" || { echo "FAIL: no pitch in the last line"; cat "$out/err"; exit 1; }
grep -Eq '"pitch[^}]*"value": ?5(\.0+)?[,}]' <<<"$last" || { echo "FAIL: pitch is not 5"; exit 1; }
grep -Eq '"roll[^}]*"value": ?10(\.0+)?[,}]' <<<"$last" || { echo "FAIL: roll is not 10"; exit 1; }
grep -q '"bad_magic":1' <<<"$last" || { echo "FAIL: the garbage datagram was not counted"; exit 1; }
grep -q '"quality":"stale"' <<<"$last" || { echo "FAIL: values older than their limit are not stale"; exit 1; }
echo "monitor_udp: ok"
