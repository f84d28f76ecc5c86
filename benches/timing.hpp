// The timing loop of the C++ benchmark harnesses (benches/pinocchio_bench.cpp,
// benches/pinocchio_codegen_bench.cpp), the same as `urdyn bench`'s: a warm-up of at least
// 20 ms and 64 calls, then `batches` batches of about `batch_ms` each over states k % 64;
// returns the median and the minimum ns per call.
#pragma once

#include <algorithm>
#include <chrono>
#include <utility>
#include <vector>

template <typename F> static std::pair<double, double> time_it(F&& f, int batches, double batch_ms) {
  using clk = std::chrono::steady_clock;
  auto start = clk::now();
  long calls = 0;
  while (std::chrono::duration<double>(clk::now() - start).count() < 0.02 || calls < 64) { f(calls % 64); ++calls; }
  double per_call = std::chrono::duration<double>(clk::now() - start).count() / calls;
  long n = std::max<long>(64, (long)(batch_ms * 1e-3 / per_call));
  std::vector<double> t;
  for (int b = 0; b < batches; ++b) {
    auto s = clk::now();
    for (long k = 0; k < n; ++k) {
      f(k % 64);
      asm volatile("" : : : "memory");  // results in `data` count as used (DoNotOptimize)
    }
    t.push_back(std::chrono::duration<double>(clk::now() - s).count() * 1e9 / n);
  }
  std::sort(t.begin(), t.end());
  return {t[t.size() / 2], t[0]};
}
