#!/bin/sh
# check_bad_tiles.sh SVS OUT_DIR HGT: a pyramid whose tiles were damaged after
# it was built (a disk error, a bad copy) is not "up to date": prep reads every
# tile back, reports the bad ones and rebuilds. The display drawing the damaged
# pyramid reports each unusable tile on stderr, never on stdout, and still
# writes its frame; svs render then fails with the count (issue 15: exit 1,
# "svs: error: N terrain tiles of pyramid ... failed to load" on stderr).
set -u
svs=$1 out=$2 hgt=$3
[ -f "$hgt" ] || { echo "skipped: $hgt not there (../shared/data, see SOURCES.md)"; [ "${CI:-}" = true ] && exit 1; exit 77; }
rm -rf "$out"; mkdir -p "$out"
pyr="$out/kauai.svsp"
"$svs" prep -q "$hgt" -o "$pyr" >"$out/prep1.txt" 2>&1 || { echo "prep failed:"; cat "$out/prep1.txt"; exit 1; }
# Overwrite 64 KiB just past the 128-byte header: the root tile and the first of level 1.
damage() { dd if=/dev/urandom of="$pyr" bs=1 seek=160 count=65536 conv=notrunc 2>/dev/null; }
damage
cp "$pyr" "$out/damaged.svsp"
"$svs" prep -q "$hgt" -o "$pyr" >"$out/prep2.stdout" 2>"$out/prep2.stderr"
rc=$?
cat "$out/prep2.stdout" "$out/prep2.stderr"
[ "$rc" -eq 0 ] || { echo "prep of the damaged pyramid: exit $rc"; exit 1; }
if grep -q "up to date" "$out/prep2.stdout" "$out/prep2.stderr"; then echo "FAIL: damaged pyramid called up to date"; exit 1; fi
grep -q "had [1-9][0-9]* bad tiles (the first: pyramid .*: tile L[0-9]" "$out/prep2.stderr" || { echo "FAIL: no bad-tile report on stderr"; exit 1; }
grep -q "^prep: [0-9]* tiles in" "$out/prep2.stdout" || { echo "FAIL: not rebuilt"; exit 1; }
"$svs" prep -q "$hgt" -o "$pyr" >"$out/prep3.txt" 2>&1
grep -q "is up to date" "$out/prep3.txt" || { echo "FAIL: the rebuilt pyramid is not up to date:"; cat "$out/prep3.txt"; exit 1; }

"$svs" render --pyramid "$out/damaged.svsp" --lat 22.10 --lon -159.60 --alt-ft 6000 --heading 90 --pitch -5 \
  --size 160x120 -o "$out/damaged.png" >"$out/render.stdout" 2>"$out/render.stderr"
rc=$?
[ "$rc" -eq 1 ] || { echo "FAIL: render of the damaged pyramid: exit $rc, not 1"; cat "$out/render.stderr"; exit 1; }
[ -s "$out/damaged.png" ] || { echo "FAIL: no frame written"; exit 1; }
grep -q "^svs: error: [1-9][0-9]* terrain tiles\{0,1\} of pyramid .* failed to load" "$out/render.stderr" ||
  { echo "FAIL: no count of the failed tiles on stderr:"; cat "$out/render.stderr"; exit 1; }
grep -q "terrain tile L0/x0/y0 unusable" "$out/render.stderr" || { echo "FAIL: the bad root tile is not reported on stderr:"; cat "$out/render.stderr"; exit 1; }
if grep -q "unusable" "$out/render.stdout"; then echo "FAIL: tile errors on stdout"; exit 1; fi
echo "ok: bad tiles reported and rebuilt; tile errors on stderr only, render fails with the count"
