// Timings of mesh generation, preparation and hydrostatics on SWATH-B meshes of growing size.
// Run: build/bench/bench_mesh
#include <benchmark/benchmark.h>

#include "seaload/hydrostatics/hydrostatics.hpp"
#include "seaload/mesh/generators.hpp"
#include "seaload/mesh/operations.hpp"

using namespace seaload;

namespace {
// SWATH-B with the diameter fixed (no displacement solve), `stations` panels along the hull.
GeneratedSwath fixed_swath(int64_t stations) {
  SwathParameters p;
  p.hull_diameter = 4.55;
  p.target_displacement = 0;
  MeshDensity d;
  d.panel_size = p.hull_length / static_cast<double>(stations);
  return generate_swath(p, d);
}
}  // namespace

static void GenerateSwathAtFixedDiameter(benchmark::State& state) {
  size_t panels = 0;
  for (auto _ : state) panels = fixed_swath(state.range(0)).mesh.faces.size();
  state.counters["panels"] = static_cast<double>(panels);
}
BENCHMARK(GenerateSwathAtFixedDiameter)->Arg(40)->Arg(80)->Arg(160)->Unit(benchmark::kMillisecond);

static void GenerateSwathForDisplacementAndCount(benchmark::State& state) {
  SwathParameters p;
  MeshDensity d;
  d.target_panels = static_cast<int>(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(generate_swath(p, d));
}
BENCHMARK(GenerateSwathForDisplacementAndCount)->Arg(800)->Arg(3000)->Unit(benchmark::kMillisecond);

static void HydrostaticsAndChecks(benchmark::State& state) {
  const Mesh m = fixed_swath(state.range(0)).mesh;
  for (auto _ : state) {
    Mesh copy = m;
    prepare_wetted_mesh(copy, "bench");
    benchmark::DoNotOptimize(compute_hydrostatics(copy));
    benchmark::DoNotOptimize(detect_symmetry(copy));
  }
  state.counters["panels"] = static_cast<double>(m.faces.size());
}
BENCHMARK(HydrostaticsAndChecks)->Arg(40)->Arg(80)->Arg(160)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
