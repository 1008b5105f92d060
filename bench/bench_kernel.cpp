// The kernel on its own: W and (1/r) dW/dr of the quintic over a spread of distances, as the
// density pass evaluates them (one square root and one division per pair, vectorised).
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "sph/kernels/kernel.hpp"

namespace {

std::vector<double> distances_squared(std::size_t n) {
  std::vector<double> r2(n);
  for (std::size_t k = 0; k < n; ++k) {
    const double r = 0.05 + 0.95 * static_cast<double>(k) / static_cast<double>(n);
    r2[k] = r * r;
  }
  return r2;
}

void BM_QuinticWAndF(benchmark::State& state) {
  const sph::QuinticKernel kernel(1.0);
  const std::vector<double> r2 = distances_squared(1024);
  std::vector<double> w(r2.size()), f(r2.size());
  for (auto _ : state) {
#pragma omp simd
    for (std::size_t k = 0; k < r2.size(); ++k) {
      const double r = std::sqrt(r2[k]);
      w[k] = kernel.W(r);
      f[k] = kernel.dW_dr_over_r(r);
    }
    benchmark::DoNotOptimize(w.data());
    benchmark::DoNotOptimize(f.data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(r2.size()));
}
BENCHMARK(BM_QuinticWAndF);

// The same pairs through the table of kernel.evaluation = "table" (kernels/tabulated.hpp):
// looked up by r^2, no square root, no division; scalar, as the density pass runs it.
void BM_TabulatedWAndF(benchmark::State& state) {
  const sph::TabulatedKernel kernel{sph::QuinticKernel(1.0)};
  const std::vector<double> r2 = distances_squared(1024);
  std::vector<double> w(r2.size()), f(r2.size());
  for (auto _ : state) {
    for (std::size_t k = 0; k < r2.size(); ++k) {
      const sph::TabulatedKernel::Values v = kernel.of_r2(r2[k]);
      w[k] = v.w;
      f[k] = v.f;
    }
    benchmark::DoNotOptimize(w.data());
    benchmark::DoNotOptimize(f.data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(r2.size()));
}
BENCHMARK(BM_TabulatedWAndF);

}  // namespace
