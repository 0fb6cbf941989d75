// Long-term design values for 50 responses x 13 headings x 3 speeds over the IACS Rec. 34 North
// Atlantic table, and environmental contours. Run: build/bench/bench_statistics
#include <benchmark/benchmark.h>

#include <cmath>

#include "seaload/environment/contour.hpp"
#include "seaload/stats/long_term.hpp"

using namespace seaload;

namespace {

// 50 synthetic responses: lightly damped resonances at different frequencies, varying with
// heading and speed, on a 100-point frequency grid.
std::vector<TransferFunction> responses() {
  std::vector<Real> w;
  for (int i = 0; i < 100; ++i) w.push_back(0.1 + 0.03 * i);
  std::vector<Real> headings, speeds = {0, 10, 20};
  for (int h = 0; h <= 12; ++h) headings.push_back(15.0 * h);
  std::vector<TransferFunction> out;
  for (int r = 0; r < 50; ++r) {
    const Real wn = 0.4 + 0.02 * r;
    std::vector<std::vector<std::vector<Real>>> a(3, std::vector<std::vector<Real>>(13, std::vector<Real>(w.size())));
    for (int s = 0; s < 3; ++s)
      for (int h = 0; h < 13; ++h)
        for (size_t k = 0; k < w.size(); ++k) {
          const Real x = w[k] / wn;
          a[s][h][k] = (1 + 0.3 * std::cos(headings[h] * pi / 180)) / std::sqrt(std::pow(1 - x * x, 2) + std::pow(0.1 * x, 2));
        }
    out.emplace_back("r" + std::to_string(r), w, headings, speeds, a);
  }
  return out;
}

}  // namespace

static void LongTermFiftyResponses(benchmark::State& state) {
  const auto tfs = responses();
  const ScatterDiagram sd = read_scatter_diagram(SEALOAD_SCATTER_DIR "/iacs_rec34_north_atlantic.csv");
  LongTermSetup setup;
  for (int h = 0; h <= 12; ++h) setup.headings.push_back({15.0 * h, 1.0 / 13});
  setup.speeds = {{0, 1.0 / 3}, {10, 1.0 / 3}, {20, 1.0 / 3}};
  for (auto _ : state) {
    Real sum = 0;
    for (auto& cases : long_term_cases(tfs, sd, setup)) sum += LongTermStatistics(std::move(cases), sd.duration_hours).value_at_probability(1e-8);
    benchmark::DoNotOptimize(sum);
  }
}
BENCHMARK(LongTermFiftyResponses)->Unit(benchmark::kMillisecond);

static void Contour(benchmark::State& state) {
  const JointModel m = predefined_joint_model("vbg2012");
  const auto method = static_cast<ContourMethod>(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(environmental_contour(m, 25, 3, method));
}
BENCHMARK(Contour)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
