#!/bin/sh
# A short fuzz run, as CI makes it (`sh setup.sh test` calls this last): builds the libFuzzer targets with
# clang (-fsanitize=fuzzer,address,undefined, -O1) in build-fuzz/, then runs each for FUZZ_SECONDS (default
# 30) from a seed corpus of tests/data and the bundled examples, two at a time (JOBS=1: one). A crash, a
# sanitizer report, a leak, an input slower than 25 s or a run past 1.5 GiB fails it; the input that did is
# left in build-fuzz/artifacts/ (replay: build-fuzz/fuzz/fuzz_NAME FILE) and belongs in a regression test.
set -eu
cd "$(dirname "$0")/.."
JOBS=${JOBS:-2}
FUZZ_SECONDS=${FUZZ_SECONDS:-30}
dir=build-fuzz
targets="fuzz_obj fuzz_stl fuzz_ply fuzz_off fuzz_gltf fuzz_glb fuzz_json_depth fuzz_gltf_textures"

t0=$(date +%s)
CC=clang CXX=clang++ cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=Fuzz -DCMAKE_CXX_FLAGS_FUZZ="-O1 -gline-tables-only" \
  -DFLOWFOLD_FUZZ=ON -DFLOWFOLD_TESTS=OFF -DFLOWFOLD_BENCH=OFF >/dev/null
# shellcheck disable=SC2086
cmake --build "$dir" -j "$JOBS" --target $targets
echo "fuzz: built $targets in $(($(date +%s) - t0)) s"

# Seeds per target: the valid files of its format and their mutations (tests/data/make_fuzz_corpus.py).
seeds() {
  case $1 in
    fuzz_obj) ls tests/data/cube/*.obj tests/data/obj/textured/*.obj tests/data/fuzz/*.obj.* ;;
    fuzz_stl) ls tests/data/cube/*.stl tests/data/fuzz/*.stl.* ;;
    fuzz_ply) ls tests/data/cube/*.ply tests/data/fuzz/*.ply.* ;;
    fuzz_off) ls tests/data/cube/*.off tests/data/fuzz/*.off.* ;;
    fuzz_glb) ls tests/data/cube/*.glb tests/data/fuzz/*.glb.* ;;
    fuzz_gltf | fuzz_json_depth) ls tests/data/cube/*.gltf tests/data/gltf/*.gltf tests/data/fuzz/*.gltf.* examples/*.gltf ;;
    fuzz_gltf_textures) ls examples/*.gltf tests/data/cube/*.glb tests/data/cube/*.gltf tests/data/gltf/*.gltf ;;
  esac
}

run() {  # run TARGET: a fresh corpus dir seeded, then libFuzzer for FUZZ_SECONDS
  corpus="$dir/corpus/$1"
  rm -rf "$corpus"
  mkdir -p "$corpus" "$dir/artifacts"
  seeds "$1" | while read -r f; do cp "$f" "$corpus/"; done
  UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 "$dir/fuzz/$1" "$corpus" -max_total_time="$FUZZ_SECONDS" \
    -rss_limit_mb=1536 -timeout=25 -artifact_prefix="$dir/artifacts/$1-" -print_final_stats=1 \
    >"$dir/$1.log" 2>&1
}

failed=""
report() {  # report TARGET PID: waits for its run
  if wait "$2"; then
    echo "fuzz: $1: $(awk '/^stat::number_of_executed_units/ {print $2}' "$dir/$1.log") runs in $FUZZ_SECONDS s, clean"
  else
    echo "fuzz: $1 FAILED; the end of $dir/$1.log:" >&2
    tail -n 40 "$dir/$1.log" >&2
    failed="$failed $1"
  fi
}

# Two at a time (one per core) when JOBS allows it.
# shellcheck disable=SC2086
set -- $targets
while [ $# -gt 0 ]; do
  a=$1; shift
  run "$a" & pa=$!
  b=""
  if [ $# -gt 0 ] && [ "$JOBS" -gt 1 ]; then
    b=$1; shift
    run "$b" & pb=$!
  fi
  report "$a" "$pa"
  [ -z "$b" ] || report "$b" "$pb"
done
if [ -n "$failed" ]; then
  echo "fuzz: failed:$failed (inputs in $dir/artifacts/)" >&2
  exit 1
fi
