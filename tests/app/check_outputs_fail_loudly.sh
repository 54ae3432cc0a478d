#!/bin/sh
# check_outputs_fail_loudly.sh SVS OUT_DIR: ports and files fail loudly.
#  1. Exclusive ports: with `svs monitor` receiving on a port (a real second
#     process), `svs record` on the same port fails, naming the holder, instead
#     of silently taking the display's datagrams.
#  2. A full disk (RLIMIT_FSIZE, SIGXFSZ ignored so write() fails with EFBIG):
#     `svs record` reports the write error, names the file and exits 1.
#  3. The same limit under `svs run`: the frame that cannot be written ends the
#     run with the file named, and no truncated PNG is left behind.
set -u
svs=$1 out=$2
rm -rf "$out"; mkdir -p "$out"
port=$(( 42000 + $$ % 5000 ))
. "$(dirname "$0")/../common/wait_bound.sh"

"$svs" monitor --udp "xplane:$port" --for 60 >"$out/monitor.txt" 2>&1 &
holder=$!
wait_bound "$port"
"$svs" record --udp "xplane:$port" --for 1 --out-dir "$out/rec1" >"$out/record1.txt" 2>&1
rc=$?
kill "$holder" 2>/dev/null; wait "$holder" 2>/dev/null
cat "$out/record1.txt"
[ "$rc" -ne 0 ] || { echo "FAIL: record on a held port exited 0"; exit 1; }
grep -q "held by pid $holder (svs)" "$out/record1.txt" || { echo "FAIL: the holder (pid $holder) is not named"; exit 1; }

# 2. 32 KiB of file at most; the sender writes far more.
( trap '' XFSZ; ulimit -f 64; exec "$svs" record --udp "xplane:$port" --for 3 --out-dir "$out/rec2" ) >"$out/record2.txt" 2>&1 &
rec=$!
wait_bound "$port"
python3 - "$port" <<'PY'
import socket, sys, time
s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
for i in range(400):
    s.sendto(b"DATA*" + bytes(36 * 8), ("127.0.0.1", int(sys.argv[1])))
    time.sleep(0.002)
PY
wait "$rec"
rc=$?
cat "$out/record2.txt"
[ "$rc" -eq 1 ] || { echo "FAIL: record on a full disk exited $rc, expected 1"; exit 1; }
grep -q "error: pcap: writing $out/rec2/udp.pcap: File too large" "$out/record2.txt" || { echo "FAIL: no write error naming the file"; exit 1; }

# 3. svs run's captured frames (a 512x384 PNG is larger than 32 KiB).
( trap '' XFSZ; ulimit -f 64; exec "$svs" run --frames 30 --capture-every 10 --size 512x384 --out-dir "$out/run" ) >"$out/run.txt" 2>&1
rc=$?
cat "$out/run.txt"
[ "$rc" -eq 1 ] || { echo "FAIL: svs run on a full disk exited $rc, expected 1"; exit 1; }
grep -q "cannot write $out/run/frame_00000.png: File too large" "$out/run.txt" || { echo "FAIL: no write error naming the frame"; exit 1; }
if ls "$out/run/" | grep -q 'png'; then echo "FAIL: a partial PNG was left behind:"; ls -la "$out/run"; exit 1; fi
echo "ok: held port refused with its holder named; full disk reported by record and run, nothing truncated left"
