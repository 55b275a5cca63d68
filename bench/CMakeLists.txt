# Benchmarks: each prints its own figures (docs/performance.md).
