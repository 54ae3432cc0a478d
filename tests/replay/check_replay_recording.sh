#!/bin/sh
# check_replay_recording.sh SVS OUT_DIR — replay-driven CI end to end (issue 20):
#  1. `svs sim default` sends live over loopback UDP while `svs record` records
#     it (a second recorder on the same ports is refused: the ports are exclusive);
#     the sender is stopped for 1.5 s: the gap replays as stale, annunciated frames;
#  2. `svs replay RECORDING` twice: byte-identical frames;
#  3. goldens made from the first run (--update-golden); the second run against
#     them passes, with its report;
#  4. a 2° heading alignment in the configuration fails against them (exit 2),
#     with the diff images and report.json/report.html naming the frames;
#  5. the render times against a baseline: the first run's passes; a baseline ten
#     times faster is a regression (exit 2);
#  6. a capture by tcpdump (the real program, Ethernet link layer on lo) of the
#     same live traffic replays with --udp PROTO:PORT, every datagram delivered.
set -u
svs=$1 out=$2
rm -rf "$out"; mkdir -p "$out"
fail() { echo "FAIL: $*"; exit 1; }
base=$(( 43000 + $$ % 4000 ))
px=$base pg=$((base + 1)) pw=$((base + 2))
. "$(dirname "$0")/../common/wait_bound.sh"

# The display the traffic is for: the default scenario's procedural valley.
cat >"$out/display.toml" <<'TOML'
[terrain]
procedural_seed = 1
[camera]
lat_deg = 46.5
lon_deg = 8.0
TOML

# 1. Record 8 s of the live simulator.
"$svs" record --udp "xplane:$px,gdl90:$pg,weather:$pw" --config "$out/display.toml" --for 10 --out-dir "$out/rec" \
  >"$out/record.txt" 2>&1 &
recorder=$!
wait_bound "$pw"
"$svs" record --udp "xplane:$px" --for 1 --out-dir "$out/rec-second" >"$out/record-second.txt" 2>&1 \
  && fail "a second recorder on port $px was let in"
grep -q "held by pid $recorder" "$out/record-second.txt" || { cat "$out/record-second.txt"; fail "the port's holder is not named"; }
# The sender stops for 1.5 s after 3 s (SIGSTOP): a real gap in the recording.
"$svs" sim default --udp 127.0.0.1 --port "xplane:$px" --port "gdl90:$pg" --port "weather:$pw" >"$out/sim.txt" 2>&1 &
sender=$!
sleep 3; kill -STOP "$sender"; sleep 1.5; kill -CONT "$sender"; sleep 3.5; kill -INT "$sender"; wait "$sender"
wait "$recorder" || { cat "$out/record.txt"; fail "svs record exited non-zero"; }
cat "$out/record.txt"
grep -q " 0 write errors, 0 dropped" "$out/record.txt" || fail "the recording lost messages"
for f in manifest.toml display.toml udp.pcap; do [ -s "$out/rec/$f" ] || fail "the recording has no $f"; done
grep -q "protocol = 'weather'" "$out/rec/manifest.toml" || fail "the manifest does not name the weather stream"

# 2. Two replays, the same frames.
replay() {  # replay NAME [options...]
  name=$1; shift
  "$svs" replay "$out/rec" --size 256x192 --rate 10 --every 0.5 --out "$out/$name" "$@" >"$out/$name.txt" 2>&1
}
replay run1 || { cat "$out/run1.txt"; fail "replay 1"; }
replay run2 || { cat "$out/run2.txt"; fail "replay 2"; }
cat "$out/run1.txt"
n=$(ls "$out/run1" | grep -c '^frame-[0-9]*\.png$')
[ "$n" -ge 12 ] || fail "only $n frames written"
for f in "$out"/run1/frame-[0-9]*.png; do
  cmp -s "$f" "$out/run2/$(basename "$f")" || fail "$(basename "$f") differs between two replays"
done
grep -q '"recording": "rec"' "$out/run1/stats.json" || fail "stats.json does not name the recording"
# The gap shows as what it is: frames without the terrain, stale values annunciated.
gap=$(sed -n 's/.*"frames_without_terrain": \([0-9]*\).*/\1/p' "$out/run1/stats.json")
[ "${gap:-0}" -ge 5 ] || { grep -A2 annunciated "$out/run1/stats.json"; fail "the 1.5 s gap left ${gap:-no} frames without terrain"; }
grep -q '"annunciated_frames": {"' "$out/run1/stats.json" || fail "no annunciation during the gap"

