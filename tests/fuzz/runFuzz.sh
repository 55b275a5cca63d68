#!/usr/bin/env bash
# Runs one libFuzzer target for a bounded time (ctest label `fuzz`, docs/testing.md):
#   runFuzz.sh TARGET SECONDS WORK_FOLDER SEED...
# SEED is a file or a folder of files; they are copied into WORK_FOLDER/corpus, which
# the fuzzer grows (kept between runs, so a local rerun starts where the last ended).
# A finding in our code (crash, sanitizer report, leak, one input over 10 s or 2 GB)
# fails the test; its input is left as WORK_FOLDER/crash-* (or leak-*, timeout-*,
# oom-*, slow-unit-*): replay it with `TARGET FILE`. A finding inside HDF5's own C
# library (classifyFinding.sh) is upstream's: its input and report are kept as
# WORK_FOLDER/upstream-*, and fuzzing goes on for the time left. LeakSanitizer
# ignores memory allocated inside libhdf5 (hdf5.lsan.supp). WETGRAN_FUZZ_SEED: see below.
set -euo pipefail
target=$1 seconds=$2 work=$3
shift 3
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
mkdir -p "$work/corpus"
for seed in "$@"; do
  if [ -d "$seed" ]; then cp -f "$seed"/* "$work/corpus/"; else cp -f "$seed" "$work/corpus/"; fi
done
# HDF5 trusts sizes read from a damaged file and mallocs them; a null return makes it
# fail cleanly, which is what we want from it (our own allocations are bounded).
export ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}allocator_may_return_null=1"
export LSAN_OPTIONS="${LSAN_OPTIONS:+$LSAN_OPTIONS:}suppressions=$here/hdf5.lsan.supp"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:+$UBSAN_OPTIONS:}print_stacktrace=1:halt_on_error=1"
export OMP_NUM_THREADS=1
end=$((SECONDS + seconds))
upstream=0
while :; do
  left=$((end - SECONDS))
  [ "$left" -gt 0 ] || break
  log="$work/last.log"
  before=$(ls "$work" | grep -E '^(crash|leak|timeout|oom|slow-unit)-' || true)
  # WETGRAN_FUZZ_SEED fixes libFuzzer's mutation sequence (CI: a reproducible run);
  # 0, the default, is a new random sequence each time (local fuzzing).
  if "$target" -seed="${WETGRAN_FUZZ_SEED:-0}" -max_total_time="$left" -timeout=10 -rss_limit_mb=2048 -max_len=65536 \
       -print_final_stats=1 -artifact_prefix="$work/" "$work/corpus" > "$log" 2>&1; then
    tail -n 8 "$log"
    break
  fi
  artifact=$(comm -13 <(echo "$before") <(ls "$work" | grep -E '^(crash|leak|timeout|oom|slow-unit)-' || true) | head -n 1)
  if [ -n "$artifact" ] && [ "$("$here/classifyFinding.sh" < "$log")" = upstream ]; then
    upstream=$((upstream + 1))
    mv "$work/$artifact" "$work/upstream-$artifact"
    cp "$log" "$work/upstream-$artifact.log"
    echo "runFuzz.sh: finding inside libhdf5 (upstream), kept as $work/upstream-$artifact; fuzzing on"
    grep -m1 -E 'ERROR|SUMMARY' "$log" || true
    continue
  fi
  cat "$log"
  echo "runFuzz.sh: FINDING in wetgran's code: $work/${artifact:-?}" >&2
  exit 1
done
echo "runFuzz.sh: $(basename "$target"): no finding in our code in ${seconds} s; $upstream inside libhdf5 (upstream, see $work/upstream-*)"
