#!/usr/bin/env bash
# Reads a libFuzzer/sanitizer report on stdin; prints "upstream" if it lies inside
# HDF5's own C library, "ours" otherwise (runFuzz.sh, docs/testing.md). Upstream means:
# the first frame of the report's stack that is not the sanitizer, libFuzzer or libc
# runtime is in libhdf5, and so is that of its "allocated by" stack if it has one (a
# buffer of ours that HDF5 overruns is ours: we sized it). Inlined std:: templates count
# as runtime, so an allocation is attributed to the first frame that asked for it.
awk '
  function runtime(line) {
    return line ~ /__sanitizer|__asan|__interceptor|__ubsan|fuzzer::|libFuzzer| in (malloc|calloc|realloc|free|operator new|operator delete)|libc\.so|libc-start|sysdeps\/| in __mem[a-z0-9_]*| in std::| in __gnu_cxx::| in main | in _start |libstdc\+\+/
  }
  /^ *#[0-9]+ 0x/ {
    if (!(section in top) && !runtime($0)) top[section] = $0
    next
  }
  /allocated by thread|previously allocated by/ { section = "alloc" }
  END {
    verdict = ("" in top) && top[""] ~ /libhdf5/
    if ("alloc" in top && top["alloc"] !~ /libhdf5/) verdict = 0
    print (verdict ? "upstream" : "ours")
  }' section=""
