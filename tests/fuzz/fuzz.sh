#!/usr/bin/env bash
# Builds the libFuzzer targets with clang-14 (ASan + UBSan, coverage on the
# datalink library) in build/fuzz and runs each for a bounded time over a
# scratch copy of its corpus (tests/fuzz/corpus/<target>, never modified).
#   bash tests/fuzz/fuzz.sh [SECONDS_PER_TARGET]     (default 15)
set -euo pipefail
cd "$(dirname "$0")/../.."
SECS=${1:-15}
B=build/fuzz
FLAGS="-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined"
if [[ ! -f $B/build.ninja ]]; then
  CC=clang-14 CXX=clang++-14 cmake -S . -B "$B" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSVS_WERROR=OFF \
    -DCMAKE_C_FLAGS="$FLAGS" -DCMAKE_CXX_FLAGS="$FLAGS" >/dev/null
fi
cmake --build "$B" --target svs_fuzzers -j "$(nproc)" >/dev/null
SCRATCH=$(mktemp -d /tmp/svs-fuzz.XXXXXX)
trap 'rm -rf "$SCRATCH"' EXIT
fail=0
for f in "$B"/tests/fuzz/fuzz_*; do
  t=$(basename "$f"); t=${t#fuzz_}
  mkdir -p "$SCRATCH/$t"
  cp tests/fuzz/corpus/"$t"/* "$SCRATCH/$t/"
  if ! "$f" -max_total_time="$SECS" -max_len=4096 -timeout=10 -rss_limit_mb=2048 -artifact_prefix="$SCRATCH/$t-" \
        "$SCRATCH/$t" >"$SCRATCH/$t.log" 2>&1; then
    echo "fuzz: $t FAILED"; tail -n 40 "$SCRATCH/$t.log"
    mkdir -p build/fuzz-artifacts && cp "$SCRATCH/$t-"* build/fuzz-artifacts/ 2>/dev/null || true
    fail=1
    continue
  fi
  runs=$(grep -ao 'Done [0-9]* runs' "$SCRATCH/$t.log" | tail -1 | awk '{print $2}')
  echo "fuzz: $t ok, ${runs:-?} executions in ${SECS}s"
done
exit $fail
