#!/bin/sh
# check_stop_signal.sh SVS OUT_DIR SIGNAL COMMAND ARGS...: starts `svs COMMAND
# ARGS... --out(-dir) OUT_DIR`, sends SIGNAL once it is rendering, and checks
# that it exits 128 + the signal having written its summary file for what ran.
set -u
svs=$1 out=$2 sig=$3
shift 3
rm -rf "$out"
mkdir -p "$out"
case "$1" in
  run) file=timing.json; outflag=--out-dir ;;
  replay) file=stats.json; outflag=--out ;;
  *) echo "unknown command $1"; exit 1 ;;
esac
"$svs" "$@" "$outflag" "$out" >"$out/stdout.txt" 2>"$out/stderr.txt" &
pid=$!
# Rendering has started when the first frame is written (both write frame 0):
# wait for it, however loaded the machine (a background job of a
# non-interactive shell ignores SIGINT until the program installs its handler).
for _ in $(seq 600); do
  ls "$out" | grep -q '^frame[-_]00000.png$' && break
  kill -0 "$pid" 2>/dev/null || break
  sleep 0.1
done
kill -"$sig" "$pid"
wait "$pid"
rc=$?
case "$sig" in TERM) want=143 ;; INT) want=130 ;; esac
cat "$out/stdout.txt"
if [ "$rc" -ne "$want" ]; then echo "exit status $rc, expected $want"; cat "$out/stderr.txt"; exit 1; fi
if [ ! -s "$out/$file" ]; then echo "no $file written"; exit 1; fi
grep -q "stopped by SIG$sig" "$out/stdout.txt" "$out/stderr.txt" || { echo "no 'stopped by SIG$sig' line"; exit 1; }
echo "ok: exit $rc, $file written"
