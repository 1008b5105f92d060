// sphlab_bench: Google Benchmark programs for the hot parts of a step (docs/performance.md).
// Run e.g. `build/sphlab_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true`;
// the large cases are filtered out with --benchmark_filter='/(760|4800)$'. The times that
// matter are CPU times per iteration (the machine is shared: wall time includes waiting).
#include <benchmark/benchmark.h>

BENCHMARK_MAIN();
