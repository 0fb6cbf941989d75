// Cost of the translating-pulsating source's two evaluators (green/translating_pulsating.hpp) per
// point, at tau = U omega / g of 0.1 (below 1/4) and 0.3 (above), points at R/|V| of 1.5 to 6:
// the closed form at its default tolerance 1e-9 and at the panel solve's table's 1e-5.
// Run: build/bench/bench_translating_pulsating
#include <chrono>
#include <cstdio>

#include "seaload/green/translating_pulsating.hpp"

using namespace seaload;

int main() {
  const Real g = 9.81, omega = 2;
  std::printf("%5s | %14s %14s %14s %8s\n", "tau", "closed ms 1e-9", "closed ms 1e-5", "reference ms", "ratio");
  for (Real tau : {0.1, 0.3}) {
    const Real U = tau * g / omega;
    Complex sink = 0;  // keeps the calls
    auto time = [&](auto&& evaluate, int n) {
      const auto t0 = std::chrono::steady_clock::now();
      for (int i = 0; i < n; ++i) sink += evaluate(0.5 + 2.0 * i / n, 0.3, -0.4, omega, U, g).value;
      return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() / n * 1e3;
    };
    const double fast = time([](auto... a) { return translating_pulsating(a...); }, 100);
    const double table = time([](auto... a) { return translating_pulsating(a..., 1e-5); }, 100);
    const double reference = time(translating_pulsating_reference, 5);
    std::printf("%5.2f | %14.2f %14.2f %14.1f %8.0f   (%g)\n", tau, fast, table, reference, reference / fast, sink.real());
  }
}
