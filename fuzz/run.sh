#!/usr/bin/env bash
# Builds the libFuzzer targets with clang (ASan + UBSan) in build-fuzz/ and runs each for a while from a
# seed corpus made of the repository's examples (docs/robustness.md, "Fuzz targets"). Not part of ctest.
#   bash fuzz/run.sh                 # every target, 60 s each
#   bash fuzz/run.sh 300 bertini     # one target, 300 s
# Findings (crashing inputs) land in build-fuzz/artifacts/TARGET/; reproduce one with
#   build-fuzz/fuzz/fuzz_TARGET build-fuzz/artifacts/TARGET/crash-...
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-60}"
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(bertini motion linkage tasks functions set_file checkpoint)
build=build-fuzz
flags="-g -O1 -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"

cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_COMPILER=clang++ \
  -DCMAKE_CXX_FLAGS="$flags" -DSIXBAR_BUILD_FUZZ=ON -DSIXBAR_BUILD_TESTS=OFF -DSIXBAR_BUILD_BENCH=OFF \
  ${CMAKE_CXX_COMPILER_LAUNCHER:+-DCMAKE_CXX_COMPILER_LAUNCHER=$CMAKE_CXX_COMPILER_LAUNCHER} >/dev/null
cmake --build "$build" --target $(printf 'fuzz_%s ' "${targets[@]}")

# Seed corpora: the shipped examples, and a small set and checkpoint made by the regular build's sixbar
# (without their 8-byte checksums, which the targets append; $SIXBAR names another binary).
corpus="$build/corpus"
mkdir -p "$corpus"/{bertini,motion,linkage,tasks,functions,set_file,checkpoint}
cp examples/systems/*.input "$corpus/bertini/"
cp data/magpie/motion.json "$corpus/motion/"
cp examples/linkage.json "$corpus/linkage/"
cp examples/tasks.json "$corpus/tasks/"
sixbar="${SIXBAR:-build/sixbar}"
[ -x "$sixbar" ] || { echo "fuzz/run.sh: no $sixbar: build it first (the README's commands) or set SIXBAR" >&2; exit 2; }
seeds="$build/seeds"
rm -rf "$seeds"
"$sixbar" fit --out "$seeds/fit" >/dev/null
cp "$seeds/fit/functions.json" "$corpus/functions/"
"$sixbar" generic --out "$seeds/set.sxs" --threads 1 --seed 3 --target-orbits 2 --quiet >/dev/null
head -c -8 "$seeds/set.sxs" > "$corpus/set_file/set.sxs"
head -c -8 "$seeds/set.sxs.checkpoint" > "$corpus/set_file/set.checkpoint"
head -c -8 "$seeds/set.sxs.checkpoint" > "$corpus/checkpoint/set.checkpoint"

export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=0}"  # the tracker's thread-local scratch outlives the run
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1}"
status=0
for target in "${targets[@]}"; do
  mkdir -p "$build/artifacts/$target" "$build/work/$target"
  echo "== fuzz_$target: $seconds s"
  if ! "$build/fuzz/fuzz_$target" "$build/work/$target" "$corpus/$target" -max_total_time="$seconds" \
      -max_len=16384 -timeout=20 -rss_limit_mb=4096 -print_final_stats=1 \
      -artifact_prefix="$build/artifacts/$target/" 2>"$build/artifacts/$target/log.txt"; then
    echo "fuzz_$target: FINDING, see $build/artifacts/$target/ (log.txt)"
    status=1
  fi
  grep -E "^stat::number_of_executed_runs|^stat::peak_rss_mb|Done [0-9]+ runs" "$build/artifacts/$target/log.txt" || true
done
exit $status
