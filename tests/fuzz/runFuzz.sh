#!/usr/bin/env bash
# Runs one libFuzzer target for a bounded time (ctest label `fuzz`, docs/testing.md):
#   runFuzz.sh TARGET SECONDS WORK_FOLDER SEED...
# SEED is a file or a folder of files; they are copied into WORK_FOLDER/corpus, which
# the fuzzer grows (kept between runs, so a local rerun starts where the last ended).
# A finding (crash, sanitizer report, leak, timeout of one input, out of memory) fails
# the test; its input is saved as WORK_FOLDER/crash-* (or leak-*, timeout-*, oom-*):
# rerun it with `TARGET FILE`. Leaks and interceptor findings inside HDF5's C library
# are upstream's and suppressed (tests/fuzz/hdf5.*.supp).
set -euo pipefail
target=$1 seconds=$2 work=$3
shift 3
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
mkdir -p "$work/corpus"
for seed in "$@"; do
  if [ -d "$seed" ]; then cp -f "$seed"/* "$work/corpus/"; else cp -f "$seed" "$work/corpus/"; fi
done
export ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}suppressions=$here/hdf5.asan.supp"
export LSAN_OPTIONS="${LSAN_OPTIONS:+$LSAN_OPTIONS:}suppressions=$here/hdf5.lsan.supp"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:+$UBSAN_OPTIONS:}print_stacktrace=1:halt_on_error=1"
export OMP_NUM_THREADS=1
exec "$target" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=65536 \
  -print_final_stats=1 -artifact_prefix="$work/" "$work/corpus"
