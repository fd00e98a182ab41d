// bench_perception: the perception stages' benchmarks live in
// perception_*_bench.cpp; this file only runs them.
#include <benchmark/benchmark.h>

BENCHMARK_MAIN();
