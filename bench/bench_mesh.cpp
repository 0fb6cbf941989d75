// Timings of mesh generation, preparation and hydrostatics on SWATH-B meshes of growing size.
// Run: build/bench/bench_mesh
#include <benchmark/benchmark.h>

#include "seaload/hydrostatics/hydrostatics.hpp"
#include "seaload/mesh/generators.hpp"
#include "seaload/mesh/operations.hpp"

using namespace seaload;

static void GenerateSwathAtFixedDiameter(benchmark::State& state) {
  SwathParameters p;
  p.hull_diameter = 4.55;
  p.target_displacement = 0;
  MeshDensity d;
  d.panel_size = 73.2 / static_cast<double>(state.range(0));
  size_t panels = 0;
  for (auto _ : state) panels = generate_swath(p, d).mesh.faces.size();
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
  SwathParameters p;
  p.hull_diameter = 4.55;
  p.target_displacement = 0;
  MeshDensity d;
  d.panel_size = 73.2 / static_cast<double>(state.range(0));
  const Mesh m = generate_swath(p, d).mesh;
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