# 3. Goldens from run 1; run 3 against them passes.
replay accept --golden "$out/golden" --update-golden || { cat "$out/accept.txt"; fail "--update-golden"; }
[ "$(ls "$out/golden" | grep -c '^frame-[0-9]*\.png$')" -eq "$n" ] || fail "--update-golden did not accept $n frames"
replay pass --golden "$out/golden" || { cat "$out/pass.txt"; fail "a replay differs from its own goldens"; }
grep -q "golden: 0 of $n frames differ" "$out/pass.txt" || { cat "$out/pass.txt"; fail "no golden summary"; }
grep -q '"passed": true' "$out/pass/golden/report.json" || fail "report.json does not say passed"
[ -s "$out/pass/golden/report.html" ] || fail "no report.html"

# 4. A 2° heading alignment error: the frames differ, exit 2, with the report.
printf '[datalink]\nheading_alignment_deg = 2.0\n' >"$out/offset.toml"
replay offset --config "$out/offset.toml" --golden "$out/golden"
rc=$?
cat "$out/offset.txt"
[ "$rc" -eq 2 ] || fail "a 2-degree heading offset exited $rc, not 2"
grep -q '"passed": false' "$out/offset/golden/report.json" || fail "report.json does not say failed"
ls "$out"/offset/golden/*-side-by-side.png >/dev/null 2>&1 || fail "no side-by-side diff image"
ls "$out"/offset/golden/*-difference.png >/dev/null 2>&1 || fail "no difference image"
grep -q "data:image/png;base64," "$out/offset/golden/report.html" || fail "report.html embeds no failing frame"
failed=$(sed -n 's/.*"frames_failed": \([0-9]*\).*/\1/p' "$out/offset/golden/report.json")
[ "$failed" -ge $((n / 2)) ] || fail "only $failed of $n frames failed with a 2-degree offset"

# 5. Timing against a baseline: its own (wide tolerance: a loaded CI machine's
#    noise between runs), and one ten times faster.
replay timing --baseline "$out/run1/stats.json" --timing-tolerance 1.0 || { cat "$out/timing.txt"; fail "timing against run 1"; }
grep -q "within the noise" "$out/timing.txt" || fail "no timing verdict"
python3 - "$out/run1/stats.json" "$out/fast.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
json.dump({"render_ms_samples": [v / 10 for v in s["render_ms_samples"]]}, open(sys.argv[2], "w"))
PY
replay slower --baseline "$out/fast.json"
rc=$?
cat "$out/slower.txt"
[ "$rc" -eq 2 ] || fail "a 10x slower replay exited $rc, not 2"
grep -q "timing regression" "$out/slower.txt" || fail "no regression message"
# 6. tcpdump's own capture of live traffic, replayed as a bare .pcap.
command -v tcpdump >/dev/null || fail "tcpdump is not installed (scripts/setup.sh installs it)"
tcpdump -i lo -n -U -w "$out/tcpdump.pcap" "udp and (dst port $px or dst port $pg)" >"$out/tcpdump.txt" 2>&1 &
dumper=$!
for _ in $(seq 100); do grep -q "listening on" "$out/tcpdump.txt" && break; sleep 0.1; done
grep -q "listening on" "$out/tcpdump.txt" || { cat "$out/tcpdump.txt"; fail "tcpdump did not start (it needs root or CAP_NET_RAW)"; }
"$svs" monitor --udp "xplane:$px,gdl90:$pg" --for 5 >"$out/monitor.txt" 2>&1 &
monitor=$!
wait_bound "$pg"
timeout -s INT 4 "$svs" sim default --udp 127.0.0.1 --port "xplane:$px" --port "gdl90:$pg" --port "weather:$pw" >"$out/sim2.txt" 2>&1
wait "$monitor"
sleep 0.5; kill -INT "$dumper"; wait "$dumper"
cat "$out/tcpdump.txt"
captured=$(sed -n 's/^\([0-9]*\) packets captured.*/\1/p' "$out/tcpdump.txt")
[ "${captured:-0}" -gt 50 ] || fail "tcpdump captured ${captured:-no} packets"
"$svs" replay "$out/tcpdump.pcap" --out "$out/no-ports" >"$out/no-ports.txt" 2>&1 && fail "a bare capture replayed without --udp"
grep -q "give --udp PROTO:PORT" "$out/no-ports.txt" || { cat "$out/no-ports.txt"; fail "no hint to give --udp"; }
"$svs" replay "$out/tcpdump.pcap" --udp "xplane:$px,gdl90:$pg" --config "$out/display.toml" --size 256x192 --rate 10 \
  --every 1 --out "$out/tcpdump-replay" >"$out/tcpdump-replay.txt" 2>&1 || { cat "$out/tcpdump-replay.txt"; fail "replay of the tcpdump capture"; }
cat "$out/tcpdump-replay.txt"
delivered=$(awk '/^  (xplane|gdl90):/ {n += $5} END {print n}' "$out/tcpdump-replay.txt")
[ "$delivered" -eq "$captured" ] || fail "$captured datagrams captured, $delivered replayed"

echo "PASS: recorded, replayed twice identically, goldens pass, a 2-degree offset fails ($failed of $n frames), timing checked, a tcpdump capture of $captured datagrams replayed"
