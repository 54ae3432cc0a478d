#!/bin/sh
# check_stop_signal.sh SVS OUT_DIR SIGNAL COMMAND ARGS...: starts `svs COMMAND
# ARGS... --out(-dir) OUT_DIR`, sends SIGNAL once it is working, and checks
# that it exits 128 + the signal having written its summary for what ran.
#   run, replay: the timing / stats file is written.
#   prep HGT: a 2x2 mosaic of HGT (linked under four names: 10+ s on one
#   thread) is stopped; neither the pyramid nor its temporary file is left.
set -u
svs=$1 out=$2 sig=$3
shift 3
rm -rf "$out"
mkdir -p "$out"
case "$1" in
  run) file=timing.json; set -- "$@" --out-dir "$out"; started='ls "$out" | grep -q "^frame_00000.png$"' ;;
  replay) file=stats.json; set -- "$@" --out "$out"; started='ls "$out" | grep -q "^frame-00000.png$"' ;;
  prep)
    [ -f "$2" ] || { echo "skipped: $2 not there (../shared/data, see SOURCES.md)"; [ "${CI:-}" = true ] && exit 1; exit 77; }
    for name in N22W160 N22W159 N23W160 N23W159; do ln -s "$2" "$out/$name.hgt"; done
    file=""
    set -- prep "$out/N22W160.hgt" "$out/N22W159.hgt" "$out/N23W160.hgt" "$out/N23W159.hgt" --threads 1 -o "$out/mosaic.svsp"
    # Its first line is printed once the handlers are installed, before the inputs are read.
    started='grep -q "^prep: " "$out/stdout.txt"' ;;
  *) echo "unknown command $1"; exit 1 ;;
esac
"$svs" "$@" >"$out/stdout.txt" 2>"$out/stderr.txt" &
pid=$!
# Wait until it is working, however loaded the machine (a background job of a
# non-interactive shell ignores SIGINT until the program installs its handler).
for _ in $(seq 600); do
  eval "$started" && break
  kill -0 "$pid" 2>/dev/null || break
  sleep 0.1
done
[ "$1" = prep ] && sleep 1  # into the horizon map
kill -"$sig" "$pid"
wait "$pid"
rc=$?
case "$sig" in TERM) want=143 ;; INT) want=130 ;; esac
cat "$out/stdout.txt"
if [ "$rc" -ne "$want" ]; then echo "exit status $rc, expected $want"; cat "$out/stderr.txt"; exit 1; fi
grep -q "stopped by SIG$sig" "$out/stdout.txt" "$out/stderr.txt" || { echo "no 'stopped by SIG$sig' line"; exit 1; }
if [ -n "$file" ]; then
  if [ ! -s "$out/$file" ]; then echo "no $file written"; exit 1; fi
  echo "ok: exit $rc, $file written"
else
  if [ -e "$out/mosaic.svsp" ]; then echo "a pyramid was left behind"; exit 1; fi
  if ls "$out" | grep -q 'tmp-'; then echo "temporary file left behind:"; ls "$out"; exit 1; fi
  echo "ok: exit $rc, nothing left behind"
fi
