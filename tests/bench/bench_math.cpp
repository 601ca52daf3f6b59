// Angle helpers sit in every estimator's inner loop; keep them cheap.
#include "core/math/angles.h"

#include <benchmark/benchmark.h>

static void BM_wrap360(benchmark::State& state) {
    double a = -12345.678;
    for (auto _ : state) {
        benchmark::DoNotOptimize(northseek::angles::wrap360(a));
        a += 1.2345;
    }
    state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_wrap360);
