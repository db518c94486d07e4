// Google Benchmark entry point for every suite in bench/micro/.
#include <benchmark/benchmark.h>

BENCHMARK_MAIN();
