#!/usr/bin/env bash
# Builds the libFuzzer targets (fuzz/: CARMEN parser, YAML configuration, map decoder)
# with clang, AddressSanitizer and UBSan into build-fuzz/, and runs each for SECONDS
# (default 60) on a copy of its seed corpus (fuzz/corpus/NAME). Fails (exit 1) on any
# crash, leak, timeout, out-of-memory or sanitizer report; prints per target the
# executions (libFuzzer's final stats) and the number of crashes. Reproducers and logs
# are kept in build-fuzz/fuzz-run/.
#   tools/scripts/fuzz.sh [SECONDS]
set -euo pipefail
cd "$(dirname "$0")/../.."
seconds=${1:-60}
build=build-fuzz
targets=(fuzz_carmen fuzz_config fuzz_map)

CC=clang CXX=clang++ cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DUMBRA_FUZZ=ON -DUMBRA_BUILD_TESTS=OFF >/dev/null
cmake --build "$build" --target "${targets[@]}" -j"${UMBRA_JOBS:-2}"

run="$build/fuzz-run"
rm -rf "$run"
mkdir -p "$run"
export ASAN_OPTIONS="detect_leaks=1:halt_on_error=1:abort_on_error=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
failed=0
for target in "${targets[@]}"; do
  name=${target#fuzz_}
  corpus="$run/$name-corpus"
  artifacts="$run/$name-artifacts"
  log="$run/$name.log"
  mkdir -p "$corpus" "$artifacts"
  cp fuzz/corpus/"$name"/* "$corpus"/
  dict=()
  [ -f fuzz/dict/"$name".dict ] && dict=("-dict=fuzz/dict/$name.dict")
  rc=0
  "$build/bin/$target" "$corpus" "${dict[@]}" -max_total_time="$seconds" -rss_limit_mb=2048 -timeout=10 \
    -print_final_stats=1 -artifact_prefix="$artifacts/" >"$log" 2>&1 || rc=$?
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  [ -n "$execs" ] || execs=$(sed -n 's/^#\([0-9]*\).*/\1/p' "$log" | tail -1)
  crashes=$(find "$artifacts" -type f | wc -l)
  reports=$(grep -c -E '^==[0-9]+==ERROR|runtime error:|^SUMMARY: ' "$log" || true)
  printf 'fuzz: %-12s %10s executions in %ss, %s crashes, exit %s\n' "$target" "${execs:-?}" "$seconds" "$crashes" "$rc"
  if [ "$rc" -ne 0 ] || [ "$crashes" -ne 0 ] || [ "$reports" -ne 0 ]; then
    failed=1
    echo "fuzz: $target FAILED (log $log, reproducers in $artifacts):"
    grep -E -m 20 'ERROR|runtime error|SUMMARY|Test unit written|fuzz_[a-z]+: ' "$log" | sed 's/^/  /' || true
  fi
done
[ "$failed" -eq 0 ] || { echo "fuzz: FAILED"; exit 1; }
echo "fuzz: all targets clean"
